# libFuzzer targets (the `fuzz` preset: clang, -fsanitize=fuzzer-no-link,address,undefined on every
# translation unit; only the fuzzer executables link libFuzzer's main).
#   cmake --preset fuzz && cmake --build build/fuzz --target fuzz_bvh_parser
#   fuzz/make-bvh-seed-corpus.sh build/fuzz/bvh-seeds
#   build/fuzz/bin/fuzz_bvh_parser -dict=fuzz/bvh.dict -max_len=65536 -max_total_time=600 \
#       build/fuzz/bvh-corpus build/fuzz/bvh-seeds
#
# The target compiles the reader's own translation units rather than linking all of libdancepro,
# so that a fuzz build takes seconds and instruments only the code under test.
add_executable(fuzz_bvh_parser
  fuzz_bvh_parser.cpp
  ${PROJECT_SOURCE_DIR}/src/motion/bvh_file.cpp
  ${PROJECT_SOURCE_DIR}/src/motion/bvh_text_cursor.cpp
  ${PROJECT_SOURCE_DIR}/src/motion/bvh_reader.cpp
  ${PROJECT_SOURCE_DIR}/src/motion/bvh_frames_reader.cpp
  ${PROJECT_SOURCE_DIR}/src/motion/bvh_writer.cpp
  ${PROJECT_SOURCE_DIR}/src/io/error.cpp
  ${PROJECT_SOURCE_DIR}/src/io/atomic_file.cpp)
target_include_directories(fuzz_bvh_parser PRIVATE ${PROJECT_SOURCE_DIR}/src/io/include ${PROJECT_SOURCE_DIR}/src/motion/include)
# (Not dancepro_warnings: its -Wshadow=local is GCC-only; the main build checks these files.)
target_link_libraries(fuzz_bvh_parser PRIVATE Eigen3::Eigen)
target_compile_options(fuzz_bvh_parser PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
target_link_options(fuzz_bvh_parser PRIVATE -fsanitize=fuzzer)
