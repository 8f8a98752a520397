// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Reading an entry's type info from cold code (tree creation, createEntry,
// debugMessage, SetBlackboard), and handing out an entry's value locked. The first typed write to an untyped entry
// replaces `info` under the entry's lock, so a reader without that lock
// races with it (a ThreadSanitizer report, and a torn TypeInfo copy).
#pragma once

#include "behaviortree_cpp/blackboard.h"

namespace BT::detail {

/// Holds an entry's lock for a short read, unless this thread already holds
/// it through a LockedPtr (then the read is already protected). Never take
/// it while a blackboard's map lock is held: entries are locked first.
class EntryReadLock {
 public:
  explicit EntryReadLock(const Blackboard::Entry& entry)
      : mutex_(entry.entry_mutex), locked_(mutex_.lockUnlessHeldHere()) {}
  ~EntryReadLock() {
    if (locked_) {
      mutex_.unlock();
    }
  }
  EntryReadLock(const EntryReadLock&) = delete;
  EntryReadLock& operator=(const EntryReadLock&) = delete;

 private:
  EntryMutex& mutex_;
  bool locked_;
};

/// A copy of the entry's type info, taken under its lock.
inline TypeInfo entryInfoSnapshot(const Blackboard::Entry& entry) {
  EntryReadLock lock(entry);
  return entry.info;
}

/// The entry's value, locked, for getAnyLocked and getLockedPortContent:
/// the result owns a reference to the entry, so an unset by another thread
/// while it is held does not free the value and the lock under it.
inline AnyPtrLocked lockedValue(std::shared_ptr<Blackboard::Entry> entry) {
  Any* value = &entry->value;
  EntryMutex* mutex = &entry->entry_mutex;
  return AnyPtrLocked(value, mutex, std::move(entry));
}

}  // namespace BT::detail
