// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Creation-time errors of XML documents with subtrees and includes (spec 05):
// unknown or recursive subtrees, duplicated IDs and names, include cycles,
// missing files, the file and line of errors inside files, and SubTree models.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "behaviortree_cpp/bt_factory.h"
#include "test_nodes.h"
#include "xml_errors_fixture.h"

namespace {

using canopy_test::has;
using canopy_test::mainTree;
using canopy_test::messageOf;
using canopy_test::startsWith;
using canopy_test::XmlErrors;

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::path(::testing::TempDir()) /
            ("canopy_errors_" + std::string(info->test_suite_name()) + "_" +
             info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  fs::path write(const std::string& relative, const std::string& text) const {
    fs::path file = path_ / relative;
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
    return file;
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// In mainTree(body) the body starts on line 3.

//---------------------------------------------------------------- subtrees

TEST_F(XmlErrors, ThrowsStdRuntimeError_WhenSubTreeIdUnknown) {
  const std::string msg = messageOf<std::runtime_error>(
      create(mainTree("<Sequence>\n<SubTree ID=\"Missing\"/>\n</Sequence>")));
  EXPECT_TRUE(has(msg, "Can't find a tree with name: Missing"));
  EXPECT_TRUE(has(msg, "node 'Missing::2'"));
  EXPECT_TRUE(startsWith(msg, "(xml text):4:"));
  EXPECT_TRUE(has(msg, "in tree 'Main'"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenSubTreeIncludesItselfDirectly) {
  const std::string msg = messageOf<BT::RuntimeError>(
      create(mainTree("<Sequence>\n<SubTree ID=\"Main\"/>\n</Sequence>")));
  EXPECT_TRUE(has(msg,
                  "Recursive behavior tree cycle detected: tree 'Main' references itself "
                  "(directly or indirectly)"));
  EXPECT_TRUE(has(msg, "node 'Main::2'"));
  EXPECT_TRUE(startsWith(msg, "(xml text):4:"));
  EXPECT_TRUE(has(msg, "in tree 'Main'"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenSubTreesFormCycle) {
  const std::string msg = messageOf<BT::RuntimeError>(create(
      mainTree("<SubTree ID=\"A\"/>",
               "<BehaviorTree ID=\"A\">\n<SubTree ID=\"B\"/>\n</BehaviorTree>\n"
               "<BehaviorTree ID=\"B\">\n<SubTree ID=\"A\"/>\n</BehaviorTree>\n")));
  EXPECT_TRUE(
      has(msg, "Recursive behavior tree cycle detected: tree 'A' references itself"));
  EXPECT_TRUE(startsWith(msg, "(xml text):9:"));
  EXPECT_TRUE(has(msg, "in tree 'B'"));
}

TEST_F(XmlErrors, AcceptsTreesSharingIdPrefix) {
  auto tree = factory.createTreeFromText(
      mainTree("<SubTree ID=\"Main2\"/>",
               "<BehaviorTree ID=\"Main2\"><SubTree ID=\"Main22\"/></BehaviorTree>\n"
               "<BehaviorTree ID=\"Main22\"><AlwaysSuccess/></BehaviorTree>\n"));
  EXPECT_EQ(tree.subtrees.size(), 3u);
}

TEST_F(XmlErrors, AcceptsSameSubtreeTwiceInSequence) {
  auto tree = factory.createTreeFromText(
      mainTree("<Sequence><SubTree ID=\"S\"/><SubTree ID=\"S\"/></Sequence>",
               "<BehaviorTree ID=\"S\"><AlwaysSuccess/></BehaviorTree>\n"));
  EXPECT_EQ(tree.subtrees.size(), 3u);
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenTwoSubTreesShareName) {
  const std::string msg = messageOf<BT::RuntimeError>(
      create(mainTree("<Sequence>\n<SubTree ID=\"S\" name=\"same\"/>\n<SubTree ID=\"S\" "
                      "name=\"same\"/>\n</Sequence>",
                      "<BehaviorTree ID=\"S\"><AlwaysSuccess/></BehaviorTree>\n")));
  EXPECT_TRUE(has(msg, "Duplicate SubTree path detected: 'same'"));
  EXPECT_TRUE(has(msg, "node 'same'"));
  EXPECT_TRUE(startsWith(msg, "(xml text):5:"));
  EXPECT_TRUE(has(msg, "in tree 'Main'"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenTwoTreesShareIdInOneDocument) {
  const std::string msg = messageOf<BT::RuntimeError>(
      create("<root BTCPP_format=\"4\" main_tree_to_execute=\"Dup\">\n"
             "<BehaviorTree ID=\"Dup\"><AlwaysSuccess/></BehaviorTree>\n"
             "<BehaviorTree ID=\"Dup\"><AlwaysFailure/></BehaviorTree>\n</root>\n"));
  EXPECT_TRUE(has(msg, "Dup"));
  EXPECT_TRUE(startsWith(msg, "(xml text):3:"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenIncludeRedefinesTreeOfIncludingDocument) {
  TempDir dir;
  dir.write("inc.xml",
            "<root BTCPP_format=\"4\">\n<BehaviorTree "
            "ID=\"Dup\"><AlwaysFailure/></BehaviorTree>\n"
            "</root>\n");
  auto main_file =
      dir.write("main.xml",
                "<root BTCPP_format=\"4\" main_tree_to_execute=\"Dup\">\n<include "
                "path=\"inc.xml\"/>\n"
                "<BehaviorTree ID=\"Dup\"><AlwaysSuccess/></BehaviorTree>\n</root>\n");
  const std::string msg =
      messageOf<BT::RuntimeError>([&] { (void)factory.createTreeFromFile(main_file); });
  EXPECT_TRUE(has(msg, "Dup"));
  EXPECT_TRUE(has(msg, ".xml:"));
}

// A diamond (two files include a third) and a file included twice load the
// shared file once: its trees are not duplicates of themselves (4.10 loads
// both layouts).
TEST_F(XmlErrors, LoadsSharedFileOnce_WhenTwoIncludesReachIt) {
  TempDir dir;
  dir.write("common.xml",
            "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Common\"><AlwaysSuccess/>"
            "</BehaviorTree>\n</root>\n");
  dir.write("left.xml",
            "<root BTCPP_format=\"4\">\n<include path=\"common.xml\"/>\n<BehaviorTree "
            "ID=\"Left\"><SubTree ID=\"Common\"/></BehaviorTree>\n</root>\n");
  dir.write("sub/right.xml",
            "<root BTCPP_format=\"4\">\n<include path=\"../common.xml\"/>\n<BehaviorTree "
            "ID=\"Right\"><SubTree ID=\"Common\"/></BehaviorTree>\n</root>\n");
  auto main_file = dir.write(
      "main.xml",
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n"
      "<include path=\"left.xml\"/>\n<include path=\"sub/right.xml\"/>\n"
      "<include path=\"left.xml\"/>\n"
      "<BehaviorTree ID=\"Main\"><Sequence><SubTree ID=\"Left\"/><SubTree "
      "ID=\"Right\"/></Sequence></BehaviorTree>\n</root>\n");
  auto tree = factory.createTreeFromFile(main_file);
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  const auto ids = factory.registeredBehaviorTrees();
  EXPECT_EQ(ids, (std::vector<std::string>{"Common", "Left", "Main", "Right"}));
}

TEST_F(XmlErrors, SaysTheIncludeIsADirectory_WhenPathNamesOne) {
  TempDir dir;
  dir.write("sub/placeholder.txt", "");
  auto main_file = dir.write("main.xml",
                             "<root BTCPP_format=\"4\">\n<include path=\"sub\"/>\n"
                             "<BehaviorTree ID=\"Main\"><AlwaysSuccess/></BehaviorTree>\n"
                             "</root>\n");
  const std::string msg =
      messageOf<BT::RuntimeError>([&] { (void)factory.createTreeFromFile(main_file); });
  EXPECT_TRUE(has(msg, "main.xml:2:")) << msg;
  EXPECT_TRUE(has(msg, "Cannot open the included file")) << msg;
  EXPECT_TRUE(has(msg, "it is a directory")) << msg;
}

// A regular file over the loader's bound is refused by its size, before any
// read, with the bound's reason (compat.md), also when it is larger than the
// memory (that reason came first, "too large to be read into memory").
TEST_F(XmlErrors, SaysTheFileIsLargerThanTheBound_WhenASparseFileIsHuge) {
  TempDir dir;
  auto main_file = dir.write("huge.xml", "<root BTCPP_format=\"4\">");
  std::error_code ec;
  std::filesystem::resize_file(main_file, uintmax_t(2) << 40, ec);  // 2 TiB, sparse
  if (ec) {
    GTEST_SKIP() << "no sparse 2 TiB file here: " << ec.message();
  }
  const std::string msg =
      messageOf<BT::RuntimeError>([&] { (void)factory.createTreeFromFile(main_file); });
  EXPECT_TRUE(has(msg, "it is larger than 256 MiB")) << msg;
  std::filesystem::resize_file(main_file, 0, ec);
}

TEST_F(XmlErrors, NamesAMissingIncludeWithoutDotDotSteps_AsEveryOtherMessage) {
  TempDir dir;
  auto main_file = dir.write("sub/main.xml",
                             "<root BTCPP_format=\"4\">\n<include path=\"../missing.xml\"/>\n"
                             "<BehaviorTree ID=\"Main\"><AlwaysSuccess/></BehaviorTree>\n"
                             "</root>\n");
  const std::string msg =
      messageOf<BT::RuntimeError>([&] { (void)factory.createTreeFromFile(main_file); });
  const std::string expected =
      (main_file.parent_path().parent_path() / "missing.xml").lexically_normal().string();
  EXPECT_TRUE(has(msg, "Cannot open the included file '" + expected + "'")) << msg;
  EXPECT_FALSE(has(msg, "/../")) << msg;
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenIncludeCycle) {
  TempDir dir;
  dir.write("b.xml",
            "<root BTCPP_format=\"4\">\n<include path=\"a.xml\"/>\n"
            "<BehaviorTree ID=\"B\"><AlwaysSuccess/></BehaviorTree>\n</root>\n");
  const fs::path a = dir.write("a.xml",
                               "<root BTCPP_format=\"4\">\n<include path=\"b.xml\"/>\n"
                               "<BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree>\n"
                               "</root>\n");
  const std::string msg =
      messageOf<BT::RuntimeError>([&] { factory.registerBehaviorTreeFromFile(a); });
  EXPECT_TRUE(has(msg, ".xml:2:"));
  EXPECT_TRUE(has(msg, "a.xml"));
}

// The cycle is shown as the files of the loop, by their paths: two files of
// one name in two directories gave "main.xml -> main.xml -> main.xml".
TEST_F(XmlErrors, NamesTheFilesOfAnIncludeCycleByTheirPaths) {
  TempDir dir;
  dir.write("b/main.xml",
            "<root BTCPP_format=\"4\">\n<include path=\"../a/main.xml\"/>\n"
            "<BehaviorTree ID=\"B\"><AlwaysSuccess/></BehaviorTree>\n</root>\n");
  const fs::path a =
      dir.write("a/main.xml",
                "<root BTCPP_format=\"4\">\n<include path=\"../b/main.xml\"/>\n"
                "<BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree>\n"
                "</root>\n");
  const std::string msg =
      messageOf<BT::RuntimeError>([&] { factory.registerBehaviorTreeFromFile(a); });
  const std::string a_path = a.string();
  const std::string b_path = (dir.path() / "b" / "main.xml").string();
  EXPECT_TRUE(has(msg, b_path + ":2: <include> cycle detected: " + a_path + " -> " +
                           b_path + " -> " + a_path))
      << msg;
}

// An include through a symbolic link to a directory and "..": the system
// follows the link, so "link/../x.xml" is the x.xml beside the link's target,
// which messages name; they named the x.xml beside the link, never read.
TEST_F(XmlErrors, NamesTheFileReadThroughALinkAndDotDot) {
  TempDir dir;
  const fs::path read =
      dir.write("elsewhere/x.xml",
                "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"X\">\n"
                "<Sequence>\n<Bogus/>\n</Sequence>\n</BehaviorTree>\n</root>\n");
  dir.write("elsewhere/sub/placeholder.txt", "");
  dir.write("proj/x.xml",
            "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"X\"><AlwaysSuccess/>"
            "</BehaviorTree>\n</root>\n");
  fs::create_directory_symlink("../elsewhere/sub", dir.path() / "proj" / "link_dir");
  const fs::path main_file = dir.write(
      "proj/main.xml",
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n"
      "<include path=\"link_dir/../x.xml\"/>\n"
      "<BehaviorTree ID=\"Main\"><SubTree ID=\"X\"/></BehaviorTree>\n</root>\n");
  const std::string msg =
      messageOf<BT::RuntimeError>([&] { (void)factory.createTreeFromFile(main_file); });
  EXPECT_TRUE(has(msg, fs::weakly_canonical(read).string() + ":4:")) << msg;
  EXPECT_TRUE(has(msg, "Bogus")) << msg;
  // A missing file is named where the system looked for it too.
  const fs::path missing = dir.write(
      "proj/missing.xml",
      "<root BTCPP_format=\"4\">\n<include path=\"link_dir/../absent.xml\"/>\n</root>\n");
  const std::string missing_msg =
      messageOf<BT::RuntimeError>([&] { factory.registerBehaviorTreeFromFile(missing); });
  const std::string looked_at =
      (fs::weakly_canonical(dir.path() / "elsewhere") / "absent.xml").string();
  EXPECT_TRUE(has(missing_msg, "Cannot open the included file '" + looked_at + "'"))
      << missing_msg;
}

// One file reached by two paths (a hard link) is loaded once, as a file
// reached twice by one path: it was a "Duplicate <BehaviorTree>" of itself.
TEST_F(XmlErrors, LoadsAFileReachedThroughAHardLinkOnce) {
  TempDir dir;
  const fs::path common =
      dir.write("real/common.xml",
                "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Common\"><AlwaysSuccess/>"
                "</BehaviorTree>\n</root>\n");
  std::error_code ec;
  fs::create_hard_link(common, dir.path() / "hard.xml", ec);
  if (ec) {
    GTEST_SKIP() << "no hard link here: " << ec.message();
  }
  const fs::path main_file = dir.write(
      "main.xml",
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n"
      "<include path=\"real/common.xml\"/>\n<include path=\"hard.xml\"/>\n"
      "<BehaviorTree ID=\"Main\"><SubTree ID=\"Common\"/></BehaviorTree>\n</root>\n");
  auto tree = factory.createTreeFromFile(main_file);
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
}

// A chain of includes is a recursion of the loader: thousands of levels
// overflowed the stack. More than 256 files is refused at the <include>
// that goes one level too deep.
TEST_F(XmlErrors, RefusesAnIncludeChainDeeperThan256Files_NamingTheLastInclude) {
  TempDir dir;
  const auto chain = [&dir](int files) {
    for (int i = 0; i < files; i++) {
      const std::string include =
          i + 1 < files ? "<include path=\"f" + std::to_string(i + 1) + ".xml\"/>\n" : "";
      dir.write("f" + std::to_string(i) + ".xml",
                "<root BTCPP_format=\"4\">\n" + include + "<BehaviorTree ID=\"T" +
                    std::to_string(i) + "\"><AlwaysSuccess/></BehaviorTree>\n</root>\n");
    }
    return dir.path() / "f0.xml";
  };
  factory.registerBehaviorTreeFromFile(chain(256));
  EXPECT_EQ(factory.registeredBehaviorTrees().size(), 256u);
  factory.clearRegisteredBehaviorTrees();
  const std::string msg =
      messageOf<BT::RuntimeError>([&] { factory.registerBehaviorTreeFromFile(chain(3000)); });
  EXPECT_TRUE(has(msg, "f255.xml:2: <include> nested too deeply: more than 256 files")) << msg;
  EXPECT_TRUE(factory.registeredBehaviorTrees().empty());
}

// Two files that both define a tree marked with _fullpath (as WriteTreeToXML
// writes them) define it twice: only copies within one document are the
// writer's instance copies.
TEST_F(XmlErrors, ThrowsOnTheSecondDefinition_WhenTwoIncludesDefineOneFullpathTree) {
  TempDir dir;
  dir.write("d1.xml",
            "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"X\" _fullpath=\"a\"><AlwaysSuccess/>"
            "</BehaviorTree>\n</root>\n");
  dir.write("d2.xml",
            "<root BTCPP_format=\"4\">\n\n<BehaviorTree ID=\"X\" _fullpath=\"b\"><AlwaysFailure/>"
            "</BehaviorTree>\n</root>\n");
  const fs::path main_file =
      dir.write("main.xml",
                "<root BTCPP_format=\"4\" main_tree_to_execute=\"X\">\n<include "
                "path=\"d1.xml\"/>\n<include path=\"d2.xml\"/>\n</root>\n");
  const std::string msg =
      messageOf<BT::RuntimeError>([&] { factory.registerBehaviorTreeFromFile(main_file); });
  EXPECT_TRUE(has(msg, "d2.xml:3: Duplicate <BehaviorTree ID=\"X\">")) << msg;
  EXPECT_TRUE(has(msg, "d1.xml:2")) << msg;
}

// An include reached through "dir/../" is named without it.
TEST_F(XmlErrors, NamesAnIncludedFileWithoutDotDot_WhenItsErrorIsReported) {
  TempDir dir;
  dir.write("sub/deep/b.xml",
            "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"B\">\n<FlyToTheMoon/>\n"
            "</BehaviorTree>\n</root>\n");
  const fs::path main_file =
      dir.write("sub/main.xml",
                "<root BTCPP_format=\"4\">\n<include path=\"../sub/deep/b.xml\"/>\n</root>\n");
  const std::string msg =
      messageOf<BT::RuntimeError>([&] { factory.registerBehaviorTreeFromFile(main_file); });
  EXPECT_TRUE(has(msg, (dir.path() / "sub/deep/b.xml:3:").string())) << msg;
  EXPECT_FALSE(has(msg, "..")) << msg;
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenFileIncludesItself) {
  TempDir dir;
  const fs::path self =
      dir.write("self.xml",
                "<root BTCPP_format=\"4\">\n<include path=\"self.xml\"/>\n"
                "<BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree>\n</root>\n");
  const std::string msg =
      messageOf<BT::RuntimeError>([&] { factory.registerBehaviorTreeFromFile(self); });
  EXPECT_TRUE(has(msg, "self.xml:2:"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenIncludedFileMissing) {
  TempDir dir;
  const fs::path main_file =
      dir.write("main.xml",
                "<root BTCPP_format=\"4\">\n<include path=\"nowhere/missing.xml\"/>\n"
                "<BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree>\n</root>\n");
  const std::string msg = messageOf<BT::RuntimeError>(
      [&] { factory.registerBehaviorTreeFromFile(main_file); });
  EXPECT_TRUE(has(msg, "missing.xml"));
  EXPECT_TRUE(startsWith(msg, main_file.string() + ":2:"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenFileMissing) {
  EXPECT_THROW(factory.registerBehaviorTreeFromFile("/definitely/not/here.xml"),
               BT::RuntimeError);
}

TEST_F(XmlErrors, NamesFileAndLine_WhenErrorInFile) {
  TempDir dir;
  const fs::path file =
      dir.write("tree.xml", mainTree("<Sequence>\n<Bogus/>\n</Sequence>"));
  const std::string msg =
      messageOf<BT::RuntimeError>([&] { (void)factory.createTreeFromFile(file); });
  EXPECT_TRUE(startsWith(msg, file.string() + ":4:"));
  EXPECT_TRUE(has(msg, "Node not recognized: Bogus"));
  EXPECT_TRUE(has(msg, "in tree 'Main'"));
}

TEST_F(XmlErrors, NamesIncludedFile_WhenErrorInsideInclude) {
  TempDir dir;
  const fs::path inc =
      dir.write("inc.xml",
                "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Inc\">\n<Inverter/>\n"
                "</BehaviorTree>\n</root>\n");
  const fs::path main_file = dir.write(
      "main.xml",
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n"
      "<include path=\"inc.xml\"/>\n"
      "<BehaviorTree ID=\"Main\"><SubTree ID=\"Inc\"/></BehaviorTree>\n</root>\n");
  const std::string msg =
      messageOf<BT::RuntimeError>([&] { (void)factory.createTreeFromFile(main_file); });
  EXPECT_TRUE(has(msg, "inc.xml:3:"));
  EXPECT_TRUE(has(msg, "The node 'Inverter' must have exactly 1 child"));
  EXPECT_TRUE(has(msg, "in tree 'Inc'"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenModelPortMandatoryAndNotRemapped) {
  const std::string msg = messageOf<BT::RuntimeError>(create(
      mainTree("<Sequence>\n<SubTree ID=\"Sub\"/>\n</Sequence>",
               "<BehaviorTree ID=\"Sub\"><AlwaysSuccess/></BehaviorTree>\n"
               "<TreeNodesModel><SubTree ID=\"Sub\"><input_port name=\"goal\"/></SubTree>"
               "</TreeNodesModel>\n")));
  EXPECT_TRUE(
      has(msg,
          "In the <TreeNodesModel> the <Subtree ID=\"Sub\"> is defining a mandatory port "
          "called [goal], but you are not remapping it"));
  EXPECT_TRUE(has(msg, "node 'Sub::2'"));
  EXPECT_TRUE(startsWith(msg, "(xml text):4:"));
  EXPECT_TRUE(has(msg, "in tree 'Main'"));
}

TEST_F(XmlErrors, AcceptsUnremappedModelPort_WhenAutoremapOrRemapped) {
  const std::string extra =
      "<BehaviorTree ID=\"Sub\"><AlwaysSuccess/></BehaviorTree>\n"
      "<TreeNodesModel><SubTree ID=\"Sub\"><input_port name=\"goal\"/></SubTree>"
      "</TreeNodesModel>\n";
  EXPECT_NO_THROW((void)factory.createTreeFromText(
      mainTree("<SubTree ID=\"Sub\" _autoremap=\"true\"/>", extra)));
  EXPECT_NO_THROW((void)factory.createTreeFromText(
      mainTree("<SubTree ID=\"Sub\" goal=\"{g}\"/>", extra)));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenSubTreeModelHasNoIdOrPortName) {
  const std::string no_id = messageOf<BT::RuntimeError>(create(
      mainTree("<AlwaysSuccess/>", "<TreeNodesModel>\n<SubTree/>\n</TreeNodesModel>\n")));
  EXPECT_TRUE(
      has(no_id, "Missing attribute 'ID' in SubTree element within TreeNodesModel"));
  const std::string no_name = messageOf<BT::RuntimeError>(
      create(mainTree("<AlwaysSuccess/>",
                      "<TreeNodesModel>\n<SubTree "
                      "ID=\"S\"><input_port/></SubTree>\n</TreeNodesModel>\n")));
  EXPECT_TRUE(has(no_name, "Missing attribute [name] in port (SubTree model)"));
}

}  // namespace

// `_autoremap` takes true or false. A pointer gets the text of a literal
// that does not convert, naming the attribute and the value (its message
// was the converter's alone: "invalid bool conversion"); the class stays
// 4.x's: RuntimeError for a pointer (the converter's), LogicError for a
// literal (the literal check's).
TEST_F(XmlErrors, AutoremapThatIsNoBoolNamesTheAttributeAndTheValue) {
  const std::string extra = "<BehaviorTree ID=\"Sub\"><AlwaysSuccess/></BehaviorTree>\n";
  for (const std::string value : {"{flag}", "yes"}) {
    const auto create_it =
        create(mainTree("<SubTree ID=\"Sub\" _autoremap=\"" + value + "\"/>", extra));
    const std::string msg = value == "yes" ? messageOf<BT::LogicError>(create_it)
                                           : messageOf<BT::RuntimeError>(create_it);
    EXPECT_TRUE(
        startsWith(msg, "(xml text):3: The port with name \"_autoremap\" and value \"" +
                            value + "\" can not be converted to bool: "))
        << msg;
    EXPECT_TRUE(has(msg, "(in tree 'Main', node 'Sub")) << msg;
  }
}
