// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/bt_parser.h"

namespace BT {

/// Loads XML documents (BTCPP_format 4) and instantiates the trees they define.
/// Not thread-safe.
class XMLParser : public Parser {
 public:
  explicit XMLParser(const BehaviorTreeFactory& factory);
  ~XMLParser() override;

  XMLParser(const XMLParser& other) = delete;
  XMLParser& operator=(const XMLParser& other) = delete;
  XMLParser(XMLParser&& other) noexcept;
  XMLParser& operator=(XMLParser&& other) noexcept;

  /// Loads a file; relative <include> paths are resolved against its folder.
  /// RuntimeError with file and line on any syntax or structure error.
  void loadFromFile(const std::filesystem::path& filename, bool add_includes = true) override;
  /// Loads a text; relative <include> paths are resolved against the working directory.
  void loadFromText(const std::string& xml_text, bool add_includes = true) override;

  [[nodiscard]] std::vector<std::string> registeredBehaviorTrees() const override;

  [[nodiscard]] Tree instantiateTree(const Blackboard::Ptr& root_blackboard,
                                     std::string main_tree_to_execute = {}) override;

  void clearInternalState() override;

  // ---- Canopy internals
  struct PImpl;
  PImpl& impl() { return *_p; }
  /// Points the parser at a factory (after the factory was moved).
  void rebindFactory(const BehaviorTreeFactory& factory);

 private:
  std::unique_ptr<PImpl> _p;
};

/// Checks the structure of a document against registered node types
/// (ID -> type). RuntimeError naming the line on failure.
void VerifyXML(const std::string& xml_text,
               const std::unordered_map<std::string, NodeType>& registered_nodes);

/// <root><TreeNodesModel> with the factory's node types (built-ins optional).
[[nodiscard]] std::string writeTreeNodesModelXML(const BehaviorTreeFactory& factory,
                                                 bool include_builtin = false);

/// An XML Schema describing the compact form of every registered node.
[[nodiscard]] std::string writeTreeXSD(const BehaviorTreeFactory& factory);

/// The XML of an instantiated tree (one <BehaviorTree> per subtree).
/// RuntimeError if a value holds a character XML cannot represent.
[[nodiscard]] std::string WriteTreeToXML(const Tree& tree, bool add_metadata,
                                         bool add_builtin_models);

namespace detail {
/// WriteTreeToXML(tree, true, true) for the observers that embed the tree
/// (FileLogger2, SqliteLogger, Groot2Publisher): a character XML cannot
/// represent is written as U+FFFD and an attribute whose name is not an XML
/// name is left out, so that a tree that runs can always be logged.
[[nodiscard]] std::string writeTreeXmlForObservers(const Tree& tree);
}  // namespace detail

}  // namespace BT
