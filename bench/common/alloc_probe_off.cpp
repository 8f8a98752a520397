// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// No counting: the default allocator stays in place, so timings are undisturbed.
#include "common/alloc_probe.h"

namespace canopy_bench {

bool allocCountingEnabled() { return false; }
AllocSnapshot allocSnapshot() { return {}; }
void resetAllocPeak() {}

}  // namespace canopy_bench
