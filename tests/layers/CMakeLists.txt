# The layer rules of cmake/Layers.cmake on a two-layer fixture: a declared include builds; an
# undeclared one, a leaked include path, a cycle and a dependency on a target that is no layer each
# fail (a few seconds a case).
foreach(case declared undeclared leaked cycle not_a_layer)
  add_test(NAME LayerRules.${case}
           COMMAND ${CMAKE_COMMAND} -DCASE=${case} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/fixture-builds -DGENERATOR=${CMAKE_GENERATOR}
                   -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/layer_rules_test.cmake)
  set_tests_properties(LayerRules.${case} PROPERTIES LABELS layers TIMEOUT 120)
endforeach()
