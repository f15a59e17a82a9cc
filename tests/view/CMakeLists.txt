# Tests of the view module (one file per source file of src/view/), the `view` tool, the page in
# a real browser (headless chromium; skipped without one), and the page's JavaScript (node).
dancepro_test_suite(view SOURCES
  view_fixtures.cpp
  dance_points_test.cpp
  dance_frame_test.cpp
  limbs_test.cpp
  quantised_positions_test.cpp
  feedback_test.cpp
  page_song_test.cpp
  viewer_page_test.cpp
  view_tool_test.cpp
  browser_test.cpp
)
add_dependencies(test_view view)  # view_tool_test and browser_test run build/bin/view

# The page's scripts: `node --check` on every file (a syntax error would only show in a browser)
# and `node --test` on the pure functions. Without node the tests say so and count as skipped.
set(_viewer_dir ${PROJECT_SOURCE_DIR}/web/viewer)
file(GLOB _viewer_tests CONFIGURE_DEPENDS ${_viewer_dir}/tests/*.test.js)
set(_viewer_scripts)
foreach(_name IN LISTS DANCEPRO_VIEWER_FILES)
  if(_name MATCHES "\\.js$")
    list(APPEND _viewer_scripts ${_viewer_dir}/${_name})
  endif()
endforeach()
find_program(DANCEPRO_NODE node)
if(DANCEPRO_NODE)
  foreach(_script IN LISTS _viewer_scripts _viewer_tests)
    get_filename_component(_name ${_script} NAME)
    add_test(NAME ViewerJs.Check.${_name} COMMAND ${DANCEPRO_NODE} --check ${_script})
    set_tests_properties(ViewerJs.Check.${_name} PROPERTIES LABELS view)
  endforeach()
  add_test(NAME ViewerJs.UnitTests COMMAND ${DANCEPRO_NODE} --test ${_viewer_tests})
  set_tests_properties(ViewerJs.UnitTests PROPERTIES LABELS view)
else()
  add_test(NAME ViewerJs.UnitTests
           COMMAND sh -c "echo 'node is not installed: the viewer scripts were not checked'; exit 77")
  set_tests_properties(ViewerJs.UnitTests PROPERTIES LABELS view SKIP_RETURN_CODE 77)
endif()
