# Tests of the data module, one file per source file of src/data/.
dancepro_test_suite(data TORCH SOURCES
)
