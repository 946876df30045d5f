#include "core/mapped_array.h"

#include <gtest/gtest.h>

#include <array>
#include <span>
#include <utility>
#include <vector>

namespace pam {
namespace {

TEST(MappedArray, OwnsTheVectorItIsGiven) {
  const MappedArray<int> a(std::vector<int>{3, 1, 4});
  EXPECT_FALSE(a.borrowing());
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0], 3);
  EXPECT_EQ(a.front(), 3);
  EXPECT_EQ(a.back(), 4);
  EXPECT_EQ(std::vector<int>(a.begin(), a.end()), (std::vector<int>{3, 1, 4}));
}

TEST(MappedArray, ACopyOfAnOwningArrayViewsItsOwnCopy) {
  auto a = std::make_unique<MappedArray<int>>(std::vector<int>{1, 2, 3});
  const MappedArray<int> b = *a;
  MappedArray<int> c;
  c = *a;
  EXPECT_NE(b.data(), a->data());
  EXPECT_NE(c.data(), a->data());
  a.reset();  // b and c do not point into a's vector
  EXPECT_EQ(std::vector<int>(b.begin(), b.end()), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(std::vector<int>(c.begin(), c.end()), (std::vector<int>{1, 2, 3}));
}

TEST(MappedArray, AMovedOwningArrayKeepsItsElementsWhereTheyWere) {
  MappedArray<int> a(std::vector<int>{5, 6});
  const int* where = a.data();
  MappedArray<int> b = std::move(a);
  EXPECT_EQ(b.data(), where);
  EXPECT_TRUE(a.empty());  // NOLINT(bugprone-use-after-move): moved-from is empty, by contract
  MappedArray<int> c;
  c = std::move(b);
  EXPECT_EQ(c.data(), where);
  EXPECT_EQ(c.size(), 2u);
  EXPECT_EQ(c[1], 6);
}

TEST(MappedArray, ABorrowingArrayAndItsCopiesViewTheLentMemory) {
  const std::array<double, 4> memory{1.5, 2.5, 3.5, 4.5};
  const MappedArray<double> a = MappedArray<double>::borrowed(memory.data(), memory.size());
  EXPECT_TRUE(a.borrowing());
  const MappedArray<double> b = a;
  MappedArray<double> c;
  c = MappedArray<double>(b);
  for (const MappedArray<double>* m : {&a, &b, static_cast<const MappedArray<double>*>(&c)}) {
    EXPECT_TRUE(m->borrowing());
    EXPECT_EQ(m->data(), memory.data());
    EXPECT_EQ(m->size(), 4u);
  }
  const std::span<const double> s = c;
  EXPECT_EQ(s.data(), memory.data());
  EXPECT_EQ(s.size(), 4u);
}

TEST(MappedArray, AssigningAnOwningArrayOverABorrowingOneOwnsAgain) {
  const std::array<int, 2> memory{7, 8};
  MappedArray<int> a = MappedArray<int>::borrowed(memory.data(), memory.size());
  a = MappedArray<int>(std::vector<int>{9});
  EXPECT_FALSE(a.borrowing());
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0], 9);
  EXPECT_NE(a.data(), memory.data());
}

TEST(MappedArray, SelfAssignmentKeepsTheElements) {
  MappedArray<int> a(std::vector<int>{1, 2});
  MappedArray<int>& same = a;
  a = same;
  EXPECT_EQ(a.size(), 2u);
  EXPECT_EQ(a[1], 2);
  a = std::move(same);
  EXPECT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0], 1);
}

}  // namespace
}  // namespace pam
