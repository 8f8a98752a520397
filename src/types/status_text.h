// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The colored names of the statuses (toStr(status, true)) as static text,
// for callers that append them without building a std::string each time.
#pragma once

#include "behaviortree_cpp/basic_types.h"

namespace BT::detail {

inline const char* coloredStatusText(NodeStatus status) {
  switch (status) {
    case NodeStatus::SUCCESS:
      return "\x1b[32mSUCCESS\x1b[0m";
    case NodeStatus::FAILURE:
      return "\x1b[31mFAILURE\x1b[0m";
    case NodeStatus::RUNNING:
      return "\x1b[33mRUNNING\x1b[0m";
    case NodeStatus::SKIPPED:
      return "\x1b[34mSKIPPED\x1b[0m";
    case NodeStatus::IDLE:
      return "\x1b[36mIDLE\x1b[0m";
  }
  return "Undefined";
}

}  // namespace BT::detail
