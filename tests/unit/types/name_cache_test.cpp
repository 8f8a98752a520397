// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The loader's and builder's name cache (src/util/name_cache.h, header only).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "../../../src/util/name_cache.h"

using BT::detail::NameCache;

TEST(NameCache, AnEmptyCache_FindsNothing) {
  NameCache<int> cache;
  EXPECT_EQ(cache.find("Sequence"), nullptr);
  EXPECT_EQ(cache.find(""), nullptr);
}

TEST(NameCache, FindsWhatWasInserted_AndNothingElse) {
  std::vector<std::string> names = {"",         "A",        "Sequence", "Fallback",
                                    "Sequence2", "SequenceWithMemory", "RetryUntilSuccessful",
                                    "Seq",       "sequence"};
  NameCache<int> cache;
  for (size_t i = 0; i < names.size(); i++) {
    cache.insert(names[i], static_cast<int>(i));
  }
  for (size_t i = 0; i < names.size(); i++) {
    const int* found = cache.find(names[i]);
    ASSERT_NE(found, nullptr) << names[i];
    EXPECT_EQ(*found, static_cast<int>(i)) << names[i];
  }
  for (const char* absent : {"B", "Sequenc", "SequenceWithMemorx", "Fallback ", "AB"}) {
    EXPECT_EQ(cache.find(absent), nullptr) << absent;
  }
}

// Every name hashes alike: only the byte comparison tells them apart, and
// every lookup walks one probe run.
struct SameHash {
  uint64_t operator()(std::string_view /*name*/) const noexcept { return 42; }
};

TEST(NameCache, NamesWithTheSameHash_AreToldApartByTheirBytes) {
  std::vector<std::string> names;
  for (char middle = 'a'; middle <= 'z'; middle++) {
    names.push_back(std::string("AAAAAAAA") + middle + "BBBBBBBB");
  }
  NameCache<int, SameHash> cache;
  for (size_t i = 0; i < names.size(); i += 2) {  // every other one
    cache.insert(names[i], static_cast<int>(i));
  }
  for (size_t i = 0; i < names.size(); i++) {
    const int* found = cache.find(names[i]);
    if (i % 2 == 0) {
      ASSERT_NE(found, nullptr) << names[i];
      EXPECT_EQ(*found, static_cast<int>(i));
    } else {
      EXPECT_EQ(found, nullptr) << names[i];
    }
  }
}

TEST(NameCache, GeneratedNamesThatDifferOnlyInTheMiddle_HashApart) {
  // Same length, same first and last eight bytes: a hash of those alone
  // would put all of them in one probe run.
  std::vector<uint64_t> hashes;
  for (int i = 0; i < 10000; i++) {
    char name[32];
    std::snprintf(name, sizeof(name), "Subtree_%04d_Behavior", i);
    hashes.push_back(NameCache<int>::hashOf(name));
  }
  std::sort(hashes.begin(), hashes.end());
  EXPECT_EQ(std::unique(hashes.begin(), hashes.end()), hashes.end());
  for (const char* a : {"AAAAAAAAaBBBBBBBB", "SequenceWithMemory", "x", "12345678"}) {
    std::string b = a;
    b[b.size() / 2] ^= 1;  // one flipped bit in the middle changes the hash
    EXPECT_NE(NameCache<int>::hashOf(a), NameCache<int>::hashOf(b)) << a;
  }
}

TEST(NameCache, KeepsEveryValueAcrossGrowth) {
  std::vector<std::string> names;
  for (int i = 0; i < 1000; i++) {
    names.push_back("Node" + std::to_string(i * 7919));
  }
  NameCache<std::string> cache;
  for (const auto& name : names) {
    cache.insert(name, name + "!");
  }
  for (const auto& name : names) {
    const std::string* found = cache.find(name);
    ASSERT_NE(found, nullptr) << name;
    EXPECT_EQ(*found, name + "!");
  }
  EXPECT_EQ(cache.find("Node1"), nullptr);
}
