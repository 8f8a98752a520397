// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Fuzz target for the scripting language: any byte string must be rejected
// with an error or parsed; a parsed script must run (or fail with an
// exception) without crashing, hanging or undefined behaviour, and give the
// same values, errors and blackboard with and without the fast forms of its
// statements (src/script/fast_lowering.cpp).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "behaviortree_cpp/blackboard.h"
#include "behaviortree_cpp/scripting/script_parser.hpp"
#include "../tests/support/script_internals.h"
#include "../tests/support/script_outcome.h"

namespace {

// Everything observable about running `script` twice (the second run uses
// the resolved names): both results or errors and the blackboards after.
std::string runTwice(const std::string& script, bool fast_forms) {
  BT::detail::setScriptFastFormsEnabled(fast_forms);
  auto parsed = BT::ParseScript(script);
  BT::detail::setScriptFastFormsEnabled(true);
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
  std::string outcome;
  // The three ways a script runs (its value; its truth, for conditions; its
  // effects only, for a Script node), twice each: the second run uses the
  // names the first one resolved.
  for (int run = 0; run < 2; run++) {
    try {
      outcome += canopy_test::describeValue(parsed.value()(env)) + "|";
    } catch (const BT::RuntimeError& err) {
      // run-time errors are expected; anything else escaping is a bug
      outcome += std::string("error:") + err.what() + "|";
    }
  }
  for (int run = 0; run < 2; run++) {
    try {
      outcome += BT::script::truthOfLookingUp(parsed.value(), env) ? "true|" : "false|";
    } catch (const std::exception& err) {  // a script error, or the cast of a non-bool
      outcome += std::string("error:") + err.what() + "|";
    }
  }
  for (int run = 0; run < 2; run++) {
    try {
      BT::script::runForEffectsLookingUp(parsed.value(), env);
      outcome += "done|";
    } catch (const BT::RuntimeError& err) {
      outcome += std::string("error:") + err.what() + "|";
    }
  }
  return outcome + canopy_test::describeBlackboard(*bb) +
         canopy_test::describeBlackboard(*parent);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string script(reinterpret_cast<const char*>(data), size);
  const bool valid = static_cast<bool>(BT::ValidateScript(script));
  const bool parses = static_cast<bool>(BT::ParseScript(script));
  if (valid != parses) {
    __builtin_trap();  // the two entry points must agree
  }
  if (!parses) {
    return 0;
  }
  const std::string fast = runTwice(script, true);
  const std::string general = runTwice(script, false);
  if (fast != general) {
    // a fast form computed something the general code does not
    std::fprintf(stderr, "script [%s]\nfast:    %s\ngeneral: %s\n", script.c_str(), fast.c_str(),
                 general.c_str());
    __builtin_trap();
  }
  return 0;
}
