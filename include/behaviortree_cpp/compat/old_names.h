// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Every backward-compatible alias, and only those.
#pragma once

namespace BT {

struct NodeConfig;
using NodeConfiguration = NodeConfig;

}  // namespace BT
