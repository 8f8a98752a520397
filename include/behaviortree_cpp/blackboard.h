// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <atomic>
#include <chrono>
#include <deque>
#include <memory>
#include <mutex>
#include <shared_mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "behaviortree_cpp/basic_types.h"
#include "behaviortree_cpp/contrib/json.hpp"  // complete, as 4.x: users call .dump() on ExportTreeToJSON
#include "behaviortree_cpp/exceptions.h"
#include "behaviortree_cpp/utils/entry_mutex.h"
#include "behaviortree_cpp/utils/locked_reference.hpp"
#include "behaviortree_cpp/utils/safe_any.hpp"

namespace BT {

/// Blackboard value locked for the lifetime of the object.
using AnyPtrLocked = LockedPtr<Any>;

class PolymorphicCastRegistry;

namespace detail {
/// What kind of C++ value a write comes from; decides the checks of Blackboard::set.
/// STRING is a std::string, whose new entry stays untyped (4.x); TEXT is any other
/// string-like value (a literal, a const char*, a string view): 4.x's Any(value)
/// holds it as a std::string, so its new entry is a strongly typed string.
enum class WriteOrigin : uint8_t { STRING, ARITHMETIC, ANY, OTHER, TEXT };

/// The origin of a string-like value of type T.
template <typename T>
constexpr WriteOrigin textOrigin() {
  return std::is_same_v<T, std::string> ? WriteOrigin::STRING : WriteOrigin::TEXT;
}
/// Time stamp for a blackboard write: the tree clock's time of the tick in
/// progress on this thread, else the steady clock. Cheap: no clock read inside a tick.
std::chrono::nanoseconds writeStamp() noexcept;
}  // namespace detail

/// A key/value store shared by the nodes of one (sub)tree. Each SubTree has
/// its own blackboard whose parent is the enclosing tree's blackboard; keys
/// reach the parent only through explicit remapping or autoremapping, and a
/// key starting with '@' addresses the root blackboard.
///
/// Thread-safety: the entry map is guarded by a shared mutex; each entry by
/// its own EntryMutex, held while a value is copied in or out. Remappings and
/// the autoremap flag are configured while the tree is built.
class Blackboard : public std::enable_shared_from_this<Blackboard> {
 public:
  using Ptr = std::shared_ptr<Blackboard>;

  struct Entry {
    Any value;
    TypeInfo info;
    StringConverter string_converter;
    mutable EntryMutex entry_mutex;
    /// Incremented on every write by set(), setOutput() and scripts.
    uint64_t sequence_id = 0;
    /// Time of the last write.
    std::chrono::nanoseconds stamp = std::chrono::nanoseconds{0};

    explicit Entry(const TypeInfo& entry_info)
        : value(entry_info.type()), info(entry_info),
          string_converter(entry_info.converter()) {}
    /// Copies value, type and converter (not the lock, sequence or stamp).
    Entry& operator=(const Entry& other);
  };

  /// A new blackboard; `parent` (held weakly) is the enclosing tree's one.
  static Ptr create(Ptr parent = {});

  virtual ~Blackboard() = default;
  Blackboard(const Blackboard&) = delete;
  Blackboard& operator=(const Blackboard&) = delete;

  /// Keys not found here (and not starting with '_') are looked up and created
  /// in the parent.
  void enableAutoRemapping(bool remapping);
  bool autoRemappingEnabled() const { return autoremapping_; }

  /// The entry for `key` ('@' root prefix, remapping and autoremapping
  /// applied), or nullptr. Thread-safe.
  std::shared_ptr<Entry> getEntry(const std::string& key) const;

  /// The value of `key`, locked; converts to false when the key is missing.
  AnyPtrLocked getAnyLocked(const std::string& key);
  AnyPtrLocked getAnyLocked(const std::string& key) const;

  [[deprecated("Use getAnyLocked instead")]] const Any* getAny(const std::string& key) const;
  [[deprecated("Use getAnyLocked instead")]] Any* getAny(const std::string& key);

  /// Copies the value of `key` into `value`. Returns false if the key is
  /// missing or was never written; throws std::runtime_error if the value
  /// cannot be converted to T.
  template <typename T>
  [[nodiscard]] bool get(const std::string& key, T& value) const;

  /// The value of `key`; throws RuntimeError when missing or never written,
  /// std::runtime_error when not convertible to T.
  template <typename T>
  [[nodiscard]] T get(const std::string& key) const;

  template <typename T>
  [[nodiscard]] Expected<Timestamp> getStamped(const std::string& key, T& value) const;
  template <typename T>
  [[nodiscard]] Expected<StampedValue<T>> getStamped(const std::string& key) const;

  /// Writes `value` into `key`, creating the entry if needed (through
  /// remapping). An entry keeps the type of its first typed write; a later
  /// write of another type must be convertible (text parsed with the entry's
  /// converter, numbers range-checked), else LogicError. Thread-safe.
  template <typename T>
  void set(const std::string& key, const T& value);

  /// Removes the local entry `key` (no remapping, no '@'); missing keys are ignored.
  void unset(const std::string& key);

  /// Type of the entry `key`, or nullptr.
  const TypeInfo* entryInfo(const std::string& key);

  /// Inside this blackboard `internal` refers to the parent's `external`.
  /// The first remapping of a key wins.
  void addSubtreeRemapping(StringView internal, StringView external);

  /// Prints the local entries and remappings to stdout.
  void debugMessage() const;

  /// The local keys (views into the stored keys).
  std::vector<StringView> getKeys() const;

  [[deprecated("This command is unsafe. Consider using Backup/Restore instead")]] void
  clear();

  /// 4.x's lock of the entries' map. Every entry here has its own lock, taken
  /// by each access (getAnyLocked holds one for you): this blackboard's mutex
  /// guards nothing else, so that code written for 4.x that locks it still
  /// compiles and excludes other such code.
  [[deprecated("Use getAnyLocked to access safely an Entry")]] std::recursive_mutex&
  entryMutex() const;

  /// Declares `key` with a type (no value). LogicError if it already exists
  /// with another strong type.
  void createEntry(const std::string& key, const TypeInfo& info);

  /// Copies every local entry into `dst` and removes dst's other local entries.
  void cloneInto(Blackboard& dst) const;

  /// The parent blackboard, or nullptr.
  Ptr parent();

  /// The top-most ancestor (this when there is no parent).
  Blackboard* rootBlackboard();
  const Blackboard* rootBlackboard() const;

  /// Safe while other threads read ports through this blackboard: a tree
  /// created over it by another factory replaces the registry under them.
  void setPolymorphicCastRegistry(std::shared_ptr<PolymorphicCastRegistry> registry);
  /// The registry last set (an empty pointer before); the reference stays
  /// valid while the blackboard lives.
  const std::shared_ptr<PolymorphicCastRegistry>& polymorphicCastRegistryPtr() const;

  // ---- Canopy internals (used by ports and scripts; not part of the 4.x API)

  /// A copy of the local (key, entry) pairs, safe to use while other threads
  /// add or remove entries (what the JSON export and the monitor read).
  std::vector<std::pair<std::string, std::shared_ptr<Entry>>> localEntries() const;

  /// Like getEntry; also returns the blackboard whose map holds the entry
  /// and, if `owner_epoch` is set, that blackboard's structureEpoch() read
  /// under the same lock as the entry: a removal after the lookup always
  /// shows as a newer epoch (reading it afterwards could miss one).
  std::shared_ptr<Entry> getEntryWithOwner(const std::string& key, Ptr* owner,
                                           uint64_t* owner_epoch = nullptr) const;

  /// set() with a type-erased value (what set<T> and setOutput call).
  void setValue(const std::string& key, Any&& value, const std::type_index& value_type,
                detail::WriteOrigin origin, TypeInfo (*make_info)());

  /// Creates (or finds) the entry for `key`, following '@', remapping and
  /// autoremapping exactly like a write would. Throws LogicError when the
  /// entry found is declared with another strong type than `info`.
  std::shared_ptr<Entry> createEntryImpl(const std::string& key, const TypeInfo& info);
  /// createEntryImpl() that returns an entry found whatever its type: for a
  /// write that checks its value against the entry's type itself (another
  /// thread may declare the key between the write's lookup and here).
  std::shared_ptr<Entry> findOrCreateEntry(const std::string& key, const TypeInfo& info);

  /// Incremented whenever an entry is removed, so that cached entry pointers
  /// (resolved ports) know they must look up again.
  uint64_t structureEpoch() const noexcept {
    return epoch_.load(std::memory_order_acquire);
  }

  /// Writes `value` into `entry` with the checks of set(). REQUIRES: the
  /// entry's mutex is held by the caller. Throws LogicError on a type conflict.
  static void assignToEntry(Entry& entry, const std::string& key, Any&& value,
                            const std::type_index& value_type, detail::WriteOrigin origin,
                            TypeInfo (*make_info)());
  /// assignToEntry(), and on a type conflict what set() does (04 §6.4):
  /// `lock` (the entry's) released, `printed.debugMessage()`, the LogicError.
  static void assignToEntry(std::unique_lock<EntryMutex>& lock, const Blackboard& printed,
                            Entry& entry, const std::string& key, Any&& value,
                            const std::type_index& value_type, detail::WriteOrigin origin,
                            TypeInfo (*make_info)());

 protected:
  explicit Blackboard(Ptr parent) : parent_bb_(std::move(parent)) {}

 private:
  std::shared_ptr<Entry> createEntryAt(const std::string& key, const TypeInfo& info,
                                       bool refuse_other_type);
  template <typename T>
  static TypeInfo makeInfoFor() {
    return TypeInfo::Create<T>();
  }
  std::shared_ptr<Entry> findLocal(const std::string& key, uint64_t* epoch = nullptr) const;
  [[noreturn]] static void throwCastFailure(const std::string& message);

  mutable std::shared_mutex storage_mutex_;
  std::unordered_map<std::string, std::shared_ptr<Entry>> storage_;
  std::weak_ptr<Blackboard> parent_bb_;
  std::unordered_map<std::string, std::string> internal_to_external_;
  // Every registry this blackboard was given, kept until it is destroyed: a
  // reader on another thread may still be using the one a newer tree
  // replaced (one per factory that built a tree over it). Appended under
  // `registries_mutex_`; `polymorphic_registry_` points at the current one.
  std::deque<std::shared_ptr<PolymorphicCastRegistry>> kept_registries_;
  std::mutex registries_mutex_;
  std::atomic<const std::shared_ptr<PolymorphicCastRegistry>*> polymorphic_registry_{nullptr};
  std::atomic<uint64_t> epoch_{0};
  bool autoremapping_ = false;
  mutable std::recursive_mutex legacy_entry_mutex_;  // entryMutex() only
};

/// Same as src.cloneInto(dst).
void BlackboardClone(const Blackboard& src, Blackboard& dst);

/// One JSON member per local entry (null when not convertible); JSON null for
/// an empty blackboard. Booleans are JSON booleans. Declared here, defined
/// with the JSON exporter (include behaviortree_cpp/json_export.h to use
/// the result).
nlohmann::json ExportBlackboardToJSON(const Blackboard& blackboard);

/// Creates or overwrites one entry per member that the exporter can decode.
void ImportBlackboardFromJSON(const nlohmann::json& json, Blackboard& blackboard);

namespace detail {
/// Polymorphic shared_ptr conversion of `value` to `wanted` through the
/// registry; empty Any when not possible.
Any polymorphicCast(const std::shared_ptr<PolymorphicCastRegistry>& registry, const Any& value,
                    const std::type_info& wanted);
/// The error of a failed read of `value` as the shared_ptr type `wanted`
/// (conversion error `error`): for types the registry relates, that the
/// object is not a `wanted` (a failed downcast), else castErrorMessage's.
std::string polymorphicCastFailure(
    const std::shared_ptr<PolymorphicCastRegistry>& registry, CastError error,
    const Any& value, const std::type_info& wanted);
/// The owner a port slot's or a script name's cached entry has before the
/// entry is found: a blackboard that exists, so that the test "is the
/// cached entry still valid" (owner's structureEpoch() equals the one
/// stored) needs no null test, with kUnresolvedEpoch stored, which no
/// blackboard's epoch ever reaches.
const std::shared_ptr<Blackboard>& unresolvedOwner();
constexpr uint64_t kUnresolvedEpoch = UINT64_MAX;

/// A blackboard entry found once and kept (a port slot's, a script name's),
/// with what tells whether it is still the blackboard's.
struct CachedEntry {
  std::shared_ptr<Blackboard::Entry> entry;
  // Blackboard whose map holds `entry`; unresolvedOwner() while `entry` is
  // null, so that current() needs no null test.
  std::shared_ptr<Blackboard> owner = unresolvedOwner();
  uint64_t epoch = kUnresolvedEpoch;  // owner's structureEpoch() when found

  /// The entry was found and its blackboard's structure has not changed
  /// since; then `entry` is not null.
  bool current() const noexcept { return owner->structureEpoch() == epoch; }
  void forget() noexcept {
    entry.reset();
    owner = unresolvedOwner();
    epoch = kUnresolvedEpoch;
  }
};

template <typename T>
struct IsSharedPtr : std::false_type {};
template <typename T>
struct IsSharedPtr<std::shared_ptr<T>> : std::true_type {};
}  // namespace detail

//---------------------------------------------------------------- templates

template <typename T>
bool Blackboard::get(const std::string& key, T& value) const {
  auto entry = getEntry(key);
  if (!entry) {
    return false;
  }
  std::unique_lock<EntryMutex> lock(entry->entry_mutex);
  if (entry->value.empty()) {
    return false;
  }
  const detail::CastError err = entry->value.convertTo(value);
  if (err == detail::CastError::OK) {
    return true;
  }
  if constexpr (detail::IsSharedPtr<T>::value) {
    Any cast = detail::polymorphicCast(polymorphicCastRegistryPtr(), entry->value, typeid(T));
    if (!cast.empty()) {
      value = *cast.castPtr<T>();
      return true;
    }
    throw std::runtime_error(detail::polymorphicCastFailure(
        polymorphicCastRegistryPtr(), err, entry->value, typeid(T)));
  }
  value = entry->value.cast<T>();  // throws std::runtime_error with the reason
  return true;
}

template <typename T>
T Blackboard::get(const std::string& key) const {
  auto entry = getEntry(key);
  if (!entry) {
    throw RuntimeError("Blackboard::get() error. Missing key [", key, "]");
  }
  using Value = std::remove_cv_t<T>;  // get<const std::string>: a copy anyway
  if constexpr (!detail::kAnyConvertsTo<Value> && !detail::IsSharedPtr<Value>::value) {
    // Copied out, as 4.x does: a type without a default constructor or an
    // assignment can be read (a shared_ptr may need a polymorphic cast).
    std::unique_lock<EntryMutex> lock(entry->entry_mutex);
    if (entry->value.empty()) {
      throw RuntimeError("Blackboard::get() error. Entry [", key,
                         "] hasn't been initialized, yet");
    }
    return entry->value.cast<Value>();
  } else {
    {
      std::unique_lock<EntryMutex> lock(entry->entry_mutex);
      if (entry->value.empty()) {
        throw RuntimeError("Blackboard::get() error. Entry [", key,
                           "] hasn't been initialized, yet");
      }
    }
    Value out{};
    if (!get(key, out)) {
      throw RuntimeError("Blackboard::get() error. Entry [", key,
                         "] hasn't been initialized, yet");
    }
    return out;
  }
}

template <typename T>
Expected<Timestamp> Blackboard::getStamped(const std::string& key, T& value) const {
  auto entry = getEntry(key);
  if (!entry) {
    return nonstd::make_unexpected(
        StrCat("Blackboard::getStamped() error. Missing key [", key, "]"));
  }
  std::unique_lock<EntryMutex> lock(entry->entry_mutex);
  if (entry->value.empty()) {
    return nonstd::make_unexpected(StrCat("Blackboard::getStamped() error. Entry [", key,
                                          "] hasn't been initialized, yet"));
  }
  const detail::CastError err = entry->value.convertTo(value);
  if (err != detail::CastError::OK) {
    if constexpr (detail::IsSharedPtr<T>::value) {
      // The polymorphic fallback of get() (04 §7 (b)).
      Any cast =
          detail::polymorphicCast(polymorphicCastRegistryPtr(), entry->value, typeid(T));
      if (!cast.empty()) {
        value = *cast.castPtr<T>();
        return Timestamp{entry->sequence_id, entry->stamp};
      }
      return nonstd::make_unexpected(detail::polymorphicCastFailure(
          polymorphicCastRegistryPtr(), err, entry->value, typeid(T)));
    }
    return nonstd::make_unexpected(
        detail::castErrorMessage(err, entry->value.type(), typeid(T), entry->value));
  }
  return Timestamp{entry->sequence_id, entry->stamp};
}

template <typename T>
Expected<StampedValue<T>> Blackboard::getStamped(const std::string& key) const {
  StampedValue<T> out;
  if (auto res = getStamped<T>(key, out.value)) {
    out.stamp = *res;
    return out;
  } else {
    return nonstd::make_unexpected(res.error());
  }
}

template <typename T>
void Blackboard::set(const std::string& key, const T& value) {
  if constexpr (std::is_same_v<T, Any>) {
    setValue(key, Any(value), value.type(), detail::WriteOrigin::ANY, &makeInfoFor<Any>);
  } else if constexpr (std::is_constructible_v<StringView, T>) {
    setValue(key, Any(std::string(StringView(value))), typeid(std::string),
            detail::textOrigin<T>(), &makeInfoFor<std::string>);
  } else if constexpr (std::is_arithmetic_v<T>) {
    setValue(key, Any(value), typeid(T), detail::WriteOrigin::ARITHMETIC, &makeInfoFor<T>);
  } else {
    setValue(key, Any(value), typeid(T), detail::WriteOrigin::OTHER, &makeInfoFor<T>);
  }
}

}  // namespace BT
