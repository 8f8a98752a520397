// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <algorithm>
#include <cstdint>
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
  void notify(CallableArgs... args) {
    bool expired = false;
    for (size_t i = 0; i < subscribers_.size(); i++) {
      auto sub = subscribers_[i].lock();
      if (!sub) {
        expired = true;
        continue;
      }
      const uint64_t prunes = prunes_;
      (*sub)(args...);
      if (prunes_ != prunes) {
        i = indexOf(sub, i);
      }
    }
    if (expired) {
      prune();
    }
  }

  void subscribe(const Subscriber& sub) { subscribers_.emplace_back(sub); }

  Subscriber subscribe(CallableFunction func) {
    Subscriber sub = std::make_shared<CallableFunction>(std::move(func));
    subscribers_.emplace_back(sub);
    return sub;
  }

  /// True when at least one subscription was made and not yet pruned.
  bool hasSubscribers() const { return !subscribers_.empty(); }

 private:
  // Where `sub` is now: at or before `from`, since a prune only removes
  // entries (the nearest to `from` when it was subscribed twice). Past the
  // end when it is gone (nothing removes a live one).
  size_t indexOf(const Subscriber& sub, size_t from) const {
    for (size_t j = std::min(from + 1, subscribers_.size()); j-- > 0;) {
      if (!subscribers_[j].owner_before(sub) && !sub.owner_before(subscribers_[j])) {
        return j;
      }
    }
    return subscribers_.size();
  }

  void prune() {
    subscribers_.erase(std::remove_if(subscribers_.begin(), subscribers_.end(),
                                      [](const auto& sub) { return sub.expired(); }),
                       subscribers_.end());
    prunes_++;
  }

  std::vector<std::weak_ptr<CallableFunction>> subscribers_;
  uint64_t prunes_ = 0;  // how often prune() ran: tells a loop its place moved
};

}  // namespace BT
