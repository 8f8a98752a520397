// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// contrib/magic_enum.hpp, the enumerator names registerScriptingEnums<E>()
// registers: the default range, its customisation, the clipping to the
// underlying type, and the names compilers print for unusual scopes.
#include <gtest/gtest.h>

#include <cstdint>
#include <string_view>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/contrib/magic_enum.hpp"

namespace reflected {
enum class Color { BLUE = -3, RED = 0, GREEN = 5 };
enum class Wide { LOW = 10, HIGH = 1000 };
enum class Unwidened { HIGH = 1000 };
enum class Unsigned : uint8_t { A = 0, B = 127, C = 200 };
enum class Tiny : int8_t { LOWEST = -128, TOP = 127 };
enum Legacy { LEGACY_A, LEGACY_B };
}  // namespace reflected

namespace {
// Clang prints these as "(anonymous namespace)::Hidden::FIRST".
enum class Hidden { FIRST = 1, SECOND = 2 };
}  // namespace

template <>
struct magic_enum::customize::enum_range<reflected::Wide> {
  static constexpr int min = 0;
  static constexpr int max = 1000;
};
// Wider than int8_t: clipped to [-128, 127].
template <>
struct magic_enum::customize::enum_range<reflected::Tiny> {
  static constexpr int min = -1000;
  static constexpr int max = 1000;
};

namespace {

using reflected::Color;

TEST(EnumReflection, ListsTheEnumeratorsByValue_InTheDefaultRange) {
  const auto& entries = magic_enum::enum_entries<Color>();
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[0].first, Color::BLUE);
  EXPECT_EQ(entries[0].second, "BLUE");
  EXPECT_EQ(entries[1].second, "RED");
  EXPECT_EQ(entries[2].second, "GREEN");
  EXPECT_EQ(magic_enum::enum_name(Color::GREEN), "GREEN");
  EXPECT_EQ(magic_enum::enum_name(static_cast<Color>(4)), "");
  EXPECT_EQ(magic_enum::enum_cast<Color>("BLUE"), Color::BLUE);
  EXPECT_FALSE(magic_enum::enum_cast<Color>("PURPLE").has_value());
  EXPECT_EQ(magic_enum::enum_count<reflected::Legacy>(), 2u);
  EXPECT_EQ(magic_enum::enum_name(reflected::LEGACY_B), "LEGACY_B");
}

TEST(EnumReflection, SeesValuesOutsideTheDefaultRange_OnlyWhenCustomised) {
  EXPECT_EQ(magic_enum::enum_count<reflected::Unwidened>(), 0u);
  ASSERT_EQ(magic_enum::enum_count<reflected::Wide>(), 2u);
  EXPECT_EQ(magic_enum::enum_name(reflected::Wide::HIGH), "HIGH");
  EXPECT_EQ(magic_enum::enum_cast<reflected::Wide>("LOW"), reflected::Wide::LOW);

  BT::BehaviorTreeFactory factory;
  factory.registerScriptingEnums<reflected::Wide>();
  auto tree = factory.createTreeFromText(R"(
    <root BTCPP_format="4"><BehaviorTree ID="Main">
      <Script code="level := HIGH"/>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("level"), 1000);
}

TEST(EnumReflection, ClipsTheRangeToTheUnderlyingType) {
  // Unsigned: [0, 127], as magic_enum does; 200 is outside the default range.
  ASSERT_EQ(magic_enum::enum_count<reflected::Unsigned>(), 2u);
  EXPECT_EQ(magic_enum::enum_name(reflected::Unsigned::B), "B");
  EXPECT_EQ(magic_enum::enum_name(reflected::Unsigned::C), "");
  // A customised range wider than int8_t holds every int8_t value, once.
  ASSERT_EQ(magic_enum::enum_count<reflected::Tiny>(), 2u);
  EXPECT_EQ(magic_enum::enum_entries<reflected::Tiny>()[0].second, "LOWEST");
  EXPECT_EQ(magic_enum::enum_entries<reflected::Tiny>()[1].second, "TOP");
}

TEST(EnumReflection, NamesEnumeratorsOfAnAnonymousNamespace) {
  ASSERT_EQ(magic_enum::enum_count<Hidden>(), 2u);
  EXPECT_EQ(magic_enum::enum_name(Hidden::SECOND), "SECOND");

  BT::BehaviorTreeFactory factory;
  factory.registerScriptingEnums<Hidden>();
  auto tree = factory.createTreeFromText(R"(
    <root BTCPP_format="4"><BehaviorTree ID="Main">
      <Script code="which := SECOND"/>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("which"), 2);
}

}  // namespace

namespace {

enum class Byte : uint8_t { LOW = 1, MID = 5, TOP = 9 };

// The rest of magic_enum's API that 4.x programs call (spec 01 lists the
// header as public): all of it usable in constant expressions, as upstream.
TEST(EnumReflection, OffersTheIntegerIndexAndTypeNameFunctions) {
  static_assert(magic_enum::enum_integer(Byte::MID) == 5);
  static_assert(magic_enum::enum_cast<Byte>(9) == Byte::TOP);
  static_assert(!magic_enum::enum_cast<Byte>(2).has_value());
  static_assert(magic_enum::enum_names<Byte>()[1] == "MID");
  static_assert(magic_enum::enum_index(Byte::TOP) == 2);
  static_assert(magic_enum::enum_value<Byte>(0) == Byte::LOW);
  static_assert(magic_enum::enum_contains(Byte::LOW));
  static_assert(!magic_enum::enum_contains<Byte>(3));
  static_assert(magic_enum::enum_contains<Byte>("TOP"));
  static_assert(!magic_enum::enum_contains<Byte>("NONE"));
  EXPECT_EQ(magic_enum::enum_type_name<Byte>(), "Byte");
  EXPECT_EQ(magic_enum::enum_type_name<reflected::Color>(), "Color");
  EXPECT_FALSE(magic_enum::enum_index(static_cast<Byte>(4)).has_value());
}

}  // namespace
