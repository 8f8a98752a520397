// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The Groot2 monitoring protocol (docs/formats/groot2.md): message headers
// and request types, shared by Groot2Publisher and by clients (tests, tools).
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace BT::Monitor {

enum RequestType : uint8_t {
  FULLTREE = 'T',
  STATUS = 'S',
  BLACKBOARD = 'B',
  HOOK_INSERT = 'I',
  HOOK_REMOVE = 'R',
  BREAKPOINT_REACHED = 'N',
  BREAKPOINT_UNLOCK = 'U',
  HOOKS_DUMP = 'D',
  REMOVE_ALL_HOOKS = 'A',
  DISABLE_ALL_HOOKS = 'X',
  TOGGLE_RECORDING = 'r',
  GET_TRANSITIONS = 't',
  UNDEFINED = 0,
};

/// "full_tree", "status", ... "undefined".
const char* ToString(const RequestType& type);

constexpr uint8_t kProtocolID = 2;
using TreeUniqueUUID = std::array<char, 16>;

struct RequestHeader {
  uint32_t unique_id = 0;
  uint8_t protocol = kProtocolID;
  RequestType type = RequestType::UNDEFINED;

  static size_t size() { return 6; }

  RequestHeader() = default;
  /// A header of `type` with a random unique id.
  explicit RequestHeader(RequestType type);

  /// Compares type and unique id (not the protocol byte).
  bool operator==(const RequestHeader& other) const {
    return type == other.type && unique_id == other.unique_id;
  }
  bool operator!=(const RequestHeader& other) const { return !(*this == other); }
};

struct ReplyHeader {
  RequestHeader request;
  TreeUniqueUUID tree_id{};

  static size_t size() { return 22; }
};

/// protocol, type, unique id (uint32 LE): 6 bytes.
std::string SerializeHeader(const RequestHeader& header);
/// The request header then the 16 bytes of the tree UUID: 22 bytes.
std::string SerializeHeader(const ReplyHeader& header);

/// std::runtime_error if `buffer` is not exactly 6 bytes.
RequestHeader DeserializeRequestHeader(const std::string& buffer);
/// std::runtime_error if `buffer` is not exactly 22 bytes.
ReplyHeader DeserializeReplyHeader(const std::string& buffer);

/// 16 random bytes with the RFC 4122 version 4 / variant bits set.
TreeUniqueUUID CreateRandomUUID();

}  // namespace BT::Monitor
