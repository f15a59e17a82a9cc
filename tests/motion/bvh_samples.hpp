// BVH text shared by the reader tests: the real files they start from and a small sample whose
// line numbers the error tests check.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/test_paths.hpp"

namespace dancepro::test {

inline std::filesystem::path shared_bvh_dir() { return shared_dir() / "data/aistpp/bvh"; }
inline std::filesystem::path first_val_file() { return shared_bvh_dir() / "gBR_sBM_cAll_d04_mBR0_ch01.bvh"; }

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// `text` with the first `from` replaced by `to` (a test failure if `from` is absent).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the sample";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Two joints, an End Site, two frames; the line numbers below refer to this layout.
inline const std::string kSample =
    "HIERARCHY\n"                                                              // 1
    "ROOT Hips\n"                                                              // 2
    "{\n"                                                                      // 3
    "\tOFFSET 0 0 0\n"                                                         // 4
    "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"  // 5
    "\tJOINT Spine\n"                                                          // 6
    "\t{\n"                                                                    // 7
    "\t\tOFFSET 0 1 0\n"                                                       // 8
    "\t\tCHANNELS 3 Zrotation Yrotation Xrotation\n"                           // 9
    "\t\tEnd Site\n"                                                           // 10
    "\t\t{\n"                                                                  // 11
    "\t\t\tOFFSET 0 2 0\n"                                                     // 12
    "\t\t}\n"                                                                  // 13
    "\t}\n"                                                                    // 14
    "}\n"                                                                      // 15
    "MOTION\n"                                                                 // 16
    "Frames: 2\n"                                                              // 17
    "Frame Time: 0.033333\n"                                                   // 18
    "1 2 3 4 5 6 7 8 9\n"                                                      // 19
    "10 11 12 13 14 15 16 17 18\n";                                            // 20

}  // namespace dancepro::test
