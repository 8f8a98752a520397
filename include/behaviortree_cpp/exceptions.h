// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <exception>
#include <string>
#include <string_view>
#include <utility>

#include "behaviortree_cpp/utils/strcat.hpp"

namespace BT {

/// Base of every exception Canopy throws. Its message is built from any list of
/// string-like pieces (concatenated with StrCat).
class BehaviorTreeException : public std::exception {
 public:
  explicit BehaviorTreeException(std::string_view message) : message_(message) {}

  template <typename... Pieces>
  explicit BehaviorTreeException(const Pieces&... pieces) : message_(StrCat(pieces...)) {}

  const char* what() const noexcept override { return message_.c_str(); }

 private:
  std::string message_;
};

/// Programming errors: misuse of the API, type mismatches, invalid declarations.
class LogicError : public BehaviorTreeException {
 public:
  explicit LogicError(std::string_view message) : BehaviorTreeException(message) {}
  template <typename... Pieces>
  explicit LogicError(const Pieces&... pieces) : BehaviorTreeException(pieces...) {}
};

/// Data and run-time errors: XML, missing inputs, conversions, tree creation.
class RuntimeError : public BehaviorTreeException {
 public:
  explicit RuntimeError(std::string_view message) : BehaviorTreeException(message) {}
  template <typename... Pieces>
  explicit RuntimeError(const Pieces&... pieces) : BehaviorTreeException(pieces...) {}
};

/// Identifies the node whose tick() let an exception escape.
struct TickBacktraceEntry {
  std::string node_name;
  std::string node_path;
  std::string registration_name;
};

/// An exception escaped a node's tick(). The innermost node wraps it; every
/// ancestor re-throws the same object. what() is
/// "Exception in node '<path>' [<registration>]: <original message>".
class NodeExecutionError : public RuntimeError {
 public:
  NodeExecutionError(TickBacktraceEntry failed_node, const std::string& original_message,
                     std::exception_ptr original = nullptr)
      : RuntimeError("Exception in node '", failed_node.node_path, "' [",
                     failed_node.registration_name, "]: ", original_message),
        failed_node_(std::move(failed_node)),
        original_message_(original_message),
        original_(std::move(original)) {}

  /// The node that failed.
  const TickBacktraceEntry& failedNode() const { return failed_node_; }
  /// The what() of the exception that escaped the node (with the location
  /// put before it when it escaped a node's constructor while a tree was
  /// built from XML).
  const std::string& originalMessage() const { return original_message_; }
  /// The exception that escaped the node (Canopy extension; may be null).
  /// std::rethrow_exception(originalException()) recovers its type.
  const std::exception_ptr& originalException() const { return original_; }

 private:
  TickBacktraceEntry failed_node_;
  std::string original_message_;
  std::exception_ptr original_;
};

}  // namespace BT
