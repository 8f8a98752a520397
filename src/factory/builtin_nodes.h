// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

namespace BT {
class BehaviorTreeFactory;
}

namespace BT::detail {

/// Registers the 42 built-in node IDs of BehaviorTree.CPP 4.10.
void registerBuiltinNodes(BehaviorTreeFactory& factory);

}  // namespace BT::detail
