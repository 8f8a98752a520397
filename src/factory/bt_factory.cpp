// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/bt_factory.h"

#include <iostream>
#include <type_traits>
#include <unordered_set>

#include "behaviortree_cpp/utils/wildcards.hpp"
#include "behaviortree_cpp/xml_parsing.h"
#include "factory/builtin_nodes.h"
#include "factory/factory_impl.h"
#include "node/instantiation.h"
#include "json/json_support.h"
#include "util/strings.h"
#include "xml/parser_access.h"
#include "xml/xml_location.h"

namespace BT {

BehaviorTreeFactory::BehaviorTreeFactory() : _p(std::make_unique<PImpl>()) {
  detail::installJsonSupport();
  _p->parser = std::make_unique<XMLParser>(*this);
  _p->scripting_enums = std::make_shared<std::unordered_map<std::string, int>>();
  _p->polymorphic_registry = std::make_shared<PolymorphicCastRegistry>();
  detail::registerBuiltinNodes(*this);
  for (const auto& [id, manifest] : _p->manifests) {
    _p->builtin_IDs.insert(id);
  }
}

BehaviorTreeFactory::~BehaviorTreeFactory() = default;

BehaviorTreeFactory::BehaviorTreeFactory(BehaviorTreeFactory&& other) noexcept
    : _p(std::move(other._p)) {
  _p->parser->rebindFactory(*this);
}

BehaviorTreeFactory& BehaviorTreeFactory::operator=(BehaviorTreeFactory&& other) noexcept {
  if (this != &other) {
    _p = std::move(other._p);
    _p->parser->rebindFactory(*this);
  }
  return *this;
}

bool BehaviorTreeFactory::unregisterBuilder(const std::string& ID) {
  if (_p->builtin_IDs.count(ID) != 0) {
    throw LogicError("You can not remove the builtin registration ID [", ID, "]");
  }
  if (_p->builders.count(ID) == 0) {
    return false;
  }
  _p->builders.erase(ID);
  _p->manifests.erase(ID);
  return true;
}

void BehaviorTreeFactory::registerBuilder(const TreeNodeManifest& manifest,
                                          const NodeBuilder& builder) {
  // No XML element can name it: the registration could only be a mistake.
  if (manifest.registration_ID.empty()) {
    throw BehaviorTreeException("registerBuilder: the registration ID is empty");
  }
  if (_p->builders.count(manifest.registration_ID) != 0) {
    throw BehaviorTreeException("ID [", manifest.registration_ID, "] already registered");
  }
  // Both or neither: out of memory between the two inserts, the ID had a
  // builder and no manifest, and could be neither used nor registered again.
  _p->manifests.insert({manifest.registration_ID, manifest});
  try {
    _p->builders.insert({manifest.registration_ID, builder});
  } catch (...) {
    _p->manifests.erase(manifest.registration_ID);
    throw;
  }
}

void BehaviorTreeFactory::registerSimpleCondition(
    const std::string& ID, const SimpleConditionNode::TickFunctor& tick_functor,
    PortsList ports) {
  NodeBuilder builder = [tick_functor](const std::string& name, const NodeConfig& config) {
    return std::make_unique<SimpleConditionNode>(name, tick_functor, config);
  };
  registerBuilder({NodeType::CONDITION, ID, std::move(ports), {}}, builder);
}

void BehaviorTreeFactory::registerSimpleAction(const std::string& ID,
                                               const SimpleActionNode::TickFunctor& tick_functor,
                                               PortsList ports) {
  NodeBuilder builder = [tick_functor](const std::string& name, const NodeConfig& config) {
    return std::make_unique<SimpleActionNode>(name, tick_functor, config);
  };
  registerBuilder({NodeType::ACTION, ID, std::move(ports), {}}, builder);
}

void BehaviorTreeFactory::registerSimpleDecorator(
    const std::string& ID, const SimpleDecoratorNode::TickFunctor& tick_functor,
    PortsList ports) {
  NodeBuilder builder = [tick_functor](const std::string& name, const NodeConfig& config) {
    return std::make_unique<SimpleDecoratorNode>(name, tick_functor, config);
  };
  registerBuilder({NodeType::DECORATOR, ID, std::move(ports), {}}, builder);
}

void BehaviorTreeFactory::registerFromROSPlugins() {
  throw RuntimeError("registerFromROSPlugins is only available in BehaviorTree.ROS2");
}

void BehaviorTreeFactory::registerBehaviorTreeFromFile(const std::filesystem::path& filename) {
  _p->parser->loadFromFile(filename);
}

void BehaviorTreeFactory::registerBehaviorTreeFromText(const std::string& xml_text) {
  _p->parser->loadFromText(xml_text);
}

std::vector<std::string> BehaviorTreeFactory::registeredBehaviorTrees() const {
  return _p->parser->registeredBehaviorTrees();
}

void BehaviorTreeFactory::clearRegisteredBehaviorTrees() { _p->parser->clearInternalState(); }

const std::unordered_map<std::string, NodeBuilder>& BehaviorTreeFactory::builders() const {
  return _p->builders;
}

const std::unordered_map<std::string, TreeNodeManifest>& BehaviorTreeFactory::manifests()
    const {
  return _p->manifests;
}

const std::set<std::string>& BehaviorTreeFactory::builtinNodes() const {
  return _p->builtin_IDs;
}

void BehaviorTreeFactory::addMetadataToManifest(const std::string& node_id,
                                                const KeyValueVector& metadata) {
  auto it = _p->manifests.find(node_id);
  if (it == _p->manifests.end()) {
    throw std::runtime_error("addMetadataToManifest: wrong ID");
  }
  it->second.metadata = metadata;
}

void BehaviorTreeFactory::registerScriptingEnum(StringView name, int value) {
  const std::string key(name);
  auto it = _p->scripting_enums->find(key);
  if (it == _p->scripting_enums->end()) {
    _p->scripting_enums->insert({key, value});
  } else if (it->second != value) {
    throw LogicError("Registering the enum [", name, "] twice with different values, first ",
                     std::to_string(it->second), " and later ", std::to_string(value));
  }
}

const std::shared_ptr<std::unordered_map<std::string, int>>&
BehaviorTreeFactory::scriptingEnums() const {
  return _p->scripting_enums;
}

void BehaviorTreeFactory::setStrictValidation(bool strict) { _p->strict = strict; }

bool BehaviorTreeFactory::strictValidation() const { return _p->strict; }

const std::vector<CreationWarning>& BehaviorTreeFactory::creationWarnings() const {
  return _p->warnings;
}

//---------------------------------------------------------------- trees

Tree BehaviorTreeFactory::createTreeFromText(const std::string& text,
                                             Blackboard::Ptr blackboard) {
  _p->parser->loadFromText(text);
  return createTree(_p->mainTreeOfLastLoad(), std::move(blackboard));
}

Tree BehaviorTreeFactory::createTreeFromFile(const std::filesystem::path& file_path,
                                             Blackboard::Ptr blackboard) {
  _p->parser->loadFromFile(file_path);
  return createTree(_p->mainTreeOfLastLoad(), std::move(blackboard));
}

Tree BehaviorTreeFactory::createTree(const std::string& tree_name, Blackboard::Ptr blackboard) {
  if (blackboard) {
    blackboard->setPolymorphicCastRegistry(_p->polymorphic_registry);
  }
  Tree tree = _p->parser->instantiateTree(blackboard, tree_name);
  if (_p->clock) {
    tree.setClock(_p->clock);
  }
  _p->warnings = detail::warningsOf(*_p->parser);
  for (const auto& warning : _p->warnings) {
    if (_p->warned.insert(warning.message).second) {
      std::cerr << "[canopy] warning: " << warning.message << std::endl;
    }
  }
  return tree;
}

void BehaviorTreeFactory::setClock(std::shared_ptr<TreeClock> clock) {
  _p->clock = std::move(clock);
}

PolymorphicCastRegistry& BehaviorTreeFactory::polymorphicCastRegistry() {
  return *_p->polymorphic_registry;
}

const PolymorphicCastRegistry& BehaviorTreeFactory::polymorphicCastRegistry() const {
  return *_p->polymorphic_registry;
}

std::shared_ptr<PolymorphicCastRegistry> BehaviorTreeFactory::polymorphicCastRegistryPtr()
    const {
  return _p->polymorphic_registry;
}

std::shared_ptr<TreeClock> BehaviorTreeFactory::clock() const { return _p->clock; }

std::string BehaviorTreeFactory::PImpl::mainTreeOfLastLoad() const {
  const detail::LoadResult& load = detail::lastLoadOf(*parser);
  if (!load.main_tree_to_execute.empty()) {
    if (!detail::hasTree(*parser, load.main_tree_to_execute)) {
      detail::throwMissingMainTree(*parser, load.main_tree_to_execute,
                                   load.main_tree_file, load.main_tree_line);
    }
    return load.main_tree_to_execute;
  }
  // Rule 2 is about the XML's ID: "BehaviorTree_A" written there counts.
  if (load.tree_ids.size() == 1 && load.named_trees == 1) {
    return load.tree_ids.front();
  }
  if (load.new_ids.size() == 1) {
    return load.new_ids.front();
  }
  if (!detail::choosesMainTree(*parser)) {
    // The 4.10 text, located at the document that left the choice open.
    throw RuntimeError(detail::locatedMessage(
        {load.file, load.root_line, {}, {}}, "[main_tree_to_execute] was not specified correctly",
        StrCat("; ", std::to_string(parser->registeredBehaviorTrees().size()),
               " trees are registered and none is named by main_tree_to_execute: name one, "
               "or create it with createTree(ID)")));
  }
  return {};  // the parser decides (first document's main tree, or the only tree)
}

//---------------------------------------------------------------- nodes

std::unique_ptr<TreeNode> BehaviorTreeFactory::instantiateTreeNode(
    const std::string& name, const std::string& ID, const NodeConfig& config) const {
  // builders and manifests are registered and removed together: one lookup.
  auto builder = _p->builders.find(ID);
  if (builder == _p->builders.end()) {
    throw RuntimeError("BehaviorTreeFactory: ID [", ID, "] not registered");
  }
  // A copy, taken before any user code runs: a substitute's or the node's
  // constructor may unregister or replace this very builder, which destroys
  // the factory's entry.
  const NodeBuilder make = builder->second;
  std::unique_ptr<TreeNode> node = _p->buildSubstitute(name, ID, config);
  if (!node) {
    node = make(name, config);
  }
  detail::finishInstantiation(node, ID, _p->scripting_enums, config);
  return node;
}

bool BehaviorTreeFactory::hasSubstitutionFor(const std::string& name, const std::string& ID,
                                             const std::string& path) const {
  return _p->findRule(name, ID, path) != nullptr;
}

void BehaviorTreeFactory::clearSubstitutionRules() {
  _p->substitution_rules.clear();
  _p->substitution_order.clear();
}

void BehaviorTreeFactory::PImpl::addRule(
    std::unordered_map<std::string, SubstitutionRule>& rules,
    std::vector<std::string>& order, const std::string& filter, SubstitutionRule&& rule) {
  const auto [it, fresh] = rules.try_emplace(filter);
  if (fresh) {
    try {
      order.push_back(filter);
    } catch (...) {
      rules.erase(it);
      throw;
    }
  }
  static_assert(std::is_nothrow_move_assignable_v<SubstitutionRule>);
  it->second = std::move(rule);
}

void BehaviorTreeFactory::addSubstitutionRule(StringView filter, SubstitutionRule rule) {
  PImpl::addRule(_p->substitution_rules, _p->substitution_order, std::string(filter),
                 std::move(rule));
}

const std::unordered_map<std::string, BehaviorTreeFactory::SubstitutionRule>&
BehaviorTreeFactory::substitutionRules() const {
  return _p->substitution_rules;
}

}  // namespace BT
