// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Testing hooks of the script engine (defined in src/script/).
#pragma once

namespace BT::detail {

/// Scripts compiled while this is off run on the general code only (no fast
/// forms, see src/script/fast_lowering.cpp). On by default.
void setScriptFastFormsEnabled(bool enabled);

}  // namespace BT::detail
