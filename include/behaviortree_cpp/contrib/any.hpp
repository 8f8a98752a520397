// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// `linb::any`, the type-erased value BehaviorTree.CPP 4.x bundled before
// C++17. Canopy's BT::Any does not use it; the header exists so that user
// code naming `linb::any` or `linb::any_cast` still compiles. The names are
// the standard library's, which has the same interface.
#pragma once

#include <any>

namespace linb {
using std::any;
using std::any_cast;
using std::bad_any_cast;
}  // namespace linb
