// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// What the factory reads from its XMLParser beyond the public API.
#pragma once

#include <vector>

#include "behaviortree_cpp/xml_parsing.h"
#include "xml/parser_state.h"

namespace BT::detail {

/// What the last loadFromText/loadFromFile found in its top document.
const LoadResult& lastLoadOf(XMLParser& parser);
/// Whether a tree with this ID is registered.
bool hasTree(XMLParser& parser, const std::string& id);
/// Whether instantiateTree() with no ID finds a main tree (the first
/// document's main_tree_to_execute, or the only registered tree).
bool choosesMainTree(XMLParser& parser);
/// Throws the 4.10 "Can't find a tree with name: <id>" (std::runtime_error,
/// as every unknown tree) located at the main_tree_to_execute that named it.
[[noreturn]] void throwMissingMainTree(XMLParser& parser, const std::string& id,
                                       const std::string& file, int line);
/// Warnings of the last instantiateTree.
const std::vector<CreationWarning>& warningsOf(XMLParser& parser);

}  // namespace BT::detail
