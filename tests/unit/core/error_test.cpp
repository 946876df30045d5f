#include "core/error.h"

#include <gtest/gtest.h>

namespace pam {
namespace {

TEST(Error, FormatsWhatPathLineWhy) {
  EXPECT_EQ(format_error("cannot read mesh", "a.mesh", 12, "bad count"), "cannot read mesh 'a.mesh':12: bad count");
  EXPECT_EQ(format_error("cannot read mesh", "a.mesh", 0, "empty file"), "cannot read mesh 'a.mesh': empty file");
  EXPECT_EQ(format_error("internal error", "", 0, "x"), "internal error: x");
}

}  // namespace
}  // namespace pam
