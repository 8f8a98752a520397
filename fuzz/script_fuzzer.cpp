// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Fuzz target for the scripting language: any byte string must be rejected
// with an error or parsed; a parsed script must run (or fail with an
// exception) without crashing, hanging or undefined behaviour.
#include <cstddef>
#include <cstdint>
#include <string>

#include "behaviortree_cpp/blackboard.h"
#include "behaviortree_cpp/scripting/script_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string script(reinterpret_cast<const char*>(data), size);
  const bool valid = static_cast<bool>(BT::ValidateScript(script));
  auto parsed = BT::ParseScript(script);
  if (valid != static_cast<bool>(parsed)) {
    __builtin_trap();  // the two entry points must agree
  }
  if (!parsed) {
    return 0;
  }
  auto parent = BT::Blackboard::create();
  auto bb = BT::Blackboard::create(parent);
  bb->enableAutoRemapping(true);
  parent->set("a", 5);
  parent->set("s", std::string("text"));
  bb->set("d", 2.5);
  bb->set("flag", true);
  bb->createEntry("u8", BT::TypeInfo::Create<uint8_t>());
  auto enums = std::make_shared<BT::EnumsTable>(BT::EnumsTable{{"RED", 1}, {"BLUE", 3}});
  BT::Ast::Environment env{bb, enums};
  for (int run = 0; run < 2; run++) {  // the second run uses the resolved names
    try {
      parsed.value()(env);
    } catch (const BT::RuntimeError&) {
      // run-time errors are expected; anything else escaping is a bug
    }
  }
  return 0;
}
