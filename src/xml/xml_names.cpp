// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "xml/xml_names.h"

#include <expat.h>

#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>

namespace BT::detail {

namespace {
bool expatTakesName(std::string_view name) {
  std::unique_ptr<XML_ParserStruct, void (*)(XML_Parser)> parser(XML_ParserCreate("UTF-8"),
                                                                   &XML_ParserFree);
  if (!parser) {
    return false;
  }
  const std::string document = "<" + std::string(name) + "/>";
  return XML_Parse(parser.get(), document.data(), static_cast<int>(document.size()),
                   XML_TRUE) == XML_STATUS_OK;
}
}  // namespace

bool readerAcceptsName(std::string_view name) {
  // The reader itself decides, once per name: a one-element document with
  // that name. A tree written with a non-ASCII ID asks for every node that
  // has it, and writers run on any thread (the observers'), so the answers
  // are kept, under a lock. The names are the registered IDs and port and
  // metadata names: a set that does not grow with the trees written.
  static std::mutex mutex;
  static std::unordered_map<std::string, bool> answers;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = answers.find(std::string(name)); it != answers.end()) {
      return it->second;
    }
  }
  const bool accepted = expatTakesName(name);
  std::lock_guard<std::mutex> lock(mutex);
  answers.emplace(std::string(name), accepted);
  return accepted;
}

}  // namespace BT::detail
