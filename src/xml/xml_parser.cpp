// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/xml_parsing.h"

#include <algorithm>

#include "util/strings.h"
#include "xml/parser_access.h"
#include "xml/parser_state.h"
#include "xml/tree_builder.h"
#include "xml/verify.h"
#include "xml/xml_dom.h"
#include "xml/xml_location.h"

namespace BT {

struct XMLParser::PImpl {
  detail::ParserState state;
  detail::LoadResult last_load;
};

XMLParser::XMLParser(const BehaviorTreeFactory& factory) : _p(std::make_unique<PImpl>()) {
  _p->state.factory = &factory;
}

XMLParser::~XMLParser() = default;
XMLParser::XMLParser(XMLParser&& other) noexcept : Parser(), _p(std::move(other._p)) {}

XMLParser& XMLParser::operator=(XMLParser&& other) noexcept {
  _p = std::move(other._p);
  return *this;
}

void XMLParser::rebindFactory(const BehaviorTreeFactory& factory) {
  _p->state.factory = &factory;
}

void XMLParser::loadFromFile(const std::filesystem::path& filename, bool add_includes) {
  _p->last_load = detail::loadDocument(_p->state, {}, &filename, add_includes);
}

void XMLParser::loadFromText(const std::string& xml_text, bool add_includes) {
  _p->last_load = detail::loadDocument(_p->state, xml_text, nullptr, add_includes);
}

std::vector<std::string> XMLParser::registeredBehaviorTrees() const {
  std::vector<std::string> out;
  out.reserve(_p->state.trees.size());
  for (const auto& [id, definition] : _p->state.trees) {
    out.push_back(id);
  }
  return out;
}

Tree XMLParser::instantiateTree(const Blackboard::Ptr& root_blackboard,
                                std::string main_tree_to_execute) {
  if (main_tree_to_execute.empty()) {
    const auto& state = _p->state;
    if (state.first_main_tree && !state.first_main_tree->empty()) {
      main_tree_to_execute = *state.first_main_tree;
      if (state.trees.count(main_tree_to_execute) == 0) {
        // Located: the caller asked for no tree by name.
        detail::throwMissingMainTree(*this, main_tree_to_execute,
                                     state.first_main_tree_file,
                                     state.first_main_tree_line);
      }
    } else if (state.trees.size() == 1) {
      main_tree_to_execute = state.trees.begin()->first;
    } else {
      throw RuntimeError("[main_tree_to_execute] was not specified correctly");
    }
  }
  return detail::buildTree(_p->state, root_blackboard, main_tree_to_execute);
}

void XMLParser::clearInternalState() {
  auto& state = _p->state;
  state.trees.clear();
  state.drop_pending = true;
  // Called from a node's constructor, the tree being built still reads its
  // documents: the build drops them when it ends, as no tree refers to them.
  detail::dropUnusedDocuments(state);
  state.anonymous_count = 0;
  state.first_main_tree.reset();
  state.first_main_tree_file.clear();
  state.first_main_tree_line = 0;
  state.warnings.clear();
}

void VerifyXML(const std::string& xml_text,
               const std::unordered_map<std::string, NodeType>& registered_nodes) {
  detail::XmlDocument doc;
  if (!doc.parse(xml_text)) {
    throw RuntimeError(detail::locatedMessage({{}, doc.errorLine(), {}, {}},
                                              StrCat("Error parsing the XML: ", doc.error())));
  }
  const auto* root = doc.root();
  if (root == nullptr) {
    throw RuntimeError("Invalid XML: missing root element");
  }
  if (std::string_view(root->name()) != "root") {
    throw RuntimeError("The XML must have a root node called <root>");
  }
  // As the loader (05 §1): one <TreeNodesModel> at most.
  if (const auto* models = root->firstChild("TreeNodesModel")) {
    if (const auto* second = models->nextSibling("TreeNodesModel")) {
      throw RuntimeError(detail::locatedMessage(
          {{}, second->line(), {}, {}}, "Only a single node <TreeNodesModel> is supported"));
    }
  }
  detail::NodeTypeLookup lookup;
  lookup.type_of = [&registered_nodes](const std::string& id) -> std::optional<NodeType> {
    auto it = registered_nodes.find(id);
    return it == registered_nodes.end() ? std::nullopt : std::optional<NodeType>(it->second);
  };
  lookup.all_ids = [&registered_nodes] {
    std::vector<std::string_view> ids;
    for (const auto& [id, type] : registered_nodes) {
      ids.emplace_back(id);
    }
    std::sort(ids.begin(), ids.end());  // the suggestion must not depend on hashing
    return ids;
  };
  int tree_count = 0;
  for (auto tree = root->firstChild("BehaviorTree"); tree != nullptr;
       tree = tree->nextSibling("BehaviorTree")) {
    tree_count++;
  }
  int anonymous = 0;
  for (auto tree = root->firstChild("BehaviorTree"); tree != nullptr;
       tree = tree->nextSibling("BehaviorTree")) {
    const char* id = tree->attribute("ID");
    std::string tree_id = id != nullptr ? id : "";
    if (tree_id.empty()) {
      if (tree_count > 1) {
        throw RuntimeError(detail::locatedMessage(
            {{}, tree->line(), {}, {}},
            "The tag <BehaviorTree> must have the attribute [ID]"));
      }
      tree_id = "BehaviorTree_" + std::to_string(anonymous++);
    }
    detail::verifyTree(tree, tree_id, detail::kTextDocumentName, lookup);
  }
}

}  // namespace BT

namespace BT::detail {
const LoadResult& lastLoadOf(XMLParser& parser) { return parser.impl().last_load; }
bool hasTree(XMLParser& parser, const std::string& id) {
  return parser.impl().state.trees.count(id) != 0;
}
bool choosesMainTree(XMLParser& parser) {
  const auto& state = parser.impl().state;
  return (state.first_main_tree && !state.first_main_tree->empty()) || state.trees.size() == 1;
}
void throwMissingMainTree(XMLParser& parser, const std::string& id,
                          const std::string& file, int line) {
  std::vector<std::string_view> known;
  for (const auto& [tree_id, definition] : parser.impl().state.trees) {
    known.emplace_back(tree_id);
  }
  throw std::runtime_error(locatedMessage(
      {file, line, {}, {}},
      "Can't find a tree with name: " + shownInMessage(id) + " (main_tree_to_execute)",
      didYouMean(id, known)));
}
const std::vector<CreationWarning>& warningsOf(XMLParser& parser) {
  return parser.impl().state.warnings;
}
}  // namespace BT::detail
