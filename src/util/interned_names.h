// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// One std::string per distinct name for the whole process, so that every
// node of a type can point to its registration ID (8 bytes) instead of
// holding a copy (32): TreeNode::registrationName() returns a reference, and
// a tree has many nodes of few types.
#pragma once

#include <string>
#include <string_view>

namespace BT::detail {

/// A string equal to `name`, the same object for every call with this text,
/// valid until the process ends (never freed: the distinct names are the
/// node types a program registers). Thread-safe.
const std::string& internName(std::string_view name);

}  // namespace BT::detail
