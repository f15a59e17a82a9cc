# Tests of the audio module, one file per source file of src/audio/.
dancepro_test_suite(audio SOURCES
)
