// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "xml/xml_names.h"

#include <expat.h>

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>

#include "xml/verify.h"

namespace BT::detail {

namespace {
// Whether expat parses a one-element document with that name: true or
// false, or nothing when it could not be asked (no memory for a parser).
std::optional<bool> expatTakesName(std::string_view name) {
  std::unique_ptr<XML_ParserStruct, void (*)(XML_Parser)> parser(XML_ParserCreate("UTF-8"),
                                                                   &XML_ParserFree);
  if (!parser) {
    return std::nullopt;
  }
  const std::string document = "<" + std::string(name) + "/>";
  return XML_Parse(parser.get(), document.data(), static_cast<int>(document.size()),
                   XML_TRUE) == XML_STATUS_OK;
}

// Expat's answers, by name. Never destroyed: a static object's destructor
// may still write a tree's XML at exit.
struct NameAnswers {
  std::mutex mutex;
  std::unordered_map<std::string, bool> accepted;
};
NameAnswers& nameAnswers() {
  static NameAnswers* const answers = new NameAnswers();
  return *answers;
}
}  // namespace

bool readerAcceptsName(std::string_view name) {
  // The reader itself decides, once per name: a tree written with a
  // non-ASCII ID asks for every node that has it, and writers run on any
  // thread (the observers'), so the answers are kept, under a lock. The
  // names are the registered IDs, port and metadata names and the names a
  // SubTree remaps: a set that grows with the trees loaded, not with the
  // number of times they are written.
  NameAnswers& answers = nameAnswers();
  {
    std::lock_guard<std::mutex> lock(answers.mutex);
    if (auto it = answers.accepted.find(std::string(name)); it != answers.accepted.end()) {
      return it->second;
    }
  }
  const std::optional<bool> accepted = expatTakesName(name);
  if (!accepted) {
    return false;  // this write only: not kept
  }
  std::lock_guard<std::mutex> lock(answers.mutex);
  answers.accepted.emplace(std::string(name), *accepted);
  return *accepted;
}

bool isCompactFormName(std::string_view id) {
  const bool explicit_form_name =
      id == "Action" || id == "Condition" || id == "Control" || id == "Decorator";
  return !explicit_form_name && isXmlName(id) && modelNameOk(id);
}

}  // namespace BT::detail
