// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Every error found in an XML document says where: file and line, the tree
// being read or built, the node, and a suggestion when a name is misspelt.
#pragma once

#include <string>
#include <string_view>

namespace BT::detail {

struct XmlLocation {
  std::string_view file;  // path of the document, or "(xml text)"
  int line = 0;
  std::string_view tree;  // ID of the <BehaviorTree>, may be empty
  std::string_view node;  // instance name or path of the node, may be empty
};

/// "<file>:<line>: <message> (in tree 'T', node 'N')<hint>"
std::string locatedMessage(const XmlLocation& where, std::string_view message,
                           std::string_view hint = {});

/// Name used for documents given as text.
inline constexpr std::string_view kTextDocumentName = "(xml text)";

}  // namespace BT::detail
