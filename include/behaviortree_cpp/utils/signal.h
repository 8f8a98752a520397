// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <algorithm>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <vector>

namespace BT {

/// A list of callbacks held by weak reference: subscribe() returns the owning
/// shared_ptr, and dropping its last copy ends the subscription (expired
/// entries are pruned during the next notify). Not thread-safe: subscribe
/// before notifications start.
template <typename... CallableArgs>
class Signal {
 public:
  using CallableFunction = std::function<void(CallableArgs...)>;
  using Subscriber = std::shared_ptr<CallableFunction>;

  /// Calls every live subscriber, in subscription order.
  /// Writes the list only to prune an expired subscriber, after the calls:
  /// two threads that change one node's status (a worker's setStatus while
  /// the tick thread resets it) only read it then, as in 4.x. Re-entrant: a
  /// subscriber may change the node's status again, and the nested notify's
  /// pruning moves the entries under this loop, which then finds its place
  /// again (compacting during the loop overwrote a live subscriber with the
  /// next one, which lost it for good).
  ///
  /// A subscriber that throws a std::exception does not keep the call from
  /// the ones after it: they are called, and the first error is thrown
  /// once all were (Canopy; 4.x stopped at it). Only std::exception: a
  /// coroutine's forced unwinding passes untouched.
  void notify(CallableArgs... args) {
    bool expired = false;
    std::exception_ptr first_error;
    for (size_t i = 0; i < subscribers_.size(); i++) {
      auto sub = subscribers_[i].callback.lock();
      if (!sub) {
        expired = true;
        continue;
      }
      const uint64_t serial = subscribers_[i].serial;
      try {
        (*sub)(args...);
      } catch (const std::exception&) {
        if (!first_error) {
          first_error = std::current_exception();
        }
      }
      if (i >= subscribers_.size() || subscribers_[i].serial != serial) {
        i = indexOf(serial, i);  // a nested notify pruned the list
      }
    }
    if (expired) {
      prune();
    }
    if (first_error) {
      std::rethrow_exception(first_error);
    }
  }

  void subscribe(const Subscriber& sub) { subscribers_.push_back({sub, next_serial_++}); }

  Subscriber subscribe(CallableFunction func) {
    Subscriber sub = std::make_shared<CallableFunction>(std::move(func));
    subscribe(sub);
    return sub;
  }

  /// True when at least one subscription was made and not yet pruned.
  bool hasSubscribers() const { return !subscribers_.empty(); }

 private:
  struct Entry {
    std::weak_ptr<CallableFunction> callback;
    // Grows with every subscription: an entry's identity also when one
    // callback is subscribed twice, and the entries stay sorted by it. A
    // loop sees its place moved when its slot holds another serial.
    uint64_t serial;
  };

  // Where the entry `serial` is now: at or before `from`, since a prune only
  // removes entries. Past the end when it is gone (nothing removes a live one).
  size_t indexOf(uint64_t serial, size_t from) const {
    for (size_t j = std::min(from + 1, subscribers_.size()); j-- > 0;) {
      if (subscribers_[j].serial == serial) {
        return j;
      }
    }
    return subscribers_.size();
  }

  void prune() {
    subscribers_.erase(
        std::remove_if(subscribers_.begin(), subscribers_.end(),
                       [](const Entry& entry) { return entry.callback.expired(); }),
        subscribers_.end());
  }

  std::vector<Entry> subscribers_;
  uint64_t next_serial_ = 0;
};

}  // namespace BT
