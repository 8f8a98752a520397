// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// writeTreeNodesModelXML and WriteTreeToXML (spec 14). Printed by a subclass
// of tinyxml2's printer, which keeps the exact layout Groot2 and the log
// formats expect; ports are sorted by name for deterministic output.
#include <tinyxml2.h>

#include <algorithm>
#include <string>
#include <unordered_map>
#include <vector>

#include "behaviortree_cpp/xml_parsing.h"
#include "tree/require_root.h"
#include "util/strings.h"
#include "xml/xml_names.h"
#include "xml/xml_printer.h"

namespace BT {

namespace {

// Every name and value of the document goes through carriedForXml: a NUL in
// a port default, a description or a node name given in C++ would end the
// C string tinyxml2 takes, and a shorter value would be written silently.
void setAttribute(tinyxml2::XMLElement* element, std::string_view name,
                  std::string_view value) {
  element->SetAttribute(detail::carriedForXml(name).c_str(),
                        detail::carriedForXml(value).c_str());
}

const char* portElementName(PortDirection direction) {
  switch (direction) {
    case PortDirection::INPUT:
      return "input_port";
    case PortDirection::OUTPUT:
      return "output_port";
    case PortDirection::INOUT:
      return "inout_port";
  }
  return "inout_port";
}

std::string typeNameForModel(const PortInfo& info) {
  if (info.type() == typeid(AnyTypeAllowed)) {
    return "BT::AnyTypeAllowed";
  }
  return info.typeName();
}

void addModel(tinyxml2::XMLDocument& doc, tinyxml2::XMLElement* parent,
              const TreeNodeManifest& manifest) {
  auto* element = doc.NewElement(toStr(manifest.type).c_str());
  setAttribute(element, "ID", manifest.registration_ID);
  std::vector<const std::pair<const std::string, PortInfo>*> ports;
  for (const auto& port : manifest.ports) {
    ports.push_back(&port);
  }
  std::sort(ports.begin(), ports.end(),
            [](const auto* a, const auto* b) { return a->first < b->first; });
  for (const auto* port : ports) {
    const PortInfo& info = port->second;
    auto* port_element = doc.NewElement(portElementName(info.direction()));
    setAttribute(port_element, "name", port->first);
    if (info.type() != typeid(void)) {
      setAttribute(port_element, "type", typeNameForModel(info));
    }
    if (!info.defaultValue().empty()) {
      setAttribute(port_element, "default", info.defaultValueString());
    }
    if (!info.description().empty()) {
      port_element->SetText(detail::carriedForXml(info.description()).c_str());
    }
    element->InsertEndChild(port_element);
  }
  if (!manifest.metadata.empty()) {
    auto* fields = doc.NewElement("MetadataFields");
    for (const auto& [key, value] : manifest.metadata) {
      auto* metadata = doc.NewElement("Metadata");
      setAttribute(metadata, key, value);
      fields->InsertEndChild(metadata);
    }
    element->InsertEndChild(fields);
  }
  parent->InsertEndChild(element);
}

void addModels(tinyxml2::XMLDocument& doc, tinyxml2::XMLElement* root,
               const std::unordered_map<std::string, TreeNodeManifest>& manifests,
               const std::set<std::string>& builtins, bool include_builtin) {
  auto* models = doc.NewElement("TreeNodesModel");
  std::vector<const TreeNodeManifest*> sorted;
  for (const auto& [id, manifest] : manifests) {
    if (include_builtin || builtins.count(id) == 0) {
      sorted.push_back(&manifest);
    }
  }
  std::sort(sorted.begin(), sorted.end(), [](const auto* a, const auto* b) {
    return a->registration_ID < b->registration_ID;
  });
  for (const auto* manifest : sorted) {
    addModel(doc, models, *manifest);
  }
  root->InsertEndChild(models);
}

// The element of a node: its registration ID, or the explicit form
// <Action ID="..."> (05 §3) when the ID is not an element name ("My Action",
// "3D"), is itself one of the explicit forms' names, or is one the loader
// refuses as an element ("root", "a.b"; written so, the output did not load).
const char* explicitFormOf(const TreeNode& node) {
  if (detail::isCompactFormName(node.registrationName())) {
    return nullptr;
  }
  // The category of the ID written, which a substitute (a TestNode is an
  // Action) does not share: the element must agree with the document's
  // TreeNodesModel, where the original's is written.
  const TreeNodeManifest* manifest = node.config().manifest;
  const NodeType type =
      manifest != nullptr && manifest->registration_ID == node.registrationName()
          ? manifest->type
          : node.type();
  switch (type) {
    case NodeType::ACTION:
      return "Action";
    case NodeType::CONDITION:
      return "Condition";
    case NodeType::CONTROL:
      return "Control";
    case NodeType::DECORATOR:
      return "Decorator";
    default:
      return nullptr;  // left to the printer's error
  }
}

// What addNode() needs besides the node: the instance name of the subtree
// whose nodes it writes, and every subtree's instance name by its root node.
struct WriteScope {
  bool add_metadata;
  const std::string& instance;
  const std::unordered_map<const TreeNode*, const std::string*>& instance_of_root;
};

// Whether the <SubTree> element had a name: the builder names an unnamed
// instance "<ID>::<UID>" in its subtree's instance name, the last segment of
// it. Read from there exactly: a guess from the root node's path took an
// explicit name for a generated one when a parent instance's name looked
// like the generated one ("S::5" holding the SubTree S of UID 5).
bool hasExplicitName(const SubTreeNode& subtree, const WriteScope& scope) {
  if (subtree.name() != subtree.subtreeID()) {
    return true;
  }
  const auto found = scope.instance_of_root.find(subtree.child());
  if (found == scope.instance_of_root.end()) {
    return false;
  }
  const std::string_view instance = *found->second;
  const size_t parent = scope.instance.empty() ? 0 : scope.instance.size() + 1;
  const std::string_view own = instance.substr(std::min(parent, instance.size()));
  return own != subtree.subtreeID() + "::" + std::to_string(subtree.UID());
}

void addNode(tinyxml2::XMLDocument& doc, tinyxml2::XMLElement* parent,
             const TreeNode& node, const WriteScope& scope) {
  const bool add_metadata = scope.add_metadata;
  const char* explicit_form = explicitFormOf(node);
  auto* element =
      doc.NewElement(explicit_form != nullptr ? explicit_form : node.registrationName().c_str());
  if (explicit_form != nullptr) {
    setAttribute(element, "ID", node.registrationName());
  }
  const auto* subtree = dynamic_cast<const SubTreeNode*>(&node);
  const NodeConfig& config = node.config();
  // A <SubTree> element: its node, or the substitute a rule put in its place.
  const bool is_subtree_element = subtree != nullptr || node.registrationName() == "SubTree";
  if (is_subtree_element && subtree == nullptr) {
    // A SubTree a substitution rule replaced: the builder kept its ID, and
    // its name if the element had one. Written only then, as for a
    // SubTreeNode: the copies of the enclosing tree (one per instance) must
    // stay alike for the document to load back, and a sibling instance's
    // SubTree may be unreplaced.
    const auto& kept = config.other_attributes;
    if (const auto id = kept.find("ID"); id != kept.end()) {
      setAttribute(element, "ID", id->second);
    }
    if (const auto name = kept.find("name"); name != kept.end()) {
      setAttribute(element, "name", name->second);
    }
  }
  if (subtree != nullptr) {
    setAttribute(element, "ID", subtree->subtreeID());
    // Canopy: the instance name is kept, so that the output loads back as
    // the same tree (4.x wrote none; Groot2 reads `_fullpath`).
    if (hasExplicitName(*subtree, scope)) {
      setAttribute(element, "name", node.name());
    }
    if (add_metadata) {
      setAttribute(element, "_fullpath", node.fullPath());
    }
  } else if (!is_subtree_element) {
    setAttribute(element, "name", node.name());
  }
  if (add_metadata) {
    element->SetAttribute("_uid", node.UID());
  }
  const auto sortedPorts = [](const PortsRemapping& ports) {
    std::vector<const std::pair<const std::string, std::string>*> sorted;
    for (const auto& port : ports) {
      sorted.push_back(&port);
    }
    std::sort(sorted.begin(), sorted.end(),
              [](const auto* a, const auto* b) { return a->first < b->first; });
    return sorted;
  };
  PortsRemapping inputs = config.input_ports;
  if (subtree != nullptr) {
    // Defaults the subtree's model gave (Canopy: 4.x wrote none, and its
    // output loaded without the model lost them).
    for (const auto& [port, text] : subtree->modelDefaults()) {
      inputs.emplace(port, text);
    }
  }
  for (const auto* port : sortedPorts(inputs)) {
    if (port->first != "_autoremap") {
      setAttribute(element, port->first, port->second);
    }
  }
  if (auto autoremap = config.input_ports.find("_autoremap");
      is_subtree_element && autoremap != config.input_ports.end()) {
    setAttribute(element, "_autoremap", autoremap->second);  // kept (4.x lost it)
  }
  for (const auto* port : sortedPorts(config.output_ports)) {
    if (config.input_ports.count(port->first) == 0) {
      setAttribute(element, port->first, port->second);
    }
  }
  for (const auto& [cond, script] : config.pre_conditions) {
    setAttribute(element, toStr(cond), script);
  }
  for (const auto& [cond, script] : config.post_conditions) {
    setAttribute(element, toStr(cond), script);
  }
  parent->InsertEndChild(element);
  if (subtree != nullptr) {
    return;
  }
  if (const auto* control = dynamic_cast<const ControlNode*>(&node)) {
    for (const TreeNode* child : control->children()) {
      addNode(doc, element, *child, scope);
    }
  } else if (const auto* decorator = dynamic_cast<const DecoratorNode*>(&node)) {
    if (decorator->child() != nullptr) {
      addNode(doc, element, *decorator->child(), scope);
    }
  }
}

const std::set<std::string>& defaultBuiltins() {
  static const std::set<std::string> builtins = BehaviorTreeFactory().builtinNodes();
  return builtins;
}

}  // namespace

std::string writeTreeNodesModelXML(const BehaviorTreeFactory& factory, bool include_builtin) {
  tinyxml2::XMLDocument doc;
  auto* root = doc.NewElement("root");
  root->SetAttribute("BTCPP_format", "4");
  doc.InsertFirstChild(root);
  addModels(doc, root, factory.manifests(), factory.builtinNodes(), include_builtin);
  return detail::printXml(doc);
}

namespace {
std::string writeTree(const Tree& tree, bool add_metadata, bool add_builtin_models,
                      detail::Unwritable policy) {
  tinyxml2::XMLDocument doc;
  auto* root = doc.NewElement("root");
  root->SetAttribute("BTCPP_format", "4");
  if (!tree.subtrees.empty()) {
    // Canopy: names the main tree, so that the document loads back alone.
    setAttribute(root, "main_tree_to_execute", tree.subtrees.front()->tree_ID);
  }
  doc.InsertFirstChild(root);
  std::unordered_map<const TreeNode*, const std::string*> instance_of_root;
  for (const auto& subtree : tree.subtrees) {
    if (!subtree->nodes.empty()) {
      instance_of_root.emplace(subtree->nodes.front().get(), &subtree->instance_name);
    }
  }
  for (const auto& subtree : tree.subtrees) {
    auto* element = doc.NewElement("BehaviorTree");
    setAttribute(element, "ID", subtree->tree_ID);
    setAttribute(element, "_fullpath", subtree->instance_name);
    if (!subtree->nodes.empty()) {
      const WriteScope scope{add_metadata, subtree->instance_name, instance_of_root};
      addNode(doc, element, *subtree->nodes.front(), scope);
    }
    root->InsertEndChild(element);
  }
  addModels(doc, root, tree.manifests, defaultBuiltins(), add_builtin_models);
  return detail::printXml(doc, policy);
}
}  // namespace

std::string WriteTreeToXML(const Tree& tree, bool add_metadata, bool add_builtin_models) {
  return writeTree(tree, add_metadata, add_builtin_models, detail::Unwritable::THROW);
}

std::string detail::writeTreeXmlForObservers(const Tree& tree) {
  requireRoot(tree.rootNode());  // an observer of an empty tree is refused
  return writeTree(tree, true, true, detail::Unwritable::REPLACE);
}

}  // namespace BT
