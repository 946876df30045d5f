#pragma once
// For the tests of pam's own binary files (figures, density targets): a
// file's bytes, and a damaged copy written back and refused.

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "core/error.h"

namespace pam::test {

inline std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Writes `content` to `path`; `open(path)` must throw BadInput whose
// message holds `why`.
template <class Open>
void expect_refused(const std::string& path, const std::string& content, const std::string& why, Open open) {
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << content;
  }
  try {
    open(path);
    ADD_FAILURE() << "accepted: " << why;
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput) << why;
    EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
  }
}

}  // namespace pam::test
