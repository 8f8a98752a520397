// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// JsonExporter and the blackboard / tree JSON export and import.
#include "behaviortree_cpp/json_export.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <mutex>
#include <new>
#include <optional>
#include <set>
#include <string_view>
#include <thread>
#include <type_traits>

#include "behaviortree_cpp/bt_factory.h"
#include "json/blackboard_export.h"
#include "json/json_text.h"
#include "types/entry_key.h"
#include "types/numeric_safety.h"

namespace BT {

JsonExporter& JsonExporter::get() {
  static JsonExporter instance;
  return instance;
}

void JsonExporter::registerNames(const std::string& type_name,
                                 const std::type_index& type,
                                 const std::type_index& vector_type, const BT::TypeInfo& info,
                                 FromJsonConverter from, FromJsonConverter from_array) {
  // All or nothing: the copies and the maps' nodes first (what can run out
  // of memory), then moves. Out of memory part-way, a name found an empty
  // converter (std::bad_function_call) or half of its own.
  static_assert(std::is_nothrow_move_assignable_v<FromJsonConverter> &&
                std::is_nothrow_move_assignable_v<BT::TypeInfo>);
  FromJsonConverter from_by_name = from;
  FromJsonConverter array_by_name = from_array;
  BT::TypeInfo name_info = info;
  bool fresh[5] = {};
  try {
    fresh[0] = from_json_converters_.try_emplace(type_name).second;
    fresh[1] = from_json_array_converters_.try_emplace(type_name).second;
    fresh[2] = from_json_type_converters_.try_emplace(vector_type).second;
    fresh[3] = from_json_type_converters_.try_emplace(type).second;
    fresh[4] = type_names_.try_emplace(type_name).second;
  } catch (...) {
    if (fresh[0]) from_json_converters_.erase(type_name);
    if (fresh[1]) from_json_array_converters_.erase(type_name);
    if (fresh[2]) from_json_type_converters_.erase(vector_type);
    if (fresh[3]) from_json_type_converters_.erase(type);
    throw;
  }
  from_json_converters_.find(type_name)->second = std::move(from_by_name);
  from_json_array_converters_.find(type_name)->second = std::move(array_by_name);
  from_json_type_converters_.find(vector_type)->second = std::move(from_array);
  from_json_type_converters_.find(type)->second = std::move(from);
  type_names_.find(type_name)->second = std::move(name_info);
}

bool JsonExporter::toJson(const BT::Any& any, nlohmann::json& destination) const {
  using detail::AnyKind;
  switch (any.kind()) {
    case AnyKind::EMPTY:
      return false;
    case AnyKind::STRING:
      destination = any.rawString();
      return true;
    case AnyKind::INT64:
      // Booleans are stored as integers: keep them booleans in JSON. A script
      // may have stored another number in a bool entry (`flag = 5`): that is
      // written as the number, which a boolean would lose.
      if (any.type() == typeid(bool) && (any.rawInt64() == 0 || any.rawInt64() == 1)) {
        destination = any.rawInt64() != 0;
      } else {
        destination = any.rawInt64();
      }
      return true;
    case AnyKind::UINT64:
      destination = any.rawUint64();
      return true;
    case AnyKind::DOUBLE:
      destination = any.rawDouble();
      return true;
    case AnyKind::OTHER:
      break;
  }
  if (const auto* doubles = any.castPtr<std::vector<double>>()) {
    destination = *doubles;
  } else if (const auto* ints = any.castPtr<std::vector<int>>()) {
    destination = *ints;
  } else if (const auto* strings = any.castPtr<std::vector<std::string>>()) {
    destination = *strings;
  } else if (const auto* bools = any.castPtr<std::vector<bool>>()) {
    destination = *bools;
  } else if (auto it = to_json_converters_.find(any.type());
             it != to_json_converters_.end()) {
    it->second(any, destination);
  } else {
    return false;
  }
  return true;
}

namespace {

JsonExporter::Entry integerEntry(const nlohmann::json& source) {
  // 64-bit integers stay 64-bit (4.x truncated them to int).
  if (source.is_number_unsigned() &&
      source.get<uint64_t>() >
          static_cast<uint64_t>(std::numeric_limits<int64_t>::max())) {
    return {Any(source.get<uint64_t>()), TypeInfo::Create<uint64_t>()};
  }
  const auto value = source.get<int64_t>();
  if (value >= std::numeric_limits<int>::min() &&
      value <= std::numeric_limits<int>::max()) {
    return {Any(static_cast<int>(value)), TypeInfo::Create<int>()};
  }
  return {Any(value), TypeInfo::Create<int64_t>()};
}

// Whether a JSON value is an element of a std::vector<T> as it is: nlohmann's
// get<std::vector<int>> casts, so 3000000000 became -1294967296 and 2.5
// became 2, and it threw type_error for a string among numbers.
template <typename T>
bool holdsElementOf(const nlohmann::json& element) {
  if constexpr (std::is_same_v<T, int>) {
    if (element.is_number_unsigned()) {
      return element.get<uint64_t>() <=
             static_cast<uint64_t>(std::numeric_limits<int>::max());
    }
    return element.is_number_integer() &&
           element.get<int64_t>() >= std::numeric_limits<int>::min() &&
           element.get<int64_t>() <= std::numeric_limits<int>::max();
  } else if constexpr (std::is_same_v<T, double>) {
    return element.is_number();
  } else if constexpr (std::is_same_v<T, bool>) {
    return element.is_boolean();
  } else {
    return element.is_string();
  }
}

template <typename T>
const char* elementName() {
  if constexpr (std::is_same_v<T, int>) {
    return "an int";
  } else if constexpr (std::is_same_v<T, double>) {
    return "a number";
  } else if constexpr (std::is_same_v<T, bool>) {
    return "a bool";
  } else {
    return "a string";
  }
}

// A std::vector<T> of the JSON array `source`, or which element is none.
template <typename T>
JsonExporter::ExpectedEntry vectorEntry(const nlohmann::json& source) {
  if (!source.is_array()) {
    return nonstd::make_unexpected(StrCat("not an array: ", detail::shownJson(source)));
  }
  for (size_t i = 0; i < source.size(); i++) {
    if (!holdsElementOf<T>(source[i])) {
      return nonstd::make_unexpected(StrCat("element ", std::to_string(i), " (",
                                            detail::shownJson(source[i]), ") is not ",
                                            elementName<T>()));
    }
  }
  return JsonExporter::Entry{Any(source.get<std::vector<T>>()),
                             TypeInfo::Create<std::vector<T>>()};
}

// An array whose first element is an integer: ints, or doubles when one
// element is a number with a fraction or an exponent ([1, 2.5]).
JsonExporter::ExpectedEntry integerArrayEntry(const nlohmann::json& source) {
  const auto is_float = [](const nlohmann::json& e) { return e.is_number_float(); };
  if (std::any_of(source.begin(), source.end(), is_float)) {
    return vectorEntry<double>(source);
  }
  return vectorEntry<int>(source);
}

}  // namespace

JsonExporter::ExpectedEntry JsonExporter::fromJson(const nlohmann::json& source) const {
  if (source.is_null()) {
    return Entry{Any(), TypeInfo::Create<std::nullptr_t>()};
  }
  if (source.is_string()) {
    return Entry{Any(source.get<std::string>()), TypeInfo::Create<std::string>()};
  }
  if (source.is_boolean()) {
    return Entry{Any(source.get<bool>()), TypeInfo::Create<bool>()};
  }
  if (source.is_number_integer()) {
    return integerEntry(source);
  }
  if (source.is_number_float()) {
    return Entry{Any(source.get<double>()), TypeInfo::Create<double>()};
  }
  if (source.is_array()) {
    if (!source.empty() && !source[0].is_object()) {
      const auto& first = source[0];
      if (first.is_string()) {
        return vectorEntry<std::string>(source);
      }
      if (first.is_boolean()) {
        return vectorEntry<bool>(source);
      }
      if (first.is_number_integer()) {
        return integerArrayEntry(source);
      }
      if (first.is_number_float()) {
        return vectorEntry<double>(source);
      }
    }
    if (source.empty() || !source[0].is_object() || !source[0].contains("__type")) {
      return nonstd::make_unexpected(std::string("Missing field '__type'"));
    }
    const auto& type = source[0]["__type"];
    if (!type.is_string()) {
      return nonstd::make_unexpected(std::string("Invalid '__type' (must be string)"));
    }
    auto it = from_json_array_converters_.find(type.get<std::string>());
    if (it == from_json_array_converters_.end()) {
      return nonstd::make_unexpected(std::string("Type not found in registered list"));
    }
    return it->second(source);
  }
  if (!source.contains("__type") || !source["__type"].is_string()) {
    return nonstd::make_unexpected(std::string("Missing field '__type'"));
  }
  auto it = from_json_converters_.find(source["__type"].get<std::string>());
  if (it == from_json_converters_.end()) {
    return nonstd::make_unexpected(std::string("Type not found in registered list"));
  }
  return it->second(source);
}

JsonExporter::ExpectedEntry JsonExporter::fromJson(const nlohmann::json& source,
                                                   std::type_index type) const {
  if (auto it = from_json_type_converters_.find(type);
      it != from_json_type_converters_.end()) {
    return it->second(source);
  }
  if (type == typeid(std::vector<int>)) {
    return vectorEntry<int>(source);
  }
  if (type == typeid(std::vector<double>)) {
    return vectorEntry<double>(source);
  }
  if (type == typeid(std::vector<bool>)) {
    return vectorEntry<bool>(source);
  }
  if (type == typeid(std::vector<std::string>)) {
    return vectorEntry<std::string>(source);
  }
  return nonstd::make_unexpected(std::string("Type not found in registered list"));
}

namespace {

// The export of both forms: `lock` takes an entry's mutex, or says it could
// not (the entry is then exported as null).
template <typename LockEntry>
nlohmann::json exportEntries(const Blackboard& blackboard, const LockEntry& lock_entry) {
  nlohmann::json dest;  // stays null when there is no entry
  for (const auto& [name, entry] : blackboard.localEntries()) {
    nlohmann::json value;
    if (lock_entry(entry->entry_mutex)) {
      const std::unique_lock<EntryMutex> lock(entry->entry_mutex, std::adopt_lock);
      if (!JsonExporter::get().toJson(entry->value, value)) {
        value = nullptr;
      }
    }
    dest[name] = std::move(value);
  }
  return dest;
}

}  // namespace

nlohmann::json ExportBlackboardToJSON(const Blackboard& blackboard) {
  return exportEntries(blackboard, [](EntryMutex& mutex) {
    mutex.lock();
    return true;
  });
}

namespace detail {

nlohmann::json exportBlackboardWaitingAtMost(const Blackboard& blackboard,
                                             std::chrono::nanoseconds& budget) {
  using std::chrono::steady_clock;
  return exportEntries(blackboard, [&budget](EntryMutex& mutex) {
    // A write holds an entry for microseconds: a few tries find it free and
    // cost nothing from the budget, which only a longer hold (a LockedPtr)
    // spends. EntryMutex has no timed lock, hence the polling.
    for (int attempt = 0; attempt < 64; attempt++) {
      if (mutex.try_lock()) {
        return true;
      }
      std::this_thread::yield();
    }
    const steady_clock::time_point start = steady_clock::now();
    while (!mutex.try_lock()) {
      if (steady_clock::now() - start >= budget) {
        budget = std::chrono::nanoseconds(0);
        return false;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
    budget -= std::min<std::chrono::nanoseconds>(budget, steady_clock::now() - start);
    return true;
  });
}

}  // namespace detail

namespace {

// `decoded` (the JSON member `source` as the exporter reads it untyped) into
// `entry`. An entry declared with another type keeps values of its type: a
// number as a script's first write stores it (the declared kind when it
// fits, a bool, a float, an enum's value), a string through the type's
// converter, anything else decoded as the declared type (a registered
// converter, a built-in vector); a member none of these takes is skipped,
// like one no converter takes. Stored as it came, `{"speed": 3}` made a
// double entry hold an int (every later setOutput(2.5) threw "Invalid
// floating point to integer conversion"), and a string in an int entry made
// every write of an int fail.
void storeImported(Blackboard::Entry& entry, const nlohmann::json& source, Any&& decoded) {
  // A null (what the export writes for a value no converter takes) leaves
  // an existing entry as it is: imported back, a tree's own export emptied
  // such values.
  if (source.is_null()) {
    return;
  }
  std::unique_lock<EntryMutex> lock(entry.entry_mutex);
  if (!decoded.empty() &&
      (!entry.info.isStronglyTyped() || entry.info.type() == decoded.type())) {
    entry.value = std::move(decoded);
    return;
  }
  if (!entry.info.isStronglyTyped()) {
    return;  // nothing the untyped reading took, nothing to read it as
  }
  const TypeInfo declared = entry.info;  // a copy: the lock is released below
  lock.unlock();
  // Converters are a user's code: they run with the entry unlocked, and
  // whatever they throw skips the member.
  Any stored;
  try {
    if (decoded.isNumber() && declared.type() == typeid(std::string)) {
      // The number's JSON text, a string: kept as a number (what a script's
      // `name := 5` stores), the entry refused every later string write.
      stored = Any(source.dump());
    } else if (decoded.isNumber()) {
      stored = detail::numberForDeclaredEntry(declared, decoded);
    } else if (decoded.isString() && declared.converter()) {
      stored = declared.converter()(decoded.rawString());
    }
    if (stored.empty()) {
      if (auto typed = JsonExporter::get().fromJson(source, declared.type());
          typed && typed->first.type() == declared.type()) {
        stored = std::move(typed->first);
      }
    }
  } catch (const std::bad_alloc&) {
    throw;  // not a member that cannot be read as its type: reported, not skipped
  } catch (...) {
    return;  // "notnum" for an int, or a converter's own error: skipped
  }
  if (stored.empty()) {
    return;
  }
  lock.lock();
  if (entry.info.type() == declared.type()) {  // unless retyped meanwhile
    entry.value = std::move(stored);
  }
}

}  // namespace

void ImportBlackboardFromJSON(const nlohmann::json& json, Blackboard& blackboard) {
  if (!json.is_object()) {
    return;
  }
  for (const auto& [key, value] : json.items()) {
    // A key no entry can have ("", "@", "@@x": createEntryImpl refuses
    // them) is skipped: it threw half-way, and the members after it were
    // lost. ("@@x" would otherwise find the root's "x" if it existed.)
    if (!detail::isEntryKey(key)) {
      continue;
    }
    // Members the exporter cannot decode are skipped (spec 12 §8.2), also
    // when a converter throws on them (nlohmann's type_error for an array
    // of mixed types, or a user's converter): the members after them are
    // still imported. One the untyped reading refuses (an object without
    // "__type", an empty array) may still be read as an existing entry's
    // declared type.
    std::optional<JsonExporter::ExpectedEntry> decoded;
    try {
      decoded = JsonExporter::get().fromJson(value);
    } catch (const std::bad_alloc&) {
      throw;  // out of memory is no member the exporter cannot decode: not skipped
              // silently
    } catch (...) {
      decoded = JsonExporter::ExpectedEntry(nonstd::make_unexpected(std::string()));
    }
    auto entry = blackboard.getEntry(key);
    if (!*decoded) {
      if (entry) {
        storeImported(*entry, value, Any());
      }
      continue;
    }
    if (!entry) {
      // The entry created is the one written: looked up again, it may be
      // gone already (unset by another thread). It cannot be created when
      // the key is remapped into a parent blackboard that is gone.
      try {
        // A null (what the export writes for a type with no converter)
        // declares nothing: as a nullptr_t entry it refused every later
        // value, and a port of the type it stood for.
        // Declared with another type by another thread since getEntry():
        // the member goes in as that type, as if it came after.
        const TypeInfo& info = (*decoded)->second;
        entry = blackboard.findOrCreateEntry(
            key, info.type() == typeid(std::nullptr_t) ? TypeInfo() : info);
      } catch (const BehaviorTreeException&) {
        continue;
      }
    }
    storeImported(*entry, value, std::move((*decoded)->first));
  }
}

namespace {
// The member of ExportTreeToJSON's document that holds a subtree's blackboard.
const std::string& memberNameOf(const Tree::Subtree& subtree) {
  return subtree.instance_name.empty() ? subtree.tree_ID : subtree.instance_name;
}
}  // namespace

nlohmann::json ExportTreeToJSON(const Tree& tree) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& subtree : tree.subtrees) {
    out[memberNameOf(*subtree)] = ExportBlackboardToJSON(*subtree->blackboard);
  }
  return out;
}

void ImportTreeFromJSON(const nlohmann::json& json, Tree& tree) {
  if (json.size() != tree.subtrees.size()) {
    throw std::runtime_error("Number of blackboards don't match:");
  }
  // ExportTreeToJSON's document names each member after its subtree, and
  // nlohmann keeps members sorted by name: taken in that order (4.10), the
  // subtree "Arm" got the main tree's values and the main tree Arm's. By
  // name when every subtree has its member; in order for any other document.
  // Only when the names tell the subtrees apart: a SubTree named like the
  // main tree shares its member (ExportTreeToJSON kept one of the two).
  std::set<std::string_view> names;
  for (const auto& subtree : tree.subtrees) {
    names.insert(memberNameOf(*subtree));
  }
  const bool by_name =
      json.is_object() && names.size() == tree.subtrees.size() &&
      std::all_of(names.begin(), names.end(), [&](std::string_view name) {
        return json.contains(std::string(name));
      });
  if (by_name) {
    for (const auto& subtree : tree.subtrees) {
      ImportBlackboardFromJSON(json.at(memberNameOf(*subtree)), *subtree->blackboard);
    }
    return;
  }
  size_t index = 0;
  for (const auto& [name, content] : json.items()) {
    ImportBlackboardFromJSON(content, *tree.subtrees[index++]->blackboard);
  }
}

}  // namespace BT
