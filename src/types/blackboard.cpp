// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/blackboard.h"

#include <iostream>
#include <iterator>
#include <mutex>

#include "behaviortree_cpp/utils/polymorphic_cast_registry.hpp"
#include "types/entry_key.h"
#include "types/entry_read.h"
#include "types/numeric_safety.h"
#include "util/tick_time.h"

namespace BT {

namespace {
bool isPrivateKey(const std::string& key) { return !key.empty() && key.front() == '_'; }
}  // namespace

Blackboard::Entry& Blackboard::Entry::operator=(const Entry& other) {
  if (this != &other) {
    value = other.value;
    info = other.info;
    string_converter = other.string_converter;
  }
  return *this;
}

Blackboard::Ptr Blackboard::create(Ptr parent) { return Ptr(new Blackboard(std::move(parent))); }

const std::shared_ptr<Blackboard>& detail::unresolvedOwner() {
  // Never destroyed (a slot of a static tree may outlive any static here),
  // and handed out as a pointer without a control block: every unresolved
  // slot holds a copy, and copying it then costs no atomic increment.
  static const std::shared_ptr<Blackboard>* const kept =
      new std::shared_ptr<Blackboard>(Blackboard::create());
  static const std::shared_ptr<Blackboard> unowned(std::shared_ptr<Blackboard>(), kept->get());
  return unowned;
}

void Blackboard::enableAutoRemapping(bool remapping) { autoremapping_ = remapping; }

Blackboard::Ptr Blackboard::parent() { return parent_bb_.lock(); }

Blackboard* Blackboard::rootBlackboard() {
  Blackboard* bb = this;
  while (auto p = bb->parent_bb_.lock()) {
    bb = p.get();
  }
  return bb;
}

const Blackboard* Blackboard::rootBlackboard() const {
  return const_cast<Blackboard*>(this)->rootBlackboard();
}

std::shared_ptr<Blackboard::Entry> Blackboard::findLocal(const std::string& key,
                                                        uint64_t* epoch) const {
  std::shared_lock<std::shared_mutex> lock(storage_mutex_);
  auto it = storage_.find(key);
  if (it == storage_.end()) {
    return nullptr;
  }
  if (epoch != nullptr) {  // removals bump it under the exclusive lock
    *epoch = epoch_.load(std::memory_order_acquire);
  }
  return it->second;
}

namespace {
// An entry without a name could be read by no port ("{}" is a literal) and
// would only collect what a mistyped key wrote ("@" is the root's "").
void requireEntryName(const std::string& key) {
  if (key.empty() || key == "@") {
    throw LogicError("Blackboard: the key [", key, "] is empty: an entry needs a name");
  }
}
}  // namespace

std::shared_ptr<Blackboard::Entry> Blackboard::getEntry(const std::string& key) const {
  return getEntryWithOwner(key, nullptr);
}

std::shared_ptr<Blackboard::Entry> Blackboard::getEntryWithOwner(const std::string& key,
                                                                Ptr* owner,
                                                                uint64_t* owner_epoch) const {
  if (!key.empty() && key.front() == '@') {
    return rootBlackboard()->getEntryWithOwner(key.substr(1), owner, owner_epoch);
  }
  if (auto local = findLocal(key, owner_epoch)) {
    if (owner != nullptr) {
      *owner = std::const_pointer_cast<Blackboard>(shared_from_this());
    }
    return local;
  }
  if (auto parent = parent_bb_.lock()) {
    auto remap = internal_to_external_.find(key);
    if (remap != internal_to_external_.end()) {
      return parent->getEntryWithOwner(remap->second, owner, owner_epoch);
    }
    if (autoremapping_ && !isPrivateKey(key)) {
      return parent->getEntryWithOwner(key, owner, owner_epoch);
    }
  }
  return nullptr;
}

AnyPtrLocked Blackboard::getAnyLocked(const std::string& key) {
  if (auto entry = getEntry(key)) {
    return detail::lockedValue(std::move(entry));
  }
  return {};
}

AnyPtrLocked Blackboard::getAnyLocked(const std::string& key) const {
  if (auto entry = getEntry(key)) {
    return detail::lockedValue(std::move(entry));
  }
  return {};
}

const Any* Blackboard::getAny(const std::string& key) const {
  auto entry = getEntry(key);
  return entry ? &entry->value : nullptr;
}

Any* Blackboard::getAny(const std::string& key) {
  auto entry = getEntry(key);
  return entry ? &entry->value : nullptr;
}

void Blackboard::unset(const std::string& key) {
  std::unique_lock<std::shared_mutex> lock(storage_mutex_);
  if (storage_.erase(key) != 0) {
    epoch_.fetch_add(1, std::memory_order_acq_rel);
  }
}

const TypeInfo* Blackboard::entryInfo(const std::string& key) {
  auto entry = getEntry(key);
  return entry ? &entry->info : nullptr;
}

void Blackboard::addSubtreeRemapping(StringView internal, StringView external) {
  internal_to_external_.insert({std::string(internal), std::string(external)});
}

void Blackboard::debugMessage() const {
  // Entries are read after the map lock is released (entries are locked
  // first, never under a map lock), each type under its entry's lock.
  std::vector<std::pair<std::string, std::shared_ptr<Entry>>> entries;
  std::vector<std::pair<std::string, std::string>> remappings;
  {
    std::shared_lock<std::shared_mutex> lock(storage_mutex_);
    entries.assign(storage_.begin(), storage_.end());
    remappings.assign(internal_to_external_.begin(), internal_to_external_.end());
  }
  for (const auto& [key, entry] : entries) {
    std::cout << key << " (" << detail::entryInfoSnapshot(*entry).typeName() << ")\n";
  }
  for (const auto& [internal, external] : remappings) {
    std::cout << "[" << internal << "] remapped to port of parent tree [" << external << "]\n";
  }
  std::cout.flush();
}

std::vector<StringView> Blackboard::getKeys() const {
  std::shared_lock<std::shared_mutex> lock(storage_mutex_);
  std::vector<StringView> keys;
  keys.reserve(storage_.size());
  for (const auto& [key, entry] : storage_) {
    keys.emplace_back(key);
  }
  return keys;
}

std::vector<std::pair<std::string, std::shared_ptr<Blackboard::Entry>>>
Blackboard::localEntries() const {
  std::shared_lock<std::shared_mutex> lock(storage_mutex_);
  std::vector<std::pair<std::string, std::shared_ptr<Entry>>> entries(storage_.begin(),
                                                                       storage_.end());
  return entries;
}

std::recursive_mutex& Blackboard::entryMutex() const { return legacy_entry_mutex_; }

void Blackboard::clear() {
  std::unique_lock<std::shared_mutex> lock(storage_mutex_);
  storage_.clear();
  epoch_.fetch_add(1, std::memory_order_acq_rel);
}

void Blackboard::createEntry(const std::string& key, const TypeInfo& info) {
  createEntryImpl(key, info);
}

std::shared_ptr<Blackboard::Entry> Blackboard::createEntryImpl(const std::string& key,
                                                              const TypeInfo& info) {
  return createEntryAt(key, info, true);
}

std::shared_ptr<Blackboard::Entry> Blackboard::findOrCreateEntry(const std::string& key,
                                                                 const TypeInfo& info) {
  return createEntryAt(key, info, false);
}

std::shared_ptr<Blackboard::Entry> Blackboard::createEntryAt(const std::string& key,
                                                             const TypeInfo& info,
                                                             bool refuse_other_type) {
  if (!detail::isEntryKey(key)) {
    requireEntryName(key);
    throw LogicError("Character '@' used multiple times in the key");
  }
  if (key.front() == '@') {
    return rootBlackboard()->createEntryAt(key.substr(1), info, refuse_other_type);
  }
  std::string parent_key;
  std::shared_ptr<Entry> existing;
  {
    std::unique_lock<std::shared_mutex> lock(storage_mutex_);
    auto it = storage_.find(key);
    if (it != storage_.end()) {
      existing = it->second;
    } else if (auto remap = internal_to_external_.find(key); remap != internal_to_external_.end()) {
      parent_key = remap->second;
    } else if (autoremapping_ && !isPrivateKey(key)) {
      parent_key = key;
    } else {
      auto entry = std::make_shared<Entry>(info);
      storage_.emplace(key, entry);
      return entry;
    }
  }
  if (existing) {
    if (!refuse_other_type) {
      return existing;
    }
    // Its type is read under its own lock (a first typed write may be
    // replacing it), taken after the map lock is released.
    std::string previous_type;
    {
      detail::EntryReadLock entry_lock(*existing);
      if (existing->info.isStronglyTyped() && info.isStronglyTyped() &&
          existing->info.type() != info.type()) {
        previous_type = existing->info.typeName();
      }
    }
    if (!previous_type.empty()) {
      throw LogicError("Blackboard entry [", key,
                       "]: once declared, the type of a port shall not change. "
                       "Previously declared type [",
                       previous_type, "], current type [", info.typeName(), "]");
    }
    return existing;
  }
  // Remapped: the entry lives in the parent (which may remap it further).
  // Our lock is released first, so locks are never held across levels.
  auto parent = parent_bb_.lock();
  if (!parent) {
    throw RuntimeError("Missing parent blackboard");
  }
  return parent->createEntryAt(parent_key, info, refuse_other_type);
}

void Blackboard::cloneInto(Blackboard& dst) const {
  // Snapshot the source entries first: entry locks are never taken while a
  // map lock is held (scripts lock an entry and then the map).
  std::vector<std::pair<std::string, std::shared_ptr<Entry>>> source;
  {
    std::shared_lock<std::shared_mutex> lock(storage_mutex_);
    source.assign(storage_.begin(), storage_.end());
  }
  std::unordered_map<std::string, std::shared_ptr<Entry>> result;
  for (const auto& [key, src_entry] : source) {
    std::shared_ptr<Entry> dst_entry = dst.findLocal(key);
    std::unique_lock<EntryMutex> src_lock(src_entry->entry_mutex, std::defer_lock);
    if (dst_entry && dst_entry != src_entry) {
      std::scoped_lock both(src_entry->entry_mutex, dst_entry->entry_mutex);
      *dst_entry = *src_entry;
      dst_entry->sequence_id++;
      dst_entry->stamp = detail::writeStamp();
    } else if (!dst_entry) {
      src_lock.lock();
      dst_entry = std::make_shared<Entry>(src_entry->info);
      dst_entry->value = src_entry->value;
      dst_entry->string_converter = src_entry->string_converter;
    }
    result.emplace(key, std::move(dst_entry));
  }
  std::unique_lock<std::shared_mutex> lock(dst.storage_mutex_);
  // In place, as 4.x: a key dst keeps keeps its map node, so the views of
  // its name that getKeys() handed out stay valid (replacing the map freed
  // every name). The buckets are reserved before anything changes; the new
  // keys' nodes move over from `result`, so nothing below allocates.
  size_t added = 0;
  for (const auto& [key, entry] : result) {
    added += dst.storage_.count(key) == 0 ? 1 : 0;
  }
  dst.storage_.reserve(dst.storage_.size() + added);
  for (auto it = dst.storage_.begin(); it != dst.storage_.end();) {
    it = result.count(it->first) == 0 ? dst.storage_.erase(it) : std::next(it);
  }
  while (!result.empty()) {
    auto node = result.extract(result.begin());
    const auto kept = dst.storage_.find(node.key());
    if (kept != dst.storage_.end()) {
      kept->second = std::move(node.mapped());
    } else {
      dst.storage_.insert(std::move(node));
    }
  }
  dst.epoch_.fetch_add(1, std::memory_order_acq_rel);
}

void BlackboardClone(const Blackboard& src, Blackboard& dst) { src.cloneInto(dst); }

const std::shared_ptr<PolymorphicCastRegistry>& Blackboard::polymorphicCastRegistryPtr() const {
  static const std::shared_ptr<PolymorphicCastRegistry> kNone;
  const auto* current = polymorphic_registry_.load(std::memory_order_acquire);
  return current != nullptr ? *current : kNone;
}

void Blackboard::setPolymorphicCastRegistry(std::shared_ptr<PolymorphicCastRegistry> registry) {
  std::lock_guard<std::mutex> lock(registries_mutex_);
  const auto* current = polymorphic_registry_.load(std::memory_order_relaxed);
  if (current != nullptr && *current == registry) {
    return;  // every tree its factory creates over this blackboard sets the same one
  }
  for (const auto& kept : kept_registries_) {
    if (kept == registry) {
      polymorphic_registry_.store(&kept, std::memory_order_release);
      return;
    }
  }
  kept_registries_.push_back(std::move(registry));  // a deque: earlier ones do not move
  polymorphic_registry_.store(&kept_registries_.back(), std::memory_order_release);
}

void Blackboard::throwCastFailure(const std::string& message) {
  throw std::runtime_error(message);
}

namespace {
// The "type shall not change" error of a write: setValue prints the
// blackboard before it reaches the caller (04 §6.4), and only for it (a
// user converter's own LogicError is not that).
class TypeChangeError final : public LogicError {
 public:
  explicit TypeChangeError(const std::string& message) : LogicError(std::string_view(message)) {}
};
}  // namespace

void Blackboard::setValue(const std::string& key, Any&& value, const std::type_index& value_type,
                         detail::WriteOrigin origin, TypeInfo (*make_info)()) {
  requireEntryName(key);  // before the root's "" is reached through "@"
  if (key.front() == '@') {
    rootBlackboard()->setValue(key.substr(1), std::move(value), value_type, origin, make_info);
    return;
  }
  // Resolve the target first (locally, through remapping or autoremapping),
  // so that writes through a remapped key get the same checks as local ones.
  std::shared_ptr<Entry> entry = getEntry(key);
  if (!entry) {
    TypeInfo info;  // a std::string creates an untyped entry, as in 4.x
    if (origin == detail::WriteOrigin::ANY) {
      // An empty Any declares nothing: typed as `void`, the entry refused
      // every later write ("Previously declared type [void]").
      if (!value.empty()) {
        info = TypeInfo(value.type(), {});
      }
    } else if (origin != detail::WriteOrigin::STRING) {
      info = make_info();
    }
    // Another thread may have declared the key since getEntry(), with
    // another type: the write then goes through that type's checks below,
    // as if it came after.
    entry = findOrCreateEntry(key, info);
    std::unique_lock<EntryMutex> lock(entry->entry_mutex);
    // The value goes in unchecked only into an entry of the type it was
    // created with (a string landed in such an int entry, unconverted).
    if (entry->value.empty() && entry->sequence_id == 0 &&
        entry->info.type() == info.type()) {
      entry->value = std::move(value);
      entry->sequence_id++;
      entry->stamp = detail::writeStamp();
      return;
    }
  }
  std::unique_lock<EntryMutex> lock(entry->entry_mutex);
  try {
    assignToEntry(*entry, key, std::move(value), value_type, origin, make_info);
  } catch (const TypeChangeError&) {
    // 04 §6.4: a write that would change a declared type prints the
    // blackboard, then throws. Printed with the entry unlocked: the dump
    // locks every entry in turn.
    lock.unlock();
    debugMessage();
    throw;
  }
}

void Blackboard::assignToEntry(std::unique_lock<EntryMutex>& lock,
                               const Blackboard& printed, Entry& entry,
                               const std::string& key, Any&& value,
                               const std::type_index& value_type,
                               detail::WriteOrigin origin, TypeInfo (*make_info)()) {
  try {
    assignToEntry(entry, key, std::move(value), value_type, origin, make_info);
  } catch (const TypeChangeError&) {
    lock.unlock();  // the dump locks every entry in turn
    printed.debugMessage();
    throw;
  }
}

void Blackboard::assignToEntry(Entry& entry, const std::string& key, Any&& value,
                               const std::type_index& value_type, detail::WriteOrigin origin,
                               TypeInfo (*make_info)()) {
  if (!entry.info.isStronglyTyped()) {
    // The first typed write declares the entry's type (a generic BT::Any
    // write keeps it generic).
    if (origin != detail::WriteOrigin::ANY) {
      entry.info = make_info();
      entry.string_converter = entry.info.converter();
    }
    entry.value = std::move(value);
  } else {
    const std::type_index& declared = entry.info.type();
    if (declared != value_type && declared != value.type()) {
      bool accepted = false;
      const bool text = origin == detail::WriteOrigin::STRING || origin == detail::WriteOrigin::TEXT;
      if (text && entry.info.converter()) {
        Any converted;
        try {
          converted = entry.info.converter()(value.rawString());
        } catch (const RuntimeError& error) {
          // The converter's text ("Can't convert string [xyz] to integer")
          // does not say which entry.
          throw RuntimeError("Blackboard::set(", key, "): ", error.what());
        }
        if (!converted.empty()) {
          value = std::move(converted);
          accepted = true;
        }
      } else if (origin == detail::WriteOrigin::ARITHMETIC) {
        accepted = detail::isCastingSafe(declared, value);
      }
      if (!accepted) {
        throw TypeChangeError(StrCat("Blackboard::set(", key,
                                     "): once declared, the type of a port shall not change. "
                                     "Previously declared type [",
                                     entry.info.typeName(), "], current type [",
                                     demangle(value_type), "]"));
      }
    }
    if (origin == detail::WriteOrigin::ANY || value.type() == declared) {
      // A value of the declared type is always the entry's to hold, whatever
      // it holds now: a script may have left a number in a `std::string`
      // entry (10 N5), and a copy into the number's kind refused the text.
      entry.value = std::move(value);
    } else if (entry.value.empty() && origin == detail::WriteOrigin::ARITHMETIC &&
               declared != value.type()) {
      // `set("speed", 3)` into a declared double entry: a double 3.0.
      entry.value = detail::inDeclaredKind(declared, value);
    } else {
      value.moveInto(entry.value);  // ours to give: a heap value is not copied again
    }
  }
  entry.sequence_id++;
  entry.stamp = detail::writeStamp();
}

namespace detail {
std::chrono::nanoseconds writeStamp() noexcept { return currentTickTime(); }

Any polymorphicCast(const std::shared_ptr<PolymorphicCastRegistry>& registry, const Any& value,
                    const std::type_info& wanted) {
  return polymorphicCastImpl(registry, value, wanted);
}

std::string polymorphicCastFailure(
    const std::shared_ptr<PolymorphicCastRegistry>& registry, CastError error,
    const Any& value, const std::type_info& wanted) {
  // "No known conversion" would be wrong where one is registered: the
  // object held is of another class (a Cat read as a Dog).
  if (registry && !value.empty() && registry->isConvertible(value.type(), wanted)) {
    return StrCat("[Any::convert]: the object the [", demangle(value.type()),
                  "] points to is not of the type [", demangle(wanted),
                  "] wants (registerPolymorphicCast relates the two types; the "
                  "dynamic_pointer_cast failed)");
  }
  return castErrorMessage(error, value.type(), wanted, value);
}
}  // namespace detail

}  // namespace BT
