// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// registerFromPlugin with a plugin built by the test suite
// (tests/plugins/): the good case, a missing file, a missing symbol, files
// that are not libraries (a FIFO, a directory, a truncated copy).
#include <gtest/gtest.h>

#include <elf.h>
#include <link.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/utils/shared_library.h"
#include "behaviortree_cpp/xml_parsing.h"
#include "test_nodes.h"

using BT::NodeStatus;
using canopy_test::mainTree;

TEST(Plugin, RegistersItsNodes_TheirPortTypesConvertWithThePluginsConverter) {
  BT::BehaviorTreeFactory factory;
  factory.registerFromPlugin(CANOPY_TEST_PLUGIN);
  ASSERT_EQ(factory.builders().count("PluginDrive"), 1u);
  ASSERT_EQ(factory.builders().count("PluginCheck"), 1u);
  EXPECT_EQ(factory.manifests().at("PluginCheck").type, BT::NodeType::CONDITION);
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence>
      <PluginCheck/>
      <PluginDrive speed="36kmh" mps="{mps}"/>
    </Sequence>)"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  // "36kmh" was parsed by the converter that exists only inside the plugin
  EXPECT_DOUBLE_EQ(tree.rootBlackboard()->get<double>("mps"), 10.0);
}

TEST(Plugin, NodesModelListsThePluginsNodes) {
  BT::BehaviorTreeFactory factory;
  factory.registerFromPlugin(CANOPY_TEST_PLUGIN);
  const std::string model = BT::writeTreeNodesModelXML(factory);
  EXPECT_NE(model.find("<Action ID=\"PluginDrive\">"), std::string::npos) << model;
  EXPECT_NE(model.find("<input_port name=\"speed\""), std::string::npos) << model;
  EXPECT_NE(model.find("<Condition ID=\"PluginCheck\"/>"), std::string::npos) << model;
}

TEST(Plugin, LoadingTwiceIntoOneFactoryReportsTheDuplicateId) {
  BT::BehaviorTreeFactory factory;
  factory.registerFromPlugin(CANOPY_TEST_PLUGIN);
  EXPECT_THROW(factory.registerFromPlugin(CANOPY_TEST_PLUGIN), BT::BehaviorTreeException);
  // a second factory may load it again
  BT::BehaviorTreeFactory other;
  EXPECT_NO_THROW(other.registerFromPlugin(CANOPY_TEST_PLUGIN));
  EXPECT_EQ(other.builders().count("PluginDrive"), 1u);
}

// A registration that throws after registering a node type takes it back:
// it stayed, and loading the plugin again (once the cause was fixed) said
// "ID [ThrowsWhenCreated] already registered".
TEST(Plugin, ARegistrationThatThrowsRegistersNoNodeType) {
  BT::BehaviorTreeFactory factory;
  const auto ids_before = factory.builders().size();
  ASSERT_EQ(setenv("CANOPY_THROW_AT", "registration", 1), 0);
  EXPECT_ANY_THROW(factory.registerFromPlugin(CANOPY_THROWING_PLUGIN));
  ASSERT_EQ(unsetenv("CANOPY_THROW_AT"), 0);
  EXPECT_EQ(factory.builders().count("ThrowsWhenCreated"), 0u);
  EXPECT_EQ(factory.manifests().count("ThrowsWhenCreated"), 0u);
  EXPECT_EQ(factory.builders().size(), ids_before);
  factory.registerFromPlugin(CANOPY_THROWING_PLUGIN);
  EXPECT_EQ(factory.builders().count("ThrowsWhenCreated"), 1u);
}

TEST(Plugin, MissingFileThrowsCouldNotLoadLibrary) {
  BT::BehaviorTreeFactory factory;
  testing::internal::CaptureStdout();
  try {
    factory.registerFromPlugin("/nonexistent/libnothing.so");
    FAIL() << "no exception";
  } catch (const BT::RuntimeError& err) {
    const std::string what = err.what();
    EXPECT_EQ(what.rfind("Could not load library: ", 0), 0u) << what;
    EXPECT_NE(what.find("/nonexistent/libnothing.so"), std::string::npos) << what;
  }
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");  // nothing printed
}

// dlopen("") would open the program itself, and find its own registration
// function if it has one.
TEST(Plugin, AnEmptyPathIsRefusedBeforeAnythingIsOpened) {
  BT::BehaviorTreeFactory factory;
  const auto ids_before = factory.builders().size();
  try {
    factory.registerFromPlugin("");
    FAIL() << "no exception";
  } catch (const BT::RuntimeError& err) {
    EXPECT_STREQ(err.what(), "registerFromPlugin: the path of the library is empty");
  }
  EXPECT_EQ(factory.builders().size(), ids_before);
}

TEST(Plugin, MissingSymbolThrowsInsteadOfPrinting) {
  BT::BehaviorTreeFactory factory;
  const auto ids_before = factory.builders().size();
  testing::internal::CaptureStdout();
  try {
    factory.registerFromPlugin(CANOPY_NO_SYMBOL_PLUGIN);
    FAIL() << "no exception";
  } catch (const BT::RuntimeError& err) {
    const std::string expected = std::string("ERROR loading library [") +
                                 CANOPY_NO_SYMBOL_PLUGIN +
                                 "]: can't find symbol [BT_RegisterNodesFromPlugin]";
    EXPECT_EQ(std::string(err.what()).rfind(expected, 0), 0u) << err.what();
  }
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(factory.builders().size(), ids_before);
}

TEST(SharedLibrary, LoadsFindsSymbolsAndNamesLibraries) {
  BT::SharedLibrary library;
  EXPECT_FALSE(library.isLoaded());
  library.load(CANOPY_TEST_PLUGIN);
  EXPECT_TRUE(library.isLoaded());
  EXPECT_EQ(library.getPath(), CANOPY_TEST_PLUGIN);
  EXPECT_TRUE(library.hasSymbol(BT::PLUGIN_SYMBOL));
  EXPECT_NE(library.getSymbol(BT::PLUGIN_SYMBOL), nullptr);
  EXPECT_FALSE(library.hasSymbol("no_such_symbol"));
  EXPECT_THROW((void)library.getSymbol("no_such_symbol"), BT::RuntimeError);
  EXPECT_THROW(library.load(CANOPY_TEST_PLUGIN), BT::RuntimeError);  // already loaded
  EXPECT_EQ(BT::SharedLibrary::getOSName("foo"), "libfoo.so");
}

namespace {

// A directory of its own, removed with what the test put in it.
struct ScratchDirectory {
  std::string path;
  ScratchDirectory() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "canopy_plugin_XXXXXX").string();
    const char* made = mkdtemp(pattern.data());
    path = made != nullptr ? made : "";
  }
  ~ScratchDirectory() {
    if (!path.empty()) {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  }
};

// The end of the last loadable segment of the ELF file `path`: the size a
// copy must keep for dlopen() to map it without reading past its end.
uint64_t loadableEnd(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  ElfW(Ehdr) header{};
  in.read(reinterpret_cast<char*>(&header), sizeof(header));
  std::vector<ElfW(Phdr)> segments(header.e_phnum);
  in.seekg(static_cast<std::streamoff>(header.e_phoff));
  in.read(reinterpret_cast<char*>(segments.data()),
          static_cast<std::streamsize>(segments.size() * sizeof(ElfW(Phdr))));
  uint64_t end = 0;
  for (const auto& segment : segments) {
    if (segment.p_type == PT_LOAD && segment.p_filesz > 0) {
      end = std::max<uint64_t>(end, segment.p_offset + segment.p_filesz);
    }
  }
  return end;
}

std::string loadError(const std::string& path) {
  BT::BehaviorTreeFactory factory;
  const auto ids_before = factory.builders().size();
  try {
    factory.registerFromPlugin(path);
  } catch (const BT::RuntimeError& err) {
    EXPECT_EQ(factory.builders().size(), ids_before);
    return err.what();
  }
  return "no exception";
}

}  // namespace

// dlopen() of a FIFO waits for a writer that never comes (`canopy run
// --plugin` hung); a directory is refused with the same kind of message.
TEST(Plugin, AFifoOrADirectoryIsRefusedWithoutOpeningItAsALibrary) {
  const ScratchDirectory scratch;
  ASSERT_FALSE(scratch.path.empty());
  const std::string fifo = scratch.path + "/libfifo.so";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(loadError(fifo),
            "Could not load library: " + fifo + ": it is not a regular file");
  EXPECT_EQ(loadError(scratch.path),
            "Could not load library: " + scratch.path + ": it is a directory");
}

// A plugin cut short inside its loadable segments (a copy interrupted, a
// full disk) ended the program with SIGBUS in glibc's loader.
TEST(Plugin, ATruncatedLibraryIsRefusedWithItsSizes) {
  const ScratchDirectory scratch;
  ASSERT_FALSE(scratch.path.empty());
  const uint64_t end = loadableEnd(CANOPY_TEST_PLUGIN);
  ASSERT_GT(end, 4096u);
  std::ifstream in(CANOPY_TEST_PLUGIN, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                          std::istreambuf_iterator<char>());
  ASSERT_GE(bytes.size(), end);
  const auto cutTo = [&](uint64_t kept) {
    const std::string copy = scratch.path + "/libcut" + std::to_string(kept) + ".so";
    std::ofstream(copy, std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(kept));
    EXPECT_EQ(std::filesystem::file_size(copy), kept);
    return copy;
  };
  for (const uint64_t kept : {end - 1, end / 2}) {
    const std::string copy = cutTo(kept);
    const std::string what = loadError(copy);
    EXPECT_EQ(
        what.rfind("Could not load library: " + copy + ": the file is truncated (" +
                       std::to_string(kept) + " bytes; its loadable segments need " +
                       std::to_string(end) + ")",
                   0),
        0u)
        << what;
  }
  // Cut inside the table of program headers.
  const std::string copy = cutTo(100);
  EXPECT_EQ(loadError(copy),
            "Could not load library: " + copy +
                ": the file is truncated (100 bytes; its program headers "
                "lie past its end)");
}
