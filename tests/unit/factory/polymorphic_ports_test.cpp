// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Polymorphic shared_ptr ports (spec 04 §7): a shared_ptr<Derived> output
// feeds a shared_ptr<Base> input once the relation is registered; the
// connection is checked when the tree is created.
#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <thread>

#include "behaviortree_cpp/bt_factory.h"
#include "test_nodes.h"

namespace {

using BT::NodeStatus;
using canopy_test::mainTree;

struct Animal {
  virtual ~Animal() = default;
  virtual std::string sound() const { return "..."; }
};
struct Cat : Animal {
  std::string sound() const override { return "meow"; }
};
struct Sphynx : Cat {
  std::string sound() const override { return "mrrp"; }
};
struct Dog : Animal {
  std::string sound() const override { return "woof"; }
};

template <typename T>
class Make : public BT::SyncActionNode {
 public:
  Make(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::OutputPort<std::shared_ptr<T>>("out")};
  }
  NodeStatus tick() override {
    setOutput("out", std::make_shared<T>());
    return NodeStatus::SUCCESS;
  }
};

template <typename T>
class Listen : public BT::SyncActionNode {
 public:
  Listen(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::InputPort<std::shared_ptr<T>>("in")}; }
  NodeStatus tick() override {
    auto animal = getInput<std::shared_ptr<T>>("in");
    if (!animal) {
      last_error = animal.error();
      return NodeStatus::FAILURE;
    }
    heard = (*animal)->sound();
    return NodeStatus::SUCCESS;
  }
  std::string heard;
  std::string last_error;
};

class PolymorphicPorts : public ::testing::Test {
 protected:
  PolymorphicPorts() {
    factory.registerNodeType<Make<Cat>>("MakeCat");
    factory.registerNodeType<Make<Sphynx>>("MakeSphynx");
    factory.registerNodeType<Make<Animal>>("MakeAnimal");
    factory.registerNodeType<Make<Dog>>("MakeDog");
    factory.registerNodeType<Listen<Animal>>("ListenAnimal");
    factory.registerNodeType<Listen<Cat>>("ListenCat");
    factory.registerNodeType<Listen<Dog>>("ListenDog");
  }
  void registerRelations() {
    factory.registerPolymorphicCast<Cat, Animal>();
    factory.registerPolymorphicCast<Sphynx, Cat>();
    factory.registerPolymorphicCast<Dog, Animal>();
  }
  BT::BehaviorTreeFactory factory;
};

}  // namespace

TEST_F(PolymorphicPorts, DerivedOutputFeedsBaseInput_Transitively) {
  registerRelations();
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence>
      <MakeSphynx out="{pet}"/>
      <ListenAnimal name="listen" in="{pet}"/>
    </Sequence>)"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  auto* listen = canopy_test::findNode<Listen<Animal>>(tree, "listen");
  EXPECT_EQ(listen->heard, "mrrp");  // Sphynx -> Cat -> Animal, same object
  // the blackboard reads it as a base too
  auto as_animal = tree.rootBlackboard()->get<std::shared_ptr<Animal>>("pet");
  EXPECT_EQ(as_animal->sound(), "mrrp");
  // and so does getStamped (it had no fallback)
  auto stamped = tree.rootBlackboard()->getStamped<std::shared_ptr<Animal>>("pet");
  ASSERT_TRUE(stamped) << stamped.error();
  EXPECT_EQ(stamped->value->sound(), "mrrp");
  EXPECT_EQ(stamped->stamp.seq, 1u);
}

TEST_F(PolymorphicPorts, WithoutTheRelationTheConnectionIsRejectedAtCreation) {
  try {
    auto tree = factory.createTreeFromText(mainTree(R"(
      <Sequence>
        <MakeCat out="{pet}"/>
        <ListenAnimal in="{pet}"/>
      </Sequence>)"));
    FAIL() << "no exception";
  } catch (const BT::RuntimeError& err) {
    EXPECT_NE(std::string(err.what()).find("was initially created with type"),
              std::string::npos)
        << err.what();
  }
}

TEST_F(PolymorphicPorts, UnrelatedTypesAreRejectedAtCreationEvenWithRelations) {
  registerRelations();
  EXPECT_THROW(auto tree = factory.createTreeFromText(mainTree(R"(
      <Sequence>
        <MakeCat out="{pet}"/>
        <ListenDog in="{pet}"/>
      </Sequence>)")),
               BT::RuntimeError);
}

TEST_F(PolymorphicPorts, BaseEntryIntoDerivedInputIsCheckedWhenRead) {
  registerRelations();
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence>
      <MakeAnimal out="{pet}"/>
      <ListenCat name="listen" in="{pet}"/>
    </Sequence>)"));
  // accepted at creation (a downcast may succeed) but the Animal is no Cat
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  auto* listen = canopy_test::findNode<Listen<Cat>>(tree, "listen");
  // It says the object is of another class, not that no conversion is known
  // (the relation is registered); the same through the blackboard's getters.
  const std::string not_a_cat = "points to is not of the type [std::shared_ptr<";
  EXPECT_NE(listen->last_error.find(not_a_cat), std::string::npos) << listen->last_error;
  EXPECT_NE(listen->last_error.find("Cat>]"), std::string::npos) << listen->last_error;
  EXPECT_EQ(listen->last_error.find("no known safe conversion"), std::string::npos);
  const auto stamped = tree.rootBlackboard()->getStamped<std::shared_ptr<Cat>>("pet");
  ASSERT_FALSE(stamped);
  EXPECT_NE(stamped.error().find(not_a_cat), std::string::npos) << stamped.error();
  try {
    const auto cat = tree.rootBlackboard()->get<std::shared_ptr<Cat>>("pet");
    ADD_FAILURE() << "no exception: " << cat.get();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(not_a_cat), std::string::npos) << e.what();
  }
  // A type the registry does not relate keeps the conversion's own text.
  tree.rootBlackboard()->set("number", 5);
  const auto unrelated =
      tree.rootBlackboard()->getStamped<std::shared_ptr<Cat>>("number");
  ASSERT_FALSE(unrelated);
  EXPECT_EQ(unrelated.error().find(not_a_cat), std::string::npos) << unrelated.error();

  // an Animal entry that holds a Cat downcasts fine
  auto blackboard = BT::Blackboard::create();
  blackboard->set<std::shared_ptr<Animal>>("pet", std::make_shared<Sphynx>());
  auto cat_tree = factory.createTreeFromText(
      mainTree(R"(<ListenCat name="listen" in="{pet}"/>)"), blackboard);
  EXPECT_EQ(cat_tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(canopy_test::findNode<Listen<Cat>>(cat_tree, "listen")->heard, "mrrp");
}

TEST_F(PolymorphicPorts, OutputsStillNeedTheSameType) {
  registerRelations();
  // two outputs of different types on one key: still an error
  EXPECT_THROW(auto tree = factory.createTreeFromText(mainTree(R"(
      <Sequence>
        <MakeCat out="{pet}"/>
        <MakeAnimal out="{pet}"/>
      </Sequence>)")),
               BT::RuntimeError);
}

TEST(PolymorphicCastRegistry, FindsChainsAndRejectsWrongDowncasts) {
  BT::PolymorphicCastRegistry registry;
  registry.registerCast<Cat, Animal>();
  registry.registerCast<Sphynx, Cat>();
  registry.registerCast<Dog, Animal>();
  using SP = std::type_index;
  EXPECT_TRUE(registry.canUpcast(SP(typeid(std::shared_ptr<Sphynx>)),
                                 SP(typeid(std::shared_ptr<Animal>))));
  EXPECT_FALSE(registry.canUpcast(SP(typeid(std::shared_ptr<Animal>)),
                                  SP(typeid(std::shared_ptr<Cat>))));
  EXPECT_TRUE(registry.isConvertible(SP(typeid(std::shared_ptr<Animal>)),
                                     SP(typeid(std::shared_ptr<Sphynx>))));
  EXPECT_FALSE(registry.isConvertible(SP(typeid(std::shared_ptr<Cat>)),
                                      SP(typeid(std::shared_ptr<Dog>))));

  const BT::Any dog_as_animal(std::shared_ptr<Animal>(std::make_shared<Dog>()));
  EXPECT_TRUE(registry.tryCast(dog_as_animal, typeid(std::shared_ptr<Cat>)).empty());
  auto back = registry.tryCast(dog_as_animal, typeid(std::shared_ptr<Dog>));
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(back.cast<std::shared_ptr<Dog>>()->sound(), "woof");
  registry.clear();
  EXPECT_FALSE(registry.isConvertible(SP(typeid(std::shared_ptr<Dog>)),
                                      SP(typeid(std::shared_ptr<Animal>))));
}

// Trees created by other factories over a blackboard that a tree is reading
// polymorphic ports through: each replaced the blackboard's cast registry
// under the reader, which could use one whose factory had just freed it
// (ASan: heap-use-after-free in the registry's path search).
TEST(PolymorphicPortsThreads, ATreeCreatedOverABlackboardInUseDoesNotPullTheRegistryAway) {
  const std::string text = mainTree(
      "<Sequence><ListenAnimal name=\"a\" in=\"{pet}\"/>"
      "<ListenAnimal name=\"b\" in=\"{pet}\"/></Sequence>");
  const auto makeFactory = [] {
    auto made = std::make_unique<BT::BehaviorTreeFactory>();
    made->registerNodeType<Listen<Animal>>("ListenAnimal");
    made->registerPolymorphicCast<Cat, Animal>();
    return made;
  };
  auto blackboard = BT::Blackboard::create();
  blackboard->set("pet", std::make_shared<Cat>());
  auto reading_factory = makeFactory();
  BT::Tree reading = reading_factory->createTreeFromText(text, blackboard);
  std::atomic<bool> stop{false};
  std::atomic<int> failures{0};
  std::thread ticker([&] {
    while (!stop) {
      if (reading.tickOnce() != NodeStatus::SUCCESS) {
        failures++;
      }
    }
  });
  for (int round = 0; round < 300; round++) {
    auto other_factory = makeFactory();
    BT::Tree other = other_factory->createTreeFromText(text, blackboard);
    EXPECT_EQ(other.tickOnce(), NodeStatus::SUCCESS);
  }
  stop = true;
  ticker.join();
  EXPECT_EQ(failures.load(), 0);
  EXPECT_EQ(reading.tickOnce(), NodeStatus::SUCCESS);
}
