// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// What a node keeps of its NodeConfig. A node the tree builder creates
// keeps the config's fields and its port slots the ports' texts; config()
// makes the NodeConfig from them on its first call (src/node/building_node.h).
// A user node's constructor may still read its whole `config` parameter;
// nodes built by hand, and nodes with conditions or other attributes, keep
// a copy.
#include <gtest/gtest.h>

#include <memory>
#include <thread>

#include "behaviortree_cpp/bt_factory.h"
#include "test_nodes.h"

using BT::NodeStatus;
using canopy_test::mainTree;

namespace {

// Reads its constructor's `config` parameter after the base constructor:
// legal in 4.x, so that parameter must still hold everything.
class ReadsConfigParameter : public BT::SyncActionNode {
 public:
  ReadsConfigParameter(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config),
        seen_inputs(config.input_ports.size()),
        seen_path(config.path),
        seen_blackboard(config.blackboard != nullptr),
        seen_preconditions(config.pre_conditions.size()),
        seen_other(config.other_attributes.size()) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<int>("a"), BT::InputPort<std::string>("b")};
  }
  NodeStatus tick() override { return NodeStatus::SUCCESS; }

  size_t seen_inputs;
  std::string seen_path;
  bool seen_blackboard;
  size_t seen_preconditions;
  size_t seen_other;
};

// The public, const accessor (the non-const one is protected).
const BT::NodeConfig& configOf(const BT::TreeNode& node) { return node.config(); }

template <typename T>
T* findNode(BT::Tree& tree, const std::string& name) {
  for (const auto& subtree : tree.subtrees) {
    for (const auto& node : subtree->nodes) {
      if (node->name() == name) {
        return dynamic_cast<T*>(node.get());
      }
    }
  }
  return nullptr;
}

// A user node without a config constructor: the factory assigns the config
// after construction.
class NameOnly : public BT::SyncActionNode {
 public:
  explicit NameOnly(const std::string& name) : BT::SyncActionNode(name, {}) {}
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
};

}  // namespace

TEST(NodeConfig, UserNodeWithANameOnlyConstructor_GetsItsConfigAssigned) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<NameOnly>("NameOnly");
  auto blackboard = BT::Blackboard::create();
  auto tree = factory.createTreeFromText(
      mainTree("<Sequence><NameOnly name=\"plain\" _onSuccess=\"done := 1\"/></Sequence>"),
      blackboard);
  auto* node = findNode<NameOnly>(tree, "plain");
  ASSERT_NE(node, nullptr);
  EXPECT_EQ(configOf(*node).path, "plain");
  EXPECT_EQ(configOf(*node).blackboard, blackboard);
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_EQ(blackboard->get<int>("done"), 1);
}

TEST(NodeConfig, UserNode_ReadsItsWholeConfigParameterAfterTheBaseConstructor) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<ReadsConfigParameter>("ReadsConfig");
  auto tree = factory.createTreeFromText(mainTree(
      "<Sequence><ReadsConfig name=\"reader\" a=\"1\" b=\"{text}\" _skipIf=\"false\"/>"
      "</Sequence>"));
  auto* node = findNode<ReadsConfigParameter>(tree, "reader");
  ASSERT_NE(node, nullptr);
  EXPECT_EQ(node->seen_inputs, 2u);
  EXPECT_EQ(node->seen_path, "reader");
  EXPECT_TRUE(node->seen_blackboard);
  EXPECT_EQ(node->seen_preconditions, 1u);
  EXPECT_EQ(configOf(*node).input_ports.size(), 2u);
}

TEST(NodeConfig, UserNodeSubstitutingABuiltin_GetsACopyOfTheWholeConfig) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<ReadsConfigParameter>("ReadsConfig");
  factory.addSubstitutionRule("AlwaysSuccess", "ReadsConfig");
  auto tree = factory.createTreeFromText(
      mainTree("<Sequence><AlwaysSuccess name=\"swapped\" _note=\"x\"/></Sequence>"));
  auto* node = findNode<ReadsConfigParameter>(tree, "swapped");
  ASSERT_NE(node, nullptr);
  EXPECT_EQ(node->seen_path, "swapped");
  EXPECT_TRUE(node->seen_blackboard);
  EXPECT_EQ(node->seen_other, 1u);
}

TEST(NodeConfig, BuiltinNodes_KeepPortsPathAndConditions) {
  BT::BehaviorTreeFactory factory;
  auto blackboard = BT::Blackboard::create();
  // Repeat and Script read ports, Inverter runs a post-condition.
  auto tree = factory.createTreeFromText(
      mainTree("<Sequence name=\"root_sequence\">"
               "<Repeat name=\"repeat\" num_cycles=\"3\">"
               "<Script name=\"count\" code=\"n := n + 1\"/></Repeat>"
               "<Inverter name=\"invert\" _onFailure=\"inverted := true\">"
               "<AlwaysSuccess/></Inverter>"
               "</Sequence>"),
      blackboard);
  blackboard->set("n", 0);
  auto* repeat = findNode<BT::RepeatNode>(tree, "repeat");
  ASSERT_NE(repeat, nullptr);
  ASSERT_EQ(configOf(*repeat).input_ports.count("num_cycles"), 1u);
  EXPECT_EQ(configOf(*repeat).input_ports.at("num_cycles"), "3");
  EXPECT_EQ(configOf(*repeat).path, "repeat");
  EXPECT_EQ(configOf(*repeat).blackboard, blackboard);
  EXPECT_NE(configOf(*repeat).enums, nullptr);
  auto* invert = findNode<BT::InverterNode>(tree, "invert");
  ASSERT_NE(invert, nullptr);
  EXPECT_EQ(configOf(*invert).post_conditions.size(), 1u);
  EXPECT_EQ(configOf(*invert).blackboard, blackboard);

  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::FAILURE);
  EXPECT_EQ(blackboard->get<int>("n"), 3);  // the Script's code was kept
  EXPECT_TRUE(blackboard->get<bool>("inverted"));
}

namespace {

// Keeps a copy of the config it was built with, to compare with the one
// config() makes later.
class KeepsACopy : public BT::SyncActionNode {
 public:
  KeepsACopy(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config), copy(config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<int>("a"),
            BT::InputPort<std::string>("text", "a default", "string default"),
            BT::InputPort<int>("number", 5, "numeric default"),
            BT::InputPort<int>("unset"),
            BT::BidirectionalPort<int>("both"),
            BT::OutputPort<int>("out"),
            BT::OutputPort<int>("out_default", "{written}", "pointer default")};
  }
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
  BT::NodeConfig copy;
};

// Calls config() from its constructor and keeps the reference.
class AsksInItsConstructor : public BT::SyncActionNode {
 public:
  AsksInItsConstructor(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config), seen(&this->config()) {}
  static BT::PortsList providedPorts() { return {BT::InputPort<int>("a")}; }
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
  const BT::NodeConfig* seen;
};

void expectSameConfig(const BT::NodeConfig& made, const BT::NodeConfig& copy) {
  EXPECT_EQ(made.input_ports, copy.input_ports);
  EXPECT_EQ(made.output_ports, copy.output_ports);
  EXPECT_EQ(made.other_attributes, copy.other_attributes);
  EXPECT_EQ(made.blackboard, copy.blackboard);
  EXPECT_EQ(made.enums, copy.enums);
  EXPECT_EQ(made.manifest, copy.manifest);
  EXPECT_EQ(made.uid, copy.uid);
  EXPECT_EQ(made.path, copy.path);
  EXPECT_EQ(made.pre_conditions, copy.pre_conditions);
  EXPECT_EQ(made.post_conditions, copy.post_conditions);
}

}  // namespace

TEST(NodeConfig, ConfigMadeAfterTheBuild_EqualsTheConfigTheNodeWasBuiltWith) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<KeepsACopy>("KeepsACopy");
  auto blackboard = BT::Blackboard::create();
  auto tree = factory.createTreeFromText(
      mainTree("<Sequence>"
               "<KeepsACopy name=\"all\" a=\"1\" both=\"{shared}\" out=\"{o}\"/>"
               "<SubTree ID=\"Inner\" name=\"sub\" x=\"{shared}\"/></Sequence>",
               "<BehaviorTree ID=\"Inner\"><KeepsACopy name=\"inside\" a=\"{x}\" "
               "text=\"given\" number=\"{=}\"/></BehaviorTree>\n"),
      blackboard);
  for (const char* name : {"all", "inside"}) {
    SCOPED_TRACE(name);
    auto* node = findNode<KeepsACopy>(tree, name);
    ASSERT_NE(node, nullptr);
    const BT::NodeConfig& made = configOf(*node);
    expectSameConfig(made, node->copy);
    EXPECT_EQ(&configOf(*node), &made);  // one object, kept
    EXPECT_EQ(made.uid, node->UID());
    EXPECT_EQ(made.path, node->fullPath());
    ASSERT_NE(made.manifest, nullptr);
    EXPECT_EQ(made.manifest->registration_ID, "KeepsACopy");
  }
  // What the copy says, spelled out for "all": the XML's ports, the string
  // and pointer defaults as texts, nothing for the port without a default.
  const BT::NodeConfig& all = configOf(*findNode<KeepsACopy>(tree, "all"));
  EXPECT_EQ(all.input_ports, (BT::PortsRemapping{{"a", "1"},
                                                 {"text", "a default"},
                                                 {"number", "5"},
                                                 {"both", "{shared}"}}));
  EXPECT_EQ(all.output_ports,
            (BT::PortsRemapping{
                {"both", "{shared}"}, {"out", "{o}"}, {"out_default", "{written}"}}));
  EXPECT_EQ(all.blackboard, blackboard);
  // The SubTree node's remapping, made the same way.
  const BT::NodeConfig& sub = configOf(*findNode<BT::TreeNode>(tree, "sub"));
  EXPECT_EQ(sub.input_ports.at("x"), "{shared}");
}

TEST(NodeConfig, ConfigAskedForInTheConstructor_IsWholeAndStaysTheNodesConfig) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<AsksInItsConstructor>("Asks");
  auto tree = factory.createTreeFromText(
      mainTree("<Sequence><Asks name=\"first\" a=\"4\"/>"
               "<Asks name=\"second\"/></Sequence>"));
  auto* first = findNode<AsksInItsConstructor>(tree, "first");
  auto* second = findNode<AsksInItsConstructor>(tree, "second");
  ASSERT_TRUE(first && second);
  EXPECT_EQ(first->seen, &configOf(*first));
  EXPECT_EQ(first->seen->input_ports, (BT::PortsRemapping{{"a", "4"}}));
  EXPECT_EQ(first->seen->path, "first");
  EXPECT_TRUE(second->seen->input_ports.empty());  // not the next node's, nor the first's
  EXPECT_EQ(second->seen->path, "second");
  EXPECT_EQ(first->getInput<int>("a").value(), 4);
}

TEST(NodeConfig, FirstCallsFromTwoThreads_ReturnOneObject) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<KeepsACopy>("KeepsACopy");
  for (int round = 0; round < 20; round++) {
    auto tree = factory.createTreeFromText(mainTree("<KeepsACopy name=\"n\" a=\"2\"/>"));
    const BT::TreeNode& node = *tree.rootNode();
    const BT::NodeConfig* seen[2] = {nullptr, nullptr};
    std::thread other([&] { seen[1] = &node.config(); });
    seen[0] = &node.config();
    other.join();
    ASSERT_EQ(seen[0], seen[1]);
    EXPECT_EQ(seen[0]->input_ports.at("a"), "2");
  }
}

TEST(NodeConfig, PortsOfABuiltNode_WorkBeforeAndAfterItsConfigIsMade) {
  // The slow paths (an entry created after the build, a port's raw text, a
  // locked entry, a remapping) read the slots' texts until config() made a
  // NodeConfig, then that object.
  for (bool make_config_first : {false, true}) {
    SCOPED_TRACE(make_config_first);
    BT::BehaviorTreeFactory factory;
    factory.registerNodeType<KeepsACopy>("KeepsACopy");
    auto blackboard = BT::Blackboard::create();
    auto tree = factory.createTreeFromText(
        mainTree("<KeepsACopy name=\"n\" a=\"{later}\" both=\"{b}\" out=\"{o}\"/>"),
        blackboard);
    auto& node = static_cast<KeepsACopy&>(*tree.rootNode());
    if (make_config_first) {
      (void)configOf(node);
    }
    EXPECT_FALSE(node.getInput<int>("a"));  // no entry yet
    blackboard->set("later", 8);
    EXPECT_EQ(node.getInput<int>("a").value(), 8);
    EXPECT_EQ(node.getRawPortValue("a"), "{later}");
    EXPECT_EQ(node.getRawPortValue("out"), "{o}");
    EXPECT_THROW((void)node.getRawPortValue("unset"), std::logic_error);
    ASSERT_TRUE(node.setOutput("out", 3));
    EXPECT_EQ(blackboard->get<int>("o"), 3);
    {
      auto locked = node.getLockedPortContent("both");
      ASSERT_TRUE(locked);
      locked.assign(11);
    }
    EXPECT_EQ(node.getInput<int>("both").value(), 11);
    EXPECT_EQ(node.getInput<std::string>("text").value(), "a default");
    EXPECT_EQ(node.getInput<int>("number").value(), 5);
  }
}

TEST(NodeConfig, ErrorFromABuiltinConstructor_NamesAShortPath) {
  // "s" sits in the string's own buffer (the case where the builder's copy
  // gets its characters back in place).
  BT::BehaviorTreeFactory factory;
  try {
    (void)factory.createTreeFromText(mainTree("<Script name=\"s\" code=\"x := \"/>"));
    FAIL() << "a bad script must not build";
  } catch (const std::exception& err) {
    const std::string message = err.what();
    EXPECT_NE(message.find("node 's')"), std::string::npos) << message;
  }
}

TEST(NodeConfig, ErrorFromABuiltinConstructor_NamesAPathInsideASubTree) {
  // Paths inside a SubTree, on the heap (more than 15 characters): still
  // readable by the builder's error location after the node took the rest
  // of the config.
  const std::string subtree =
      "<BehaviorTree ID=\"Inner\"><Script name=\"a_rather_long_script_name\" code=\"x := \"/>"
      "</BehaviorTree>\n";
  for (const std::string& name : {std::string("s"), std::string("an_outer_subtree_name")}) {
    BT::BehaviorTreeFactory factory;
    try {
      (void)factory.createTreeFromText(
          mainTree("<SubTree ID=\"Inner\" name=\"" + name + "\"/>", subtree));
      FAIL() << "a bad script must not build";
    } catch (const std::exception& err) {
      const std::string message = err.what();
      EXPECT_NE(message.find(name + "/a_rather_long_script_name"), std::string::npos)
          << message;
    }
  }
}

TEST(NodeConfig, NodesBuiltByHand_CopyTheirConfig) {
  BT::NodeConfig config;
  config.blackboard = BT::Blackboard::create();
  config.input_ports["num_cycles"] = "2";
  config.path = "by_hand";
  BT::RepeatNode repeat("by_hand", config);
  EXPECT_EQ(config.input_ports.size(), 1u);  // still there: copied, not taken
  EXPECT_EQ(config.blackboard.use_count(), 2);
  EXPECT_EQ(configOf(repeat).input_ports.at("num_cycles"), "2");
  EXPECT_EQ(configOf(repeat).path, "by_hand");

  // A user node deriving from TreeNode may pass a temporary.
  canopy_test::SyncAction from_temporary("temp", BT::NodeConfig{});
  EXPECT_EQ(configOf(from_temporary).blackboard, nullptr);
}

// The tree's shared_ptr<TreeNode>s get their control blocks from one arena
// per tree (src/util/node_block_arena.h): they must behave like any other.
TEST(TreeNodeOwnership, ANodeHeldPastItsTree_StaysValidAndIsFreedLast) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<canopy_test::SyncAction>("Plain");
  std::shared_ptr<BT::TreeNode> kept;
  std::weak_ptr<BT::TreeNode> other;
  {
    auto tree = factory.createTreeFromText(mainTree(
        "<Sequence><Plain name=\"kept\"/><Plain name=\"other\"/></Sequence>"));
    for (const auto& node : tree.subtrees.front()->nodes) {
      if (node->name() == "kept") {
        kept = node;
      } else if (node->name() == "other") {
        other = node;
      }
    }
    ASSERT_TRUE(kept);
    EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  }
  // The tree is gone: its other nodes are freed, the one still held is not
  // (and its control block, in the tree's arena, is still readable).
  EXPECT_TRUE(other.expired());
  EXPECT_EQ(kept->name(), "kept");
  EXPECT_EQ(kept.use_count(), 1);
  kept.reset();  // frees the node, then the arena with its last block
}

// The builder fills one config object for every node in turn
// (src/xml/tree_builder.cpp, staging_): nothing of a node may reach the next.
TEST(NodeConfig, ConsecutiveNodes_DoNotInheritEachOthersConfig) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<ReadsConfigParameter>("ReadsConfig");
  auto blackboard = BT::Blackboard::create();
  auto tree = factory.createTreeFromText(
      mainTree("<Sequence>"
               "<ReadsConfig name=\"full\" a=\"1\" b=\"{text}\" _skipIf=\"false\" _note=\"n\"/>"
               "<ReadsConfig name=\"bare\"/>"
               "<Repeat name=\"repeat\" num_cycles=\"1\" _onSuccess=\"r := 1\">"
               "<AlwaysSuccess name=\"inner\"/></Repeat>"
               "<Inverter name=\"invert\"><AlwaysFailure name=\"fails\"/></Inverter>"
               "<SubTree ID=\"Inner\" name=\"sub\" _autoremap=\"true\"/>"
               "<ReadsConfig name=\"after_subtree\"/>"
               "</Sequence>",
               "<BehaviorTree ID=\"Inner\">"
               "<ReadsConfig name=\"inside\" a=\"2\"/></BehaviorTree>\n"),
      blackboard);
  auto* full = findNode<ReadsConfigParameter>(tree, "full");
  auto* bare = findNode<ReadsConfigParameter>(tree, "bare");
  auto* after = findNode<ReadsConfigParameter>(tree, "after_subtree");
  auto* inside = findNode<ReadsConfigParameter>(tree, "inside");
  ASSERT_TRUE(full && bare && after && inside);
  EXPECT_EQ(full->seen_inputs, 2u);
  EXPECT_EQ(full->seen_other, 1u);
  EXPECT_EQ(bare->seen_inputs, 0u);
  EXPECT_EQ(bare->seen_other, 0u);
  EXPECT_EQ(bare->seen_preconditions, 0u);
  EXPECT_EQ(bare->seen_path, "bare");
  EXPECT_EQ(inside->seen_inputs, 1u);
  EXPECT_EQ(inside->seen_path, "sub/inside");
  EXPECT_NE(configOf(*inside).blackboard, blackboard);  // the subtree's own
  EXPECT_EQ(after->seen_inputs, 0u);
  EXPECT_EQ(configOf(*after).blackboard, blackboard);  // back to the main tree's
  for (const char* name : {"inner", "invert", "fails"}) {
    auto* node = findNode<BT::TreeNode>(tree, name);
    ASSERT_NE(node, nullptr) << name;
    EXPECT_TRUE(configOf(*node).input_ports.empty()) << name;
    EXPECT_TRUE(configOf(*node).post_conditions.empty()) << name;
    EXPECT_EQ(configOf(*node).path, name);
  }
  EXPECT_EQ(configOf(*findNode<BT::TreeNode>(tree, "repeat")).post_conditions.size(), 1u);
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_EQ(blackboard->get<int>("r"), 1);
}

namespace {

// Valid 4.x code: a class derived from a built-in that 4.x builds from a
// name only, itself with a name-only constructor.
class MyInverter : public BT::InverterNode {
 public:
  explicit MyInverter(const std::string& name) : BT::InverterNode(name) {}
};

class NameOnlyLeaf : public BT::SyncActionNode {
 public:
  explicit NameOnlyLeaf(const std::string& name) : BT::SyncActionNode(name, {}) {}
  NodeStatus tick() override {
    ticks++;
    return NodeStatus::SUCCESS;
  }
  int ticks = 0;
};

}  // namespace

TEST(NodeConfig, ClassesDerivedFromNameOnlyBuiltins_RegisterAsIn4x) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<MyInverter>("MyInverter");
  factory.registerNodeType<BT::SequenceNode>("MySequence");  // a built-in class, new ID
  factory.registerNodeType<BT::FallbackNode>("MyAsyncFallback", true);
  auto tree = factory.createTreeFromText(mainTree(
      "<MySequence><MyInverter><AlwaysFailure/></MyInverter>"
      "<MyAsyncFallback><AlwaysSuccess/></MyAsyncFallback></MySequence>"));
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_TRUE(factory.manifests().at("MyInverter").ports.empty());
}

TEST(NodeConfig, BuilderThatDropsTheConfig_StillGetsItsConditions) {
  // A builder need not pass the config on; the conditions written on the
  // element come from the config the builder was given, as before.
  BT::BehaviorTreeFactory factory;
  factory.registerBuilder({BT::NodeType::ACTION, "DropsConfig", {}, {}},
                          [](const std::string& name, const BT::NodeConfig&) {
                            return std::make_unique<NameOnlyLeaf>(name);
                          });
  auto tree = factory.createTreeFromText(
      mainTree("<Sequence><DropsConfig name=\"skipped\" _skipIf=\"true\"/>"
               "<AlwaysSuccess/></Sequence>"));
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  auto* node = findNode<NameOnlyLeaf>(tree, "skipped");
  ASSERT_NE(node, nullptr);
  EXPECT_EQ(node->ticks, 0);
}

// ---- Ports the builder resolved (src/node/known_ports.h): it looks each
// "{key}" entry up once, to check the types, and hands the entry to the
// node; the node's slots live in the tree's arena.

namespace {

class ReadsInt : public BT::SyncActionNode {
 public:
  ReadsInt(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::InputPort<int>("in")}; }
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
  int read() const { return getInput<int>("in").value(); }
  void remap(const BT::PortsRemapping& remapping) { modifyPortsRemapping(remapping); }
};

// Replaces the entry its port names while it is being constructed, between
// the builder's lookup and the node's.
class ReplacesItsEntry : public ReadsInt {
 public:
  ReplacesItsEntry(const std::string& name, const BT::NodeConfig& config)
      : ReadsInt(name, config) {
    config.blackboard->unset("shared");
    config.blackboard->set("shared", 42);
  }
};

}  // namespace

TEST(KnownPorts, AnEntryReplacedDuringConstruction_IsReadFromTheNewEntry) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<ReadsInt>("ReadsInt");
  factory.registerNodeType<ReplacesItsEntry>("ReplacesItsEntry");
  auto tree = factory.createTreeFromText(mainTree(
      "<Sequence><ReadsInt name=\"first\" in=\"{shared}\"/>"
      "<ReplacesItsEntry name=\"second\" in=\"{shared}\"/></Sequence>"));
  // The builder found the entry before "second" was constructed; the node
  // keeps the blackboard's structure epoch of that lookup, so the change is
  // seen at the first read.
  EXPECT_EQ(findNode<ReadsInt>(tree, "second")->read(), 42);
  EXPECT_EQ(findNode<ReadsInt>(tree, "first")->read(), 42);
}

TEST(KnownPorts, ABuilderGivingTheNodeAnotherBlackboard_IsResolvedInThatOne) {
  BT::BehaviorTreeFactory factory;
  auto own = BT::Blackboard::create();
  own->set("x", 7);
  factory.registerBuilder<ReadsInt>("OwnBoard",
                                    [own](const std::string& name, const BT::NodeConfig& config) {
                                      BT::NodeConfig copy = config;
                                      copy.blackboard = own;
                                      return std::make_unique<ReadsInt>(name, copy);
                                    });
  auto tree_board = BT::Blackboard::create();
  tree_board->set("x", 1);  // found by the builder's type check
  auto tree = factory.createTreeFromText(mainTree("<OwnBoard name=\"own\" in=\"{x}\"/>"),
                                         tree_board);
  EXPECT_EQ(findNode<ReadsInt>(tree, "own")->read(), 7);
}

TEST(KnownPorts, SlotsOfANodeHeldPastItsTree_StayReadable) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<ReadsInt>("ReadsInt");
  std::shared_ptr<BT::TreeNode> kept;
  {
    auto board = BT::Blackboard::create();
    board->set("v", 5);
    auto tree = factory.createTreeFromText(
        mainTree("<Sequence><ReadsInt name=\"literal\" in=\"3\"/>"
                 "<ReadsInt name=\"entry\" in=\"{v}\"/></Sequence>"),
        board);
    for (const auto& node : tree.subtrees.front()->nodes) {
      if (node->name() == "entry") {
        kept = node;
      }
    }
    EXPECT_EQ(findNode<ReadsInt>(tree, "literal")->read(), 3);
  }
  ASSERT_TRUE(kept);
  // The slot (in the tree's arena, kept alive by the node's control block)
  // and the entry it holds outlive the tree.
  EXPECT_EQ(static_cast<ReadsInt&>(*kept).read(), 5);
}

TEST(KnownPorts, PortsRemappedAfterTheBuild_AreResolvedAgain) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<ReadsInt>("ReadsInt");
  auto board = BT::Blackboard::create();
  board->set("a", 1);
  board->set("b", 2);
  auto tree =
      factory.createTreeFromText(mainTree("<ReadsInt name=\"reader\" in=\"{a}\"/>"), board);
  auto* reader = findNode<ReadsInt>(tree, "reader");
  EXPECT_EQ(reader->read(), 1);
  reader->remap({{"in", "{b}"}});
  EXPECT_EQ(reader->read(), 2);
  reader->remap({{"in", "9"}});
  EXPECT_EQ(reader->read(), 9);
}

TEST(KnownPorts, ABuilderChangingAPortsText_IsResolvedFromTheNewText) {
  BT::BehaviorTreeFactory factory;
  factory.registerBuilder<ReadsInt>("Retext",
                                    [](const std::string& name, const BT::NodeConfig& config) {
                                      BT::NodeConfig copy = config;
                                      copy.input_ports["in"] = "{y}";
                                      return std::make_unique<ReadsInt>(name, copy);
                                    });
  auto board = BT::Blackboard::create();
  board->set("x", 1);  // what the element names, found by the builder
  board->set("y", 2);  // what the node was given instead
  auto tree = factory.createTreeFromText(mainTree("<Retext name=\"retext\" in=\"{x}\"/>"), board);
  EXPECT_EQ(findNode<ReadsInt>(tree, "retext")->read(), 2);
}

namespace {
class Increments : public BT::SyncActionNode {
 public:
  Increments(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::BidirectionalPort<int>("io")}; }
  NodeStatus tick() override {
    const int value = getInput<int>("io").value();
    return setOutput("io", value + 1) ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }
};
}  // namespace

TEST(KnownPorts, InOutPortsAndEveryRemappingForm_ReachTheirEntries) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<ReadsInt>("ReadsInt");
  factory.registerNodeType<Increments>("Increments");
  auto board = BT::Blackboard::create();
  board->set("k", 3);
  board->set("in", 5);
  board->set("v", 6);
  auto tree = factory.createTreeFromText(
      mainTree("<Sequence><ReadsInt name=\"first\" in=\"{k}\"/>"
               "<Increments name=\"inout\" io=\"{k}\"/>"
               "<ReadsInt name=\"same_name\" in=\"{=}\"/>"
               "<ReadsInt name=\"spaced\" in=\" {v} \"/></Sequence>"),
      board);
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_EQ(board->get<int>("k"), 4);  // read and written through the in/out port
  EXPECT_EQ(findNode<ReadsInt>(tree, "first")->read(), 4);
  EXPECT_EQ(findNode<ReadsInt>(tree, "same_name")->read(), 5);
  EXPECT_EQ(findNode<ReadsInt>(tree, "spaced")->read(), 6);
}

TEST(KnownPorts, ABuildFailingAfterSomeSlots_NamesTheNodeAndFreesTheRest) {
  // The slots of the nodes already built are in the tree's arena: ASan
  // checks that the failed build frees them once, and only them.
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<ReadsInt>("ReadsInt");
  auto board = BT::Blackboard::create();
  board->set("v", 1);
  try {
    auto tree = factory.createTreeFromText(
        mainTree("<Sequence><ReadsInt in=\"1\"/><ReadsInt in=\"{v}\"/>"
                 "<ReadsInt name=\"bad\" in=\"abc\"/></Sequence>"),
        board);
    FAIL() << "a literal that is not an int must fail the build";
  } catch (const std::exception& err) {
    const std::string message = err.what();
    EXPECT_NE(message.find("bad"), std::string::npos) << message;
    EXPECT_NE(message.find("abc"), std::string::npos) << message;
  }
}

// ---- The registration ID: one string per distinct ID in the process
// (src/util/interned_names.h), pointed to by every node of the type.

namespace {

class SetsItsOwnID : public BT::SyncActionNode {
 public:
  SetsItsOwnID(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
  void rename(BT::StringView id) { setRegistrationID(id); }
};

}  // namespace

TEST(RegistrationID, NodesOfOneType_ShareOneStringEqualToTheirID) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<KeepsACopy>("KeepsACopy");
  auto tree = factory.createTreeFromText(
      mainTree("<Sequence><KeepsACopy name=\"x\"/><KeepsACopy name=\"y\"/>"
               "<Sequence name=\"inner\"><AlwaysSuccess/></Sequence></Sequence>"));
  auto* x = findNode<KeepsACopy>(tree, "x");
  auto* y = findNode<KeepsACopy>(tree, "y");
  ASSERT_TRUE(x && y);
  EXPECT_EQ(x->registrationName(), "KeepsACopy");
  EXPECT_EQ(&x->registrationName(), &y->registrationName());
  EXPECT_EQ(tree.rootNode()->registrationName(), "Sequence");
  EXPECT_EQ(&tree.rootNode()->registrationName(),
            &findNode<BT::TreeNode>(tree, "inner")->registrationName());
}

TEST(RegistrationID, SetFromATemporaryText_KeepsItsValue) {
  SetsItsOwnID node("n", BT::NodeConfig{});
  EXPECT_EQ(node.registrationName(), "");
  std::string id = "FirstName";
  node.rename(id);
  id = "OtherName";  // same length, same buffer: the node's ID does not follow
  EXPECT_EQ(node.registrationName(), "FirstName");
  node.rename(id);
  EXPECT_EQ(node.registrationName(), "OtherName");
  // Many distinct IDs from one buffer (more than the per-thread cache holds).
  for (int i = 0; i < 20; i++) {
    id = "Name" + std::to_string(i);
    node.rename(id);
    EXPECT_EQ(node.registrationName(), id);
  }
  BT::SequenceNode by_hand("seq");
  EXPECT_EQ(by_hand.registrationName(), "Sequence");
}

TEST(NodeConfig, ANodeHeldPastItsTree_StillMakesItsConfig) {
  // Its blackboard and enum table are kept once per subtree in the tree's
  // arena, which the node's control block keeps alive.
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<KeepsACopy>("KeepsACopy");
  std::shared_ptr<BT::TreeNode> kept;
  std::weak_ptr<BT::Blackboard> subtree_board;
  {
    auto tree = factory.createTreeFromText(
        mainTree("<SubTree ID=\"Inner\" name=\"sub\"/>",
                 "<BehaviorTree ID=\"Inner\"><KeepsACopy name=\"leaf\" a=\"{v}\"/>"
                 "</BehaviorTree>\n"));
    tree.subtrees.back()->blackboard->set("v", 9);
    for (const auto& node : tree.subtrees.back()->nodes) {
      if (node->name() == "leaf") {
        kept = node;
      }
    }
    subtree_board = tree.subtrees.back()->blackboard;
  }
  ASSERT_TRUE(kept);
  EXPECT_FALSE(subtree_board.expired());  // the node still needs it
  const BT::NodeConfig& made = configOf(*kept);
  EXPECT_EQ(made.blackboard, subtree_board.lock());
  EXPECT_EQ(made.path, "sub/leaf");
  EXPECT_EQ(made.input_ports.at("a"), "{v}");
  EXPECT_NE(made.enums, nullptr);
  EXPECT_EQ(made.blackboard->get<int>("v"), 9);
  // The ports' declarations are the arena's copy of the manifests, not the
  // tree's (freed with it: 4.x read freed memory here).
  ASSERT_NE(made.manifest, nullptr);
  EXPECT_EQ(made.manifest->registration_ID, "KeepsACopy");
  EXPECT_EQ(kept->getInput<int>("a").value(), 9);
  EXPECT_EQ(kept->getInput<int>("number").value(), 5);       // a default
  EXPECT_EQ(kept->getInput<std::string>("text").value(), "a default");
  EXPECT_FALSE(kept->getInput<int>("unset"));
  std::weak_ptr<BT::TreeNode> watcher = kept;
  kept.reset();
  // The node's blackboard goes with the last node of its subtree, even while
  // a weak_ptr keeps the node's control block (and the arena) alive.
  EXPECT_TRUE(subtree_board.expired());
  EXPECT_TRUE(watcher.expired());
}

namespace {

// A builder making a helper node from the builder's config before the node
// it returns (valid 4.x code): the helper must keep its whole config.
class Wrapper : public BT::SyncActionNode {
 public:
  Wrapper(const std::string& name, const BT::NodeConfig& config,
          std::unique_ptr<KeepsACopy> inner)
      : BT::SyncActionNode(name, config), inner_(std::move(inner)) {}
  static BT::PortsList providedPorts() { return KeepsACopy::providedPorts(); }
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
  KeepsACopy& inner() { return *inner_; }

 private:
  std::unique_ptr<KeepsACopy> inner_;
};

}  // namespace

TEST(NodeConfig, AHelperNodeBuiltFirstFromTheBuildersConfig_KeepsItWhole) {
  BT::BehaviorTreeFactory factory;
  factory.registerBuilder<Wrapper>("Wrapper", [](const std::string& name,
                                                 const BT::NodeConfig& config) {
    auto inner = std::make_unique<KeepsACopy>(name + "_inner", config);
    return std::make_unique<Wrapper>(name, config, std::move(inner));
  });
  auto blackboard = BT::Blackboard::create();
  blackboard->set("v", 6);
  auto tree = factory.createTreeFromText(
      mainTree("<Sequence><Wrapper name=\"w\" a=\"{v}\"/><AlwaysSuccess/></Sequence>"),
      blackboard);
  auto* wrapper = findNode<Wrapper>(tree, "w");
  ASSERT_NE(wrapper, nullptr);
  KeepsACopy& inner = wrapper->inner();
  expectSameConfig(configOf(inner), inner.copy);
  EXPECT_EQ(configOf(inner).input_ports.at("a"), "{v}");
  EXPECT_EQ(inner.getInput<int>("a").value(), 6);
  EXPECT_EQ(inner.fullPath(), "w");
  EXPECT_EQ(wrapper->getInput<int>("a").value(), 6);
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
}

// ---- The path: made from the subtree's prefix, the name and maybe the uid
// the first time fullPath() is asked for, or held as given.

TEST(NodePath, EveryFormOfTheBuildersPaths_ReadsAsBuilt) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<KeepsACopy>("KeepsACopy");
  // A builder giving its node another name than the element's: the path
  // the builder made is kept as it is.
  factory.registerBuilder<KeepsACopy>(
      "Renamed", [](const std::string&, const BT::NodeConfig& config) {
        return std::make_unique<KeepsACopy>("renamed_inside", config);
      });
  auto tree = factory.createTreeFromText(
      mainTree("<Sequence name=\"root\"><KeepsACopy name=\"named\"/><KeepsACopy/>"
               "<Renamed name=\"given\"/><SubTree ID=\"Inner\" name=\"sub\"/></Sequence>",
               "<BehaviorTree ID=\"Inner\"><Sequence><KeepsACopy name=\"leaf\"/>"
               "<AlwaysSuccess/></Sequence></BehaviorTree>\n"));
  std::vector<std::string> paths;
  tree.applyVisitor([&paths](const BT::TreeNode* node) {
    paths.push_back(node->fullPath());
    // What the node was built with, kept by KeepsACopy.
    if (auto* keeper = dynamic_cast<const KeepsACopy*>(node)) {
      EXPECT_EQ(node->fullPath(), keeper->copy.path);
    }
    EXPECT_EQ(&node->fullPath(), &node->fullPath());  // one string, kept
  });
  EXPECT_EQ(paths, (std::vector<std::string>{"root", "named", "KeepsACopy::3", "given",
                                              "sub", "sub/Sequence::6", "sub/leaf",
                                              "sub/AlwaysSuccess::8"}));
  auto* renamed = findNode<KeepsACopy>(tree, "renamed_inside");
  ASSERT_NE(renamed, nullptr);
  EXPECT_EQ(renamed->fullPath(), "given");
  EXPECT_EQ(configOf(*renamed).path, "given");
}

TEST(NodePath, FirstCallsFromTwoThreads_ReturnOneString) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<KeepsACopy>("KeepsACopy");
  for (int round = 0; round < 20; round++) {
    auto tree = factory.createTreeFromText(
        mainTree("<SubTree ID=\"Inner\" name=\"s\"/>",
                 "<BehaviorTree ID=\"Inner\"><KeepsACopy/></BehaviorTree>\n"));
    const BT::TreeNode& node = *tree.subtrees.back()->nodes.front();
    const std::string* seen[2] = {nullptr, nullptr};
    std::thread other([&] { seen[1] = &node.fullPath(); });
    seen[0] = &node.fullPath();
    other.join();
    ASSERT_EQ(seen[0], seen[1]);
    EXPECT_EQ(*seen[0], "s/KeepsACopy::2");
  }
}
