// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "util/interned_names.h"

#include <cstdint>
#include <cstring>
#include <memory>
#include <mutex>
#include <unordered_map>

namespace BT::detail {

namespace {

struct NameTable {
  std::mutex mutex;
  // The keys view the strings the values own.
  std::unordered_map<std::string_view, std::unique_ptr<const std::string>> names;
};

NameTable& table() {
  // Never destroyed: nodes may outlive the other statics.
  static NameTable* const names = new NameTable();
  return *names;
}

// The names this thread asked for recently, keyed by the caller's
// characters (where they are and how many) and checked byte for byte: a
// built-in node's constructor passes the same literal for every node of its
// type, and a tree's builder the same string per type, so most calls take
// no lock. Direct-mapped: one slot per key, found without a search.
struct RecentName {
  const char* data = nullptr;
  const std::string* interned = nullptr;  // its size is the key's
};
// 16 slots of 16 bytes: initial-exec TLS comes from the static TLS block,
// which a dlopen()ed library shares with every other one; keep it small.
constexpr size_t kRecent = 16;
// Initial-exec: the library's thread_locals are reached without a call to
// __tls_get_addr (as the tick's are).
thread_local RecentName t_recent[kRecent] __attribute__((tls_model("initial-exec")));

size_t recentSlot(std::string_view name) noexcept {
  const auto address = reinterpret_cast<uintptr_t>(name.data());
  return ((address >> 3) ^ (address >> 11) ^ name.size()) % kRecent;
}

}  // namespace

const std::string& internName(std::string_view name) {
  if (name.empty()) {
    static const std::string* const empty = new std::string();
    return *empty;
  }
  RecentName& recent = t_recent[recentSlot(name)];
  if (recent.data == name.data() && recent.interned != nullptr &&
      recent.interned->size() == name.size() &&
      std::memcmp(recent.interned->data(), name.data(), name.size()) == 0) {
    return *recent.interned;
  }
  NameTable& names = table();
  const std::string* interned = nullptr;
  {
    std::lock_guard<std::mutex> lock(names.mutex);
    auto it = names.names.find(name);
    if (it == names.names.end()) {
      auto owned = std::make_unique<const std::string>(name);
      const std::string_view key(*owned);
      it = names.names.emplace(key, std::move(owned)).first;
    }
    interned = it->second.get();
  }
  recent = RecentName{name.data(), interned};
  return *interned;
}

}  // namespace BT::detail
