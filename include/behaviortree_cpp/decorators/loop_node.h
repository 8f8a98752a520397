// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "behaviortree_cpp/decorator_node.h"

namespace BT {

/// A queue shared through the blackboard (LoopNode pops from it in place).
template <typename T>
using SharedQueue = std::shared_ptr<std::deque<T>>;

template <>
[[nodiscard]] SharedQueue<int> convertFromString<SharedQueue<int>>(StringView str);
template <>
[[nodiscard]] SharedQueue<bool> convertFromString<SharedQueue<bool>>(StringView str);
template <>
[[nodiscard]] SharedQueue<double> convertFromString<SharedQueue<double>>(StringView str);
template <>
[[nodiscard]] SharedQueue<std::string> convertFromString<SharedQueue<std::string>>(
    StringView str);

namespace detail {
[[noreturn]] void throwLoopQueueType();
[[noreturn]] void throwLoopQueueEmpty();
[[noreturn]] void throwLoopIfEmpty(const std::string& reason);

template <typename T>
constexpr bool kIsBuiltinLoopItem =
    std::is_same_v<T, int> || std::is_same_v<T, bool> || std::is_same_v<T, double> ||
    std::is_same_v<T, std::string>;

/// The items of a ';' text (the parts splitString gives) converted into
/// `items`, over the items already there: a loop over an entry holding
/// "1;2;3" parses it at every loop start, and this builds no list of parts or
/// deque and reuses the vector's capacity and its strings' buffers.
template <typename T>
void parseLoopItems(StringView text, std::vector<T>& items) {
  std::size_t count = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(';', start);
    if (end == StringView::npos) {
      end = text.size();
    }
    const StringView part = text.substr(start, end - start);
    if (count == items.size()) {
      items.push_back(convertFromString<T>(part));
    } else if constexpr (std::is_same_v<T, std::string>) {
      items[count].assign(part.data(), part.size());
    } else {
      items[count] = convertFromString<T>(part);
    }
    ++count;
    start = end + 1;
  }
  items.erase(items.begin() + static_cast<std::ptrdiff_t>(count), items.end());
}
}  // namespace detail

/// LoopInt/LoopBool/LoopDouble/LoopString: pops one item of `queue` per
/// iteration into `value` and ticks the child.
///
/// | event | returns |
/// |---|---|
/// | nothing (left) to pop, child not running | `if_empty` (default SUCCESS) |
/// | child FAILURE | FAILURE |
/// | child SUCCESS / SKIPPED / RUNNING | RUNNING (next item on the next tick) |
///
/// `queue` is a ';' literal (parsed once, given again from its first item on
/// each activation) or a "{key}" holding a SharedQueue<T> (consumed in
/// place), a std::vector<T> (copied at each activation) or a string.
template <typename T = Any>
class LoopNode : public DecoratorNode {
 public:
  LoopNode(const std::string& name, const NodeConfig& config) : DecoratorNode(name, config) {
    auto raw_port = getRawPortValue("queue");
    if (!isBlackboardPointer(raw_port)) {
      const SharedQueue<T> parsed = convertFromString<SharedQueue<T>>(raw_port);
      static_items_.assign(parsed->begin(), parsed->end());
      is_static_ = true;
    }
  }

  static PortsList providedPorts() {
    return {BidirectionalPort("queue", "Vector of values, or a SharedQueue"),
            InputPort<NodeStatus>("if_empty", NodeStatus::SUCCESS,
                                  "Status to return if queue is empty: SUCCESS, FAILURE, "
                                  "SKIPPED"),
            OutputPort<T>("value")};
  }

 private:
  NodeStatus tick() override {
    bool popped = false;
    if (status() == NodeStatus::IDLE) {
      child_running_ = false;
      forgetQueue();
      if (is_static_) {
        items_ = &static_items_;
      }
    }
    if (!child_running_) {
      popped = is_static_ ? writeNextItem() : takeNextFromBlackboard();
    }
    if (!popped && !child_running_) {
      auto if_empty = getInput<NodeStatus>("if_empty");
      if (!if_empty) {
        // The port has a default (SUCCESS): this is a remapped entry that
        // cannot be read, an error rather than a silent SUCCESS.
        detail::throwLoopIfEmpty(if_empty.error());
      }
      return *if_empty;
    }
    if (status() == NodeStatus::IDLE) {
      setStatus(NodeStatus::RUNNING);
    }
    const NodeStatus child_state = tickedChild().executeTick();
    child_running_ = (child_state == NodeStatus::RUNNING);
    if (isStatusCompleted(child_state)) {
      resetChild();
    }
    return child_state == NodeStatus::FAILURE ? NodeStatus::FAILURE : NodeStatus::RUNNING;
  }

  // 03 §4.10 copies a literal or vector queue into a fresh deque on every
  // activation and pops from it. Walking an index over a copy kept in a
  // member gives the same items without the three allocations of a new
  // shared deque per loop: a literal needs no copy at all (it is never
  // modified), a vector is copied into capacity (and strings) that are reused.
  void forgetQueue() {
    shared_queue_.reset();
    items_ = nullptr;
    next_item_ = 0;
  }

  // The next item of the entry's queue: a SharedQueue is popped under the
  // entry's lock, which producers and Groot2's blackboard dump take too
  // (03 §4.10); the item is written to `value` after the lock is released,
  // so a `value` remapped to the queue's own entry does not wait on it.
  bool takeNextFromBlackboard() {
    std::optional<T> taken;
    {
      auto any_ref = getLockedPortContent("queue");
      if (any_ref) {
        refreshQueue(*any_ref.get());
      }
      if (shared_queue_ && !shared_queue_->empty()) {
        taken.emplace(std::move(shared_queue_->front()));
        shared_queue_->pop_front();
      }
    }
    if (taken) {
      static_cast<void>(setOutput("value", *taken));
      return true;
    }
    return writeNextItem();
  }

  bool writeNextItem() {
    if (items_ == nullptr || next_item_ >= items_->size()) {
      return false;
    }
    // Written from the item itself: a copy of a long string would allocate,
    // and the item keeps its buffer for the next loop's copy of the queue.
    static_cast<void>(setOutput("value", (*items_)[next_item_++]));
    return true;
  }

  void refreshQueue(const Any& queue) {
    if (queue.empty()) {
      detail::throwLoopQueueEmpty();
    }
    if (auto* shared = queue.template castPtr<SharedQueue<T>>()) {
      // Popped from the blackboard's own deque: the queue is consumed.
      forgetQueue();
      shared_queue_ = *shared;
      return;
    }
    if (shared_queue_ || items_ != nullptr) {
      return;  // this loop's copy was taken when it started
    }
    if (auto* vec = queue.template castPtr<std::vector<T>>()) {
      copied_items_.assign(vec->begin(), vec->end());
    } else if (queue.isString()) {
      if constexpr (detail::kIsBuiltinLoopItem<T>) {
        detail::parseLoopItems(StringView(queue.rawString()), copied_items_);
      } else {
        // A user's item type may bring its own SharedQueue<T> conversion.
        const SharedQueue<T> parsed =
            convertFromString<SharedQueue<T>>(queue.rawString());
        copied_items_.assign(parsed->begin(), parsed->end());
      }
    } else {
      detail::throwLoopQueueType();
    }
    items_ = &copied_items_;
  }

  bool child_running_ = false;
  bool is_static_ = false;
  std::vector<T> static_items_;  // a literal queue, parsed once
  std::vector<T> copied_items_;  // this loop's copy of a vector or string entry
  const std::vector<T>* items_ = nullptr;
  std::size_t next_item_ = 0;
  SharedQueue<T> shared_queue_;  // a SharedQueue entry, consumed in place
};

}  // namespace BT
