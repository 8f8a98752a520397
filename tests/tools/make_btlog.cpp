// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Writes the .btlog files the `canopy replay` tests read:
//   canopy_make_btlog <tree.xml> <output directory>
// * mission.btlog: the main tree of <tree.xml> ticked to the end by FileLogger2
//   on a ManualClock starting at the epoch, so every byte is reproducible;
// * truncated.btlog: mission.btlog cut inside the tree XML;
// * garbage.btlog: pseudo-random bytes;
// * bad_xml.btlog: a valid header around an unterminated XML document;
// * unknown_uid.btlog: the tree of mission.btlog and a record for UID 999;
// * nul_xml.btlog, bad_utf8_xml.btlog: a NUL byte, a broken UTF-8 sequence
//   in the tree's XML (not well formed);
// * control_ref, surrogate_ref, nonchar_ref.btlog: character references to
//   what is no XML character, and raw_control, raw_nonchar.btlog: the same
//   characters written raw; leading_zeros_ref.btlog: &#x0000000041; ('A');
// * doctype.btlog: the tree of mission.btlog after a DOCTYPE whose internal
//   subset holds a '>' (well formed: it is skipped);
// * repeated_attr.btlog: an element whose 20th attribute repeats its 2nd
//   (past the scanner's linear search, which gives way to a set);
// * many_doctypes.btlog: 300,000 DOCTYPEs before the tree (each one made the
//   scanner look for a '[' to the end of the text: minutes, now linear);
// * explicit_form.btlog: a node registered as "My Node", which the writer
//   stores as <Action ID="My Node">, logged by FileLogger2;
// * newline_ref.btlog: a name with &#10;, &#13;, &#9;, U+0085, U+2028 and a
//   backslash (replay printed them raw: a name could fake a transition line);
//   raw_whitespace.btlog: a raw newline, tab and CR LF in a name (spaces).
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <string>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/clock.h"
#include "behaviortree_cpp/loggers/bt_file_logger_v2.h"
#include "behaviortree_cpp/xml_parsing.h"

namespace {

void appendLittleEndian(std::string& out, uint64_t value, int bytes) {
  for (int i = 0; i < bytes; i++) {
    out.push_back(static_cast<char>((value >> (8 * i)) & 0xFF));
  }
}

// Header of docs/formats/btlog.md (magic, version, XML, T0 = 0).
std::string btlogHeader(const std::string& tree_xml) {
  std::string out = "BTCPP4-FileLogger2";
  out.push_back('\x01');
  appendLittleEndian(out, tree_xml.size(), 4);
  out += tree_xml;
  appendLittleEndian(out, 0, 8);
  return out;
}

// One 9-byte transition record.
std::string btlogRecord(uint64_t time_us, uint16_t uid, BT::NodeStatus status) {
  std::string out;
  appendLittleEndian(out, time_us, 6);
  appendLittleEndian(out, uid, 2);
  out.push_back(static_cast<char>(status));
  return out;
}

void writeFile(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!file) {
    throw BT::RuntimeError("cannot write ", path.string());
  }
}

std::string readFile(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(file)),
                     std::istreambuf_iterator<char>());
}

// Returns the XML the logger stored, for the hand-made files.
std::string writeMissionLog(const std::filesystem::path& tree_file,
                            const std::filesystem::path& out) {
  BT::BehaviorTreeFactory factory;
  factory.setClock(std::make_shared<BT::ManualClock>());
  BT::Tree tree = factory.createTreeFromFile(tree_file);
  {
    BT::FileLogger2 logger(tree, out);
    // Tree::sleep advances the manual clock by 10 ms per round; the Sleep
    // node's timer wakes the tree at exactly 1.5 s.
    tree.tickWhileRunning();
  }  // the logger's destructor writes the last records
  return BT::WriteTreeToXML(tree, true, true);
}

// A tree whose action has an ID no element can be named after.
void writeExplicitFormLog(const std::filesystem::path& out) {
  BT::BehaviorTreeFactory factory;
  factory.setClock(std::make_shared<BT::ManualClock>());
  factory.registerSimpleAction("My Node",
                               [](BT::TreeNode&) { return BT::NodeStatus::SUCCESS; });
  BT::Tree tree = factory.createTreeFromText(R"(
    <root BTCPP_format="4"><BehaviorTree ID="Main">
      <Sequence name="seq"><Action ID="My Node"/></Sequence>
    </BehaviorTree></root>)");
  BT::FileLogger2 logger(tree, out);
  tree.tickWhileRunning();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "Usage: " << argv[0] << " <tree.xml> <output directory>" << std::endl;
    return 1;
  }
  try {
    const std::filesystem::path dir = argv[2];
    std::filesystem::create_directories(dir);
    const std::string tree_xml = writeMissionLog(argv[1], dir / "mission.btlog");

    writeFile(dir / "truncated.btlog", readFile(dir / "mission.btlog").substr(0, 30));

    std::string garbage;
    uint32_t state = 12345;
    for (int i = 0; i < 4096; i++) {
      state = state * 1103515245u + 12345u;
      garbage.push_back(static_cast<char>(state >> 24));
    }
    writeFile(dir / "garbage.btlog", garbage);

    writeFile(
        dir / "bad_xml.btlog",
        btlogHeader("<root><BehaviorTree ID=\"A\"><Sequence _uid=\"1\" name=\"x\">") +
            btlogRecord(0, 1, BT::NodeStatus::RUNNING));

    // A one-node tree whose name is "x" followed by `name_tail`, and one record.
    const auto writeOneNode = [&dir](const char* file, const std::string& name_tail) {
      writeFile(dir / file,
                btlogHeader("<root><BehaviorTree ID=\"A\"><Sequence _uid=\"1\" name=\"x" +
                            name_tail + "\"/></BehaviorTree></root>") +
                    btlogRecord(0, 1, BT::NodeStatus::RUNNING));
    };
    writeOneNode("nul_xml.btlog", std::string(1, '\0'));
    writeOneNode("bad_utf8_xml.btlog", "\xC3\x28");
    // Character references XML has no character for (a control character,
    // a surrogate, U+FFFE), and such characters written raw: replay printed
    // them, or bytes that are not UTF-8. A reference with leading zeros is a
    // valid 'A'.
    writeOneNode("control_ref.btlog", "&#1;&#x1b;[31m");
    writeOneNode("surrogate_ref.btlog", "&#xD800;");
    writeOneNode("nonchar_ref.btlog", "&#xFFFE;");
    writeOneNode("raw_control.btlog", "\x1b[31m");
    writeOneNode("raw_nonchar.btlog", "\xEF\xBF\xBE");
    writeOneNode("leading_zeros_ref.btlog", "&#x0000000041;");
    writeOneNode("newline_ref.btlog", "&#10;[9.999]: fake&#13;&#9;&#x85;&#x2028;\\");
    writeOneNode("raw_whitespace.btlog", "a\n\tb\r\nc");
    writeExplicitFormLog(dir / "explicit_form.btlog");
    writeFile(dir / "doctype.btlog",
              btlogHeader("<!DOCTYPE root [ <!ELEMENT root ANY> ]>\n" + tree_xml) +
                  btlogRecord(0, 1, BT::NodeStatus::RUNNING));

    std::string many = "<root><BehaviorTree ID=\"A\"><Sequence _uid=\"1\" name=\"x\"";
    for (int i = 0; i < 18; i++) {
      many += " a" + std::to_string(i) + "=\"v\"";
    }
    many += " name=\"again\"/></BehaviorTree></root>";
    writeFile(dir / "repeated_attr.btlog",
              btlogHeader(many) + btlogRecord(0, 1, BT::NodeStatus::RUNNING));

    std::string doctypes;
    for (int i = 0; i < 300000; i++) {
      doctypes += "<!DOCTYPE a>";
    }
    writeFile(dir / "many_doctypes.btlog",
              btlogHeader(doctypes + tree_xml) + btlogRecord(0, 1, BT::NodeStatus::RUNNING));

    writeFile(dir / "unknown_uid.btlog",
              btlogHeader(tree_xml) + btlogRecord(0, 1, BT::NodeStatus::RUNNING) +
                  btlogRecord(10, 999, BT::NodeStatus::SUCCESS));
  } catch (const std::exception& error) {
    std::cerr << "canopy_make_btlog: " << error.what() << std::endl;
    return 1;
  }
  return 0;
}
