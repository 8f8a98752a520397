// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "behaviortree_cpp/blackboard.h"

namespace BT {

class Tree;

/// Interface of a tree-definition loader (XMLParser implements it).
class Parser {
 public:
  Parser() = default;
  virtual ~Parser() = default;

  Parser(const Parser& other) = delete;
  Parser& operator=(const Parser& other) = delete;

  virtual void loadFromFile(const std::filesystem::path& filename, bool add_includes = true) = 0;
  virtual void loadFromText(const std::string& xml_text, bool add_includes = true) = 0;
  virtual std::vector<std::string> registeredBehaviorTrees() const = 0;
  virtual Tree instantiateTree(const Blackboard::Ptr& root_blackboard,
                               std::string tree_name = {}) = 0;
  virtual void clearInternalState() {}
};

}  // namespace BT
