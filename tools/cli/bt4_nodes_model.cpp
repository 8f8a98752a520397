// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// bt4_nodes_model [--include-builtin] [--plugin <path>]... : the executable of
// BehaviorTree.CPP 4.10 (spec 13 §1), also available as `canopy nodes-model`.
#include <exception>
#include <iostream>
#include <string>

#include "cli_helpers.h"

int main(int argc, char** argv) {
  try {
    // Inside: a long argv[0] allocates (see canopy's main).
    const std::string program = argc > 0 ? argv[0] : "bt4_nodes_model";
    return BT::cli::checkedOutput(BT::cli::runNodesModel(
        program, BT::cli::Args(argv + (argc > 0 ? 1 : 0), argv + argc)));
  } catch (const std::exception& error) {
    std::cerr << "Error: " << error.what() << std::endl;
    return BT::cli::kExitFailure;
  } catch (...) {
    std::cerr << "Error: an exception that is not a std::exception" << std::endl;
    return BT::cli::kExitFailure;
  }
}
