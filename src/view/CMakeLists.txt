# The `view` page (docs/view.md): the points of a dance, their quantised and compressed form, the
# feedback file, the song to embed, and the page itself, whose HTML, CSS and scripts are the files
# of web/viewer/, embedded at build time (cmake/EmbedFiles.cmake).
dancepro_layer(view DEPENDS io motion audio)
target_sources(dancepro_view PRIVATE
  dance_points.cpp
  dance_frame.cpp
  limbs.cpp
  quantised_positions.cpp
  feedback.cpp
  page_song.cpp
  viewer_assets.cpp
  viewer_page.cpp
)

include(${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake)
set(DANCEPRO_VIEWER_FILES
  viewer.html viewer.css
  page_errors.js motion_data.js orbit_camera.js stage_renderer.js playback_clock.js timeline.js viewer.js
  test_hook.js
  CACHE INTERNAL "the files of web/viewer/ that the page embeds (tests/view lints the same list)")
set(_generated ${CMAKE_CURRENT_BINARY_DIR}/viewer_asset_data.cpp)
dancepro_embed_files(OUTPUT ${_generated} HEADER dancepro/view/viewer_assets.hpp
                     NAMESPACE dancepro::view FUNCTION viewer_assets
                     BASE_DIR ${PROJECT_SOURCE_DIR}/web/viewer FILES ${DANCEPRO_VIEWER_FILES})
target_sources(dancepro_view PRIVATE ${_generated})
target_link_libraries(dancepro_view PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
