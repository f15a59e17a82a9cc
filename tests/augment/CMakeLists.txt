# Tests of the augment module, one file per source file of src/augment/.
dancepro_test_suite(augment SOURCES
)
