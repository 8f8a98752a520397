// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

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
  /// Writes the list only to prune an expired subscriber: two threads that
  /// change one node's status (a worker's setStatus while the tick thread
  /// resets it) only read it then, as in 4.x.
  void notify(CallableArgs... args) {
    size_t kept = 0;
    for (size_t i = 0; i < subscribers_.size(); i++) {
      if (auto sub = subscribers_[i].lock()) {
        (*sub)(args...);
        if (kept != i) {
          subscribers_[kept] = subscribers_[i];
        }
        kept++;
      }
    }
    if (kept != subscribers_.size()) {
      subscribers_.resize(kept);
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
  std::vector<std::weak_ptr<CallableFunction>> subscribers_;
};

}  // namespace BT
