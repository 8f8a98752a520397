// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The one refusal of an empty tree (default-constructed or moved from) by
// what walks it: the visitors, and the observers that write the tree before
// they open their file (so that the refusal leaves the file untouched).
#pragma once

namespace BT {
class TreeNode;
namespace detail {
/// Throws LogicError when `root_node` is null.
void requireRoot(const TreeNode* root_node);
}  // namespace detail
}  // namespace BT
