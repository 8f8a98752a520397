// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// BT::Any (spec 04 §5): storage and original types, inline storage of small
// values, the safe-conversion rules of tryCast/cast, copyInto, castPtr and
// value semantics.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <typeindex>
#include <utility>
#include <vector>

#include "behaviortree_cpp/blackboard.h"
#include "behaviortree_cpp/utils/safe_any.hpp"

namespace {

using BT::Any;

enum class Color { RED = 0, GREEN = 1, BLUE = 2 };
enum Plain { PLAIN_A = 3, PLAIN_B = 7 };

struct SmallPod {
  int x = 0;
  int y = 0;
};

struct BigPod {
  std::array<char, 128> data{};
};

bool pointsInside(const void* ptr, const void* object, size_t size) {
  const auto* p = static_cast<const unsigned char*>(ptr);
  const auto* begin = static_cast<const unsigned char*>(object);
  return p >= begin && p < begin + size;
}

//---------------------------------------------------------------- storage

TEST(AnyStorage, IsEmpty_WhenDefaultConstructed) {
  Any any;
  EXPECT_TRUE(any.empty());
  EXPECT_FALSE(any.isNumber());
  EXPECT_FALSE(any.isString());
  EXPECT_EQ(any.type(), std::type_index(typeid(void)));
}

TEST(AnyStorage, CarriesTypeButNoValue_WhenBuiltFromTypeIndex) {
  Any any(std::type_index(typeid(int)));
  EXPECT_TRUE(any.empty());
  EXPECT_EQ(any.type(), std::type_index(typeid(int)));
  EXPECT_THROW((void)any.cast<int>(), std::runtime_error);
}

TEST(AnyStorage, StoresAsInt64AndKeepsOriginalType_WhenIntegral) {
  Any i(int(5));
  EXPECT_EQ(i.type(), std::type_index(typeid(int)));
  EXPECT_EQ(i.castedType(), typeid(int64_t));
  EXPECT_TRUE(i.isNumber());
  EXPECT_TRUE(i.isIntegral());
  EXPECT_TRUE(i.isType<int>());
  EXPECT_FALSE(i.isType<int64_t>());

  Any u8(uint8_t(200));
  EXPECT_EQ(u8.type(), std::type_index(typeid(uint8_t)));
  EXPECT_EQ(u8.castedType(), typeid(int64_t));

  Any b(true);
  EXPECT_EQ(b.type(), std::type_index(typeid(bool)));
  EXPECT_EQ(b.castedType(), typeid(int64_t));

  Any u32(uint32_t(7));
  EXPECT_EQ(u32.castedType(), typeid(int64_t));
}

TEST(AnyStorage, StoresAsUint64_WhenUnsigned64Bit) {
  Any u(uint64_t(42));
  EXPECT_EQ(u.type(), std::type_index(typeid(uint64_t)));
  EXPECT_EQ(u.castedType(), typeid(uint64_t));
  EXPECT_TRUE(u.isIntegral());
}

TEST(AnyStorage, StoresAsDouble_WhenFloat) {
  Any f(1.5f);
  EXPECT_EQ(f.type(), std::type_index(typeid(float)));
  EXPECT_EQ(f.castedType(), typeid(double));
  EXPECT_TRUE(f.isNumber());
  EXPECT_FALSE(f.isIntegral());
  EXPECT_DOUBLE_EQ(f.cast<double>(), 1.5);
  EXPECT_FLOAT_EQ(f.cast<float>(), 1.5f);
}

TEST(AnyStorage, StoresAsInt64_WhenEnum) {
  Any c(Color::BLUE);
  EXPECT_EQ(c.type(), std::type_index(typeid(Color)));
  EXPECT_EQ(c.castedType(), typeid(int64_t));
  EXPECT_EQ(c.cast<Color>(), Color::BLUE);
  EXPECT_EQ(c.cast<int>(), 2);

  Any p(PLAIN_B);
  EXPECT_EQ(p.castedType(), typeid(int64_t));
  EXPECT_EQ(p.cast<Plain>(), PLAIN_B);
}

TEST(AnyStorage, ReportsStdString_WhenBuiltFromAnyStringFlavour) {
  const char* c_str = "hello";
  std::string_view view = "view";
  Any a(std::string("str"));
  Any b(c_str);
  Any c(view);
  for (const Any* any : {&a, &b, &c}) {
    EXPECT_TRUE(any->isString());
    EXPECT_FALSE(any->isNumber());
    EXPECT_EQ(any->type(), std::type_index(typeid(std::string)));
    EXPECT_EQ(any->castedType(), typeid(std::string));
  }
  EXPECT_EQ(a.cast<std::string>(), "str");
  EXPECT_EQ(b.cast<std::string>(), "hello");
  EXPECT_EQ(c.cast<std::string>(), "view");
}

TEST(AnyStorage, StoresAsIs_WhenOtherType) {
  Any any(std::vector<int>{1, 2, 3});
  EXPECT_EQ(any.type(), std::type_index(typeid(std::vector<int>)));
  EXPECT_EQ(any.castedType(), typeid(std::vector<int>));
  EXPECT_FALSE(any.isNumber());
  EXPECT_FALSE(any.isString());
  EXPECT_EQ(any.cast<std::vector<int>>(), (std::vector<int>{1, 2, 3}));
}

TEST(AnyStorage, KeepsValueInsideObject_WhenTypeIsSmall) {
  Any any(SmallPod{1, 2});
  const SmallPod* ptr = any.castPtr<SmallPod>();
  ASSERT_NE(ptr, nullptr);
  EXPECT_EQ(ptr->y, 2);
  EXPECT_TRUE(pointsInside(ptr, &any, sizeof(Any)));

  Any str(std::string("short"));
  EXPECT_TRUE(pointsInside(str.castPtr<std::string>(), &str, sizeof(Any)));
}

TEST(AnyStorage, KeepsValueOnHeap_WhenTypeIsLarge) {
  BigPod pod;
  pod.data[100] = 'z';
  Any any(pod);
  const BigPod* ptr = any.castPtr<BigPod>();
  ASSERT_NE(ptr, nullptr);
  EXPECT_EQ(ptr->data[100], 'z');
  EXPECT_FALSE(pointsInside(ptr, &any, sizeof(Any)));
}

TEST(AnyStorage, MovesHeapValueWithoutCopy_WhenTypeIsLarge) {
  BigPod pod;
  Any source(pod);
  const BigPod* before = source.castPtr<BigPod>();
  Any target(std::move(source));
  EXPECT_EQ(target.castPtr<BigPod>(), before);
}

//---------------------------------------------------------------- tryCast / cast

TEST(AnyCast, ThrowsRuntimeError_WhenEmpty) {
  Any any;
  try {
    (void)any.tryCast<int>();
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "Any::cast failed because it is empty");
  }
  EXPECT_THROW((void)any.cast<std::string>(), std::runtime_error);
}

TEST(AnyCast, ReturnsValue_WhenStorageTypeMatches) {
  EXPECT_EQ(Any(int64_t(-7)).cast<int64_t>(), -7);
  EXPECT_EQ(Any(uint64_t(9)).cast<uint64_t>(), 9u);
  EXPECT_DOUBLE_EQ(Any(2.25).cast<double>(), 2.25);
  EXPECT_EQ(Any(std::string("abc")).cast<std::string>(), "abc");
}

TEST(AnyCast, ConvertsIntToDouble_WhenExactlyRepresentable) {
  auto res = Any(int(3)).tryCast<double>();
  ASSERT_TRUE(res.has_value()) << res.error();
  EXPECT_DOUBLE_EQ(*res, 3.0);
  EXPECT_DOUBLE_EQ(Any(int64_t((1LL << 53) - 1)).cast<double>(), 9007199254740991.0);
}

TEST(AnyCast, FailsIntToDouble_WhenAbove2Pow53) {
  EXPECT_FALSE(Any(int64_t(1LL << 53) + 1).tryCast<double>().has_value());
  EXPECT_FALSE(Any(int64_t(-(1LL << 53) - 1)).tryCast<double>().has_value());
  EXPECT_THROW((void)Any(uint64_t(1ULL << 60)).cast<double>(), std::runtime_error);
}

TEST(AnyCast, FailsDoubleToInt_WhenValueHasFraction) {
  auto res = Any(3.5).tryCast<int>();
  EXPECT_FALSE(res.has_value());
  EXPECT_FALSE(res.error().empty());
  EXPECT_THROW((void)Any(3.5).cast<int>(), std::runtime_error);
}

TEST(AnyCast, ConvertsDoubleToInt_WhenValueIsIntegral) {
  EXPECT_EQ(Any(4.0).cast<int>(), 4);
  EXPECT_EQ(Any(-2.0).cast<int64_t>(), -2);
}

TEST(AnyCast, FailsDoubleToInt_WhenOutOfRange) {
  EXPECT_FALSE(Any(1e20).tryCast<int64_t>().has_value());
  EXPECT_FALSE(Any(300.0).tryCast<uint8_t>().has_value());
  EXPECT_FALSE(Any(-1.0).tryCast<uint32_t>().has_value());
}

TEST(AnyCast, FailsNarrowing_WhenValueOutOfTargetRange) {
  EXPECT_FALSE(Any(int(300)).tryCast<uint8_t>().has_value());
  EXPECT_FALSE(Any(int(200)).tryCast<int8_t>().has_value());
  EXPECT_FALSE(Any(int(-200)).tryCast<int8_t>().has_value());
  EXPECT_FALSE(Any(int64_t(1) << 40).tryCast<int32_t>().has_value());
  EXPECT_THROW((void)Any(int(300)).cast<uint8_t>(), std::runtime_error);
}

TEST(AnyCast, ConvertsNarrowing_WhenValueInTargetRange) {
  EXPECT_EQ(Any(int(255)).cast<uint8_t>(), 255);
  EXPECT_EQ(Any(int(-128)).cast<int8_t>(), -128);
  EXPECT_EQ(Any(int64_t(70000)).cast<int32_t>(), 70000);
  EXPECT_EQ(Any(uint64_t(12)).cast<int>(), 12);
}

TEST(AnyCast, FailsNegativeToUnsigned) {
  EXPECT_FALSE(Any(int(-1)).tryCast<unsigned>().has_value());
  EXPECT_FALSE(Any(int(-1)).tryCast<uint64_t>().has_value());
  EXPECT_FALSE(Any(int(-1)).tryCast<uint8_t>().has_value());
}

TEST(AnyCast, FailsUint64ToSigned_WhenAboveMax) {
  EXPECT_FALSE(Any(std::numeric_limits<uint64_t>::max()).tryCast<int64_t>().has_value());
  EXPECT_EQ(Any(uint64_t(5)).cast<int64_t>(), 5);
}

TEST(AnyCast, ConvertsIntegerToBool_OnlyWhenZeroOrOne) {
  EXPECT_TRUE(Any(int(1)).cast<bool>());
  EXPECT_FALSE(Any(int(0)).cast<bool>());
  EXPECT_FALSE(Any(int(2)).tryCast<bool>().has_value());
  EXPECT_FALSE(Any(int(-1)).tryCast<bool>().has_value());
  EXPECT_FALSE(Any(uint64_t(7)).tryCast<bool>().has_value());
}

TEST(AnyCast, ConvertsFloatingToBool_WithPlainCast) {
  EXPECT_TRUE(Any(0.5).cast<bool>());
  EXPECT_FALSE(Any(0.0).cast<bool>());
}

TEST(AnyCast, ConvertsBoolToInt) {
  EXPECT_EQ(Any(true).cast<int>(), 1);
  EXPECT_EQ(Any(false).cast<int>(), 0);
  EXPECT_TRUE(Any(true).cast<bool>());
}

TEST(AnyCast, ParsesNumericPrefix_WhenStringToNumber) {
  EXPECT_EQ(Any(std::string("42")).cast<int>(), 42);
  EXPECT_EQ(Any(std::string("12abc")).cast<int>(), 12);
  EXPECT_DOUBLE_EQ(Any(std::string("3.25xyz")).cast<double>(), 3.25);
  EXPECT_EQ(Any("-5").cast<int64_t>(), -5);
  EXPECT_EQ(Any("7").cast<uint8_t>(), 7);
}

TEST(AnyCast, FailsStringToNumber_WhenNotANumber) {
  auto res = Any(std::string("abc")).tryCast<int>();
  ASSERT_FALSE(res.has_value());
  EXPECT_NE(res.error().find("Any failed string to number conversion"), std::string::npos)
      << res.error();
  EXPECT_FALSE(Any(std::string("")).tryCast<double>().has_value());
  EXPECT_THROW((void)Any("xyz").cast<double>(), std::runtime_error);
}

TEST(AnyCast, FailsStringToNumber_WhenOutOfRange) {
  // from_chars<T> (04 §5): a number T cannot hold is a failed string conversion.
  for (const auto& res : {Any("300").tryCast<uint8_t>(), Any("-1").tryCast<uint8_t>()}) {
    ASSERT_FALSE(res.has_value());
    EXPECT_EQ(res.error(), "Any failed string to number conversion");
  }
  EXPECT_FALSE(Any("-1").tryCast<unsigned>().has_value());
  EXPECT_FALSE(Any("2147483648").tryCast<int>().has_value());
  EXPECT_EQ(Any("2147483647").cast<int>(), 2147483647);
}

TEST(AnyCast, FailsStringToFloat_WhenOutsideFloatRange) {
  // Parsed as float, not as a double cast to float (which gave inf or 0).
  for (const char* text : {"1e39", "-1e39", "1e-50"}) {
    const auto res = Any(text).tryCast<float>();
    ASSERT_FALSE(res.has_value()) << text << " gave " << *res;
    EXPECT_EQ(res.error(), "Any failed string to number conversion") << text;
  }
  EXPECT_FLOAT_EQ(Any("3.4e38").cast<float>(), 3.4e38f);
  EXPECT_EQ(Any("0.1").cast<float>(), 0.1f);
  EXPECT_DOUBLE_EQ(Any("1e39").cast<double>(), 1e39);
}

TEST(AnyCast, FailsStringToBool) {
  EXPECT_FALSE(Any(std::string("1")).tryCast<bool>().has_value());
}

TEST(AnyCast, UsesToString_WhenNumberToString) {
  EXPECT_EQ(Any(int(42)).cast<std::string>(), "42");
  EXPECT_EQ(Any(int64_t(-3)).cast<std::string>(), "-3");
  EXPECT_EQ(Any(uint64_t(18446744073709551615ULL)).cast<std::string>(),
            "18446744073709551615");
  EXPECT_EQ(Any(2.5).cast<std::string>(), std::to_string(2.5));
}

TEST(AnyCast, ReportsNoSafeConversion_WhenTypesUnrelated) {
  Any vec(std::vector<int>{1});
  auto res = vec.tryCast<int>();
  ASSERT_FALSE(res.has_value());
  EXPECT_NE(res.error().find("[Any::convert]: no known safe conversion between"),
            std::string::npos)
      << res.error();
  try {
    (void)vec.cast<std::string>();
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no known safe conversion"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(Any(int(1)).tryCast<std::vector<int>>().has_value());
  EXPECT_FALSE(Any(SmallPod{}).tryCast<BigPod>().has_value());
}

TEST(AnyCast, ConvertsNumberToEnum) {
  EXPECT_EQ(Any(int(1)).cast<Color>(), Color::GREEN);
  EXPECT_EQ(Any(int64_t(2)).cast<Color>(), Color::BLUE);
  EXPECT_EQ(Any(int(7)).cast<Plain>(), PLAIN_B);
}

TEST(AnyCast, ConvertsIntegerStringToEnum) {
  EXPECT_EQ(Any(std::string("2")).cast<Color>(), Color::BLUE);
}

TEST(AnyCast, FailsToEnum_WhenStringIsNotAnInteger) {
  auto res = Any(std::string("GREEN")).tryCast<Color>();
  ASSERT_FALSE(res.has_value());
  EXPECT_NE(res.error().find("Any::cast failed to cast to enum type"), std::string::npos)
      << res.error();
  EXPECT_FALSE(Any(std::vector<int>{}).tryCast<Color>().has_value());
}

enum class Small : uint8_t { ZERO = 0, BIG = 200 };

// Through the underlying type, range-checked: a value cut to its low bits
// would silently be another enumerator.
TEST(AnyCast, FailsToEnum_WhenNumberOutsideTheUnderlyingType) {
  EXPECT_EQ(Any(int64_t(200)).cast<Small>(), Small::BIG);
  EXPECT_EQ(Any(uint64_t(200)).cast<Small>(), Small::BIG);
  EXPECT_EQ(Any(200.0).cast<Small>(), Small::BIG);
  EXPECT_EQ(Any("200").cast<Small>(), Small::BIG);
  for (const auto& res :
       {Any(int64_t(456)).tryCast<Small>(), Any(int64_t(-1)).tryCast<Small>(),
        Any(uint64_t(UINT64_MAX)).tryCast<Small>(), Any(456.0).tryCast<Small>(),
        Any(2.5).tryCast<Small>(), Any("456").tryCast<Small>()}) {
    ASSERT_FALSE(res.has_value()) << static_cast<int>(*res);
    EXPECT_EQ(res.error(), "Any::cast failed to cast to enum type");
  }
  EXPECT_FALSE(Any(int64_t(1) << 40).tryCast<Color>().has_value());  // int: would be 0
  EXPECT_FALSE(Any(int64_t(3000000000)).tryCast<Color>().has_value());
  EXPECT_EQ(Any(int64_t(-7)).cast<Color>(), static_cast<Color>(-7));
}

enum class Mask : uint64_t { NONE = 0, HIGH = uint64_t(1) << 63, ALL = ~uint64_t(0) };

// Any(E) stores a 64-bit unsigned enum's value as int64 bits: it reads back,
// as in 4.10 (the range check refused ALL and HIGH, stored as negatives).
TEST(AnyCast, RoundTripsA64BitUnsignedEnum) {
  EXPECT_EQ(Any(Mask::ALL).cast<Mask>(), Mask::ALL);
  EXPECT_EQ(Any(Mask::HIGH).cast<Mask>(), Mask::HIGH);
  EXPECT_EQ(Any(uint64_t(UINT64_MAX)).cast<Mask>(), Mask::ALL);
  // Every int64 is its bits, whether a number or a text (one rule, enumFromInt64).
  EXPECT_EQ(Any(int64_t(-1)).cast<Mask>(), Mask::ALL);
  EXPECT_EQ(Any(std::string("-1")).cast<Mask>(), Mask::ALL);
  EXPECT_EQ(Any(-1.0).cast<Mask>(), Mask::ALL);  // a script's -1 in an untyped entry
  EXPECT_EQ(Any(9223372036854775808.0).cast<Mask>(), Mask::HIGH);
  EXPECT_FALSE(Any(0.5).tryCast<Mask>().has_value());
  auto blackboard = BT::Blackboard::create();
  blackboard->set("mask", Mask::HIGH);
  EXPECT_EQ(blackboard->get<Mask>("mask"), Mask::HIGH);
}

TEST(AnyCast, ConvertsEnumToNumber) {
  EXPECT_EQ(Any(Color::GREEN).cast<int>(), 1);
  EXPECT_EQ(Any(Color::BLUE).cast<uint8_t>(), 2);
}

TEST(AnyCast, ConvertsUnsignedToUnsigned_WhenInRange) {
  EXPECT_EQ(Any(uint16_t(65535)).cast<uint16_t>(), 65535);
  EXPECT_EQ(Any(uint32_t(4000000000u)).cast<uint32_t>(), 4000000000u);
  EXPECT_EQ(Any(uint32_t(4000000000u)).cast<int64_t>(), 4000000000LL);
  EXPECT_FALSE(Any(uint32_t(4000000000u)).tryCast<int32_t>().has_value());
}

TEST(AnyCast, ReturnsCustomType_WhenStoredAsIs) {
  Any any(SmallPod{3, 4});
  auto res = any.tryCast<SmallPod>();
  ASSERT_TRUE(res.has_value());
  EXPECT_EQ(res->x, 3);
  EXPECT_EQ(res->y, 4);
}

//---------------------------------------------------------------- copyInto

TEST(AnyCopyInto, CopiesValueAndType_WhenDestinationEmpty) {
  Any src(int(5));
  Any dst;
  src.copyInto(dst);
  EXPECT_EQ(dst.type(), std::type_index(typeid(int)));
  EXPECT_EQ(dst.cast<int>(), 5);

  Any typed_empty(std::type_index(typeid(double)));
  Any(std::string("x")).copyInto(typed_empty);
  EXPECT_EQ(typed_empty.cast<std::string>(), "x");
}

TEST(AnyCopyInto, KeepsDestinationOriginalType_WhenSameStorage) {
  Any dst(uint8_t(3));
  Any(int(7)).copyInto(dst);
  EXPECT_EQ(dst.type(), std::type_index(typeid(uint8_t)));
  EXPECT_EQ(dst.cast<int>(), 7);
}

TEST(AnyCopyInto, CopiesString_WhenBothStrings) {
  Any dst(std::string("old"));
  Any("new value").copyInto(dst);
  EXPECT_EQ(dst.cast<std::string>(), "new value");
  EXPECT_EQ(dst.type(), std::type_index(typeid(std::string)));
}

TEST(AnyCopyInto, ConvertsToDestinationStorage_WhenBothNumbers) {
  Any dst_double(1.5);
  Any(int(4)).copyInto(dst_double);
  EXPECT_EQ(dst_double.castedType(), typeid(double));
  EXPECT_DOUBLE_EQ(dst_double.cast<double>(), 4.0);

  Any dst_int(int(1));
  Any(2.0).copyInto(dst_int);
  EXPECT_EQ(dst_int.castedType(), typeid(int64_t));
  EXPECT_EQ(dst_int.type(), std::type_index(typeid(int)));
  EXPECT_EQ(dst_int.cast<int>(), 2);
}

TEST(AnyCopyInto, Throws_WhenNumberConversionUnsafe) {
  Any dst_int(int(1));
  EXPECT_THROW(Any(2.5).copyInto(dst_int), std::runtime_error);
  EXPECT_EQ(dst_int.cast<int>(), 1);
  Any dst_u64(uint64_t(1));
  EXPECT_THROW(Any(int(-3)).copyInto(dst_u64), std::runtime_error);
}

TEST(AnyCopyInto, Throws_WhenKindsIncompatible) {
  Any dst_int(int(1));
  try {
    Any(std::string("5")).copyInto(dst_int);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("Any::copyInto fails"), std::string::npos)
        << e.what();
  }
  Any dst_vec(std::vector<int>{});
  EXPECT_THROW(Any(int(1)).copyInto(dst_vec), std::runtime_error);
  Any dst_str(std::string("s"));
  EXPECT_THROW(Any(SmallPod{}).copyInto(dst_str), std::runtime_error);
}

TEST(AnyCopyInto, ReplacesCustomValue_WhenSameCustomType) {
  Any dst(std::vector<int>{1});
  Any(std::vector<int>{4, 5}).copyInto(dst);
  EXPECT_EQ(dst.cast<std::vector<int>>(), (std::vector<int>{4, 5}));
}

//---------------------------------------------------------------- castPtr

TEST(AnyCastPtr, ReturnsStoragePointer_WhenStorageTypeMatches) {
  Any any(int(5));
  int64_t* p = any.castPtr<int64_t>();
  ASSERT_NE(p, nullptr);
  *p = 11;
  EXPECT_EQ(any.cast<int>(), 11);
  EXPECT_EQ(any.castPtr<int>(), nullptr);  // stored as int64_t, not int
  EXPECT_EQ(any.castPtr<double>(), nullptr);
}

TEST(AnyCastPtr, ModifiesString_WhenStringStored) {
  Any any(std::string("abc"));
  std::string* p = any.castPtr<std::string>();
  ASSERT_NE(p, nullptr);
  p->append("def");
  EXPECT_EQ(any.cast<std::string>(), "abcdef");
}

TEST(AnyCastPtr, ReturnsNull_WhenEmptyOrOtherType) {
  Any empty;
  EXPECT_EQ(empty.castPtr<int64_t>(), nullptr);
  Any vec(std::vector<int>{1, 2});
  EXPECT_EQ(vec.castPtr<std::string>(), nullptr);
  ASSERT_NE(vec.castPtr<std::vector<int>>(), nullptr);
  EXPECT_EQ(vec.castPtr<std::vector<int>>()->size(), 2u);
  const Any& cref = vec;
  EXPECT_NE(cref.castPtr<std::vector<int>>(), nullptr);
}

//---------------------------------------------------------------- value semantics

TEST(AnyValueSemantics, CopyIsIndependent_WhenString) {
  Any a(std::string("a fairly long string that will not fit in any SSO buffer"));
  Any b(a);
  b.castPtr<std::string>()->assign("changed");
  EXPECT_EQ(a.cast<std::string>(),
            "a fairly long string that will not fit in any SSO buffer");
  EXPECT_EQ(b.cast<std::string>(), "changed");
}

TEST(AnyValueSemantics, CopyAssignmentReplacesValueAndType) {
  Any a(int(1));
  Any b(std::string("text"));
  a = b;
  EXPECT_TRUE(a.isString());
  EXPECT_EQ(a.type(), std::type_index(typeid(std::string)));
  EXPECT_EQ(a.cast<std::string>(), "text");
  b = Any(2.5);
  EXPECT_EQ(a.cast<std::string>(), "text");
  EXPECT_DOUBLE_EQ(b.cast<double>(), 2.5);
  Any& self = a;
  a = self;
  EXPECT_EQ(a.cast<std::string>(), "text");
}

TEST(AnyValueSemantics, MoveTransfersValue) {
  Any a(std::string("moved"));
  Any b(std::move(a));
  EXPECT_EQ(b.cast<std::string>(), "moved");
  Any c;
  c = std::move(b);
  EXPECT_EQ(c.cast<std::string>(), "moved");
  EXPECT_EQ(c.type(), std::type_index(typeid(std::string)));
}

TEST(AnyValueSemantics, CopiesAndReleasesHeldObject_WhenSharedPtr) {
  auto shared = std::make_shared<int>(5);
  {
    Any a(shared);
    EXPECT_EQ(shared.use_count(), 2);
    Any b(a);
    EXPECT_EQ(shared.use_count(), 3);
    Any c(std::move(b));
    EXPECT_EQ(shared.use_count(), 3);
    a = Any(int(1));
    EXPECT_EQ(shared.use_count(), 2);
    EXPECT_EQ(*c.cast<std::shared_ptr<int>>(), 5);
  }
  EXPECT_EQ(shared.use_count(), 1);
}

TEST(AnyValueSemantics, CopiesLargeObjectDeeply) {
  BigPod pod;
  pod.data[0] = 'a';
  Any a(pod);
  Any b(a);
  b.castPtr<BigPod>()->data[0] = 'b';
  EXPECT_EQ(a.castPtr<BigPod>()->data[0], 'a');
  EXPECT_EQ(b.castPtr<BigPod>()->data[0], 'b');
}

TEST(AnyValueSemantics, KeepsEmbeddedNulBytes_WhenString) {
  std::string with_nul("a\0b", 3);
  Any a(with_nul);
  EXPECT_EQ(a.cast<std::string>().size(), 3u);
  EXPECT_EQ(a.cast<std::string>(), with_nul);
}

}  // namespace
