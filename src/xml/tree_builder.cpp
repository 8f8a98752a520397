// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// From a loaded <BehaviorTree> to a Tree: one pass over the DOM, pre-order.
#include "xml/tree_builder.h"

#include <algorithm>
#include <charconv>
#include <deque>
#include <functional>
#include <limits>
#include <new>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "node/instantiation.h"
#include "node/building_node.h"
#include "node/inline_tick.h"
#include "node/known_ports.h"
#include "util/name_cache.h"
#include "util/node_block_arena.h"
#include "util/strings.h"
#include "xml/verify.h"
#include "xml/xml_location.h"
#include "types/entry_read.h"

namespace BT::detail {

namespace {

constexpr int kMaxDepth = 256;
const std::string kSubTreeId = "SubTree";

// Re-throws the exception in flight with a location prepended. The class is
// kept for the library's own exceptions and the standard ones (a handler for
// std::out_of_range still catches it); a class of the user's own derived
// from one of them arrives as that base, another std::exception (nlohmann's)
// as RuntimeError. std::bad_alloc passes unchanged.
[[noreturn]] void rethrowLocated(const XmlLocation& where) {
  const auto located = [&where](const auto& err) {
    if constexpr (std::is_convertible_v<decltype(err), const std::exception&>) {
      return locatedMessage(where, err.what());
    } else {
      return locatedMessage(where, err);
    }
  };
  try {
    throw;
  } catch (const NodeExecutionError& err) {
    // (A constructor that ticked a tree of its own.) The class, the failed
    // node and the original exception are kept; the location goes before
    // the original message, so what() reads "Exception in node ...: file:line: ...".
    throw NodeExecutionError(err.failedNode(), located(err.originalMessage()),
                             err.originalException());
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const LogicError& err) {
    throw LogicError(located(err));
  } catch (const RuntimeError& err) {
    throw RuntimeError(located(err));
  } catch (const BehaviorTreeException& err) {
    throw BehaviorTreeException(located(err));
  } catch (const std::invalid_argument& err) {
    throw std::invalid_argument(located(err));
  } catch (const std::out_of_range& err) {
    throw std::out_of_range(located(err));
  } catch (const std::length_error& err) {
    throw std::length_error(located(err));
  } catch (const std::domain_error& err) {
    throw std::domain_error(located(err));
  } catch (const std::logic_error& err) {
    throw std::logic_error(located(err));
  } catch (const std::range_error& err) {
    throw std::range_error(located(err));
  } catch (const std::overflow_error& err) {
    throw std::overflow_error(located(err));
  } catch (const std::underflow_error& err) {
    throw std::underflow_error(located(err));
  } catch (const std::runtime_error& err) {
    throw std::runtime_error(located(err));
  } catch (const std::exception& err) {
    throw RuntimeError(located(err));
  }
}

// A SubTree literal keeps a numeric type when the text is a number.
Any typedLiteral(const std::string& text) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (!text.empty() && text.find_first_of(".eE") == std::string::npos) {
    int64_t value = 0;
    const auto res = std::from_chars(begin, end, value);
    if (res.ec == std::errc() && res.ptr == end) {
      if (value >= std::numeric_limits<int>::min() && value <= std::numeric_limits<int>::max()) {
        return Any(static_cast<int>(value));
      }
      return Any(value);
    }
  }
  double real = 0;
  const auto res = std::from_chars(begin, end, real);
  if (!text.empty() && res.ec == std::errc() && res.ptr == end) {
    return Any(real);
  }
  return Any(text);
}

std::optional<PreCond> preCondOf(std::string_view name) {
  for (size_t i = 0; i < PreCondNames.size(); i++) {
    if (name == PreCondNames[i]) {
      return static_cast<PreCond>(i);
    }
  }
  return std::nullopt;
}

std::optional<PostCond> postCondOf(std::string_view name) {
  for (size_t i = 0; i < PostCondNames.size(); i++) {
    if (name == PostCondNames[i]) {
      return static_cast<PostCond>(i);
    }
  }
  return std::nullopt;
}

size_t countChildElements(const XmlElement* element) {
  size_t count = 0;
  for (auto child = element->firstChild(); child != nullptr;
       child = child->nextSibling()) {
    count++;
  }
  return count;
}

// A node has a handful of ports and attributes. With a load factor of 16
// the maps keep their one inline bucket up to 16 entries (libstdc++ sizes a
// fresh table for 11), so neither this map nor the node's copy of it (the
// policy is copied too) allocates a bucket array: two allocations fewer per
// map. A lookup then compares the cached hashes of at most 16 entries;
// bigger maps grow their buckets as usual.
void singleBucket(PortsRemapping& map) { map.max_load_factor(16.0f); }

struct Scope {
  Tree::Subtree& subtree;
  const LoadedDocument& document;
  const std::string& tree_id;
  const Blackboard::Ptr& blackboard;
  const std::string& prefix;  // "" or "<subtree instance>/"
};

class TreeBuilder {
 public:
  TreeBuilder(ParserState& state, Tree& tree)
      : state_(state), factory_(*state.factory), tree_(tree) {}
  ~TreeBuilder() {
    for (SharedConfigFields* fields : all_shared_fields_) {
      fields->release();
    }
  }
  TreeBuilder(const TreeBuilder&) = delete;
  TreeBuilder& operator=(const TreeBuilder&) = delete;

  /// The warnings of this build (state.warnings once it ends: a tree built
  /// by a node's constructor meanwhile sets its own there).
  std::vector<CreationWarning> takeWarnings() { return std::move(warnings_); }

  void build(const std::string& main_id, const Blackboard::Ptr& blackboard) {
    tree_.shareNodeArena(node_blocks_.get());
    const TreeDefinition& definition = findTree(main_id, nullptr);
    auto subtree = std::make_shared<Tree::Subtree>();
    subtree->blackboard = blackboard;
    subtree->tree_ID = main_id;
    tree_.subtrees.push_back(subtree);
    subtree_paths_.insert(subtree->instance_name);
    chain_.push_back(main_id);
    const std::string prefix;
    const Scope scope{*subtree, *definition.document, main_id, blackboard, prefix};
    subtree->nodes.reserve(nodesIn(definition.element->firstChild()));
    buildElement(definition.element->firstChild(), scope, ParentLink{}, 1);
  }

 private:
  XmlLocation where(const Scope& scope, const XmlElement* element,
                    std::string_view node) const {
    return {scope.document.file, element->line(), scope.tree_id, node};
  }

  // How many nodes a tree definition's root element makes in its own
  // Subtree (a SubTree element is one: its tree goes to another Subtree),
  // counted once per definition: a tree's nodes vector is reserved once
  // instead of growing step by step in every instance of the definition.
  size_t nodesIn(const XmlElement* root) {
    auto [it, fresh] = node_counts_.try_emplace(root, 0);
    if (fresh) {
      it->second = countNodes(root, 1);
    }
    return it->second;
  }
  static size_t countNodes(const XmlElement* element, int depth) {
    // Deeper documents fail in buildElement: only a hint is needed.
    if (element == nullptr || depth > kMaxDepth) {
      return 0;
    }
    size_t count = 1;
    if (std::string_view(element->name()) != "SubTree") {
      for (auto child = element->firstChild(); child != nullptr; child = child->nextSibling()) {
        count += countNodes(child, depth + 1);
      }
    }
    return count;
  }

  const TreeDefinition& findTree(const std::string& id, const XmlLocation* from) const {
    auto it = state_.trees.find(id);
    if (it != state_.trees.end()) {
      return it->second;
    }
    std::vector<std::string_view> known;
    for (const auto& [tree_id, def] : state_.trees) {
      known.emplace_back(tree_id);
    }
    const std::string message = "Can't find a tree with name: " + shownInMessage(id);
    if (from == nullptr) {
      throw std::runtime_error(message + didYouMean(id, known));
    }
    throw std::runtime_error(locatedMessage(*from, message, didYouMean(id, known)));
  }

  const TreeNodeManifest* treeManifest(const std::string& id) {
    // Only the manifests the tree uses are copied into it; nodes point at
    // the copy, so the tree outlives the factory (and the tree hands them to
    // the nodes' arena when destroyed: Tree::shareNodeArena).
    auto it = tree_.manifests.find(id);
    if (it != tree_.manifests.end()) {
      return &it->second;
    }
    auto source = factory_.manifests().find(id);
    if (source == factory_.manifests().end()) {
      return nullptr;
    }
    return &tree_.manifests.emplace(id, source->second).first->second;
  }

  // The blackboard and enum table of `config` as the nodes keep them: once
  // per (sub)tree, in the arena. Nodes come a (sub)tree at a time: the last
  // one is checked first, then those of the blackboards seen before.
  SharedConfigFields& sharedFields(const NodeConfig& config,
                                         const std::string& prefix) {
    const auto matches = [&config, &prefix](const SharedConfigFields* fields) {
      return fields != nullptr && fields->blackboard == config.blackboard &&
             fields->enums == config.enums && fields->path_prefix == prefix;
    };
    // Within one scope, the same prefix object: no string compare.
    if (&prefix == shared_prefix_ && shared_fields_->blackboard == config.blackboard &&
        shared_fields_->enums == config.enums) {
      return *shared_fields_;
    }
    if (matches(shared_fields_)) {
      shared_prefix_ = &prefix;
      return *shared_fields_;
    }
    SharedConfigFields*& known = shared_fields_of_[config.blackboard.get()];
    if (!matches(known)) {
      auto fields = std::make_shared<SharedConfigFields>();
      fields->blackboard = config.blackboard;
      fields->enums = config.enums;
      fields->path_prefix = prefix;
      fields->users = 1;  // the builder's, until it is done (~TreeBuilder)
      known = &node_blocks_->keep(std::move(fields));
      all_shared_fields_.push_back(known);
    }
    shared_fields_ = known;
    shared_prefix_ = &prefix;
    return *known;
  }

  // Empties staging_ for the next node, keeping what it can: the maps' one
  // bucket, the path's capacity, the enum table, the blackboard of the
  // previous node when it is the same (no reference count change).
  void resetStaging(const Blackboard::Ptr& blackboard, const TreeNodeManifest* manifest) {
    NodeConfig& config = staging_;
    for (PortsRemapping* map :
         {&config.input_ports, &config.output_ports, &config.other_attributes}) {
      // The entries are kept for the next nodes' attributes (stage()): a
      // node copies the maps or keeps none of them, so they are free again.
      while (!map->empty()) {
        spare_entries_.push_back(map->extract(map->begin()));
      }
      if (map->bucket_count() > 1) {
        // A node with more than 16 entries grew the buckets: a fresh map, or
        // every later node's copy would allocate that many again.
        PortsRemapping().swap(*map);
      }
      singleBucket(*map);  // a fresh map (and the first one) needs it
    }
    config.pre_conditions.clear();
    config.post_conditions.clear();
    if (config.blackboard != blackboard) {
      config.blackboard = blackboard;
    }
    if (config.enums != enums_) {  // the first node
      config.enums = enums_;
    }
    config.manifest = manifest;
    known_ports_.clear();
  }

  // What the builder needs of a node type, found once per type and tree:
  // the tree's copy of its manifest, a copy of its builder, whether it is
  // built in. A copy: a node's constructor may unregister or replace a
  // builder (its own too) while the build goes on, and the factory's entry
  // is then destroyed.
  struct NodeTypeInfo {
    std::string id;  // the registration ID
    const TreeNodeManifest* manifest = nullptr;
    NodeBuilder builder;  // empty when the factory has none
    bool builtin = false;
  };

  // nullptr when `id` is not registered.
  const NodeTypeInfo* typeOf(std::string_view id_view) {
    if (NodeTypeInfo** known = types_.find(id_view)) {
      return *known;
    }
    const std::string id(id_view);
    const TreeNodeManifest* manifest = treeManifest(id);
    if (manifest == nullptr) {
      return nullptr;
    }
    NodeTypeInfo& info = type_store_.emplace_back();
    info.id = id;
    info.manifest = manifest;
    auto builder = factory_.builders().find(id);
    if (builder != factory_.builders().end()) {
      info.builder = builder->second;
    }
    // builtinNodes() is a std::set of strings (the 4.x type).
    info.builtin = factory_.builtinNodes().count(id) != 0;
    return types_.insert(info.id, &info);  // the key views the stored ID
  }

  void warn(const XmlLocation& location, const std::string& problem) {
    std::string message = locatedMessage(location, problem);
    if (factory_.strictValidation()) {
      throw RuntimeError(message);
    }
    warnings_.push_back({std::move(message)});
  }

  // Type rules between ports sharing a blackboard entry (04 §8); creates
  // the entry for the first port that mentions the key.
  // The entry found is kept in `known` for the node's resolvePorts().
  void connectPort(const std::string& port_name, KnownPort& known, const PortInfo& info,
                   const Scope& scope, const XmlLocation& location) {
    StringView remapped;
    if (!remappedKey(port_name, known.text, remapped)) {
      return;
    }
    const std::string key(remapped);
    std::shared_ptr<Blackboard::Entry> entry;
    try {
      Blackboard::Ptr owner;
      uint64_t epoch = 0;
      entry = scope.blackboard->getEntryWithOwner(key, &owner, &epoch);
      if (!entry) {
        // (A remapping may put it in another blackboard: the node looks
        // it up itself.)
        entry = scope.blackboard->createEntryImpl(key, info);
        origins_.emplace(entry.get(),
                         StrCat(location.file, ":", std::to_string(location.line)));
        return;
      }
      known.epoch = epoch;
      known.owner = std::move(owner);
      known.entry = entry;
    } catch (...) {
      rethrowLocated(location);
    }
    // The entry's type, read under its lock: another tree sharing the
    // blackboard may be making its first typed write, which replaces it.
    std::type_index prev_type = typeid(void);
    std::string prev_name;
    {
      detail::EntryReadLock entry_lock(*entry);
      const TypeInfo& prev = entry->info;
      if (!prev.isStronglyTyped() || !info.isStronglyTyped() || prev.type() == info.type() ||
          prev.type() == typeid(std::string) || literal_entries_.count(entry.get()) != 0) {
        return;
      }
      prev_type = prev.type();
      prev_name = prev.typeName();
    }
    // An input may read a registered base or derived shared_ptr type (a
    // downcast is checked when read); outputs and in/outs need the same type.
    const auto& registry = scope.blackboard->polymorphicCastRegistryPtr();
    if (info.direction() == PortDirection::INPUT && registry &&
        registry->isConvertible(prev_type, info.type())) {
      return;
    }
    std::string first;
    if (auto origin = origins_.find(entry.get()); origin != origins_.end()) {
      first = "; the entry was first declared at " + origin->second;
    }
    throw RuntimeError(locatedMessage(
        location,
        StrCat("The creation of the tree failed because the port [", key,
               "] was initially created with type [", prev_name, "] and, later type [",
               info.typeName(), "] was used somewhere else."),
        first));
  }

  // map.emplace(name, value), in an entry of an earlier node when there is one.
  void stage(PortsRemapping& map, const std::string& name, const char* value) {
    if (spare_entries_.empty()) {
      map.emplace(name, value);
      return;
    }
    PortsRemapping::node_type entry = std::move(spare_entries_.back());
    spare_entries_.pop_back();
    entry.key() = name;  // both fit the strings' capacity, usually
    entry.mapped() = value;
    auto result = map.insert(std::move(entry));
    if (!result.inserted) {
      spare_entries_.push_back(std::move(result.node));
    }
  }

  // The ports an element sets are few: a scan of this list is cheaper than
  // hashing each declared port's name again to ask the config.
  KnownPort* givenPort(const PortInfo* info) {
    for (KnownPort& known : known_ports_) {
      if (known.info == info) {
        return &known;
      }
    }
    return nullptr;
  }

  void readAttributes(const XmlElement* element, const TreeNodeManifest& manifest,
                      bool is_subtree, NodeConfig& config, const Scope& scope,
                      const XmlLocation& location) {
    // emplace: both XML readers refuse duplicate attributes.
    for (const XmlAttribute& attr : element->attributes()) {
      if (attr.name == "ID" || attr.name == "name") {
        continue;
      }
      const std::string name(attr.name);
      if (name[0] == '_') {  // the pre- and post-conditions all start with '_'
        if (auto pre = preCondOf(name)) {
          config.pre_conditions[*pre] = attr.value;
          continue;
        }
        if (auto post = postCondOf(name)) {
          config.post_conditions[*post] = attr.value;
          continue;
        }
        if (const std::string typo = misspeltConditionProblem(name, is_subtree);
            !typo.empty()) {
          warn(location, typo);
        }
      }
      if (is_subtree) {
        // Every port-like attribute of a SubTree is a remapping.
        if (IsAllowedPortName(name) || name == "_autoremap") {
          stage(config.input_ports, name, attr.value);
        } else {
          stage(config.other_attributes, name, attr.value);
        }
        continue;
      }
      if (!IsAllowedPortName(name)) {
        stage(config.other_attributes, name, attr.value);
        continue;
      }
      auto port = manifest.ports.find(name);
      if (port == manifest.ports.end()) {
        std::vector<std::string_view> declared;
        for (const auto& [port_name, info] : manifest.ports) {
          declared.emplace_back(port_name);
        }
        throw RuntimeError(locatedMessage(
            location,
            StrCat("a port with name [", shownInMessage(name), "] is found in the XML (",
                   shownInMessage(element->name()),
                   ", line ", std::to_string(element->line()),
                   ") but not in the providedPorts() of its registered node type."),
            didYouMean(name, declared)));
      }
      const PortDirection direction = port->second.direction();
      if (direction != PortDirection::OUTPUT) {
        stage(config.input_ports, name, attr.value);
      }
      if (direction != PortDirection::INPUT) {
        stage(config.output_ports, name, attr.value);
      }
      KnownPort known;
      known.name = port->first;
      known.text = attr.value;
      known.info = &port->second;
      known_ports_.push_back(std::move(known));
    }
    if (is_subtree) {
      return;
    }
    for (const auto& [name, info] : manifest.ports) {
      if (KnownPort* given = givenPort(&info)) {
        connectPort(name, *given, info, scope, location);
        continue;
      }
      const std::string& default_text = info.defaultValueString();
      if (default_text.empty()) {
        continue;
      }
      if (info.direction() != PortDirection::OUTPUT) {
        config.input_ports[name] = default_text;
      }
      if (info.direction() != PortDirection::INPUT && TreeNode::isBlackboardPointer(default_text)) {
        config.output_ports[name] = default_text;
      }
    }
  }

  // Where a new node is attached: the parent's kind is found once for all
  // its children, not with two dynamic_casts per child.
  struct ParentLink {
    ControlNode* control = nullptr;
    DecoratorNode* decorator = nullptr;

    static ParentLink of(TreeNode* node, size_t children = 0) {
      ParentLink link;
      switch (InlineTick::familyOf(*node)) {
        case InlineTick::Family::CONTROL:
          link.control = static_cast<ControlNode*>(node);
          // children() is the node's own (non-const) vector: one allocation
          // for all the children instead of the growth steps.
          const_cast<std::vector<TreeNode*>&>(link.control->children()).reserve(children);
          break;
        case InlineTick::Family::DECORATOR:
          link.decorator = static_cast<DecoratorNode*>(node);
          break;
        case InlineTick::Family::OTHER:
          break;
      }
      return link;
    }
    void attach(TreeNode* child) const {
      if (control != nullptr) {
        control->addChild(child);
      } else if (decorator != nullptr) {
        decorator->setChild(child);
      }
    }
  };

  TreeNode* buildElement(const XmlElement* element, const Scope& scope,
                         const ParentLink& parent, int depth) {
    if (depth > kMaxDepth) {
      throw RuntimeError(
          locatedMessage(where(scope, element, {}),
                         "Maximum XML nesting depth exceeded during tree instantiation "
                         "(limit: 256). The XML is too deeply nested. The depth counts "
                         "through SubTrees: a SubTree's nodes are as deep as the SubTree "
                         "element plus their depth in its tree."));
    }
    const ElementIdentity identity = identityOf(element);
    const bool is_subtree = identity.explicit_form && identity.element_name == "SubTree";
    const std::string_view id_view = identity.registrationId();
    const char* name_attr = identity.name_attr;
    const NodeTypeInfo* type = typeOf(is_subtree ? std::string_view(kSubTreeId) : id_view);
    if (type == nullptr) {
      std::vector<std::string_view> known;
      for (const auto& [known_id, m] : factory_.manifests()) {
        known.emplace_back(known_id);
      }
      throw RuntimeError(locatedMessage(where(scope, element, {}),
                                        StrCat(shownInMessage(id_view), " is not a registered node"),
                                        didYouMean(id_view, known)));
    }
    if (const InstantiationProblem problem = instantiationProblem(identity);
        problem != InstantiationProblem::NONE) {
      throw RuntimeError(locatedMessage(
          where(scope, element,
                name_attr != nullptr && name_attr[0] != '\0' ? name_attr : id_view),
          describe(problem, identity)));
    }
    // A SubTree's ID names its tree; any other element's is its type's.
    const std::string subtree_id = is_subtree ? std::string(id_view) : std::string();
    const std::string& id = is_subtree ? subtree_id : type->id;
    const std::string& builder_id = type->id;
    const std::string name = name_attr != nullptr ? name_attr : id;
    const TreeNodeManifest* manifest = type->manifest;
    // One config object serves every node of the tree, in turn: the node
    // copies it (or takes it over) before its children are built, and the
    // builder reads it no more once they are (see staging_).
    NodeConfig& config = staging_;
    resetStaging(scope.blackboard, manifest);
    try {
      config.uid = tree_.getUID();
    } catch (const RuntimeError&) {
      rethrowLocated(where(scope, element, {}));  // too many nodes: say where
    }
    // (clear() and append(): assign() costs twice as much for short strings.)
    config.path.clear();
    if (!scope.prefix.empty()) {
      config.path.append(scope.prefix);
    }
    config.path.append(name);
    if (name == id) {
      config.path.append("::").append(std::to_string(config.uid));
    }
    XmlLocation location = where(scope, element, config.path);
    readAttributes(element, *manifest, is_subtree, config, scope, location);

    const bool substituted =
        has_substitutions_ && factory_.hasSubstitutionFor(name, builder_id, config.path);
    if (substituted && is_subtree) {
      // The substitute is not a SubTreeNode: the ID the element names is
      // kept here, where WriteTreeToXML finds it (without it, the written
      // <SubTree> did not load back).
      config.other_attributes.emplace("ID", id_view);
      // And its name, if it had one: a name equal to the ID gives the node
      // the name and path no name gives, so only this tells the writer
      // (whose copies of the enclosing tree must match an unreplaced
      // instance's, where the subtree's instance name tells).
      if (name_attr != nullptr) {
        config.other_attributes.emplace("name", name_attr);
      }
    }
    // A built-in type that no substitution rule replaces: its attributes are
    // checked here.
    const bool builtin = type->builtin && !substituted;
    const size_t children = countChildElements(element);
    if (builtin && !is_subtree) {
      for (const auto& problem : builtinNodeProblems(id, config, children)) {
        warn(location, problem);
      }
    }

    std::unique_ptr<TreeNode> created;
    try {
      // A node whose config its port slots describe whole keeps the fields
      // of this config instead of a copy (node/building_node.h), until its
      // ports are resolved.
      std::optional<BuildingNode> building;
      if (config.pre_conditions.empty() && config.post_conditions.empty() &&
          config.other_attributes.empty()) {
        building.emplace(config, sharedFields(config, scope.prefix));
      }
      if (substituted || !type->builder) {
        created = factory_.instantiateTreeNode(name, builder_id, config);
      } else {
        // What instantiateTreeNode does, with the builder found once per type.
        created = type->builder(name, config);
        finishInstantiation(created, builder_id, enums_, config);
      }
      KnownPorts known;
      known.arena = node_blocks_.get();
      known.manifest = manifest;
      known.blackboard = scope.blackboard.get();
      known.ports = &known_ports_;
      created->resolvePorts(known);
      NodeConfigAccess::settleClaim(created.get());
    } catch (...) {
      rethrowLocated(location);
    }
    TreeNode* node = created.get();
    // The control block comes from the tree's arena (util/node_block_arena.h);
    // if this throws, the shared_ptr constructor deletes the node.
    scope.subtree.nodes.push_back(TreeNode::Ptr(created.release(), std::default_delete<TreeNode>(),
                                                NodeBlockAllocator<TreeNode>(node_blocks_)));

    parent.attach(node);

    if (is_subtree) {
      if (auto subtree_node = dynamic_cast<SubTreeNode*>(node)) {
        expandSubtree(element, *subtree_node, scope, location, depth);
      }
      return node;  // a substituted SubTree is not expanded
    }
    const XmlElement* first = element->firstChild();
    if (first == nullptr) {
      return node;
    }
    const ParentLink link = ParentLink::of(node, children);
    for (auto child = first; child != nullptr; child = child->nextSibling()) {
      buildElement(child, scope, link, depth + 1);
    }
    return node;
  }

  void expandSubtree(const XmlElement* element, SubTreeNode& node, const Scope& scope,
                     const XmlLocation& location, int depth) {
    const std::string tree_id = registrationIdOf(element);
    if (std::find(chain_.begin(), chain_.end(), tree_id) != chain_.end()) {
      std::string chain;
      for (const auto& id : chain_) {
        StrAppend(chain, id, " -> ");
      }
      chain += tree_id;
      throw RuntimeError(locatedMessage(
          location, StrCat("Recursive behavior tree cycle detected: tree '", tree_id,
                           "' references itself (directly or indirectly): ", chain)));
    }
    const TreeDefinition& definition = findTree(tree_id, &location);
    node.setSubtreeID(tree_id);

    auto new_bb = Blackboard::create(scope.blackboard);
    new_bb->setPolymorphicCastRegistry(scope.blackboard->polymorphicCastRegistryPtr());
    auto subtree = std::make_shared<Tree::Subtree>();
    subtree->blackboard = new_bb;
    subtree->tree_ID = tree_id;
    const std::string& parent_instance = scope.subtree.instance_name;
    const char* name_attr = element->attribute("name");
    const std::string own_name =
        name_attr != nullptr ? std::string(name_attr) : tree_id + "::" + std::to_string(node.UID());
    subtree->instance_name =
        parent_instance.empty() ? own_name : parent_instance + "/" + own_name;
    // A set, not a scan of tree_.subtrees: a tree with thousands of SubTree
    // instances would otherwise compare every new path with all the others.
    if (!subtree_paths_.insert(subtree->instance_name).second) {
      throw RuntimeError(locatedMessage(
          location,
          StrCat("Duplicate SubTree path detected: '", subtree->instance_name,
                 "'. Multiple SubTree nodes with the same 'name' attribute under the same "
                 "parent are not allowed. Please use unique names or omit the 'name' "
                 "attribute to auto-generate unique paths.")));
    }
    tree_.subtrees.push_back(subtree);

    applyRemapping(element, tree_id, node, *new_bb, location);

    chain_.push_back(tree_id);
    const std::string prefix = subtree->instance_name + "/";
    const Scope inner{*subtree, *definition.document, tree_id, new_bb, prefix};
    subtree->nodes.reserve(nodesIn(definition.element->firstChild()));
    buildElement(definition.element->firstChild(), inner, ParentLink::of(&node), depth + 1);
    chain_.pop_back();
  }

  void remapOne(const std::string& port, const std::string& value, Blackboard& bb,
                const XmlLocation& location) {
    StringView key;
    if (remappedKey(port, value, key)) {
      bb.addSubtreeRemapping(port, key);
    } else {
      // A literal is written into the subtree's own blackboard.
      try {
        // set<T> with the literal's own type, so that the entry has that
        // type's converter: text written to it later is converted (04 §6.4)
        // as for any entry of that type. Text stays untyped, as in 4.x.
        const Any literal = typedLiteral(value);
        if (literal.type() == typeid(int)) {
          bb.set(port, literal.cast<int>());
        } else if (literal.type() == typeid(int64_t)) {
          bb.set(port, literal.cast<int64_t>());
        } else if (literal.type() == typeid(double)) {
          bb.set(port, literal.cast<double>());
        } else {
          bb.set(port, value);
        }
        if (auto entry = bb.getEntry(port)) {
          literal_entries_.insert(entry.get());
        }
      } catch (...) {
        rethrowLocated(location);
      }
    }
  }

  void applyRemapping(const XmlElement* element, const std::string& tree_id,
                      SubTreeNode& node, Blackboard& bb, const XmlLocation& location) {
    bool autoremap = false;
    if (const char* value = element->attribute("_autoremap")) {
      try {
        try {
          autoremap = convertFromString<bool>(value);
        } catch (const std::bad_alloc&) {
          throw;
        } catch (const std::exception& error) {
          // The text the literal check of a port gives: a pointer
          // ("{flag}", which that check leaves alone) got the converter's
          // text alone, naming neither the attribute nor the value. A
          // RuntimeError still, as 4.x's converter threw.
          throw RuntimeError("The port with name \"_autoremap\" and value \"",
                             detail::shownInMessage(value),
                             "\" can not be converted to bool: ", error.what());
        }
      } catch (...) {
        rethrowLocated(location);
      }
    }
    // The element's own remappings (a SubTree has a few: a list is enough).
    std::vector<std::string_view> remapped;
    for (const XmlAttribute& attr : element->attributes()) {
      const std::string name(attr.name);
      if (name == "ID" || name == "name" || !IsAllowedPortName(name)) {
        continue;
      }
      remapOne(name, attr.value, bb, location);
      remapped.push_back(attr.name);
    }
    auto model = state_.subtree_models.find(tree_id);
    if (model != state_.subtree_models.end() && !autoremap) {
      // A scan for the few remappings a SubTree has; a set when both lists
      // are long (thousands of each made the scans take seconds).
      std::unordered_set<std::string_view> remapped_set;
      if (remapped.size() > 16 && model->second.ports.size() > 16) {
        remapped_set.insert(remapped.begin(), remapped.end());
      }
      const auto isRemapped = [&](const std::string& name) {
        return remapped_set.empty()
                   ? std::find(remapped.begin(), remapped.end(), name) != remapped.end()
                   : remapped_set.count(name) != 0;
      };
      for (const auto& port : model->second.ports) {
        if (isRemapped(port.name)) {
          continue;
        }
        if (!port.default_value) {
          throw RuntimeError(locatedMessage(
              location, StrCat("In the <TreeNodesModel> the <Subtree ID=\"", tree_id,
                               "\"> is defining a mandatory port called [", port.name,
                               "], but you are not remapping it")));
        }
        remapOne(port.name, *port.default_value, bb, location);
        node.addModelDefault(port.name, *port.default_value);
      }
    }
    bb.enableAutoRemapping(autoremap);
  }

  ParserState& state_;
  const BehaviorTreeFactory& factory_;
  Tree& tree_;
  std::vector<std::string> chain_;  // tree IDs being expanded, outermost first
  std::vector<CreationWarning> warnings_;
  std::unordered_set<const Blackboard::Entry*> literal_entries_;
  std::unordered_map<const Blackboard::Entry*, std::string> origins_;
  std::unordered_set<std::string> subtree_paths_;  // instance names of tree_.subtrees
  std::deque<NodeTypeInfo> type_store_;  // stable addresses: types_ views their IDs
  NameCache<NodeTypeInfo*> types_;       // by registration ID
  std::unordered_map<const XmlElement*, size_t> node_counts_;  // see nodesIn()
  // The config of the node being built. Only one is ever in use: buildElement
  // is done with it (the node exists, errors were located) before it recurses
  // into the children, and expandSubtree reads its location (a view of the
  // path) only before it builds the subtree's nodes.
  NodeConfig staging_;
  // The ports staging_ was given, for connectPort() and resolvePorts().
  std::vector<KnownPort> known_ports_;
  std::vector<PortsRemapping::node_type> spare_entries_;  // see stage()
  const std::shared_ptr<ScriptingEnumsRegistry> enums_ = factory_.scriptingEnums();
  const bool has_substitutions_ = !factory_.substitutionRules().empty();
  NodeBlockArenaRef node_blocks_;
  // What sharedFields() kept in node_blocks_: the last one, and one per blackboard.
  SharedConfigFields* shared_fields_ = nullptr;
  const std::string* shared_prefix_ = nullptr;  // the scope prefix shared_fields_ matched
  std::unordered_map<const Blackboard*, SharedConfigFields*> shared_fields_of_;
  std::vector<SharedConfigFields*> all_shared_fields_;
};

}  // namespace

Tree buildTree(ParserState& state, const Blackboard::Ptr& root_blackboard,
               const std::string& main_id) {
  if (!root_blackboard) {
    throw RuntimeError("XMLParser::instantiateTree needs a non-empty root_blackboard");
  }
  // While the builder runs, a node's constructor may load documents, clear
  // the trees or build another tree with this parser (its own build, its own
  // warnings): the documents stay until the last build ends.
  struct BuildInProgress {
    ParserState& state;
    explicit BuildInProgress(ParserState& s) : state(s) { state.builds_in_progress++; }
    ~BuildInProgress() {
      if (--state.builds_in_progress == 0) {
        try {
          dropUnusedDocuments(state);
        } catch (...) {
          // Out of memory for the set of used documents: the next load drops them.
        }
      }
    }
  } in_progress(state);
  Tree tree;
  TreeBuilder builder(state, tree);
  builder.build(main_id, root_blackboard);
  tree.initialize();
  state.warnings = builder.takeWarnings();
  return tree;
}

}  // namespace BT::detail
