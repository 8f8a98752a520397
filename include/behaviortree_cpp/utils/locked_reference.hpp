// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <memory>
#include <mutex>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "behaviortree_cpp/utils/entry_mutex.h"
#include "behaviortree_cpp/utils/safe_any.hpp"

namespace BT {

/// A pointer to an object together with the lock that protects it: the lock
/// is taken on construction and released on destruction (or by unlock()).
/// Move-only. Works with BT::EntryMutex (blackboard entries) and std::mutex.
template <typename T>
class LockedPtr {
 public:
  LockedPtr() = default;

  LockedPtr(T* obj, EntryMutex* obj_mutex) : ref_(obj), mutex_(obj_mutex) {
    ops_ = &kEntryOps;
    lock();
  }
  /// Also keeps `owner` (the blackboard entry holding `obj` and its lock)
  /// alive while the lock is held: another thread may unset the entry
  /// meanwhile, which would otherwise free the object and the lock under it.
  LockedPtr(T* obj, EntryMutex* obj_mutex, std::shared_ptr<const void> owner)
      : ref_(obj), mutex_(obj_mutex), owner_(std::move(owner)) {
    ops_ = &kEntryOps;
    lock();
  }
  LockedPtr(T* obj, std::mutex* obj_mutex) : ref_(obj), mutex_(obj_mutex) {
    ops_ = &opsFor<std::mutex>;
    lock();
  }

  ~LockedPtr() { unlock(); }

  LockedPtr(const LockedPtr&) = delete;
  LockedPtr& operator=(const LockedPtr&) = delete;

  LockedPtr(LockedPtr&& other) noexcept { swap(other); }
  LockedPtr& operator=(LockedPtr&& other) noexcept {
    if (this != &other) {
      unlock();
      ref_ = nullptr;
      mutex_ = nullptr;
      ops_ = nullptr;
      locked_ = false;
      swap(other);
    }
    return *this;
  }

  /// True when this points to an object.
  operator bool() const { return ref_ != nullptr; }

  void lock() {
    if (mutex_ != nullptr && !locked_) {
      ops_->lock(mutex_);
      locked_ = true;
    }
  }
  void unlock() {
    if (mutex_ != nullptr && locked_) {
      ops_->unlock(mutex_);
      locked_ = false;
    }
  }

  const T* get() const { return ref_; }
  T* get() { return ref_; }
  const T* operator->() const { return ref_; }
  T* operator->() { return ref_; }

  /// Assigns `other` to the referenced object (04 §3): a value of the same
  /// type is assigned; an Any is converted into a T; anything else makes a
  /// T (so a LockedPtr<Any> takes the new value whatever its type, as in
  /// 4.x). Note: writes through a locked pointer do not update the
  /// blackboard entry's sequence id or timestamp. Throws
  /// std::runtime_error("Empty LockedPtr reference") when empty.
  template <typename OtherT>
  void assign(const OtherT& other) {
    if (ref_ == nullptr) {
      throw std::runtime_error("Empty LockedPtr reference");
    }
    if constexpr (std::is_same_v<T, OtherT>) {
      *ref_ = other;
    } else if constexpr (std::is_same_v<OtherT, Any>) {
      *ref_ = other.template cast<T>();
    } else {
      *ref_ = T(other);
    }
  }

 private:
  struct MutexOps {
    void (*lock)(void*);
    void (*unlock)(void*);
  };
  template <typename M>
  static inline const MutexOps opsFor{[](void* m) { static_cast<M*>(m)->lock(); },
                                      [](void* m) { static_cast<M*>(m)->unlock(); }};
  // An entry's lock notes its holder (EntryMutex::lockHeld).
  static inline const MutexOps kEntryOps{
      [](void* m) { static_cast<EntryMutex*>(m)->lockHeld(); },
      [](void* m) { static_cast<EntryMutex*>(m)->unlockHeld(); }};

  void swap(LockedPtr& other) noexcept {
    std::swap(ref_, other.ref_);
    std::swap(mutex_, other.mutex_);
    std::swap(ops_, other.ops_);
    std::swap(locked_, other.locked_);
    owner_.swap(other.owner_);
  }

  T* ref_ = nullptr;
  void* mutex_ = nullptr;
  const MutexOps* ops_ = nullptr;
  bool locked_ = false;
  std::shared_ptr<const void> owner_;  // destroyed after ~LockedPtr() unlocks
};

}  // namespace BT
