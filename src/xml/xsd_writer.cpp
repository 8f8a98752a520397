// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// writeTreeXSD (spec 14 §5): an XML Schema for tree files, generated from
// the node types registered in a factory. Canopy's schema accepts what
// Canopy itself writes (docs/compat.md): WriteTreeToXML output with its
// metadata attributes and full node models (inout ports, SubTree models,
// MetadataFields), the explicit <Action ID="..."> form, and input ports
// left out (the runtime accepts them missing).
#include <tinyxml2.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <system_error>
#include <type_traits>
#include <typeindex>
#include <vector>

#include "behaviortree_cpp/xml_parsing.h"
#include "util/strings.h"
#include "xml/xml_names.h"
#include "xml/xml_printer.h"

namespace BT {

namespace {

using Element = tinyxml2::XMLElement;

class SchemaBuilder {
 public:
  SchemaBuilder() {
    doc_.InsertFirstChild(doc_.NewDeclaration());
    schema_ = doc_.NewElement("xs:schema");
    schema_->SetAttribute("xmlns:xs", "http://www.w3.org/2001/XMLSchema");
    schema_->SetAttribute("elementFormDefault", "qualified");
    doc_.InsertEndChild(schema_);
  }

  Element* add(Element* parent, const char* tag,
               std::initializer_list<std::pair<const char*, const char*>> attributes = {}) {
    Element* element = doc_.NewElement(tag);
    for (const auto& [name, value] : attributes) {
      element->SetAttribute(name, value);
    }
    parent->InsertEndChild(element);
    return element;
  }

  Element* schema() { return schema_; }
  void comment(const char* text) { schema_->InsertEndChild(doc_.NewComment(text)); }

  // The trees' printer: what XML cannot hold is an error, not a schema no
  // reader accepts (addNodeType names the port first, or leaves a default out).
  std::string print() { return detail::printXml(doc_); }

 private:
  tinyxml2::XMLDocument doc_;
  Element* schema_ = nullptr;
};

constexpr const char* kNonFinitePattern =
    "-?([Ii][Nn][Ff]([Ii][Nn][Ii][Tt][Yy])?|[Nn][Aa][Nn])";

// Whether `text` matches kNonFinitePattern.
bool isNonFiniteText(std::string text) {
  if (!text.empty() && text[0] == '-') {
    text.erase(0, 1);
  }
  for (char& c : text) {
    c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  }
  return text == "inf" || text == "infinity" || text == "nan";
}

// The literals the loader's converters read (04 §4.2), as patterns on
// xs:string (integers: kIntegerKinds): xs:integer, xs:decimal and xs:boolean collapse
// white space and take a leading '+', which std::from_chars refuses, so a tree the schema
// accepted failed to load (" 5", "+1.5", "true ").
constexpr const char* kDecimalPattern =
    "-?([0-9]+(\\.[0-9]*)?|\\.[0-9]+)([eE][+\\-]?[0-9]+)?";

// The integer types of ports, one schema type each: the loader refuses a
// literal outside its port type's range ("-1" for an unsigned, "256" for a
// uint8_t), so one pattern for every width let the schema accept trees that
// did not load. `int` keeps 4.10's name.
struct IntegerKind {
  const char* schema_type;
  uint64_t max;           // the largest value
  uint64_t negative_max;  // the magnitude of the lowest, 0 for unsigned types
  // "-0" reads as 0: the narrow unsigned types are read as int64_t, then
  // range-checked (04 §4.2); uint64_t's own parse refuses any sign.
  bool minus_zero;
};

constexpr IntegerKind kIntegerKinds[] = {
    {"int8OrBlackboardType", 127, 128, false},
    {"int16OrBlackboardType", 32767, 32768, false},
    {"integerOrBlackboardType", 2147483647, 2147483648, false},
    {"int64OrBlackboardType", 9223372036854775807ull, 9223372036854775808ull, false},
    {"uint8OrBlackboardType", 255, 0, true},
    {"uint16OrBlackboardType", 65535, 0, true},
    {"uint32OrBlackboardType", 4294967295ull, 0, true},
    {"uint64OrBlackboardType", 18446744073709551615ull, 0, false},
};

template <typename T>
const IntegerKind* integerKindOf() {
  constexpr int bytes = static_cast<int>(sizeof(T));
  constexpr int index = (bytes == 1   ? 0
                         : bytes == 2 ? 1
                         : bytes == 4 ? 2
                                      : 3) +
                        (std::is_signed_v<T> ? 0 : 4);
  return &kIntegerKinds[index];
}

// The kind of the port type `type` among Ints, or nullptr.
template <typename... Ints>
const IntegerKind* integerKindFor(const std::type_index& type) {
  const IntegerKind* found = nullptr;
  ((found = found == nullptr && type == typeid(Ints) ? integerKindOf<Ints>() : found),
   ...);
  return found;
}

// The decimal numbers 0..max as an XSD pattern, leading zeros allowed (as
// std::from_chars reads them): the shorter numbers, then per digit of max
// the numbers that share its first digits and are smaller at that one.
std::string upToPattern(uint64_t max) {
  const std::string digits = std::to_string(max);
  const size_t length = digits.size();
  std::string alternatives;
  const auto add = [&alternatives](const std::string& alternative) {
    alternatives += (alternatives.empty() ? "" : "|") + alternative;
  };
  if (length > 1) {
    // 0, or a nonzero digit and optional ones, not [0-9]{1,N}: libxml2
    // (xmllint) takes ([0-9]{1,2}|[1-2][0-9]{2}) for "1234", and the range
    // was lost. No leading zero here: "0*" takes them all, and a branch
    // that could take them too made libxml2's matcher give up ("internal
    // error") on a bad literal with 80 leading zeros.
    add("0");
    std::string shorter = "[1-9]";
    for (size_t k = 2; k < length; k++) {
      shorter += "[0-9]?";
    }
    add(shorter);
  }
  for (size_t i = 0; i < length; i++) {
    const char lowest = i == 0 && length > 1 ? '1' : '0';
    if (digits[i] > lowest) {
      std::string alternative = digits.substr(0, i) + "[" + lowest + "-" +
                                static_cast<char>(digits[i] - 1) + "]";
      if (const size_t rest = length - i - 1; rest > 0) {
        alternative += "[0-9]{" + std::to_string(rest) + "}";
      }
      add(alternative);
    }
  }
  add(digits);
  return "0*(" + alternatives + ")";
}

std::string integerPattern(const IntegerKind& kind) {
  std::string pattern = upToPattern(kind.max);
  if (kind.negative_max != 0) {
    pattern += "|-" + upToPattern(kind.negative_max);
  } else if (kind.minus_zero) {
    pattern += "|-0+";
  }
  return pattern;
}

const IntegerKind* integerKindNamed(const std::string& schema_type) {
  for (const IntegerKind& kind : kIntegerKinds) {
    if (schema_type == kind.schema_type) {
      return &kind;
    }
  }
  return nullptr;
}

void addSimpleTypes(SchemaBuilder& b) {
  Element* s = b.schema();
  auto* blackboard = b.add(s, "xs:simpleType", {{"name", "blackboardType"}});
  // "=" is a pointer too (the port's own entry, 04 §2), and WriteTreeToXML
  // writes it back as given; "{}" names no entry. Spaces around it are
  // ignored, as isBlackboardPointer ignores them (04 §2).
  b.add(b.add(blackboard, "xs:restriction", {{"base", "xs:string"}}), "xs:pattern",
        {{"value", "\\s*(\\{.+\\}|=)\\s*"}});
  for (const IntegerKind& kind : kIntegerKinds) {
    auto* type = b.add(s, "xs:simpleType", {{"name", kind.schema_type}});
    auto* kinds = b.add(type, "xs:union", {{"memberTypes", "blackboardType"}});
    const std::string pattern = integerPattern(kind);
    b.add(b.add(b.add(kinds, "xs:simpleType"), "xs:restriction", {{"base", "xs:string"}}),
          "xs:pattern", {{"value", pattern.c_str()}});
  }
  for (const char* base : {"boolean", "decimal", "string"}) {
    const std::string name = std::string(base) + "OrBlackboardType";
    auto* type = b.add(s, "xs:simpleType", {{"name", name.c_str()}});
    const std::string members =
        std::string(base) == "string" ? "xs:string blackboardType" : "blackboardType";
    auto* kinds = b.add(type, "xs:union", {{"memberTypes", members.c_str()}});
    if (std::string(base) == "string") {
      continue;
    }
    auto* literal =
        b.add(b.add(kinds, "xs:simpleType"), "xs:restriction", {{"base", "xs:string"}});
    if (std::string(base) == "boolean") {
      // What convertFromString<bool> takes (04 §4.2), xs:boolean's four and more.
      for (const char* word :
           {"true", "false", "1", "0", "TRUE", "True", "FALSE", "False"}) {
        b.add(literal, "xs:enumeration", {{"value", word}});
      }
    } else {
      // Numbers are written in their shortest form, "1e-04" for 0.0001 (a
      // port's default too); infinity and NaN as from_chars reads them and a
      // double default is printed ("inf", "-nan").
      const std::string either = std::string(kDecimalPattern) + "|" + kNonFinitePattern;
      b.add(literal, "xs:pattern", {{"value", either.c_str()}});
    }
  }
  auto* description = b.add(s, "xs:simpleType", {{"name", "descriptionType"}});
  b.add(b.add(description, "xs:restriction", {{"base", "xs:string"}}), "xs:whiteSpace",
        {{"value", "preserve"}});
}

void addPortTypes(SchemaBuilder& b) {
  Element* s = b.schema();
  for (const char* name : {"inputPortType", "outputPortType", "inoutPortType"}) {
    auto* type = b.add(s, "xs:complexType", {{"name", name}});
    auto* extension =
        b.add(b.add(type, "xs:simpleContent"), "xs:extension", {{"base", "xs:string"}});
    b.add(extension, "xs:attribute", {{"name", "name"}, {"type", "xs:string"}, {"use", "required"}});
    b.add(extension, "xs:attribute", {{"name", "type"}, {"type", "xs:string"}, {"use", "optional"}});
    // Output ports have defaults too (a pointer: OutputPort<int>("r", "{r}", ...)).
    b.add(extension, "xs:attribute",
          {{"name", "default"}, {"type", "xs:string"}, {"use", "optional"}});
    // The loader also reads a port's description from this attribute (05 §7).
    b.add(extension, "xs:attribute",
          {{"name", "description"}, {"type", "xs:string"}, {"use", "optional"}});
  }
}

void addAttributeGroups(SchemaBuilder& b) {
  Element* s = b.schema();
  auto* pre = b.add(s, "xs:attributeGroup", {{"name", "preconditionAttributeGroup"}});
  for (const char* name : {"_failureIf", "_skipIf", "_successIf", "_while"}) {
    b.add(pre, "xs:attribute", {{"name", name}, {"type", "xs:string"}, {"use", "optional"}});
  }
  auto* post = b.add(s, "xs:attributeGroup", {{"name", "postconditionAttributeGroup"}});
  for (const char* name : {"_onSuccess", "_onFailure", "_post", "_onHalted"}) {
    b.add(post, "xs:attribute", {{"name", name}, {"type", "xs:string"}, {"use", "optional"}});
  }
  auto* common = b.add(s, "xs:attributeGroup", {{"name", "commonAttributeGroup"}});
  b.add(common, "xs:attribute", {{"name", "name"}, {"type", "xs:string"}, {"use", "optional"}});
  // Written by WriteTreeToXML with metadata, and a comment attribute of 4.x files.
  b.add(common, "xs:attribute",
        {{"name", "_uid"}, {"type", "xs:nonNegativeInteger"}, {"use", "optional"}});
  b.add(common, "xs:attribute",
        {{"name", "_fullpath"}, {"type", "xs:string"}, {"use", "optional"}});
  b.add(common, "xs:attribute",
        {{"name", "_description"}, {"type", "xs:string"}, {"use", "optional"}});
  b.add(common, "xs:attributeGroup", {{"ref", "preconditionAttributeGroup"}});
  b.add(common, "xs:attributeGroup", {{"ref", "postconditionAttributeGroup"}});
}

void addModelTypes(SchemaBuilder& b) {
  Element* s = b.schema();
  auto* model = b.add(s, "xs:complexType", {{"name", "treeNodesModelNodeType"}});
  // In any order, as the loader reads them (a description before the ports).
  auto* parts = b.add(model, "xs:choice", {{"minOccurs", "0"}, {"maxOccurs", "unbounded"}});
  b.add(parts, "xs:element", {{"name", "input_port"}, {"type", "inputPortType"}});
  b.add(parts, "xs:element", {{"name", "output_port"}, {"type", "outputPortType"}});
  b.add(parts, "xs:element", {{"name", "inout_port"}, {"type", "inoutPortType"}});
  b.add(parts, "xs:element", {{"name", "MetadataFields"}, {"type", "metadataFieldsType"}});
  b.add(parts, "xs:element", {{"name", "description"}, {"type", "descriptionType"}});
  b.add(model, "xs:attribute", {{"name", "ID"}, {"type", "xs:string"}, {"use", "required"}});
  // Other attributes as the loader takes them: Groot2 marks a SubTree's
  // model `editable="true"` in the files it saves.
  b.add(model, "xs:anyAttribute", {{"processContents", "skip"}});

  // <MetadataFields><Metadata key="value"/>...</MetadataFields>
  auto* fields = b.add(s, "xs:complexType", {{"name", "metadataFieldsType"}});
  auto* entry = b.add(b.add(fields, "xs:sequence"), "xs:element",
                      {{"name", "Metadata"}, {"minOccurs", "0"}, {"maxOccurs", "unbounded"}});
  b.add(b.add(entry, "xs:complexType"), "xs:anyAttribute", {{"processContents", "skip"}});

  auto* group = b.add(s, "xs:group", {{"name", "treeNodesModelNodeGroup"}});
  auto* choice = b.add(group, "xs:choice");
  for (const char* type : {"Action", "Condition", "Control", "Decorator", "SubTree"}) {
    b.add(choice, "xs:element", {{"name", type}, {"type", "treeNodesModelNodeType"}});
  }
}

// Node ID -> the name of its complex type: "<ID>Type" as in 4.10, with '_'
// appended while that names one of the schema's own types (a node
// registered as "explicitAction" or "inputPort" made the schema invalid).
using TypeNames = std::map<std::string, std::string>;

TypeNames nodeTypeNames(const std::vector<const TreeNodeManifest*>& sorted) {
  std::set<std::string> taken = {
      "blackboardType",         "booleanOrBlackboardType", "integerOrBlackboardType",
      "int8OrBlackboardType",   "int16OrBlackboardType",   "int64OrBlackboardType",
      "uint8OrBlackboardType",  "uint16OrBlackboardType",  "uint32OrBlackboardType",
      "uint64OrBlackboardType", "decimalOrBlackboardType", "stringOrBlackboardType",
      "descriptionType",        "inputPortType",           "outputPortType",
      "inoutPortType",          "treeNodesModelNodeType",  "metadataFieldsType",
      "explicitActionType",     "explicitConditionType",   "explicitControlType",
      "explicitDecoratorType"};
  TypeNames names;
  for (const TreeNodeManifest* manifest : sorted) {
    std::string name = manifest->registration_ID + "Type";
    while (!taken.insert(name).second) {
      name += '_';
    }
    names.emplace(manifest->registration_ID, std::move(name));
  }
  return names;
}

void addDocumentElements(SchemaBuilder& b, const std::vector<const TreeNodeManifest*>& sorted,
                         const TypeNames& type_names) {
  Element* s = b.schema();
  // <root>: trees, includes and the model, in any order.
  auto* root = b.add(b.add(s, "xs:element", {{"name", "root"}}), "xs:complexType");
  auto* content = b.add(root, "xs:choice", {{"minOccurs", "0"}, {"maxOccurs", "unbounded"}});
  b.add(content, "xs:element", {{"ref", "include"}});
  b.add(content, "xs:element", {{"ref", "BehaviorTree"}});
  b.add(content, "xs:element", {{"ref", "TreeNodesModel"}});
  b.add(root, "xs:attribute", {{"name", "BTCPP_format"}, {"type", "xs:string"}, {"use", "required"}});
  b.add(root, "xs:attribute",
        {{"name", "main_tree_to_execute"}, {"type", "xs:string"}, {"use", "optional"}});

  // One element per registered node, plus the explicit form.
  auto* nodes = b.add(b.add(s, "xs:group", {{"name", "oneNodeGroup"}}), "xs:choice");
  for (const TreeNodeManifest* manifest : sorted) {
    const std::string& type = type_names.at(manifest->registration_ID);
    b.add(nodes, "xs:element",
          {{"name", manifest->registration_ID.c_str()}, {"type", type.c_str()}});
  }
  for (const char* form : {"Action", "Condition", "Control", "Decorator"}) {
    const std::string type = std::string("explicit") + form + "Type";
    b.add(nodes, "xs:element", {{"name", form}, {"type", type.c_str()}});
  }

  auto* include = b.add(b.add(s, "xs:element", {{"name", "include"}}), "xs:complexType");
  b.add(include, "xs:attribute", {{"name", "path"}, {"type", "xs:string"}, {"use", "required"}});
  b.add(include, "xs:attribute", {{"name", "ros_pkg"}, {"type", "xs:string"}, {"use", "optional"}});

  auto* tree = b.add(b.add(s, "xs:element", {{"name", "BehaviorTree"}}), "xs:complexType");
  b.add(tree, "xs:group", {{"ref", "oneNodeGroup"}});
  b.add(tree, "xs:attribute", {{"name", "ID"}, {"type", "xs:string"}, {"use", "optional"}});
  b.add(tree, "xs:attribute", {{"name", "_fullpath"}, {"type", "xs:string"}, {"use", "optional"}});
  b.add(tree, "xs:attribute",
        {{"name", "_description"}, {"type", "xs:string"}, {"use", "optional"}});

  auto* models = b.add(b.add(s, "xs:element", {{"name", "TreeNodesModel"}}), "xs:complexType");
  b.add(models, "xs:group",
        {{"ref", "treeNodesModelNodeGroup"}, {"minOccurs", "0"}, {"maxOccurs", "unbounded"}});

  // <Action ID="X" .../>: the node's ports cannot be checked in this form.
  for (const char* form : {"Action", "Condition", "Control", "Decorator"}) {
    const std::string name = std::string("explicit") + form + "Type";
    auto* type = b.add(s, "xs:complexType", {{"name", name.c_str()}});
    if (std::string(form) == "Control") {
      b.add(type, "xs:group",
            {{"ref", "oneNodeGroup"}, {"minOccurs", "1"}, {"maxOccurs", "unbounded"}});
    } else if (std::string(form) == "Decorator") {
      b.add(type, "xs:group", {{"ref", "oneNodeGroup"}, {"minOccurs", "1"}, {"maxOccurs", "1"}});
    }
    b.add(type, "xs:attribute", {{"name", "ID"}, {"type", "xs:string"}, {"use", "required"}});
    b.add(type, "xs:anyAttribute", {{"processContents", "skip"}});
  }
}

const char* portValueType(const PortInfo& info) {
  if (info.direction() == PortDirection::OUTPUT) {
    return "blackboardType";
  }
  const std::type_index type = info.type();
  const IntegerKind* integer =
      integerKindFor<int, unsigned, long, unsigned long, long long, unsigned long long,
                     short, unsigned short, signed char, unsigned char>(type);
  if (integer != nullptr) {
    return integer->schema_type;
  }
  if (type == typeid(double) || type == typeid(float)) {
    return "decimalOrBlackboardType";
  }
  if (type == typeid(bool)) {
    return "booleanOrBlackboardType";
  }
  if (type == typeid(std::string)) {
    return "stringOrBlackboardType";
  }
  return nullptr;  // any text: a converter decides
}

// A port default as the schema's `default` constraint of the attribute's
// type, or nothing when no value of that type spells it: a default that
// does not fit its type makes the whole schema invalid.
std::optional<std::string> schemaDefault(const char* value_type, const std::string& text) {
  const bool pointer =
      text == "=" || (text.size() >= 3 && text.front() == '{' && text.back() == '}');
  if (value_type == nullptr || pointer || std::string(value_type) == "stringOrBlackboardType") {
    return text;
  }
  const std::string type(value_type);
  const auto digits = [](const std::string& s, size_t from) {
    size_t end = from;
    while (end < s.size() && s[end] >= '0' && s[end] <= '9') {
      end++;
    }
    return end - from;
  };
  const size_t sign = !text.empty() && text[0] == '-' ? 1 : 0;  // no '+' (from_chars)
  if (const IntegerKind* kind = integerKindNamed(type)) {
    if (digits(text, sign) == 0 || sign + digits(text, sign) != text.size()) {
      return std::nullopt;
    }
    uint64_t magnitude = 0;
    const char* first = text.data() + sign;
    const auto read = std::from_chars(first, text.data() + text.size(), magnitude);
    const uint64_t bound = sign != 0 ? kind->negative_max : kind->max;
    const bool minus_zero = sign != 0 && kind->minus_zero && magnitude == 0;
    if (read.ec != std::errc() || (sign != 0 && bound == 0 && !minus_zero) ||
        magnitude > bound) {
      return std::nullopt;
    }
    return text;
  }
  if (type == "decimalOrBlackboardType") {
    if (isNonFiniteText(text)) {
      return text;
    }
    // [sign] digits [. digits] [e [sign] digits], with a digit before or after the point.
    size_t at = sign;
    const size_t whole = digits(text, at);
    at += whole;
    size_t fraction = 0;
    if (at < text.size() && text[at] == '.') {
      fraction = digits(text, at + 1);
      at += 1 + fraction;
    }
    if (whole + fraction == 0) {
      return std::nullopt;
    }
    if (at < text.size() && (text[at] == 'e' || text[at] == 'E')) {
      at++;
      if (at < text.size() && (text[at] == '+' || text[at] == '-')) {
        at++;
      }
      const size_t exponent = digits(text, at);
      if (exponent == 0) {
        return std::nullopt;
      }
      at += exponent;
    }
    return at == text.size() ? std::optional<std::string>(text) : std::nullopt;
  }
  if (type == "booleanOrBlackboardType") {
    for (const char* word : {"true", "false", "1", "0", "TRUE", "True", "FALSE", "False"}) {
      if (text == word) {
        return text;
      }
    }
    return std::nullopt;
  }
  return std::nullopt;  // blackboardType (an output port): only a pointer
}

void addNodeType(SchemaBuilder& b, const TreeNodeManifest& manifest, const std::string& name) {
  auto* type = b.add(b.schema(), "xs:complexType", {{"name", name.c_str()}});
  if (manifest.type == NodeType::DECORATOR) {
    b.add(type, "xs:group", {{"ref", "oneNodeGroup"}, {"minOccurs", "1"}, {"maxOccurs", "1"}});
  } else if (manifest.type == NodeType::CONTROL) {
    // As many children as the loader asks for (src/xml/verify.cpp).
    const char* least = manifest.registration_ID == "TryCatch" ? "2" : "1";
    b.add(type, "xs:group",
          {{"ref", "oneNodeGroup"}, {"minOccurs", least}, {"maxOccurs", "unbounded"}});
  }
  b.add(type, "xs:attributeGroup", {{"ref", "commonAttributeGroup"}});
  std::vector<const std::pair<const std::string, PortInfo>*> ports;
  for (const auto& port : manifest.ports) {
    ports.push_back(&port);
  }
  std::sort(ports.begin(), ports.end(),
            [](const auto* x, const auto* y) { return x->first < y->first; });
  for (const auto* port : ports) {
    // IsAllowedPortName takes "a+b", "a:b" or "xmlns"; a schema cannot
    // declare such an attribute (not an xs:NCName, or the namespace
    // declaration), and one declaration of it made the schema invalid for
    // every tree. No document a schema validates holds it either: left out.
    if (!detail::isXmlName(port->first, false) || port->first == "xmlns") {
      continue;
    }
    auto* attribute = b.add(type, "xs:attribute", {{"name", port->first.c_str()}});
    const char* value_type = portValueType(port->second);
    if (value_type != nullptr) {
      attribute->SetAttribute("type", value_type);
    }
    if (!port->second.defaultValue().empty()) {
      // A default XML cannot hold ("\x1b[31m") is left out: it is optional.
      if (auto text = schemaDefault(value_type, port->second.defaultValueString());
          text && detail::unwritablePartOf(*text).empty()) {
        attribute->SetAttribute("default", text->c_str());
      }
    }
  }
  if (manifest.type == NodeType::SUBTREE) {
    b.add(type, "xs:attribute", {{"name", "ID"}, {"type", "xs:string"}, {"use", "required"}});
    b.add(type, "xs:anyAttribute", {{"processContents", "skip"}});  // remappings
  }
}

}  // namespace

std::string writeTreeXSD(const BehaviorTreeFactory& factory) {
  // An ID that cannot be an element name ("My Action", "3D"), is one of the
  // explicit forms' names, or one the loader refuses as an element ("root",
  // "a.b") gets no element of its own (it made the schema invalid, or valid
  // for a tree that does not load): such nodes are written, and validated,
  // in the explicit form.
  std::vector<const TreeNodeManifest*> sorted;
  for (const auto& [id, manifest] : factory.manifests()) {
    if (detail::isCompactFormName(id)) {
      sorted.push_back(&manifest);
    }
  }
  std::sort(sorted.begin(), sorted.end(), [](const auto* x, const auto* y) {
    return x->registration_ID < y->registration_ID;
  });
  SchemaBuilder builder;
  builder.comment("Define the common elements");
  addSimpleTypes(builder);
  addPortTypes(builder);
  addAttributeGroups(builder);
  addModelTypes(builder);
  builder.comment("Define the elements of a tree document");
  const TypeNames type_names = nodeTypeNames(sorted);
  addDocumentElements(builder, sorted, type_names);
  builder.comment("One type per registered node");
  for (const TreeNodeManifest* manifest : sorted) {
    addNodeType(builder, *manifest, type_names.at(manifest->registration_ID));
  }
  return builder.print();
}

}  // namespace BT
