# Tests of the train module, one file per source file of src/train/.
dancepro_test_suite(train TORCH SOURCES
)
