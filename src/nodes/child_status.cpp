// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "nodes/child_status.h"

namespace BT::detail {

void throwChildReturnedIdle(const TreeNode& parent) {
  throw LogicError("[", parent.name(), "]: A children should not return IDLE (node '",
                   parent.fullPath(), "')");
}

}  // namespace BT::detail
