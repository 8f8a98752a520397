// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/loggers/groot2_protocol.h"

#include <mutex>
#include <random>
#include <stdexcept>

namespace BT::Monitor {

namespace {

// One generator for the whole process: headers are made on several threads.
uint32_t randomWord() {
  static std::mutex mutex;
  static std::mt19937 generator{std::random_device{}()};
  std::lock_guard<std::mutex> lock(mutex);
  return static_cast<uint32_t>(generator());
}

void appendRequest(std::string& out, const RequestHeader& header) {
  out.push_back(static_cast<char>(header.protocol));
  out.push_back(static_cast<char>(header.type));
  for (int i = 0; i < 4; i++) {
    out.push_back(static_cast<char>((header.unique_id >> (8 * i)) & 0xFF));
  }
}

RequestHeader parseRequest(const std::string& buffer) {
  const auto byte = [&buffer](size_t i) { return static_cast<uint8_t>(buffer[i]); };
  RequestHeader header;
  header.protocol = byte(0);
  header.type = static_cast<RequestType>(byte(1));
  header.unique_id = uint32_t(byte(2)) | uint32_t(byte(3)) << 8 |
                     uint32_t(byte(4)) << 16 | uint32_t(byte(5)) << 24;
  return header;
}

}  // namespace

const char* ToString(const RequestType& type) {
  switch (type) {
    case FULLTREE:
      return "full_tree";
    case STATUS:
      return "status";
    case BLACKBOARD:
      return "blackboard";
    case HOOK_INSERT:
      return "hook_insert";
    case HOOK_REMOVE:
      return "hook_remove";
    case BREAKPOINT_REACHED:
      return "breakpoint_reached";
    case BREAKPOINT_UNLOCK:
      return "breakpoint_unlock";
    case HOOKS_DUMP:
      return "hooks_dump";
    case REMOVE_ALL_HOOKS:
      return "hooks_remove_all";
    case DISABLE_ALL_HOOKS:
      return "disable_hooks";
    case TOGGLE_RECORDING:
      return "toggle_recording";
    case GET_TRANSITIONS:
      return "get_transitions";
    case UNDEFINED:
      break;
  }
  return "undefined";
}

RequestHeader::RequestHeader(RequestType request_type)
    : unique_id(randomWord()), type(request_type) {}

std::string SerializeHeader(const RequestHeader& header) {
  std::string out;
  appendRequest(out, header);
  return out;
}

std::string SerializeHeader(const ReplyHeader& header) {
  std::string out;
  out.reserve(ReplyHeader::size());
  appendRequest(out, header.request);
  out.append(header.tree_id.data(), header.tree_id.size());
  return out;
}

RequestHeader DeserializeRequestHeader(const std::string& buffer) {
  if (buffer.size() != RequestHeader::size()) {
    throw std::runtime_error("wrong request header");
  }
  return parseRequest(buffer);
}

ReplyHeader DeserializeReplyHeader(const std::string& buffer) {
  if (buffer.size() != ReplyHeader::size()) {
    throw std::runtime_error("wrong reply header");
  }
  ReplyHeader header;
  header.request = parseRequest(buffer.substr(0, RequestHeader::size()));
  for (size_t i = 0; i < header.tree_id.size(); i++) {
    header.tree_id[i] = buffer[RequestHeader::size() + i];
  }
  return header;
}

TreeUniqueUUID CreateRandomUUID() {
  TreeUniqueUUID uuid;
  for (size_t i = 0; i < uuid.size(); i += 4) {
    const uint32_t word = randomWord();
    for (size_t k = 0; k < 4; k++) {
      uuid[i + k] = static_cast<char>((word >> (8 * k)) & 0xFF);
    }
  }
  uuid[6] = static_cast<char>((static_cast<uint8_t>(uuid[6]) & 0x4F) | 0x40);
  uuid[8] = static_cast<char>((static_cast<uint8_t>(uuid[8]) & 0xBF) | 0x80);
  return uuid;
}

}  // namespace BT::Monitor
