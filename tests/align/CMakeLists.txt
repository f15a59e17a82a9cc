# Tests of the align module, one file per source file of src/align/.
dancepro_test_suite(align SOURCES
)
