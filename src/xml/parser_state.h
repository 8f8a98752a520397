// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// What an XMLParser keeps between calls: the loaded documents (compact
// DOMs, kept while a tree they define is registered), the tree definitions
// by ID, the SubTree port models and the warnings of the last build.
#pragma once

#include <filesystem>
#include <list>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "xml/xml_dom.h"

namespace BT::detail {

struct LoadedDocument {
  std::string file;                 // path, or "(xml text)"
  std::filesystem::path directory;  // base of relative <include> paths
  XmlDocument doc;
};

struct TreeDefinition {
  const XmlElement* element = nullptr;  // the <BehaviorTree>
  const LoadedDocument* document = nullptr;
};

struct SubtreePortModel {
  std::string name;
  PortDirection direction = PortDirection::INPUT;
  std::optional<std::string> default_value;
  std::string description;
};

struct SubtreeModel {
  std::vector<SubtreePortModel> ports;                 // in the order first read
  std::unordered_map<std::string, size_t> port_index;  // by name, into ports
};

/// What one load call found in its top-level document.
struct LoadResult {
  std::string main_tree_to_execute;
  // Where main_tree_to_execute was read: its document and the <root> line.
  std::string main_tree_file;
  int main_tree_line = 0;
  // The top document and its <root> line.
  std::string file;
  int root_line = 0;
  std::vector<std::string> tree_ids;  // IDs of the top document's trees
  // How many of them have an ID in the XML (the others are BehaviorTree_<k>).
  size_t named_trees = 0;
  std::vector<std::string> new_ids;   // IDs that were not registered before
};

struct ParserState {
  const BehaviorTreeFactory* factory = nullptr;
  std::list<LoadedDocument> documents;  // stable addresses
  std::map<std::string, TreeDefinition> trees;
  std::unordered_map<std::string, SubtreeModel> subtree_models;  // survive clearing
  int anonymous_count = 0;
  std::optional<std::string> first_main_tree;  // of the first document ever loaded
  // Where first_main_tree was read (its document, the <root> line).
  std::string first_main_tree_file;
  int first_main_tree_line = 0;
  std::vector<CreationWarning> warnings;       // of the last instantiation
  // Trees being built from these documents (a node's constructor may build
  // another tree, or load a document that replaces the trees of the one
  // being built): documents are freed only when none is (dropUnusedDocuments).
  int builds_in_progress = 0;
  // A document may have lost its last tree (trees cleared or replaced, a
  // document loaded with none): dropUnusedDocuments has work to do. Without
  // it every tree creation scanned every registered tree, and creating each
  // of 20,000 trees of one file took 56 s.
  bool drop_pending = false;
};

/// Loads a document (text, or a file when `path` is set) and its includes.
LoadResult loadDocument(ParserState& state, const std::string& text,
                        const std::filesystem::path* path, bool add_includes);

/// Removes documents that no registered tree refers to any more, when one
/// may have lost its last tree (drop_pending); none while a tree is being
/// built, whose builder still reads them (buildTree drops them once the last
/// build ends).
void dropUnusedDocuments(ParserState& state);

}  // namespace BT::detail
