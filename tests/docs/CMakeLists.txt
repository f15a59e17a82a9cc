# The commands the README and docs/ show, run as written (issue 21): a documented command that no
# longer works, or a test command that finds no test, fails here. They need the tools and the
# shipped sample, so the suite depends on every tool.
dancepro_test_suite(docs SOURCES
  doc_commands_test.cpp
  markdown_blocks.cpp
  markdown_blocks_test.cpp
)
add_dependencies(test_docs inspect features dtw augment eval)
if(DANCEPRO_WITH_TORCH)
  add_dependencies(test_docs enhance make-cache train-align train-enhance export-model)
endif()
