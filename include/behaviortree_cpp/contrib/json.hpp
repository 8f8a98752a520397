// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// nlohmann::json is part of the 4.x API; Canopy uses Debian's copy
// (nlohmann-json3-dev) instead of bundling one.
#pragma once

#include <nlohmann/json.hpp>
