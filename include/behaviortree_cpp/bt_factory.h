// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// BehaviorTreeFactory (node registration, tree creation) and Tree.
#pragma once

#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <unordered_map>
#include <variant>
#include <vector>

#include "behaviortree_cpp/behavior_tree.h"
#include "behaviortree_cpp/clock.h"
#include "behaviortree_cpp/utils/polymorphic_cast_registry.hpp"
#include "behaviortree_cpp/utils/wildcards.hpp"
#include "behaviortree_cpp/contrib/magic_enum.hpp"

namespace BT {

/// Creates a node instance for a registration ID.
using NodeBuilder =
    std::function<std::unique_ptr<TreeNode>(const std::string&, const NodeConfig&)>;

/// A builder calling TreeNode::Instantiate<T>(name, config, args...).
template <typename T, typename... Args>
inline NodeBuilder CreateBuilder(Args... args) {
  return [=](const std::string& name, const NodeConfig& config) {
    return TreeNode::Instantiate<T, Args...>(name, config, args...);
  };
}

/// The manifest of T: its type, ports and metadata.
template <typename T>
inline TreeNodeManifest CreateManifest(const std::string& ID,
                                       PortsList portlist = getProvidedPorts<T>()) {
  if constexpr (has_static_method_metadata<T>::value) {
    return {getType<T>(), ID, portlist, T::metadata()};
  } else {
    return {getType<T>(), ID, portlist, {}};
  }
}

// A plugin defines its registration function with BT_REGISTER_NODES(factory)
// and is compiled with BT_PLUGIN_EXPORT defined, which exports the function
// unmangled. Without BT_PLUGIN_EXPORT the function is static, so the same
// source can be linked into an executable.
#ifdef BT_PLUGIN_EXPORT
#if defined(_WIN32)
#define BTCPP_EXPORT extern "C" __declspec(dllexport)
#else
#define BTCPP_EXPORT extern "C" __attribute__((visibility("default")))
#endif
#else
#define BTCPP_EXPORT static
#endif
#define BT_REGISTER_NODES(factory) \
  BTCPP_EXPORT void BT_RegisterNodesFromPlugin(BT::BehaviorTreeFactory& factory)

/// Name of the function a plugin library exports.
constexpr const char* PLUGIN_SYMBOL = "BT_RegisterNodesFromPlugin";

namespace detail {
class TreeContext;
class NodeBlockArena;
}  // namespace detail

/// An instantiated tree: it owns every node and blackboard. Movable, not
/// copyable. Tick it from one thread at a time.
class Tree {
 public:
  /// The nodes of one instantiated <BehaviorTree> (main tree or subtree).
  struct Subtree {
    using Ptr = std::shared_ptr<Subtree>;
    std::vector<TreeNode::Ptr> nodes;
    Blackboard::Ptr blackboard;
    std::string instance_name;
    std::string tree_ID;
  };

  std::vector<Subtree::Ptr> subtrees;
  std::unordered_map<std::string, TreeNodeManifest> manifests;

  Tree();
  Tree(const Tree&) = delete;
  Tree& operator=(const Tree&) = delete;
  Tree(Tree&& other) noexcept;
  Tree& operator=(Tree&& other) noexcept;

  /// Halts the RUNNING nodes (exceptions from halt are swallowed) and joins
  /// the tree's timer thread.
  ~Tree();

  /// Installs a wake-up signal, the clock and the timers in every node.
  /// Called by the factory.
  void initialize();

  /// Halts every RUNNING node (the root first) and leaves the tree IDLE.
  /// Call it from the thread that ticks the tree.
  void haltTree();

  /// Canopy extension: asks, from any thread, for the tree to be halted. The
  /// thread that ticks the tree does it (wakes up from a sleep at once) before
  /// its next root tick; that tick function returns IDLE. Thread-safe.
  void requestHalt();

  /// First node of the first subtree, or nullptr for an empty tree.
  [[nodiscard]] TreeNode* rootNode() const;

  /// Waits up to `timeout` for a wake-up signal; true if woken. Consumes the
  /// signal. On a ManualClock, advances the clock by `timeout` instead of
  /// waiting (unless a signal is pending); while a ThreadedAction worker of
  /// this tree runs, waits for its signal first, and advances only if none came.
  bool sleep(std::chrono::system_clock::duration timeout);

  /// Canopy extension: the clock every timed behaviour of this tree reads
  /// (behaviortree_cpp/clock.h); SteadyClock unless one was set.
  [[nodiscard]] std::shared_ptr<TreeClock> clock() const;
  /// Canopy extension: replaces the clock (and the timer thread). Only while
  /// no node is RUNNING and no tick of this tree is in progress (a call from
  /// inside one, also through a tree ticked by one of its nodes): LogicError
  /// otherwise. Call it on the thread that ticks the tree, or while none
  /// does (docs/testing.md).
  void setClock(std::shared_ptr<TreeClock> clock);

  /// One tick of the root, ignoring wake-up signals. Throws RuntimeError("Empty Tree").
  NodeStatus tickExactlyOnce();
  /// One tick, re-ticked at once while RUNNING and a wake-up signal is pending.
  NodeStatus tickOnce();
  /// Ticks until the result is not RUNNING, sleeping `sleep_time` between
  /// ticks; a wake-up signal ends the sleep early.
  NodeStatus tickWhileRunning(std::chrono::milliseconds sleep_time = std::chrono::milliseconds(10));

  /// Blackboard of the main tree (the one passed to createTree).
  [[nodiscard]] Blackboard::Ptr rootBlackboard();

  /// Pre-order visit of every node, through subtrees.
  void applyVisitor(const std::function<void(const TreeNode*)>& visitor) const;
  void applyVisitor(const std::function<void(TreeNode*)>& visitor);

  /// Next free UID (used while building).
  [[nodiscard]] uint16_t getUID();

  /// Nodes whose fullPath() matches the wildcard ('*', '?') and that are NodeType.
  template <typename NodeType = BT::TreeNode>
  [[nodiscard]] std::vector<const TreeNode*> getNodesByPath(StringView wildcard_filter) const {
    std::vector<const TreeNode*> nodes;
    for (const auto& subtree : subtrees) {
      for (const auto& node : subtree->nodes) {
        if (dynamic_cast<const NodeType*>(node.get()) != nullptr &&
            wildcards_match(node->fullPath(), wildcard_filter)) {
          nodes.push_back(node.get());
        }
      }
    }
    return nodes;
  }

  /// Wakes a sleeping tick loop. Thread-safe.
  void emitWakeUpSignal();
  /// The tree's wake-up signal (null before initialize()).
  std::shared_ptr<WakeUpSignal> wakeUpSignal() const;

  // ---- Canopy internals
  const std::shared_ptr<detail::TreeContext>& context() const { return context_; }
  /// The arena of the nodes' control blocks (called by the builder): the
  /// tree shares it, and hands `manifests` over to it when destroyed, so a
  /// node held past its tree still reads its ports' declarations.
  void shareNodeArena(detail::NodeBlockArena* arena) noexcept;

 private:
  enum TickOption { EXACTLY_ONCE, ONCE_UNLESS_WOKEN_UP, WHILE_RUNNING };
  NodeStatus tickRoot(TickOption opt, std::chrono::milliseconds sleep_time);
  // One pass of tickRoot's loop: the root's tick (and re-ticks while woken
  // up), then the reset of a completed root.
  NodeStatus tickPass(detail::TreeContext& context, TreeNode& root, TickOption opt);
  // The same, recording the changes for batching observers (out of line:
  // the common pass keeps no recording state).
  NodeStatus tickPassRecording(detail::TreeContext& context, TreeNode& root, TickOption opt);
  void release() noexcept;
  void detachChildrenOfKeptNodes() noexcept;

  // The context as other threads read it (requestHalt, emitWakeUpSignal,
  // wakeUpSignal), under context_guard_, while setClock replaces it.
  std::shared_ptr<detail::TreeContext> sharedContext() const;
  // Replaces context_ under the guard and returns the old value.
  std::shared_ptr<detail::TreeContext> exchangeContext(
      std::shared_ptr<detail::TreeContext> next) noexcept;

  std::shared_ptr<detail::TreeContext> context_;
  uint16_t uid_counter_ = 0;
  mutable std::atomic<bool> context_guard_{false};  // see sharedContext()
  detail::NodeBlockArena* node_arena_ = nullptr;  // one of its owners
};

/// One member per subtree (keyed by instance name, or tree ID for the main
/// tree) holding ExportBlackboardToJSON of its blackboard.
[[nodiscard]] nlohmann::json ExportTreeToJSON(const BT::Tree& tree);
/// Imports a document made by ExportTreeToJSON; std::runtime_error when the
/// number of members differs from the number of subtrees.
void ImportTreeFromJSON(const nlohmann::json& json, BT::Tree& tree);

/// Backup of every subtree's blackboard (cloned, in subtrees order).
[[nodiscard]] std::vector<Blackboard::Ptr> BlackboardBackup(const BT::Tree& tree);
/// Restores a backup made with BlackboardBackup (sizes must match).
void BlackboardRestore(const std::vector<Blackboard::Ptr>& backup, BT::Tree& tree);

/// A problem found while creating a tree that BehaviorTree.CPP would only
/// report when the node is ticked (kept as a warning unless strict mode is on).
struct CreationWarning {
  std::string message;  // located: "file:line: ... (in tree 'X', node 'Y')"
};

/// Registers node types and creates trees from XML. Movable, not copyable.
/// Not thread-safe: register everything before creating trees.
class BehaviorTreeFactory {
 public:
  BehaviorTreeFactory();
  ~BehaviorTreeFactory();

  BehaviorTreeFactory(const BehaviorTreeFactory& other) = delete;
  BehaviorTreeFactory& operator=(const BehaviorTreeFactory& other) = delete;
  BehaviorTreeFactory(BehaviorTreeFactory&& other) noexcept;
  BehaviorTreeFactory& operator=(BehaviorTreeFactory&& other) noexcept;

  /// Removes a registration. Returns false if unknown; LogicError for built-ins.
  bool unregisterBuilder(const std::string& ID);

  /// Registers a builder; BehaviorTreeException if the ID is taken.
  void registerBuilder(const TreeNodeManifest& manifest, const NodeBuilder& builder);

  template <typename T>
  void registerBuilder(const std::string& ID, const NodeBuilder& builder) {
    auto manifest = CreateManifest<T>(ID);
    registerBuilder(manifest, builder);
  }

  void registerSimpleAction(const std::string& ID,
                            const SimpleActionNode::TickFunctor& tick_functor,
                            PortsList ports = {});
  void registerSimpleCondition(const std::string& ID,
                               const SimpleConditionNode::TickFunctor& tick_functor,
                               PortsList ports = {});
  void registerSimpleDecorator(const std::string& ID,
                               const SimpleDecoratorNode::TickFunctor& tick_functor,
                               PortsList ports = {});

  /// Loads a shared library (dlopen, RTLD_NOW | RTLD_GLOBAL; never unloaded)
  /// and calls its BT_RegisterNodesFromPlugin. Throws RuntimeError("Could not
  /// load library: <reason>") when the file cannot be loaded and
  /// RuntimeError("ERROR loading library [<path>]: can't find symbol
  /// [BT_RegisterNodesFromPlugin]") when it has no such symbol (4.x printed
  /// that on stdout and went on). Registration errors propagate.
  void registerFromPlugin(const std::string& file_path);

  /// Deprecated; throws RuntimeError.
  void registerFromROSPlugins();

  /// Loads the <BehaviorTree> definitions of a file (and its includes).
  void registerBehaviorTreeFromFile(const std::filesystem::path& filename);
  /// Loads the <BehaviorTree> definitions of an XML text.
  void registerBehaviorTreeFromText(const std::string& xml_text);

  /// IDs of the loaded trees, sorted.
  [[nodiscard]] std::vector<std::string> registeredBehaviorTrees() const;

  /// Forgets every loaded tree definition.
  void clearRegisteredBehaviorTrees();

  /// Builds one node (substitution rules applied). RuntimeError for unknown IDs.
  [[nodiscard]] std::unique_ptr<TreeNode> instantiateTreeNode(const std::string& name,
                                                              const std::string& ID,
                                                              const NodeConfig& config) const;

  /// Registers T with explicit ports (providedPorts() not needed).
  template <typename T, typename... ExtraArgs>
  void registerNodeType(const std::string& ID, const PortsList& ports, ExtraArgs... args) {
    static_assert(std::is_base_of_v<ActionNodeBase, T> || std::is_base_of_v<ControlNode, T> ||
                      std::is_base_of_v<DecoratorNode, T> ||
                      std::is_base_of_v<ConditionNode, T>,
                  "[registerNode]: accepts only classed derived from either "
                  "ActionNodeBase, DecoratorNode, ControlNode or ConditionNode");
    static_assert(!std::is_abstract_v<T>,
                  "[registerNode]: Some methods are pure virtual. "
                  "Did you override the methods tick() and halt()?");
    constexpr bool default_constructable =
        std::is_constructible_v<T, const std::string&, ExtraArgs...>;
    constexpr bool param_constructable =
        std::is_constructible_v<T, const std::string&, const NodeConfig&, ExtraArgs...>;
    static_assert(default_constructable || param_constructable,
                  "[registerNode]: the registered class must have at least one of these two "
                  "constructors:\n"
                  "  (const std::string&, const NodeConfig&) or (const std::string&)\n"
                  "Check also if the constructor is public!)");
    registerBuilder(CreateManifest<T>(ID, ports), CreateBuilder<T>(args...));
  }

  /// Registers T with the ports of T::providedPorts().
  template <typename T, typename... ExtraArgs>
  void registerNodeType(const std::string& ID, ExtraArgs... args) {
    static_assert(!std::is_abstract_v<T>,
                  "[registerNode]: Some methods are pure virtual. "
                  "Did you override the methods tick() and halt()?");
    constexpr bool param_constructable =
        std::is_constructible_v<T, const std::string&, const NodeConfig&, ExtraArgs...>;
    constexpr bool has_static_ports_list = has_static_method_providedPorts<T>::value;
    static_assert(!(param_constructable && !has_static_ports_list),
                  "[registerNode]: you MUST implement the static method:\n"
                  "  PortsList providedPorts();\n");
    static_assert(!(has_static_ports_list && !param_constructable),
                  "[registerNode]: since you have a static method providedPorts(),\n"
                  "you MUST add a constructor with signature:\n"
                  "(const std::string&, const NodeConfig&)\n");
    registerNodeType<T>(ID, getProvidedPorts<T>(), args...);
  }

  [[nodiscard]] const std::unordered_map<std::string, NodeBuilder>& builders() const;
  [[nodiscard]] const std::unordered_map<std::string, TreeNodeManifest>& manifests() const;
  /// IDs registered by the constructor.
  [[nodiscard]] const std::set<std::string>& builtinNodes() const;

  /// Loads `text` and instantiates its main tree (see the XML format docs).
  [[nodiscard]] Tree createTreeFromText(const std::string& text,
                                        Blackboard::Ptr blackboard = Blackboard::create());
  [[nodiscard]] Tree createTreeFromFile(const std::filesystem::path& file_path,
                                        Blackboard::Ptr blackboard = Blackboard::create());
  /// Instantiates a loaded tree. std::runtime_error for an unknown ID.
  [[nodiscard]] Tree createTree(const std::string& tree_name,
                                Blackboard::Ptr blackboard = Blackboard::create());

  /// Replaces the metadata of a registered ID; std::runtime_error if unknown.
  void addMetadataToManifest(const std::string& node_id, const KeyValueVector& metadata);

  /// Adds a name usable in scripts, Switch cases and enum ports. LogicError
  /// when the name is already registered with another value.
  void registerScriptingEnum(StringView name, int value);

  /// Registers every enumerator of E by its name.
  template <typename EnumType>
  void registerScriptingEnums() {
    for (const auto& entry : magic_enum::enum_entries<EnumType>()) {
      registerScriptingEnum(entry.second, static_cast<int>(entry.first));
    }
  }

  void clearSubstitutionRules();

  using SubstitutionRule =
      std::variant<std::string, TestNodeConfig, std::shared_ptr<TestNodeConfig>>;

  /// Replaces every node whose name, ID or full path (wildcards) matches
  /// `filter` when trees are created. Rules are tried in insertion order.
  void addSubstitutionRule(StringView filter, SubstitutionRule rule);

  /// Loads rules from JSON text (see the spec's format).
  void loadSubstitutionRuleFromJSON(const std::string& json_text);

  [[nodiscard]] const std::unordered_map<std::string, SubstitutionRule>&
  substitutionRules() const;

  // ---- Canopy extensions

  /// Strict mode turns creation warnings (problems 4.x only finds when a
  /// node is ticked) into RuntimeError at tree creation. Default off.
  void setStrictValidation(bool strict);
  bool strictValidation() const;

  /// Lets a std::shared_ptr<Derived> feed an input port of type
  /// std::shared_ptr<Base> (and the reverse, checked with dynamic_pointer_cast
  /// when read). Connections are checked when the tree is created; applies
  /// to the trees created afterwards. Register at start-up.
  template <typename Derived, typename Base>
  void registerPolymorphicCast() {
    polymorphicCastRegistry().registerCast<Derived, Base>();
  }
  /// The registry shared by this factory, its trees and their blackboards.
  [[nodiscard]] PolymorphicCastRegistry& polymorphicCastRegistry();
  [[nodiscard]] const PolymorphicCastRegistry& polymorphicCastRegistry() const;
  [[nodiscard]] std::shared_ptr<PolymorphicCastRegistry> polymorphicCastRegistryPtr() const;

  /// Canopy extension: the clock of the trees created from now on (nullptr:
  /// each tree uses the steady clock). See behaviortree_cpp/clock.h.
  void setClock(std::shared_ptr<TreeClock> clock);
  [[nodiscard]] std::shared_ptr<TreeClock> clock() const;

  /// Warnings found by the last createTree* call (each also printed once to stderr).
  [[nodiscard]] const std::vector<CreationWarning>& creationWarnings() const;

  /// True when a substitution rule applies to the node (name, ID, full path).
  [[nodiscard]] bool hasSubstitutionFor(const std::string& name, const std::string& ID,
                                        const std::string& path) const;

  /// The scripting enum table shared with every node this factory creates.
  [[nodiscard]] const std::shared_ptr<std::unordered_map<std::string, int>>&
  scriptingEnums() const;

  struct PImpl;

 private:
  std::unique_ptr<PImpl> _p;
};

}  // namespace BT
