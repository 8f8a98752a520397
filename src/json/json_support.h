// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

namespace BT::detail {

/// Installs the "json:" conversions into the core (done at load time; the
/// factory calls it too so that a static link keeps this module). Idempotent.
void installJsonSupport();

}  // namespace BT::detail
