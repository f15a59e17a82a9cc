# Turns files of the source tree into a generated .cpp that holds their bytes, so that a tool
# carries them (the `view` page's HTML, CSS and scripts live as real files in web/, linted and
# tested as such, never as strings in C++). cmake/embed_files_script.cmake writes the .cpp;
# editing one of the files regenerates it and rebuilds what links it.
#
#   dancepro_embed_files(OUTPUT <file.cpp> HEADER <dancepro/x/y.hpp> NAMESPACE <ns> FUNCTION <fn>
#                        BASE_DIR <dir> FILES <name> ...)
# defines `std::span<const EmbeddedFile> ns::fn()`, one entry {name, bytes} per file, in order.
function(dancepro_embed_files)
  cmake_parse_arguments(ARG "" "OUTPUT;HEADER;NAMESPACE;FUNCTION;BASE_DIR" "FILES" ${ARGN})
  set(_paths)
  foreach(_name IN LISTS ARG_FILES)
    list(APPEND _paths ${ARG_BASE_DIR}/${_name})
  endforeach()
  # A list cannot travel as one -D value on a command line; '|' separates the names instead.
  string(REPLACE ";" "|" _names "${ARG_FILES}")
  add_custom_command(
    OUTPUT ${ARG_OUTPUT}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${ARG_OUTPUT} -DHEADER=${ARG_HEADER} -DNAMESPACE=${ARG_NAMESPACE}
            -DFUNCTION=${ARG_FUNCTION} -DBASE_DIR=${ARG_BASE_DIR} -DNAMES=${_names}
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_files_script.cmake
    DEPENDS ${_paths} ${PROJECT_SOURCE_DIR}/cmake/embed_files_script.cmake
    COMMENT "Embedding ${ARG_FILES}"
    VERBATIM)
endfunction()
