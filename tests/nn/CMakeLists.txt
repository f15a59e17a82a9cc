# Tests of the nn module, one file per source file of src/nn/.
dancepro_test_suite(nn TORCH SOURCES
)
