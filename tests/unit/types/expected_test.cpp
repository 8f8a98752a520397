// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// contrib/expected.hpp (nonstd::expected, BT::Expected's template): the parts
// of the expected-lite API that 4.x programs use beyond has_value/value/error.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "behaviortree_cpp/contrib/expected.hpp"

namespace {

using Result = nonstd::expected<int, std::string>;
using Done = nonstd::expected<void, std::string>;

TEST(Expected, ComparesWithAValueAndWithAnError) {
  const Result five = 5;
  const Result failed = nonstd::make_unexpected(std::string("no"));
  EXPECT_TRUE(five == 5);
  EXPECT_TRUE(5 == five);
  EXPECT_TRUE(five != 6);
  EXPECT_FALSE(failed == 5);
  EXPECT_TRUE(failed == nonstd::make_unexpected(std::string("no")));
  EXPECT_TRUE(five != nonstd::make_unexpected(std::string("no")));
  EXPECT_TRUE(failed != nonstd::make_unexpected(std::string("other")));
  EXPECT_TRUE(five == Result(5));
}

TEST(Expected, EmplaceReplacesAnErrorWithAValue) {
  Result result(nonstd::unexpect, "bad");
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error(), "bad");
  EXPECT_EQ(result.emplace(3), 3);
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(*result, 3);
}

TEST(Expected, VoidHoldsSuccessOrAnError) {
  Done done;
  EXPECT_TRUE(done.has_value());
  EXPECT_NO_THROW(done.value());
  Done failed = nonstd::make_unexpected(std::string("stuck"));
  ASSERT_FALSE(failed);
  EXPECT_EQ(failed.error(), "stuck");
  try {
    failed.value();
    FAIL() << "no exception";
  } catch (const nonstd::bad_expected_access<std::string>& error) {
    EXPECT_EQ(error.error(), "stuck");
  }
  done = failed;
  EXPECT_TRUE(done == failed);
  done.emplace();
  EXPECT_TRUE(done.has_value());
  EXPECT_TRUE(done != failed);
  const Done moved(std::move(failed));
  EXPECT_EQ(moved.error(), "stuck");
}

// 4.x programs catch the error-independent base, as expected-lite and
// std::expected name it, and read the error type from the exception.
TEST(Expected, EveryBadAccessIsCaughtByTheVoidBase) {
  static_assert(
      std::is_same_v<nonstd::bad_expected_access<std::string>::error_type, std::string>);
  static_assert(std::is_base_of_v<nonstd::bad_expected_access<void>,
                                  nonstd::bad_expected_access<int>>);
  static_assert(
      std::is_same_v<nonstd::bad_expected_access<>, nonstd::bad_expected_access<void>>);
  Result failed = nonstd::make_unexpected(std::string("no value"));
  try {
    (void)failed.value();
    FAIL() << "no exception";
  } catch (const nonstd::bad_expected_access<void>& error) {
    EXPECT_STREQ(error.what(), "bad_expected_access");
    const auto* typed =
        dynamic_cast<const nonstd::bad_expected_access<std::string>*>(&error);
    ASSERT_NE(typed, nullptr);
    EXPECT_EQ(typed->error(), "no value");
  }
  Done stuck = nonstd::make_unexpected(std::string("stuck"));
  EXPECT_THROW(stuck.value(), std::exception);
  try {
    stuck.value();
    FAIL() << "no exception";
  } catch (nonstd::bad_expected_access<std::string>& error) {
    std::string taken = std::move(error).error();
    EXPECT_EQ(taken, "stuck");
  }
}

struct Fragile {
  explicit Fragile(int value) : value(value) {
    if (value < 0) {
      throw std::invalid_argument("negative");
    }
  }
  int value;
};

// A constructor that throws inside emplace leaves the old content in place
// (it was destroyed first, then destroyed again by the destructor).
TEST(Expected, EmplaceThatThrowsKeepsTheOldContent) {
  nonstd::expected<Fragile, std::string> held(Fragile(4));
  EXPECT_THROW(held.emplace(-1), std::invalid_argument);
  ASSERT_TRUE(held.has_value());
  EXPECT_EQ(held->value, 4);
}

// The value comparisons leave a type derived from expected to the
// same-type comparison (they made `a == b` ambiguous).
struct Derived : nonstd::expected<int, std::string> {
  using expected::expected;
};
TEST(Expected, DerivedTypesStillCompareWithEachOther) {
  const Derived a(1);
  const Derived b(1);
  EXPECT_TRUE(a == b);
  EXPECT_TRUE(a == 1);
}

}  // namespace
