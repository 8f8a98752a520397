// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// JSON export of blackboard values (spec 12 §8): built-in kinds, registered
// user types, and the blackboard export/import round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "behaviortree_cpp/blackboard.h"
#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/json_export.h"
#include "behaviortree_cpp/scripting/script_parser.hpp"

namespace {

struct Vector3D {
  double x = 0, y = 0, z = 0;
};
struct Pose3D {
  Vector3D pos;
  double yaw = 0;
};

BT_JSON_CONVERTER(Vector3D, v) {
  add_field("x", &v.x);
  add_field("y", &v.y);
  add_field("z", &v.z);
}
BT_JSON_CONVERTER(Pose3D, p) {
  add_field("pos", &p.pos);
  add_field("yaw", &p.yaw);
}

struct Unregistered {
  int a = 0;
};

}  // namespace

TEST(JsonExporter, BuiltInKindsExportNatively) {
  const auto& exporter = BT::JsonExporter::get();
  nlohmann::json out;
  ASSERT_TRUE(exporter.toJson(BT::Any(std::string("txt")), out));
  EXPECT_EQ(out, "txt");
  ASSERT_TRUE(exporter.toJson(BT::Any(42), out));
  EXPECT_EQ(out, 42);
  ASSERT_TRUE(exporter.toJson(BT::Any(2.5), out));
  EXPECT_EQ(out, 2.5);
  ASSERT_TRUE(exporter.toJson(BT::Any(std::vector<double>{1.0, 2.5}), out));
  EXPECT_EQ(out, nlohmann::json::parse("[1.0,2.5]"));
  nlohmann::json untouched = "keep";
  EXPECT_FALSE(exporter.toJson(BT::Any(), untouched));
  EXPECT_FALSE(exporter.toJson(BT::Any(Unregistered{}), untouched));
  EXPECT_EQ(untouched, "keep");
}

TEST(JsonExporter, RegisteredTypesRoundTripWithTheirTypeName) {
  BT::RegisterJsonDefinition<Vector3D>();
  BT::RegisterJsonDefinition<Pose3D>();
  auto& exporter = BT::JsonExporter::get();
  Pose3D pose{{1, 2, 3}, 0.5};
  nlohmann::json out;
  ASSERT_TRUE(exporter.toJson(BT::Any(pose), out));
  EXPECT_EQ(out["__type"], "Pose3D");
  EXPECT_EQ(out["pos"]["__type"], "Vector3D");
  EXPECT_EQ(out["pos"]["y"], 2.0);

  auto back = exporter.fromJson<Pose3D>(out);
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(back->pos.z, 3.0);
  EXPECT_EQ(back->yaw, 0.5);

  ASSERT_TRUE(exporter.toJson(BT::Any(std::vector<Pose3D>{pose, pose}), out));
  ASSERT_TRUE(out.is_array());
  EXPECT_EQ(out.size(), 2u);
  auto vector_back = exporter.fromJson(out);
  ASSERT_TRUE(vector_back) << vector_back.error();
  EXPECT_EQ(vector_back->first.cast<std::vector<Pose3D>>().size(), 2u);
}

TEST(JsonExporter, FromJsonErrorsAreTheSpecsTexts) {
  const auto& exporter = BT::JsonExporter::get();
  EXPECT_EQ(exporter.fromJson(nlohmann::json::parse(R"({"a":1})")).error(),
            "Missing field '__type'");
  EXPECT_EQ(exporter.fromJson(nlohmann::json::parse(R"({"__type":"Nope"})")).error(),
            "Type not found in registered list");
  EXPECT_EQ(exporter.fromJson(nlohmann::json::parse(R"([{"__type":3}])")).error(),
            "Invalid '__type' (must be string)");
  auto null_entry = exporter.fromJson(nlohmann::json());
  ASSERT_TRUE(null_entry);
  EXPECT_TRUE(null_entry->first.empty());
}

TEST(BlackboardJson, ExportImportRoundTripKeepsBoolsAnd64BitIntegers) {
  auto source = BT::Blackboard::create();
  source->set("flag", true);
  source->set("big", int64_t(1) << 40);
  source->set("d", 2.5);
  source->set("s", std::string("txt"));
  source->set("vd", std::vector<double>{1.0, 2.5});
  source->createEntry("empty", BT::TypeInfo::Create<int>());
  const nlohmann::json exported = BT::ExportBlackboardToJSON(*source);
  EXPECT_EQ(exported["flag"], true);
  EXPECT_TRUE(exported["flag"].is_boolean());
  EXPECT_EQ(exported["big"].get<int64_t>(), int64_t(1) << 40);
  EXPECT_TRUE(exported["empty"].is_null());

  auto target = BT::Blackboard::create();
  BT::ImportBlackboardFromJSON(exported, *target);
  EXPECT_EQ(target->get<bool>("flag"), true);
  EXPECT_EQ(target->get<int64_t>("big"), int64_t(1) << 40);
  EXPECT_EQ(target->get<double>("d"), 2.5);
  EXPECT_EQ(target->get<std::string>("s"), "txt");
  EXPECT_EQ(target->get<std::vector<double>>("vd"), (std::vector<double>{1.0, 2.5}));
  EXPECT_EQ(BT::ExportBlackboardToJSON(*target).dump(), exported.dump());
}

// A script may store any number in a bool entry (`flag = 5`, as in 4.10):
// it is exported as that number, which `true` would lose on the way back.
TEST(BlackboardJson, ExportsABoolEntryHoldingAnotherNumberAsTheNumber) {
  auto blackboard = BT::Blackboard::create();
  blackboard->set("flag", true);
  blackboard->set("off", false);
  BT::Ast::Environment env{blackboard, nullptr};
  BT::ParseScriptAndExecute(env, "flag = 5");
  ASSERT_EQ(blackboard->getEntry("flag")->value.cast<int64_t>(), 5);
  const nlohmann::json exported = BT::ExportBlackboardToJSON(*blackboard);
  EXPECT_TRUE(exported["flag"].is_number_integer()) << exported.dump();
  EXPECT_EQ(exported["flag"], 5);
  EXPECT_TRUE(exported["off"].is_boolean()) << exported.dump();
}

// Spec 12 §8.2: a member that cannot be converted is skipped, also when the
// JSON library throws on it (an array of mixed types), and the members after
// it are still imported.
TEST(BlackboardJson, ImportSkipsAMemberThatFailsToConvert_AndImportsTheRest) {
  const nlohmann::json json = nlohmann::json::parse(R"({"a": 1, "mixed": [1, "x"], "z": "last"})");
  auto target = BT::Blackboard::create();
  BT::ImportBlackboardFromJSON(json, *target);
  EXPECT_EQ(target->get<int64_t>("a"), 1);
  EXPECT_EQ(target->getEntry("mixed"), nullptr);
  EXPECT_EQ(target->get<std::string>("z"), "last");
}

// A key no entry can have threw LogicError half-way through the import,
// and the members sorted after it were lost. "@@x" must not reach the
// root's "x" either.
TEST(BlackboardJson, ImportSkipsAKeyNoEntryCanHave_AndImportsTheRest) {
  auto root = BT::Blackboard::create();
  root->set("x", 5);
  auto child = BT::Blackboard::create(root);
  const nlohmann::json json = nlohmann::json::parse(
      R"({"": 1, "@": 2, "@@x": 3, "@root_new": 4, "a@b": 6, "z": "last"})");
  BT::ImportBlackboardFromJSON(json, *child);
  EXPECT_EQ(root->get<int>("x"), 5);
  EXPECT_EQ(root->get<int64_t>("root_new"), 4);
  EXPECT_EQ(child->get<int64_t>("a@b"), 6);
  EXPECT_EQ(child->get<std::string>("z"), "last");
  EXPECT_EQ(child->getEntry(""), nullptr);
  EXPECT_EQ(root->getEntry(""), nullptr);
}

// An entry declared with a type keeps values of that type: a number in the
// declared kind when it fits, else the member is skipped. Stored as it came,
// {"speed": 3} made a double entry hold an int, and setOutput(2.5) threw.
enum class ImportColor : uint8_t { Red = 1, Dark = 2 };

// Numbers and texts into declared entries as a script's first write takes
// them: an enum's value (an export writes an enum as its number), 0/1 into a
// bool (4.x's export writes booleans so), 0.1 into a float, "42" into an
// int through its converter; a null declares nothing.
TEST(BlackboardJson, ImportIntoDeclaredEntries_TakesWhatAScriptsFirstWriteTakes) {
  auto bb = BT::Blackboard::create();
  bb->createEntry("color", BT::TypeInfo::Create<ImportColor>());
  bb->set("color", ImportColor::Dark);
  const nlohmann::json exported = BT::ExportBlackboardToJSON(*bb);
  bb->set("color", ImportColor::Red);
  BT::ImportBlackboardFromJSON(exported, *bb);
  EXPECT_EQ(bb->get<ImportColor>("color"), ImportColor::Dark);
  bb->createEntry("flag", BT::TypeInfo::Create<bool>());
  bb->createEntry("gain", BT::TypeInfo::Create<float>());
  bb->createEntry("count", BT::TypeInfo::Create<int>());
  BT::ImportBlackboardFromJSON(
      nlohmann::json::parse(R"({"flag": 1, "gain": 0.1, "count": "42", "none": null})"),
      *bb);
  EXPECT_EQ(bb->get<bool>("flag"), true);
  EXPECT_FLOAT_EQ(bb->get<float>("gain"), 0.1f);
  EXPECT_EQ(bb->get<int>("count"), 42);
  BT::ImportBlackboardFromJSON(nlohmann::json::parse(R"({"none": 5})"), *bb);
  EXPECT_EQ(bb->get<int64_t>("none"), 5);
  // A null leaves an entry as it is, declared BT::Any or untyped; an empty
  // array (no "__type" to read untyped) is read as the declared vector.
  struct NoConverter {
    int v = 0;
  };
  bb->createEntry("any", BT::TypeInfo::Create<BT::Any>());
  bb->set<BT::Any>("any", BT::Any(NoConverter{9}));
  bb->createEntry("list", BT::TypeInfo::Create<std::vector<double>>());
  bb->set("list", std::vector<double>{9.0});
  BT::ImportBlackboardFromJSON(
      nlohmann::json::parse(R"({"any": null, "none": null, "list": []})"), *bb);
  EXPECT_EQ(bb->get<BT::Any>("any").cast<NoConverter>().v, 9);
  EXPECT_EQ(bb->get<int64_t>("none"), 5);
  EXPECT_TRUE(bb->get<std::vector<double>>("list").empty());
}

TEST(BlackboardJson, ImportIntoADeclaredEntryKeepsItsType_OrSkipsTheMember) {
  auto bb = BT::Blackboard::create();
  bb->createEntry("speed", BT::TypeInfo::Create<double>());
  bb->createEntry("count", BT::TypeInfo::Create<int>());
  bb->set("count", 4);
  bb->createEntry("label", BT::TypeInfo::Create<std::string>());
  bb->set("label", std::string("kept"));
  bb->createEntry("small", BT::TypeInfo::Create<uint8_t>());
  BT::ImportBlackboardFromJSON(
      nlohmann::json::parse(
          R"({"speed": 3, "count": "notnum", "label": 5, "small": 300, "free": 3})"),
      *bb);
  EXPECT_EQ(bb->getEntry("speed")->value.type(), typeid(double));
  EXPECT_EQ(bb->get<double>("speed"), 3.0);
  EXPECT_NO_THROW(bb->set("speed", 2.5));
  EXPECT_EQ(bb->get<double>("speed"), 2.5);
  EXPECT_EQ(bb->get<int>("count"), 4);  // "notnum" is no int: skipped
  EXPECT_NO_THROW(bb->set("count", 7));
  EXPECT_EQ(bb->get<std::string>("label"), "5");            // the number's JSON text
  EXPECT_NO_THROW(bb->set<std::string>("label", "later"));  // "Any::copyInto fails"
  EXPECT_TRUE(bb->getEntry("small")->value.empty());  // 300 does not fit
  EXPECT_EQ(bb->get<int64_t>("free"), 3);             // undeclared: as it came
  BT::ImportBlackboardFromJSON(nlohmann::json::parse(R"({"count": 9})"), *bb);
  EXPECT_EQ(bb->get<int>("count"), 9);
  // The null exported for a type no converter knows does not empty it.
  struct Unregistered {
    int x = 0;
  };
  bb->set("pose", Unregistered{5});
  BT::ImportBlackboardFromJSON(BT::ExportBlackboardToJSON(*bb), *bb);
  EXPECT_EQ(bb->get<Unregistered>("pose").x, 5);
  EXPECT_EQ(bb->get<double>("speed"), 2.5);
}

TEST(BlackboardJson, EmptyBlackboardExportsNull_ParentsAreNotIncluded) {
  auto parent = BT::Blackboard::create();
  parent->set("outer", 1);
  auto child = BT::Blackboard::create(parent);
  EXPECT_TRUE(BT::ExportBlackboardToJSON(*child).is_null());
  child->set("inner", 2);
  EXPECT_EQ(BT::ExportBlackboardToJSON(*child), nlohmann::json::parse(R"({"inner":2})"));
}

namespace {
enum class Shade { Light, Dark };
NLOHMANN_JSON_SERIALIZE_ENUM(Shade, {{Shade::Light, "Light"}, {Shade::Dark, "Dark"}})
}  // namespace

TEST(JsonExporter, VectorsOfEnumsAndNarrowIntegersExport) {
  // Each item was wrapped in an Any, which stores an enum or an int16_t as
  // an int64: castPtr<T> gave null, and the export dereferenced it.
  auto& exporter = BT::JsonExporter::get();
  exporter.addConverter<Shade>();
  exporter.addConverter<int16_t>();
  nlohmann::json shades;
  ASSERT_TRUE(exporter.toJson(BT::Any(std::vector<Shade>{Shade::Dark, Shade::Light}), shades));
  EXPECT_EQ(shades.dump(), R"(["Dark","Light"])");
  nlohmann::json narrow;
  ASSERT_TRUE(exporter.toJson(BT::Any(std::vector<int16_t>{-3, 7}), narrow));
  EXPECT_EQ(narrow.dump(), "[-3,7]");
  // A single one is the integer it is stored as (12 §8.1).
  nlohmann::json single;
  ASSERT_TRUE(exporter.toJson(BT::Any(Shade::Dark), single));
  EXPECT_EQ(single.dump(), "1");
}

TEST(JsonExporter, TextThatIsNotUtf8IsReplacedNotThrown) {
  // toStr of a vector of strings went through nlohmann's dump(), which
  // throws type_error.316 on invalid UTF-8.
  EXPECT_EQ(BT::toStr(std::vector<std::string>{"ok", "caf\xE9"}),
            "json:[\"ok\",\"caf\xEF\xBF\xBD\"]");
}

TEST(JsonExporter, BadJsonTextIsARuntimeErrorNamingTextAndType) {
  // nlohmann's parse_error / type_error escaped as they were (04 §4.4 says
  // std::runtime_error), naming neither.
  BT::RegisterJsonDefinition<Vector3D>();
  for (const std::string& text : {std::string("json:{bad"), std::string("json:{\"x\":1}")}) {
    SCOPED_TRACE(text);
    try {
      (void)BT::convertFromString<Vector3D>(text);
      FAIL() << "no exception";
    } catch (const std::runtime_error& error) {
      const std::string what = error.what();
      EXPECT_NE(what.find("Cannot convert " + text), std::string::npos) << what;
      EXPECT_NE(what.find("Vector3D"), std::string::npos) << what;
    }
  }
  try {
    (void)BT::convertFromString<std::vector<int>>("json:[\"a\"]");
    FAIL() << "no exception";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("json:[\"a\"]"), std::string::npos) << error.what();
  }
}

TEST(JsonExporter, AVectorOfARegisteredTypeReadsFromJsonText) {
  // 04 §4.4: addConverter<T>() registers std::vector<T> too; a port of
  // std::vector<T> given "json:[...]" is read through it (the typed lookup
  // knew only T).
  BT::RegisterJsonDefinition<Vector3D>();
  const auto points = BT::convertFromString<std::vector<Vector3D>>(
      R"(json:[{"__type":"Vector3D","x":1,"y":2,"z":3},{"x":4,"y":5,"z":6}])");
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].y, 2.0);
  EXPECT_EQ(points[1].z, 6.0);
  auto entry = BT::JsonExporter::get().fromJson(nlohmann::json::array(),
                                                typeid(std::vector<Vector3D>));
  ASSERT_TRUE(entry) << entry.error();
  EXPECT_TRUE(entry->first.cast<std::vector<Vector3D>>().empty());
}

namespace {
// The default-ports tutorial's pattern (4.x t12): a user type read from its own
// text form, or from "json:" text through the public convertFromJSON.
struct Point2D {
  int x = 0;
  int y = 0;
};
BT_JSON_CONVERTER(Point2D, point) {
  add_field("x", &point.x);
  add_field("y", &point.y);
}
}  // namespace

namespace BT {
template <>
Point2D convertFromString<Point2D>(StringView str) {
  if (StartWith(str, "json:")) {
    str.remove_prefix(5);
    return convertFromJSON<Point2D>(str);
  }
  const auto parts = splitString(str, ',');
  if (parts.size() != 2) {
    throw RuntimeError("invalid input");
  }
  return {convertFromString<int>(parts[0]), convertFromString<int>(parts[1])};
}
}  // namespace BT

TEST(JsonExporter, PublicConvertFromJsonAndStartWith_AsTheTutorialUsesThem) {
  BT::RegisterJsonDefinition<Point2D>();
  EXPECT_TRUE(BT::StartWith("json:{}", "json:"));
  EXPECT_FALSE(BT::StartWith("jso", "json:"));
  EXPECT_TRUE(BT::StartWith("@key", '@'));
  EXPECT_FALSE(BT::StartWith("", '@'));

  const Point2D from_json = BT::convertFromString<Point2D>(R"(json:{"x":9,"y":10})");
  EXPECT_EQ(from_json.x, 9);
  EXPECT_EQ(from_json.y, 10);
  const Point2D from_text = BT::convertFromString<Point2D>("1,2");
  EXPECT_EQ(from_text.y, 2);

  const BT::Any any = BT::convertFromJSON(R"({"x":3,"y":4})", typeid(Point2D));
  EXPECT_EQ(any.cast<Point2D>().x, 3);
  EXPECT_THROW((void)BT::convertFromJSON("{bad", typeid(Point2D)), std::runtime_error);
  EXPECT_THROW((void)BT::convertFromJSON<Unregistered>("{}"), std::runtime_error);
}

// nlohmann's get<std::vector<int>> casts each element: 5000000000 became
// 705032704 and 2.5 became 2, silently, while a scalar 5000000000 stays an
// int64 and the ';' text form refuses the value.
TEST(BlackboardJson, IntegerArraysAreNeverCut_BeyondIntIsSkipped_AFractionMakesDoubles) {
  const nlohmann::json json =
      nlohmann::json::parse(R"({"ids": [1, 5000000000], "mix": [1, 2.5], "small": [1, -2]})");
  auto target = BT::Blackboard::create();
  BT::ImportBlackboardFromJSON(json, *target);
  EXPECT_EQ(target->getEntry("ids"), nullptr);
  EXPECT_EQ(target->get<std::vector<double>>("mix"), (std::vector<double>{1.0, 2.5}));
  EXPECT_EQ(target->get<std::vector<int>>("small"), (std::vector<int>{1, -2}));

  const auto typed = BT::JsonExporter::get().fromJson(nlohmann::json::parse("[1, 2.5]"),
                                                      typeid(std::vector<int>));
  ASSERT_FALSE(typed.has_value());
  EXPECT_EQ(typed.error(), "element 1 (2.5) is not an int");
  // Whatever the order of the elements; a wrong element is an error, not a throw.
  const auto doubles = BT::JsonExporter::get().fromJson(nlohmann::json::parse("[1, 3000000000, 2.5]"));
  ASSERT_TRUE(doubles.has_value());
  EXPECT_EQ(doubles->first.cast<std::vector<double>>(), (std::vector<double>{1, 3e9, 2.5}));
  const auto mixed = BT::JsonExporter::get().fromJson(nlohmann::json::parse(R"([1, "a"])"));
  ASSERT_FALSE(mixed.has_value());
  EXPECT_EQ(mixed.error(), R"(element 1 ("a") is not an int)");
  const auto strings = BT::JsonExporter::get().fromJson(nlohmann::json::parse(R"(["a", 1])"));
  ASSERT_FALSE(strings.has_value());
  EXPECT_EQ(strings.error(), "element 1 (1) is not a string");
  const auto huge = BT::JsonExporter::get().fromJson(
      nlohmann::json::parse("[18446744073709551615]"), typeid(std::vector<int>));
  ASSERT_FALSE(huge.has_value());
  EXPECT_EQ(huge.error(), "element 0 (18446744073709551615) is not an int");
}

namespace {
class IntList : public BT::SyncActionNode {
 public:
  IntList(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::InputPort<std::vector<int>>("values")}; }
  BT::NodeStatus tick() override { return BT::NodeStatus::SUCCESS; }
};
}  // namespace

TEST(JsonExporter, AnIntVectorLiteralWithAValueBeyondIntIsACreationError) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<IntList>("IntList");
  const std::string xml = R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
      <IntList values="json:[1, 3000000000]"/></BehaviorTree></root>)";
  try {
    (void)factory.createTreeFromText(xml);
    FAIL() << "no exception";
  } catch (const std::exception& err) {
    const std::string what = err.what();
    EXPECT_NE(what.find("(xml text):2"), std::string::npos) << what;
    EXPECT_NE(what.find("element 1 (3000000000) is not an int"), std::string::npos) << what;
  }
}

// ExportTreeToJSON names each member after its subtree; nlohmann sorts them
// by name. Taken in that order, the subtree "Arm" (sorted first) got the main
// tree's entries and the main tree Arm's.
TEST(BlackboardJson, ATreesExportImportsBackIntoTheSubtreesItCameFrom) {
  BT::BehaviorTreeFactory factory;
  const std::string xml = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
      <BehaviorTree ID="Main"><Sequence><Script code="main_var := 1"/>
        <SubTree ID="Child" name="Arm"/></Sequence></BehaviorTree>
      <BehaviorTree ID="Child"><Script code="child_var := 2"/></BehaviorTree></root>)";
  auto tree = factory.createTreeFromText(xml);
  ASSERT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  const nlohmann::json saved = BT::ExportTreeToJSON(tree);
  auto fresh = factory.createTreeFromText(xml);
  BT::ImportTreeFromJSON(saved, fresh);
  EXPECT_EQ(BT::ExportTreeToJSON(fresh), saved);
  EXPECT_EQ(fresh.subtrees[0]->blackboard->getEntry("child_var"), nullptr);
  EXPECT_EQ(fresh.subtrees[1]->blackboard->get<int>("child_var"), 2);

  // A SubTree named like the main tree shares its member: the names do not
  // tell the blackboards apart, so the members are taken in order (each
  // subtree got the one member, and a third was dropped).
  const std::string clash = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
      <BehaviorTree ID="Main"><SubTree ID="Child" name="Main"/></BehaviorTree>
      <BehaviorTree ID="Child"><AlwaysSuccess/></BehaviorTree></root>)";
  auto clashing = factory.createTreeFromText(clash);
  BT::ImportTreeFromJSON(nlohmann::json::parse(R"({"Main": {"m": 10}, "Zzz": {"z": 1}})"),
                         clashing);
  EXPECT_EQ(clashing.subtrees[0]->blackboard->get<int>("m"), 10);
  EXPECT_EQ(clashing.subtrees[0]->blackboard->getEntry("z"), nullptr);
  EXPECT_EQ(clashing.subtrees[1]->blackboard->get<int>("z"), 1);
}

// An element nested 100,000 levels deep, in a `json:` port literal of a tree
// file or in an import: its error message dumped it recursively and
// overflowed the stack. The literal is an error naming the element; the
// import skips the member and imports the rest (12 §8.2).
TEST(JsonExport, ADeeplyNestedElementIsAnErrorNotAStackOverflow) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  try {
    (void)BT::convertFromString<std::vector<int>>("json:[1," + deep + "]");
    ADD_FAILURE() << "no exception";
  } catch (const std::exception& err) {
    EXPECT_NE(std::string(err.what())
                  .find("element 1 (an array of 1 elements nested more than 16 levels) "
                        "is not an int"),
              std::string::npos)
        << std::string(err.what()).substr(0, 300);
  }
  auto bb = BT::Blackboard::create();
  BT::ImportBlackboardFromJSON(
      nlohmann::json::parse(R"({"a": [1, )" + deep + R"(], "b": 1})"), *bb);
  EXPECT_EQ(bb->getEntry("a"), nullptr);
  EXPECT_EQ(bb->get<int>("b"), 1);
}

namespace {
struct Narrow {
  int i = 0;
  uint8_t small = 0;
  float f = 0;
  int64_t wide = 0;
  std::vector<int> list;
};
BT_JSON_CONVERTER(Narrow, n) {
  add_field("i", &n.i);
  add_field("small", &n.small);
  add_field("f", &n.f);
  add_field("wide", &n.wide);
  add_field("list", &n.list);
}

nlohmann::json narrowJson(const char* field, const nlohmann::json& value) {
  nlohmann::json js = {{"i", 1}, {"small", 2}, {"f", 3.5}, {"wide", 4}, {"list", {5}}};
  js[field] = value;
  return js;
}

// The message of the exception a Narrow read from `js` throws; "" if none.
std::string narrowError(const nlohmann::json& js) {
  try {
    (void)js.get<Narrow>();
  } catch (const nlohmann::json::out_of_range& err) {
    return err.what();
  }
  return "";
}
}  // namespace

namespace {
struct Containers {
  std::array<int, 2> pair{};
  std::deque<uint8_t> bytes;
  std::list<float> floats;
  std::map<std::string, int> table;
  std::unordered_map<std::string, std::vector<int16_t>> lists;
  std::vector<std::array<int, 2>> grid;
  std::vector<bool> flags;
};
BT_JSON_CONVERTER(Containers, c) {
  add_field("pair", &c.pair);
  add_field("bytes", &c.bytes);
  add_field("floats", &c.floats);
  add_field("table", &c.table);
  add_field("lists", &c.lists);
  add_field("grid", &c.grid);
  add_field("flags", &c.flags);
}

nlohmann::json containersJson(const char* field, const nlohmann::json& value) {
  nlohmann::json js = {{"pair", {1, 2}},      {"bytes", {3}},          {"floats", {4.5}},
                       {"table", {{"a", 5}}}, {"lists", {{"b", {6}}}}, {"grid", {{7, 8}}},
                       {"flags", {true}}};
  js[field] = value;
  return js;
}

std::string containersError(const nlohmann::json& js) {
  try {
    (void)js.get<Containers>();
  } catch (const nlohmann::json::out_of_range& err) {
    return err.what();
  }
  return "";
}
}  // namespace

// The numbers inside std::array, std::deque, std::list, string-keyed maps and
// containers of containers are checked too (nlohmann's cast of 1e300 into an
// int there was the same undefined behaviour), each error naming the place.
TEST(JsonConverter, ANumberBeyondItsRangeInsideAnyContainerIsOutOfRangeNamingThePlace) {
  const std::string prefix = "[json.exception.out_of_range.406] field ";
  EXPECT_EQ(containersError(containersJson("pair", {1, 1e300})),
            prefix + "\"pair[1]\": 1e+300 does not fit in [int]");
  EXPECT_EQ(containersError(containersJson("bytes", {0, 256})),
            prefix + "\"bytes[1]\": 256 does not fit in [unsigned char]");
  EXPECT_EQ(containersError(containersJson("floats", {1e39})),
            prefix + "\"floats[0]\": 1e+39 does not fit in [float]");
  EXPECT_EQ(containersError(containersJson("table", {{"a", 1}, {"z", 3000000000LL}})),
            prefix + "\"table[\"z\"]\": 3000000000 does not fit in [int]");
  EXPECT_EQ(containersError(containersJson("lists", {{"k", {1, 2, 40000}}})),
            prefix + "\"lists[\"k\"][2]\": 40000 does not fit in [short]");
  EXPECT_EQ(containersError(containersJson("grid", {{1, 2}, {3, -1e20}})),
            prefix + "\"grid[1][1]\": -1e+20 does not fit in [int]");
  // A std::array reads its first N elements: what follows is not checked.
  EXPECT_EQ(containersJson("pair", {1, 2, 1e300}).get<Containers>().pair,
            (std::array<int, 2>{1, 2}));
  // What fits reads as before; a bool vector is not a vector of numbers.
  const auto fits = containersJson("grid", {{1, 2}, {3, 4}}).get<Containers>();
  EXPECT_EQ(fits.pair, (std::array<int, 2>{1, 2}));
  EXPECT_EQ(fits.bytes, (std::deque<uint8_t>{3}));
  EXPECT_EQ(fits.table.at("a"), 5);
  EXPECT_EQ(fits.lists.at("b"), (std::vector<int16_t>{6}));
  EXPECT_EQ(fits.grid.size(), 2u);
  EXPECT_EQ(fits.flags, (std::vector<bool>{true}));
  // Another shape is nlohmann's own error, as before.
  EXPECT_THROW(containersJson("table", {1, 2}).get<Containers>(),
               nlohmann::json::exception);
}

// nlohmann casts a number into the field: a double beyond an int's range was
// undefined behaviour (1.5e300 into an int), an integer beyond a uint8_t wrapped.
TEST(JsonConverter, ANumberBeyondAFieldsRangeIsOutOfRangeNamingTheField) {
  EXPECT_EQ(
      narrowError(narrowJson("i", 1.5e300)),
      "[json.exception.out_of_range.406] field \"i\": 1.5e+300 does not fit in [int]");
  EXPECT_NE(narrowError(narrowJson("i", 2147483648.0)), "");
  EXPECT_NE(narrowError(narrowJson("i", -2147483649.0)), "");
  EXPECT_NE(narrowError(narrowJson("i", 3000000000LL)), "");
  EXPECT_NE(narrowError(narrowJson("i", std::nan(""))), "");
  EXPECT_EQ(narrowError(narrowJson("small", 256)),
            "[json.exception.out_of_range.406] field \"small\": 256 does not fit in "
            "[unsigned char]");
  EXPECT_NE(narrowError(narrowJson("small", -1)), "");
  EXPECT_NE(narrowError(narrowJson("small", 256.0)), "");
  EXPECT_NE(narrowError(narrowJson("f", 1e39)), "");
  EXPECT_NE(narrowError(narrowJson("wide", 9.3e18)), "");
  EXPECT_NE(narrowError(narrowJson("wide", 18446744073709551615ULL)), "");
  EXPECT_EQ(narrowError(narrowJson("list", {1, 1e300})),
            "[json.exception.out_of_range.406] field \"list[1]\": 1e+300 does not fit in "
            "[int]");
  EXPECT_EQ(narrowJson("list", {1, 2.5}).get<Narrow>().list, (std::vector<int>{1, 2}));
  // The lowest int64 is a double exactly: it fits.
  EXPECT_EQ(narrowJson("wide", -9223372036854775808.0).get<Narrow>().wide,
            std::numeric_limits<int64_t>::min());

  // What fits converts as before: a fraction is truncated, as in 4.x.
  const auto fits = nlohmann::json{
      {"i", -2147483648.9},
      {"small", 255.5},
      {"f", -3.4e38},
      {"wide", -9.2e18},
      {"list", {1}}}.get<Narrow>();
  EXPECT_EQ(fits.i, std::numeric_limits<int>::min());
  EXPECT_EQ(fits.small, 255);
  EXPECT_FLOAT_EQ(fits.f, -3.4e38f);
  EXPECT_EQ(fits.wide, static_cast<int64_t>(-9.2e18));
  EXPECT_EQ(narrowJson("small", 255).get<Narrow>().small, 255);
  EXPECT_EQ(narrowJson("i", 2147483647.5).get<Narrow>().i, 2147483647);
}

TEST(JsonConverter, ImportSkipsAStructWhoseFieldDoesNotFit_AndImportsTheRest) {
  BT::RegisterJsonDefinition<Narrow>();
  auto blackboard = BT::Blackboard::create();
  auto bad = narrowJson("i", 1.5e300);
  bad["__type"] = "Narrow";
  auto good = narrowJson("i", 7);
  good["__type"] = "Narrow";
  BT::ImportBlackboardFromJSON(nlohmann::json{{"a_bad", bad}, {"b_good", good}},
                               *blackboard);
  EXPECT_EQ(blackboard->getEntry("a_bad"), nullptr);
  ASSERT_NE(blackboard->getEntry("b_good"), nullptr);
  EXPECT_EQ(blackboard->get<Narrow>("b_good").i, 7);
}
