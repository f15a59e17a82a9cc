# Tests of the motion module, one file per source file of src/motion/.
dancepro_test_suite(motion SOURCES
  bvh_file_test.cpp
  bvh_reader_test.cpp
  bvh_writer_test.cpp
)
