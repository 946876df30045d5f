#include "core/loop_check.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace pam {
namespace {

// The steps of x -> f(x) from x0 until the check reports a repeat (or the limit).
template <class F>
int steps_to_report(int x0, F f, int limit, std::vector<int>* seen = nullptr) {
  LoopCheck<int> check;
  int x = x0;
  for (int step = 0; step < limit; ++step) {
    if (check.repeats(x)) return step;
    if (seen) seen->push_back(x);
    x = f(x);
  }
  return -1;
}

TEST(LoopCheck, NeverReportsAnIterationThatDoesNotRepeat) {
  EXPECT_EQ(steps_to_report(0, [](int x) { return x + 1; }, 10000), -1);
}

TEST(LoopCheck, ReportsOnlyARepeatedStateAndSoonAfterTheLoopStarts) {
  // Tails m and loop lengths L: x -> x + 1 up to m + L - 1, then back to m.
  for (int m = 0; m < 40; ++m)
    for (int L = 1; L < 40; ++L) {
      const auto f = [m, L](int x) { return x + 1 < m + L ? x + 1 : m; };
      std::vector<int> seen;
      const int at = steps_to_report(0, f, 100000, &seen);
      ASSERT_GE(at, m + L) << "m " << m << " L " << L;  // the first repeat is at step m + L
      // The state reported was seen before.
      int x = 0;
      for (int i = 0; i < at; ++i) x = f(x);
      EXPECT_NE(std::find(seen.begin(), seen.end(), x), seen.end());
      EXPECT_LE(at, 2 * std::max(m, L) + 2 * L + 2) << "m " << m << " L " << L;
    }
}

TEST(LoopCheck, PartsTogetherAndRestart) {
  LoopCheck<std::vector<int>, int> check;
  const std::vector<int> a{1, 2, 3}, b{1, 2};
  // Kept at steps 1, 2 and 4: (b, 1) differs from the kept (b, 0) in its
  // second part only; the sixth step is the fifth again.
  EXPECT_FALSE(check.repeats(a, 0));
  EXPECT_FALSE(check.repeats(a, 1));
  EXPECT_FALSE(check.repeats(b, 0));
  EXPECT_FALSE(check.repeats(b, 1));
  EXPECT_FALSE(check.repeats(a, 0));
  EXPECT_TRUE(check.repeats(a, 0));
  // Forgotten on restart (the kept (a, 0) does not count); kept again at 1 and 2.
  check.restart();
  EXPECT_FALSE(check.repeats(a, 0));
  EXPECT_FALSE(check.repeats(a, 0));
  EXPECT_FALSE(check.repeats(a, 0));
  EXPECT_TRUE(check.repeats(a, 0));
}

}  // namespace
}  // namespace pam
