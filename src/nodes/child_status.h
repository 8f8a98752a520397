// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include "behaviortree_cpp/tree_node.h"

namespace BT::detail {

/// LogicError("[<name>]: A children should not return IDLE"), naming the
/// parent and its path.
[[noreturn]] void throwChildReturnedIdle(const TreeNode& parent);

}  // namespace BT::detail
