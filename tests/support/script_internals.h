// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Testing hooks of the script engine (defined in src/script/).
#pragma once

#include "behaviortree_cpp/scripting/script_parser.hpp"

namespace BT::script {

/// What a Script node (the effects of the code, no value) and ScriptCondition
/// or a pre-condition (the truth of the value) call, for a ScriptFunction
/// that ParseScript() made. Defined in src/script/script_api.cpp.
void runForEffectsLookingUp(const ScriptFunction& script, Ast::Environment& env);
bool truthOfLookingUp(const ScriptFunction& script, Ast::Environment& env);

}  // namespace BT::script

namespace BT::detail {

/// Scripts compiled while this is off run on the general code only (no fast
/// forms, see src/script/fast_lowering.cpp). On by default.
void setScriptFastFormsEnabled(bool enabled);

}  // namespace BT::detail
