// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Compiling scripts for nodes: like ParseScript, but a syntax error shows
// the script line and a caret under the offending column.
#pragma once

#include <string>
#include <string_view>

#include "behaviortree_cpp/scripting/script_parser.hpp"

namespace BT::detail {

/// "<message>\n    <script line>\n    <spaces>^"
std::string describeScriptError(std::string_view script, std::string_view message,
                                size_t position);

/// "Error in the script \"<script>\"\n<error>", the text every node that
/// compiles a script throws; a script longer than a line of text is quoted
/// by its start and its length.
std::string scriptErrorText(std::string_view script, std::string_view error);

/// ParseScript with the caret display in the error text.
Expected<ScriptFunction> compileScript(const std::string& script);

}  // namespace BT::detail
