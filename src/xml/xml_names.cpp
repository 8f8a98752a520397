// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "xml/xml_names.h"

#include <expat.h>

#include <memory>
#include <string>

namespace BT::detail {

bool readerAcceptsName(std::string_view name) {
  // The reader itself decides: a one-element document with that name. Only
  // names with non-ASCII characters come here, few per written tree.
  std::unique_ptr<XML_ParserStruct, void (*)(XML_Parser)> parser(XML_ParserCreate("UTF-8"),
                                                                   &XML_ParserFree);
  if (!parser) {
    return false;
  }
  const std::string document = "<" + std::string(name) + "/>";
  return XML_Parse(parser.get(), document.data(), static_cast<int>(document.size()),
                   XML_TRUE) == XML_STATUS_OK;
}

}  // namespace BT::detail
