// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Fuzz target for reading .btlog files: the library's ParseBtLog and the
// whole `canopy replay` command (its own XML scanner, node paths, UID
// checks) on the same bytes. Any input must give a result or a clean error
// (BT::RuntimeError, or exit code 1 for the command), never a crash.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "behaviortree_cpp/exceptions.h"
#include "behaviortree_cpp/loggers/btlog_reader.h"
#include "cli_helpers.h"
#include "xml_scan.h"

namespace {
const std::string& scratchFile() {
  static const std::string path = "/tmp/canopy_btlog_fuzz_" + std::to_string(::getpid()) + ".btlog";
  return path;
}

// The command prints the log; the output is not what is tested.
struct SilencedOutput {
  std::ostringstream sink;
  std::streambuf* out = std::cout.rdbuf(sink.rdbuf());
  std::streambuf* err = std::cerr.rdbuf(sink.rdbuf());
  ~SilencedOutput() {
    std::cout.rdbuf(out);
    std::cerr.rdbuf(err);
  }
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    const BT::BtLog log = BT::ParseBtLog(bytes, "fuzz");
    static_cast<void>(BT::cli::scanXmlElements(log.tree_xml));
  } catch (const BT::RuntimeError&) {
    // a clean rejection
  }
  try {
    static_cast<void>(BT::cli::scanXmlElements(bytes));  // the scanner on raw text too
  } catch (const BT::RuntimeError&) {
  }
  {
    std::ofstream file(scratchFile(), std::ios::binary | std::ios::trunc);
    file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  int code = 0;
  {
    const SilencedOutput silenced;
    code = BT::cli::runReplay("canopy", {scratchFile()});
  }
  if (code != 0 && code != 1) {
    std::fprintf(stderr, "canopy replay returned %d\n", code);
    __builtin_trap();
  }
  std::remove(scratchFile().c_str());
  return 0;
}
