// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Canopy extension: reads a .btlog file written by FileLogger2.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "behaviortree_cpp/basic_types.h"

namespace BT {

struct BtLog {
  struct Transition {
    /// Microseconds since `start_time_us`.
    uint64_t time_us = 0;
    uint16_t uid = 0;
    NodeStatus status = NodeStatus::IDLE;
  };
  /// WriteTreeToXML(tree, true, true) of the logged tree (node UIDs in `_uid`).
  std::string tree_xml;
  /// Microseconds since the Unix epoch when the log started.
  int64_t start_time_us = 0;
  std::vector<Transition> transitions;
};

/// Loads a .btlog file. Throws RuntimeError (naming the file and the byte
/// offset) when it is not a .btlog file or is truncated inside its header; a
/// truncated last record is ignored (the writer may have been interrupted).
BtLog ReadBtLog(const std::filesystem::path& filepath);

/// The same, from the bytes of a file.
BtLog ParseBtLog(const std::string& bytes, const std::string& name = "(bytes)");

}  // namespace BT
