// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Differential fuzz target for the fast XML scanner (src/xml/xml_fast_scan.cpp):
// on any input, the document it builds (or the error after it left the
// input to Expat) must be exactly what Expat alone gives. A difference
// aborts, so libFuzzer keeps the input.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "xml_internals.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  bool fast_scanned = false;
  const std::string fast = BT::detail::describeXmlDocument(text, true, &fast_scanned);
  bool unused = false;
  const std::string expat = BT::detail::describeXmlDocument(text, false, &unused);
  if (fast != expat) {
    std::fprintf(stderr, "fast scanner and Expat differ\n--- fast:\n%s\n--- expat:\n%s\n",
                 fast.c_str(), expat.c_str());
    std::abort();
  }
  return 0;
}
