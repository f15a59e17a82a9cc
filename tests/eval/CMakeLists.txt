# Tests of the eval module, one file per source file of src/eval/.
dancepro_test_suite(eval SOURCES
)
