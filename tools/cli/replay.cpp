// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// `canopy replay <file.btlog>`: prints the nodes a FileLogger2 log describes
// and its transitions in time order, as text (docs/formats/btlog.md).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <iostream>
#include <map>
#include <new>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "behaviortree_cpp/basic_types.h"
#include "behaviortree_cpp/exceptions.h"
#include "behaviortree_cpp/loggers/btlog_reader.h"
#include "cli_helpers.h"
#include "xml_scan.h"

namespace BT::cli {

namespace {

struct LoggedNode {
  std::string id;    // registration ID
  std::string name;  // the name attribute, else the ID
  std::string path;  // _fullpath, else the name
  std::string type;  // Action, Condition, Control, Decorator, SubTree or "?"
};

struct LoggedTree {
  std::string main_tree;
  std::map<uint16_t, LoggedNode> nodes;  // by UID
};

void printUsage(const std::string& program) {
  std::cout
      << "Usage: " << program << " <file.btlog> [OPTIONS]\n"
      << "Prints the nodes of a FileLogger2 log and its transitions in time order.\n"
      << "\n"
      << "Options:\n"
      << "  --transitions-only  print only the transition lines\n"
      << "  -h, --help          print this help and exit\n";
}

uint16_t parseUid(const std::string& text, int line) {
  uint32_t value = 0;
  for (char c : text) {
    if (c < '0' || c > '9' || value > 0xFFFF) {
      value = 0x10000;
      break;
    }
    value = value * 10 + static_cast<uint32_t>(c - '0');
  }
  if (text.empty() || value > 0xFFFF) {
    throw RuntimeError("line ", std::to_string(line), ": bad _uid \"", text, "\"");
  }
  return static_cast<uint16_t>(value);
}

// TreeNode::fullPath() of a logged node: the subtree instance path (the
// `_fullpath` of its <BehaviorTree>, `prefix`), '/', its name, and "::<uid>"
// when the name is the registration ID. A SubTree node carries its own
// `_fullpath`.
std::string nodePath(const ScannedElement& element, const LoggedNode& node, uint16_t uid,
                     const std::string* prefix) {
  if (element.name == "SubTree") {
    if (const std::string* path = element.attribute("_fullpath")) {
      return *path;
    }
  }
  std::string path =
      prefix != nullptr && !prefix->empty() ? *prefix + "/" + node.name : node.name;
  if (node.name == node.id) {
    path += "::" + std::to_string(uid);
  }
  return path;
}

// `text` for a terminal line: a control character decoded from the log's
// XML (`name="a&#10;[9.999]: fake"`, the scanner refuses the raw bytes but
// not a character reference), C0 or C1 (U+0085 is a line break and U+009B
// starts an escape sequence on some terminals), or a line or paragraph
// separator, is written as an escape, so no name can start a line of its
// own or rewrite one; a backslash is doubled, so that an escape is told
// from a name's own text.
std::string printable(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); i++) {
    const auto byte = static_cast<unsigned char>(text[i]);
    const auto next = [&](std::size_t k) {
      return i + k < text.size() ? static_cast<unsigned char>(text[i + k]) : 0;
    };
    char escape[16];
    if (byte == '\\') {
      out += "\\\\";
    } else if (byte == '\n') {
      out += "\\n";
    } else if (byte == '\r') {
      out += "\\r";
    } else if (byte == '\t') {
      out += "\\t";
    } else if (byte < 0x20 || byte == 0x7F) {
      std::snprintf(escape, sizeof(escape), "\\x%02x", byte);
      out += escape;
    } else if (byte == 0xC2 && next(1) >= 0x80 && next(1) <= 0x9F) {
      std::snprintf(escape, sizeof(escape), "\\u%04x", next(1));
      out += escape;
      i += 1;
    } else if (byte == 0xE2 && next(1) == 0x80 && (next(2) == 0xA8 || next(2) == 0xA9)) {
      std::snprintf(escape, sizeof(escape), "\\u20%02x", next(2) - 0x80);
      out += escape;
      i += 2;
    } else {
      out += text[i];
    }
  }
  return out;
}

// WriteTreeToXML's explicit form, <Action ID="My Node">, for an ID that is
// no plain element name (or is a category's): the element names the type.
bool isExplicitForm(const ScannedElement& element) {
  static const char* const kCategories[] = {"Action", "Condition", "Control",
                                            "Decorator"};
  return element.attribute("ID") != nullptr &&
         std::any_of(std::begin(kCategories), std::end(kCategories),
                     [&](const char* category) { return element.name == category; });
}

// Node type by registration ID, from the <TreeNodesModel> entries.
std::map<std::string, std::string> modelTypes(
    const std::vector<ScannedElement>& elements) {
  std::map<std::string, std::string> types;
  for (const ScannedElement& element : elements) {
    const std::string* id = element.attribute("ID");
    if (id != nullptr && element.parent >= 0 &&
        elements[static_cast<std::size_t>(element.parent)].name == "TreeNodesModel") {
      types[*id] = element.name;
    }
  }
  return types;
}

// main_tree_to_execute, else the ID of the first <BehaviorTree>.
std::string mainTreeId(const std::vector<ScannedElement>& elements) {
  if (const std::string* main = elements.front().attribute("main_tree_to_execute")) {
    return *main;
  }
  for (const ScannedElement& element : elements) {
    const std::string* id = element.attribute("ID");
    if (id != nullptr && element.name == "BehaviorTree") {
      return *id;
    }
  }
  return {};
}

// Reads the nodes of WriteTreeToXML(tree, true, true): elements carrying a
// `_uid`, typed by the <TreeNodesModel> entries. Throws RuntimeError.
LoggedTree readLoggedTree(const std::string& tree_xml) {
  const std::vector<ScannedElement> elements = scanXmlElements(tree_xml);
  if (elements.front().name != "root") {
    throw RuntimeError("line 1: the document element is not <root>");
  }
  LoggedTree tree;
  tree.main_tree = printable(mainTreeId(elements));
  const std::map<std::string, std::string> types = modelTypes(elements);
  // prefix[i]: the `_fullpath` of the <BehaviorTree> around element i, or
  // null (parents come before their children). Looked up once per tree: a
  // tree element with 40,000 attributes made a lookup per node quadratic.
  std::vector<const std::string*> prefix(elements.size(), nullptr);
  for (std::size_t i = 0; i < elements.size(); i++) {
    const ScannedElement& element = elements[i];
    if (element.name == "BehaviorTree") {
      prefix[i] = element.attribute("_fullpath");
    } else if (element.parent >= 0) {
      prefix[i] = prefix[static_cast<std::size_t>(element.parent)];
    }
    const std::string* uid_text = element.attribute("_uid");
    if (uid_text == nullptr) {
      continue;
    }
    const uint16_t uid = parseUid(*uid_text, element.line);
    LoggedNode node;
    const std::string* id = element.attribute("ID");
    const bool subtree = element.name == "SubTree";
    const bool explicit_form = !subtree && isExplicitForm(element);
    node.id = (subtree || explicit_form) && id != nullptr ? *id : element.name;
    const std::string* name = element.attribute("name");
    node.name = name != nullptr ? *name : node.id;
    node.path = nodePath(element, node, uid, prefix[i]);
    const auto type = types.find(node.id);
    node.type = subtree               ? "SubTree"
                : type != types.end() ? type->second
                : explicit_form       ? element.name
                                      : "?";
    for (std::string* field : {&node.id, &node.name, &node.path, &node.type}) {
      *field = printable(*field);
    }
    if (!tree.nodes.emplace(uid, std::move(node)).second) {
      throw RuntimeError("line ", std::to_string(element.line), ": _uid ", *uid_text,
                         " used twice");
    }
  }
  return tree;
}

// "[1.500]": seconds with 3 decimals, rounded to the millisecond.
std::string formatTime(uint64_t time_us) {
  const uint64_t ms = (time_us + 500) / 1000;
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "[%llu.%03llu]",
                static_cast<unsigned long long>(ms / 1000),
                static_cast<unsigned long long>(ms % 1000));
  return buffer;
}

void printNodes(const std::string& file, const LoggedTree& tree,
                std::size_t transitions) {
  std::cout << file << ": tree '" << tree.main_tree << "', " << tree.nodes.size()
            << " nodes, " << transitions << " transitions\n";
  for (const auto& [uid, node] : tree.nodes) {
    char uid_column[16];
    std::snprintf(uid_column, sizeof(uid_column), "%5u", static_cast<unsigned>(uid));
    std::string type = node.type;
    type.resize(std::max<std::size_t>(type.size(), 9), ' ');
    std::cout << uid_column << "  " << type << "  " << node.path << " (" << node.id
              << ")\n";
  }
  std::cout << "\n";
}

// Takes the transitions by value: it sorts them.
void printTransitions(const LoggedTree& tree,
                      std::vector<BtLog::Transition> transitions) {
  // Records of nodes ticked by other threads may be slightly out of order.
  std::stable_sort(transitions.begin(), transitions.end(),
                   [](const BtLog::Transition& a, const BtLog::Transition& b) {
                     return a.time_us < b.time_us;
                   });
  std::map<uint16_t, NodeStatus> status;  // every node starts IDLE
  for (const BtLog::Transition& transition : transitions) {
    const NodeStatus previous =
        status.count(transition.uid) != 0 ? status[transition.uid] : NodeStatus::IDLE;
    status[transition.uid] = transition.status;
    std::cout << formatTime(transition.time_us) << ": "
              << tree.nodes.at(transition.uid).name << " " << toStr(previous) << " -> "
              << toStr(transition.status) << "\n";
  }
  std::cout << std::flush;
}

// Fills `file` and `transitions_only`; returns the exit code when the
// command line says to stop.
std::optional<int> parseOptions(const std::string& program, const Args& args,
                                std::string& file, bool& transitions_only) {
  bool have_file = false;
  for (const std::string& arg : args) {
    if (arg == "--transitions-only") {
      transitions_only = true;
    } else if (isHelpOption(arg)) {
      printUsage(program);
      return kExitOk;
    } else if (!arg.empty() && arg[0] == '-') {
      reportUnknownOption(arg);
      printUsage(program);
      return kExitFailure;
    } else if (have_file) {
      std::cerr << "Error: only one log can be replayed, got '" << file << "' and '"
                << arg << "'" << std::endl;
      return kExitFailure;
    } else {
      file = arg;
      have_file = true;
    }
  }
  if (!have_file) {
    std::cerr << "Error: missing the .btlog file" << std::endl;
    printUsage(program);
    return kExitFailure;
  }
  return std::nullopt;
}

// Reads and checks the whole log before printing anything. Throws RuntimeError.
void replay(const std::string& file, bool transitions_only) {
  BtLog log;
  try {
    log = ReadBtLog(file);
  } catch (const BehaviorTreeException&) {
    throw;  // already names the file
  } catch (const std::exception& error) {
    throw RuntimeError("Cannot read the .btlog file ", file, ": ", error.what());
  }
  LoggedTree tree;
  try {
    tree = readLoggedTree(log.tree_xml);
  } catch (const std::bad_alloc&) {
    throw;  // out of memory says nothing of the file
  } catch (const std::exception& error) {
    throw RuntimeError("Invalid .btlog file ", file, ": tree XML ", error.what());
  }
  for (std::size_t i = 0; i < log.transitions.size(); i++) {
    if (tree.nodes.count(log.transitions[i].uid) == 0) {
      throw RuntimeError("Invalid .btlog file ", file, ": transition ", std::to_string(i),
                         " refers to the unknown node UID ",
                         std::to_string(log.transitions[i].uid));
    }
  }
  if (!transitions_only) {
    printNodes(file, tree, log.transitions.size());
  }
  printTransitions(tree, std::move(log.transitions));
}

}  // namespace

int runReplay(const std::string& program, const Args& args) {
  std::string file;
  bool transitions_only = false;
  if (const std::optional<int> exit_code =
          parseOptions(program, args, file, transitions_only)) {
    return *exit_code;
  }
  try {
    replay(file, transitions_only);
  } catch (const std::exception& error) {
    std::cerr << "Error: " << error.what() << std::endl;
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace BT::cli
