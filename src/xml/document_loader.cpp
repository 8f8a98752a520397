// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Loading documents: syntax, <include> (relative to the including file,
// cycles detected), verification, TreeNodesModel, and the registration of
// every <BehaviorTree>. A load call is all-or-nothing: trees are registered
// only when the document and all its includes are valid.
#include <sys/stat.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <new>
#include <optional>
#include <string_view>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "behaviortree_cpp/tree_node.h"
#include "xml/parser_state.h"
#include "xml/verify.h"
#include "util/read_file.h"
#include "util/strings.h"
#include "xml/xml_location.h"

namespace BT::detail {

namespace {

struct DefinedTree {
  std::string id;
  TreeDefinition definition;
  int line;
};

// Larger files are refused (readFile).
constexpr size_t kMaxXmlFileBytes = size_t(256) << 20;
// Deeper chains of <include> are refused: each level is a recursion of
// loadInto, and thousands of them overflowed the stack. Real trees include
// a few levels; 256 is the limit of element nesting too.
constexpr size_t kMaxIncludeDepth = 256;

// A file of the include chain: what identifies it, and how messages name it.
struct OpenFile {
  std::string identity;
  std::string shown;
};

// One file has one identity however it is reached: its device and inode (a
// hard link, a bind mount or a symbolic link give another path to the same
// file), or its canonical path when it cannot be examined.
std::string fileIdentity(const std::filesystem::path& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0) {
    return StrCat("inode ", std::to_string(info.st_dev), ":",
                  std::to_string(info.st_ino));
  }
  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, ec);
  return (ec ? path : canonical).native();
}

// How a message names an included file: without "dir/../" steps, unless
// they matter ("link/../x.xml" with link a symbolic link to a directory is
// not "x.xml": the system follows the link first), then by its real path.
std::string shownName(const std::filesystem::path& path) {
  const std::filesystem::path normal = path.lexically_normal();
  if (normal == path) {
    return normal.string();
  }
  // Resolved as far as the files exist: also right for a missing file.
  std::error_code ec;
  const std::filesystem::path real = std::filesystem::weakly_canonical(path, ec);
  if (ec) {
    return normal.string();
  }
  const std::filesystem::path real_normal = std::filesystem::weakly_canonical(normal, ec);
  return !ec && real_normal == real ? normal.string() : real.string();
}

// Everything one load call collects before committing it to the state.
struct Batch {
  std::list<LoadedDocument> documents;
  // The files being loaded, each included by the one before it.
  std::vector<OpenFile> include_stack;
  // Every file this call has loaded, by identity (fileIdentity): a file
  // reached again through another include (a diamond, the same include
  // written twice, a link to it) is not loaded a second time. A hash set,
  // so that a document with thousands of includes is not quadratic.
  std::unordered_set<std::string> loaded_files;
  std::vector<DefinedTree> trees;
  // trees[i].id -> i, so that the duplicate test is not quadratic.
  std::unordered_map<std::string, size_t> tree_index;
  std::unordered_map<std::string, SubtreeModel> models;
  int anonymous_count = 0;
};

[[noreturn]] void fail(const LoadedDocument& doc, int line, std::string_view message,
                       std::string_view tree = {}) {
  throw RuntimeError(locatedMessage({doc.file, line, tree, {}}, message));
}

std::string withProblem(std::string message, const std::string& problem) {
  if (!problem.empty()) {
    StrAppend(message, ": ", problem);
  }
  return message;
}

std::string readFile(const std::filesystem::path& path) {
  std::string problem;
  std::optional<std::string> text = detail::tryReadFile(path, kMaxXmlFileBytes, problem);
  if (!text) {
    throw RuntimeError(
        withProblem(StrCat("Cannot open the XML file '", path.string(), "'"), problem));
  }
  return std::move(*text);
}

void parseText(LoadedDocument& doc, const std::string& text) {
  if (!doc.doc.parse(text)) {
    fail(doc, doc.doc.errorLine(), StrCat("Error parsing the XML: ", doc.doc.error()));
  }
}

NodeTypeLookup lookupFor(const BehaviorTreeFactory& factory) {
  NodeTypeLookup lookup;
  lookup.type_of = [&factory](const std::string& id) -> std::optional<NodeType> {
    auto it = factory.manifests().find(id);
    if (it == factory.manifests().end()) {
      return std::nullopt;
    }
    return it->second.type;
  };
  lookup.all_ids = [&factory] {
    std::vector<std::string_view> ids;
    for (const auto& [id, manifest] : factory.manifests()) {
      ids.emplace_back(id);
    }
    std::sort(ids.begin(), ids.end());  // deterministic suggestion on ties
    return ids;
  };
  return lookup;
}

// Models of one SubTree ID merge, port by port, the last one read winning
// (4.x keys them by name). A list held a repeated port twice: the first
// default was written by WriteTreeToXML, the last one used, and a port
// without a default followed by one with it was refused as not remapped.
// A port is added before its index entry, and taken back if that fails
// (out of memory): indexed first, a failed append left the index naming a
// port that did not exist.
void mergePortModel(SubtreeModel& model, SubtreePortModel&& port) {
  if (const auto known = model.port_index.find(port.name);
      known != model.port_index.end()) {
    model.ports[known->second] = std::move(port);
    return;
  }
  model.ports.push_back(std::move(port));
  try {
    model.port_index.emplace(model.ports.back().name, model.ports.size() - 1);
  } catch (...) {
    model.ports.pop_back();
    throw;
  }
}

void readSubtreeModels(const LoadedDocument& doc, const XmlElement* models,
                       Batch& batch) {
  for (auto model = models->firstChild("SubTree"); model != nullptr;
       model = model->nextSibling("SubTree")) {
    const char* id = model->attribute("ID");
    if (id == nullptr) {
      fail(doc, model->line(),
           "Missing attribute 'ID' in SubTree element within TreeNodesModel");
    }
    if (std::string_view(id) == "SubTree") {
      continue;  // the model of the SubTree node itself (WriteTreeToXML writes it)
    }
    SubtreeModel& result = batch.models[id];
    for (auto port = model->firstChild(); port != nullptr;
         port = port->nextSibling()) {
      const std::string_view kind = port->name();
      SubtreePortModel port_model;
      if (kind == "input_port") {
        port_model.direction = PortDirection::INPUT;
      } else if (kind == "output_port") {
        port_model.direction = PortDirection::OUTPUT;
      } else if (kind == "inout_port") {
        port_model.direction = PortDirection::INOUT;
      } else {
        continue;
      }
      const char* name = port->attribute("name");
      if (name == nullptr) {
        fail(doc, port->line(), "Missing attribute [name] in port (SubTree model)");
      }
      const std::string_view name_view = name;
      if (name_view.empty() || (name_view.front() >= '0' && name_view.front() <= '9') ||
          findForbiddenChar(name_view) != '\0') {
        fail(doc, port->line(), StrCat("Invalid port name '", name_view, "' in the model of SubTree '", id, "'"));
      }
      if (IsReservedAttribute(name_view)) {
        fail(doc, port->line(),
             StrCat("Port name '", name_view, "' is a reserved attribute name"));
      }
      port_model.name = name;
      if (const char* def = port->attribute("default")) {
        port_model.default_value = def;
      }
      if (const char* description = port->attribute("description")) {
        port_model.description = description;
      }
      mergePortModel(result, std::move(port_model));
    }
  }
}

void loadInto(ParserState& state, Batch& batch, LoadedDocument& doc, bool add_includes,
              LoadResult* top);

void processInclude(ParserState& state, Batch& batch, const LoadedDocument& doc,
                    const XmlElement* include) {
  const char* path_attr = include->attribute("path");
  if (path_attr == nullptr) {
    fail(doc, include->line(), "Invalid <include> tag: missing 'path' attribute");
  }
  std::filesystem::path path(path_attr);
  if (include->attribute("ros_pkg") != nullptr) {
    if (!path.is_absolute()) {
      fail(doc, include->line(),
           "Using attribute [ros_pkg] in <include>, but this library was compiled without ROS "
           "support. Recompile the BehaviorTree.CPP using catkin");
    }
    // 05 §2: an absolute path wins, with a warning (on stdout, as 4.x's).
    std::cout << "Warning: " << doc.file << ":" << include->line()
              << ": <include> has an absolute path: its ros_pkg attribute is ignored"
              << std::endl;
  }
  if (path.is_relative()) {
    path = doc.directory / path;
  }
  const std::string key = fileIdentity(path);
  // Messages name the file without "dir/../" steps, the file's own and this one's.
  std::string shown_name = shownName(path);
  const auto open =
      std::find_if(batch.include_stack.begin(), batch.include_stack.end(),
                   [&](const OpenFile& file) { return file.identity == key; });
  if (open != batch.include_stack.end()) {
    std::string chain;
    for (auto file = open; file != batch.include_stack.end(); ++file) {
      StrAppend(chain, file->shown, " -> ");
    }
    chain += shown_name;
    fail(doc, include->line(), StrCat("<include> cycle detected: ", chain));
  }
  if (batch.loaded_files.count(key) != 0) {
    return;  // its trees are already defined by this load (4.10 loads it again, same result)
  }
  if (batch.include_stack.size() >= kMaxIncludeDepth) {
    fail(doc, include->line(),
         StrCat("<include> nested too deeply: more than ", std::to_string(kMaxIncludeDepth),
                " files, each included by the previous one"));
  }
  std::string problem;
  // An include names a file of trees. A named pipe nobody writes to blocked
  // the load for ever in open(), and a device is no tree file either; the
  // top-level file may be a pipe (the caller chose it, as `cat` would read
  // it), an included one is refused.
  std::error_code status_error;
  const auto type = std::filesystem::status(path, status_error).type();
  if (!status_error && type != std::filesystem::file_type::regular &&
      type != std::filesystem::file_type::directory) {
    fail(doc, include->line(),
         StrCat("Cannot open the included file '", shown_name,
                "': it is not a regular file (a pipe, a socket or a device)"));
  }
  std::optional<std::string> text = detail::tryReadFile(path, kMaxXmlFileBytes, problem);
  if (!text) {
    fail(doc, include->line(),
         withProblem(StrCat("Cannot open the included file '", shown_name, "'"), problem));
  }
  batch.loaded_files.insert(key);
  LoadedDocument& included = batch.documents.emplace_back();
  included.file = shown_name;
  included.directory = path.parent_path();
  parseText(included, *text);
  batch.include_stack.push_back({key, std::move(shown_name)});
  loadInto(state, batch, included, true, nullptr);
  batch.include_stack.pop_back();
}

// Two copies of one tree written per subtree instance: the same elements
// and attributes in the same order, but for the per-instance `_uid` and
// `_fullpath`. (Nesting is bounded by the parser's depth limit.)
bool sameInstanceCopy(const XmlElement& a, const XmlElement& b) {
  if (a.name() != b.name()) {
    return false;
  }
  const auto significant = [](const XmlElement& element) {
    std::vector<const XmlAttribute*> kept;
    for (const XmlAttribute& attr : element.attributes()) {
      if (attr.name != "_uid" && attr.name != "_fullpath") {
        kept.push_back(&attr);
      }
    }
    return kept;
  };
  const auto a_attrs = significant(a);
  const auto b_attrs = significant(b);
  if (a_attrs.size() != b_attrs.size()) {
    return false;
  }
  for (size_t i = 0; i < a_attrs.size(); i++) {
    if (a_attrs[i]->name != b_attrs[i]->name ||
        std::string_view(a_attrs[i]->value) != std::string_view(b_attrs[i]->value)) {
      return false;
    }
  }
  const XmlElement* a_child = a.firstChild();
  const XmlElement* b_child = b.firstChild();
  for (; a_child != nullptr && b_child != nullptr;
       a_child = a_child->nextSibling(), b_child = b_child->nextSibling()) {
    if (!sameInstanceCopy(*a_child, *b_child)) {
      return false;
    }
  }
  return a_child == nullptr && b_child == nullptr;
}

void loadInto(ParserState& state, Batch& batch, LoadedDocument& doc, bool add_includes,
              LoadResult* top) {
  const XmlElement* root = doc.doc.root();
  if (root == nullptr) {
    fail(doc, 1, "Invalid XML: missing root element");
  }
  if (std::string_view(root->name()) != "root") {
    fail(doc, root->line(), "The XML must have a root node called <root>");
  }
  if (root->attribute("BTCPP_format") == nullptr) {
    // 4.x prints a warning on stdout and reads the document anyway (05 §1).
    std::cout << "Warning: " << doc.file << ":" << root->line()
              << ": <root> has no BTCPP_format attribute; the document is read as "
                 "BTCPP_format=\"4\""
              << std::endl;
  }
  if (top != nullptr) {
    top->file = doc.file;
    top->root_line = root->line();
    if (const char* main = root->attribute("main_tree_to_execute")) {
      top->main_tree_to_execute = main;
      top->main_tree_file = doc.file;
      top->main_tree_line = root->line();
    }
  }
  if (add_includes) {
    for (auto include = root->firstChild("include"); include != nullptr;
         include = include->nextSibling("include")) {
      processInclude(state, batch, doc, include);
    }
  }

  int models_count = 0;
  for (auto models = root->firstChild("TreeNodesModel"); models != nullptr;
       models = models->nextSibling("TreeNodesModel")) {
    if (++models_count > 1) {
      fail(doc, models->line(), "Only a single node <TreeNodesModel> is supported");
    }
    readSubtreeModels(doc, models, batch);
  }

  int tree_count = 0;
  for (auto tree = root->firstChild("BehaviorTree"); tree != nullptr;
       tree = tree->nextSibling("BehaviorTree")) {
    tree_count++;
  }
  const NodeTypeLookup lookup = lookupFor(*state.factory);
  for (auto tree = root->firstChild("BehaviorTree"); tree != nullptr;
       tree = tree->nextSibling("BehaviorTree")) {
    const char* id_attr = tree->attribute("ID");
    std::string id = id_attr != nullptr ? id_attr : "";
    if (id.empty()) {
      if (tree_count > 1) {
        fail(doc, tree->line(), "The tag <BehaviorTree> must have the attribute [ID]");
      }
      id = "BehaviorTree_" + std::to_string(state.anonymous_count + batch.anonymous_count++);
    }
    bool instance_copy = false;
    if (auto found = batch.tree_index.find(id); found != batch.tree_index.end()) {
      const DefinedTree& defined = batch.trees[found->second];
      // WriteTreeToXML writes one <BehaviorTree> per subtree *instance*,
      // each marked with `_fullpath`, in one document: the later copies of
      // one definition are skipped, so that its output loads back as the
      // same tree. In two files they are two definitions: an error.
      if (tree->attribute("_fullpath") != nullptr &&
          defined.definition.element->attribute("_fullpath") != nullptr &&
          defined.definition.document == &doc) {
        // Skipped only when it is a copy: an edited one was silently
        // replaced by the first (its instance then ran the other tree).
        if (!sameInstanceCopy(*tree, *defined.definition.element)) {
          fail(doc, tree->line(),
               StrCat("<BehaviorTree ID=\"", shownInMessage(id), "\" _fullpath=\"",
                      shownInMessage(tree->attribute("_fullpath")),
                      "\"> differs from the copy at line ", std::to_string(defined.line),
                      ": the copies of one tree per subtree instance (as WriteTreeToXML writes "
                      "them) must be identical but for _uid and _fullpath"),
               id);
        }
        instance_copy = true;
      } else {
        fail(doc, tree->line(),
             StrCat("Duplicate <BehaviorTree ID=\"", id, "\">: it is already defined at ",
                    defined.definition.document->file, ":", std::to_string(defined.line),
                    " (in the same document or its includes)"),
             id);
      }
    }
    if (instance_copy) {
      continue;
    }
    verifyTree(tree, id, doc.file, lookup);
    batch.tree_index.emplace(id, batch.trees.size());
    batch.trees.push_back({id, {tree, &doc}, tree->line()});
    if (top != nullptr) {
      top->tree_ids.push_back(id);
      if (id_attr != nullptr && *id_attr != '\0') {
        top->named_trees++;
      }
    }
  }
}

}  // namespace

LoadResult loadDocument(ParserState& state, const std::string& text,
                        const std::filesystem::path* path, bool add_includes) {
  Batch batch;
  LoadedDocument& doc = batch.documents.emplace_back();
  std::string file_text;
  if (path != nullptr) {
    doc.file = path->string();
    std::error_code ec;
    const auto absolute = std::filesystem::absolute(*path, ec);
    doc.directory = (ec ? *path : absolute).parent_path();
    file_text = readFile(*path);
    batch.include_stack.push_back({fileIdentity(*path), doc.file});
    batch.loaded_files.insert(batch.include_stack.back().identity);
  } else {
    doc.file = std::string(kTextDocumentName);
    std::error_code ec;
    doc.directory = std::filesystem::current_path(ec);
  }
  parseText(doc, path != nullptr ? file_text : text);

  LoadResult result;
  loadInto(state, batch, doc, add_includes, &result);

  // Commit: everything was valid. What allocates is prepared first, away
  // from the state, which then changes only by steps that cannot throw: a
  // load that fails (out of memory) leaves the factory as it was. Changed
  // one tree at a time, it left trees registered whose document the failure
  // freed (a later build read freed memory).
  const XmlElement* root = doc.doc.root();
  std::optional<std::string> first_main_tree;
  std::string first_main_tree_file;
  if (!state.first_main_tree) {
    const char* main = root->attribute("main_tree_to_execute");
    first_main_tree.emplace(main != nullptr ? main : "");
    first_main_tree_file = doc.file;
  }
  // The new IDs' map nodes, moved into the state below without allocating.
  std::map<std::string, TreeDefinition> added_trees;
  for (const DefinedTree& defined : batch.trees) {
    if (state.trees.count(defined.id) == 0) {
      result.new_ids.push_back(defined.id);
      added_trees.emplace(defined.id, defined.definition);
    }
  }
  // Each model merged into a copy of the one registered under its ID.
  std::unordered_map<std::string, SubtreeModel> merged_models;
  for (auto& [id, model] : batch.models) {
    const auto registered = state.subtree_models.find(id);
    SubtreeModel merged =
        registered != state.subtree_models.end() ? registered->second : SubtreeModel{};
    for (SubtreePortModel& port : model.ports) {
      mergePortModel(merged, std::move(port));
    }
    merged_models.emplace(id, std::move(merged));
  }
  // No rehash (an allocation) when the new models' nodes go in below; only
  // when there are new IDs (libstdc++'s reserve may also shrink the table).
  const size_t new_models = static_cast<size_t>(std::count_if(
      merged_models.begin(), merged_models.end(),
      [&](const auto& model) { return state.subtree_models.count(model.first) == 0; }));
  if (new_models > 0) {
    state.subtree_models.reserve(state.subtree_models.size() + new_models);
  }

  // From here on nothing throws.
  for (const DefinedTree& defined : batch.trees) {
    if (const auto registered = state.trees.find(defined.id);
        registered != state.trees.end()) {
      registered->second = defined.definition;
      state.drop_pending = true;  // its document may have no tree left
    }
  }
  // One document with a tree is used; of several (includes) or one without
  // a tree, one may be unused.
  if (batch.trees.empty() || batch.documents.size() > 1) {
    state.drop_pending = true;
  }
  while (!added_trees.empty()) {
    state.trees.insert(added_trees.extract(added_trees.begin()));
  }
  while (!merged_models.empty()) {
    auto node = merged_models.extract(merged_models.begin());
    if (const auto registered = state.subtree_models.find(node.key());
        registered != state.subtree_models.end()) {
      static_assert(std::is_nothrow_move_assignable_v<SubtreeModel>);
      registered->second = std::move(node.mapped());
    } else {
      state.subtree_models.insert(std::move(node));
    }
  }
  if (first_main_tree) {
    state.first_main_tree = std::move(first_main_tree);
    state.first_main_tree_file = std::move(first_main_tree_file);
    state.first_main_tree_line = root->line();
  }
  state.anonymous_count += batch.anonymous_count;
  state.documents.splice(state.documents.end(), batch.documents);
  dropUnusedDocuments(state);
  return result;
}

void dropUnusedDocuments(ParserState& state) {
  if (state.builds_in_progress > 0 || !state.drop_pending) {
    return;
  }
  // Only memory is at stake: out of memory, the documents stay until a
  // later call frees them (a committed load must not report a failure).
  try {
    std::unordered_set<const LoadedDocument*> used;
    for (const auto& [id, definition] : state.trees) {
      used.insert(definition.document);
    }
    state.documents.remove_if(
        [&used](const LoadedDocument& doc) { return used.count(&doc) == 0; });
    state.drop_pending = false;
  } catch (const std::bad_alloc&) {
  }
}

}  // namespace BT::detail
