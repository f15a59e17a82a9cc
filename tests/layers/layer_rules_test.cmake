# One case of the layer rules (cmake/Layers.cmake), on the two-layer project in fixture/:
#   cmake -DCASE=declared|undeclared|leaked|cycle|not_a_layer -DSOURCE_DIR=<repo> -DWORK_DIR=<dir>
#         -DGENERATOR=<gen> -DCXX=<compiler> -P layer_rules_test.cmake
# declared    top declares base: it builds
# undeclared  top includes base's header without declaring it: the include is not found
# leaked      as undeclared, but base's headers reach every target: the layer check fails the build
# cycle       base declares top, which comes after it: configuring fails
# not_a_layer top declares `warnings`, a target named dancepro_warnings but no layer: configuring fails
set(fixture ${SOURCE_DIR}/tests/layers/fixture)
set(build ${WORK_DIR}/${CASE})
file(REMOVE_RECURSE ${build})
set(options -DDANCEPRO_SOURCE_DIR=${SOURCE_DIR} -DCMAKE_CXX_COMPILER=${CXX})
if(CASE STREQUAL "declared")
  list(APPEND options -DTOP_DEPENDS=base)
  set(fails_at "")
elseif(CASE STREQUAL "undeclared")
  set(fails_at build)
  set(expected "dancepro/base/base.hpp: No such file or directory")
elseif(CASE STREQUAL "leaked")
  list(APPEND options -DLEAK=ON)
  set(fails_at build)
  set(expected "layer top sees the headers of base, which it does not declare")
elseif(CASE STREQUAL "cycle")
  list(APPEND options -DTOP_DEPENDS=base -DBASE_DEPENDS=top)
  set(fails_at configure)
  set(expected "layer base: depends on 'top', which is not a layer declared before it")
elseif(CASE STREQUAL "not_a_layer")
  list(APPEND options -DTOP_DEPENDS=warnings)
  set(fails_at configure)
  set(expected "layer top: depends on 'warnings', which is not a layer declared before it")
else()
  message(FATAL_ERROR "unknown CASE '${CASE}'")
endif()

execute_process(COMMAND ${CMAKE_COMMAND} -S ${fixture} -B ${build} -G ${GENERATOR} ${options}
                RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
set(stage configure)
if(status EQUAL 0)
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${build}
                  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
  set(stage build)
endif()

if(fails_at STREQUAL "")
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${CASE}: the ${stage} failed, expected the fixture to build:\n${output}")
  endif()
elseif(status EQUAL 0)
  message(FATAL_ERROR "${CASE}: the fixture built, expected the ${fails_at} to fail with '${expected}'")
elseif(NOT stage STREQUAL fails_at)
  message(FATAL_ERROR "${CASE}: the ${stage} failed, expected the ${fails_at} to:\n${output}")
else()
  string(FIND "${output}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${CASE}: the ${stage} failed without '${expected}':\n${output}")
  endif()
endif()
