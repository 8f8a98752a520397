// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "xml/verify.h"

#include <cstring>

#include "util/name_cache.h"
#include "util/strings.h"
#include "xml/xml_location.h"

namespace BT::detail {

namespace {

constexpr int kMaxDepth = 256;

int countChildElements(const XmlElement* element) {
  int count = 0;
  for (auto child = element->firstChild(); child != nullptr;
       child = child->nextSibling()) {
    count++;
  }
  return count;
}

// The first control character of an instance name (tab, CR and LF are
// allowed), or NUL.
char instanceNameControl(std::string_view name) {
  for (const char c : name) {
    const auto byte = static_cast<unsigned char>(c);
    if ((byte < 32 && c != '\t' && c != '\n' && c != '\r') || byte == 127) {
      return c;
    }
  }
  return '\0';
}

class Verifier {
 public:
  Verifier(std::string_view file, const std::string& tree_id, const NodeTypeLookup& lookup)
      : file_(file), tree_id_(tree_id), lookup_(lookup) {}

  [[noreturn]] void fail(const XmlElement* element, std::string_view message,
                         std::string_view node = {}, std::string_view hint = {}) const {
    throw RuntimeError(locatedMessage({file_, element->line(), tree_id_, node},
                                      message, hint));
  }

  void checkModelName(const XmlElement* element, std::string_view name, bool name_ok) const {
    if (!name_ok) {
      fail(element, modelNameError(name));
    }
  }

  void check(const XmlElement* element, int depth) const {
    if (depth > kMaxDepth) {
      fail(element,
           "Maximum XML nesting depth exceeded (limit: 256). The XML is too deeply nested.");
    }
    const std::string_view element_name = element->name();
    const bool explicit_form = isExplicitCategory(element_name);
    const char* id_attr = element->attribute("ID");
    if (explicit_form && (id_attr == nullptr || id_attr[0] == '\0')) {
      fail(element, StrCat("The tag <", element_name, "> must have the attribute [ID]"));
    }
    const std::string_view id = explicit_form ? std::string_view(id_attr) : element_name;
    const char* name_attr = element->attribute("name");
    // The node a message names: its instance name if it has one (the
    // element's ID says nothing about which of several Sequences it is).
    // Only measured when a message needs it: this runs for every element.
    const auto node = [name_attr, id] {
      return name_attr != nullptr && name_attr[0] != '\0' ? std::string_view(name_attr) : id;
    };
    const int children = countChildElements(element);
    const Known& known = knownAbout(id);
    if (element_name == "SubTree") {
      if (children > 0) {
        fail(element, StrCat("<SubTree> with ID '", id, "' should not have any child"), node());
      }
      if (known.type) {
        fail(element,
             "The attribute [ID] of tag <SubTree> must not use the name of a registered Node",
             node());
      }
      checkModelName(element, id, known.name_ok);
      return;
    }
    if (!explicit_form) {
      checkModelName(element, id, known.name_ok);
    }
    const std::optional<NodeType> type = known.type;
    if (!type) {
      fail(element, StrCat("Node not recognized: ", shownInMessage(id)), {},
           didYouMean(id, lookup_.all_ids()));
    }
    switch (*type) {
      case NodeType::DECORATOR:
      case NodeType::SUBTREE:
        if (children != 1) {
          fail(element, StrCat("The node '", id, "' must have exactly 1 child"), node());
        }
        break;
      case NodeType::CONTROL:
        if (children == 0) {
          fail(element, StrCat("The node '", id, "' must have 1 or more children"), node());
        }
        if (id == "TryCatch" && children < 2) {
          fail(element, "The node 'TryCatch' must have at least 2 children", node());
        }
        break;
      case NodeType::ACTION:
      case NodeType::CONDITION:
        if (children != 0) {
          fail(element, StrCat("The node '", id, "' must not have any child"), node());
        }
        break;
      case NodeType::UNDEFINED:
        break;
    }
    for (auto child = element->firstChild(); child != nullptr;
         child = child->nextSibling()) {
      check(child, depth + 1);
    }
  }

 private:
  // What the checks need to know of a type name, found once per name and
  // tree: a tree repeats a few names thousands of times.
  struct Known {
    std::optional<NodeType> type;
    bool name_ok = false;
  };
  const Known& knownAbout(std::string_view id) const {
    if (const Known* known = known_.find(id)) {
      return *known;
    }
    Known known;
    known.type = lookup_.type_of(std::string(id));
    known.name_ok = modelNameOk(id);
    return known_.insert(id, known);  // `id` views the document
  }

  std::string_view file_;
  const std::string& tree_id_;
  const NodeTypeLookup& lookup_;
  mutable NameCache<Known> known_;
};

}  // namespace

ElementIdentity identityOf(const XmlElement* element) {
  ElementIdentity identity;
  identity.element_name = element->name();
  identity.explicit_form = isExplicitCategory(identity.element_name);
  for (const XmlAttribute& attr : element->attributes()) {
    if (attr.name == "ID") {
      identity.id_attr = attr.value;
    } else if (attr.name == "name") {
      identity.name_attr = attr.value;
    }
  }
  return identity;
}

InstantiationProblem instantiationProblem(const ElementIdentity& identity) {
  if (!identity.explicit_form && identity.id_attr != nullptr) {
    return InstantiationProblem::ID_ON_COMPACT_ELEMENT;
  }
  if (identity.name_attr != nullptr && instanceNameControl(identity.name_attr) != '\0') {
    return InstantiationProblem::CONTROL_IN_NAME;
  }
  return InstantiationProblem::NONE;
}

std::string describe(InstantiationProblem problem, const ElementIdentity& identity) {
  switch (problem) {
    case InstantiationProblem::ID_ON_COMPACT_ELEMENT:
      return StrCat("Attribute [ID] is not allowed in <", identity.element_name, ">");
    case InstantiationProblem::CONTROL_IN_NAME: {
      const char bad = instanceNameControl(identity.name_attr);
      return StrCat("Instance name '", identity.name_attr,
                    "' contains invalid control character (ASCII ",
                    std::to_string(int(static_cast<unsigned char>(bad))), ")");
    }
    case InstantiationProblem::NONE:
      break;
  }
  return {};
}

bool isExplicitCategory(std::string_view element_name) {
  return element_name == "Action" || element_name == "Condition" ||
         element_name == "Control" || element_name == "Decorator" ||
         element_name == "SubTree";
}

std::string registrationIdOf(const XmlElement* element) {
  return std::string(identityOf(element).registrationId());
}

bool modelNameOk(std::string_view name) {
  return !name.empty() && name != "Root" && name != "root" && findForbiddenChar(name) == '\0';
}

std::string modelNameError(std::string_view name) {
  if (name.empty()) {
    return "Model/Node type name cannot be empty";
  }
  if (name == "Root" || name == "root") {
    return "'Root' is a reserved name and cannot be used as a node type";
  }
  const char bad = findForbiddenChar(name);
  if (bad != '\0') {
    const auto byte = static_cast<unsigned char>(bad);
    if (byte < 32 || byte == 127) {
      return StrCat("Model name '", name, "' contains control character (ASCII ",
                    std::to_string(int(byte)), ")");
    }
    return StrCat("Model name '", name, "' contains forbidden character '",
                  std::string(1, bad), "'");
  }
  return {};
}

void verifyTree(const XmlElement* tree, const std::string& tree_id,
                std::string_view file, const NodeTypeLookup& lookup) {
  Verifier verifier(file, tree_id, lookup);
  verifier.checkModelName(tree, tree_id, modelNameOk(tree_id));
  if (lookup.type_of(tree_id)) {
    verifier.fail(
        tree, "The attribute [ID] of tag <BehaviorTree> must not use the name of a registered Node");
  }
  if (countChildElements(tree) != 1) {
    verifier.fail(tree,
                  StrCat("The tag <BehaviorTree> with ID '", tree_id, "' must have exactly 1 child"));
  }
  verifier.check(tree->firstChild(), 1);
}

}  // namespace BT::detail
