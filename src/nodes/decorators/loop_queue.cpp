// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Text form of the Loop nodes' queues ("1;2;3").
#include "behaviortree_cpp/decorators/loop_node.h"

namespace BT {

namespace {
template <typename T>
SharedQueue<T> parseQueue(StringView str) {
  auto queue = std::make_shared<std::deque<T>>();
  for (const auto& part : splitString(str, ';')) {
    queue->push_back(convertFromString<T>(part));
  }
  return queue;
}
}  // namespace

template <>
SharedQueue<int> convertFromString<SharedQueue<int>>(StringView str) {
  return parseQueue<int>(str);
}
template <>
SharedQueue<bool> convertFromString<SharedQueue<bool>>(StringView str) {
  return parseQueue<bool>(str);
}
template <>
SharedQueue<double> convertFromString<SharedQueue<double>>(StringView str) {
  return parseQueue<double>(str);
}
template <>
SharedQueue<std::string> convertFromString<SharedQueue<std::string>>(StringView str) {
  return parseQueue<std::string>(str);
}

namespace detail {
void throwLoopQueueType() {
  throw RuntimeError(
      "LoopNode: port 'queue' must contain either SharedQueue<T>, std::vector<T>, or a string");
}
void throwLoopQueueEmpty() {
  throw RuntimeError(
      "LoopNode: the blackboard entry of port 'queue' was never written (Any::cast failed "
      "because it is empty)");
}
void throwLoopIfEmpty(const std::string& reason) {
  throw RuntimeError("Missing parameter [if_empty] in LoopNode: ", reason);
}
}  // namespace detail

}  // namespace BT
