// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A driver for the fuzz targets when they are not linked with libFuzzer
// (gcc builds, the test suite's smoke pass): runs every file given on the
// command line, then `--mutations N` deterministic random mutations of them.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {
std::string mutate(std::string input, std::mt19937& rng) {
  static const char* kTokens[] = {"<", ">", "/>", "\"", "'", "{", "}", ":=", "&&", "..", "(",
                                  ")", "?", ";", "0x", "1e", "@", "_skipIf", "SubTree", "\n"};
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits; e++) {
    const size_t pos = input.empty() ? 0 : rng() % (input.size() + 1);
    switch (rng() % 4) {
      case 0:
        input.insert(pos, kTokens[rng() % (sizeof(kTokens) / sizeof(kTokens[0]))]);
        break;
      case 1:
        if (!input.empty() && pos < input.size()) {
          input.erase(pos, 1 + rng() % 3);
        }
        break;
      case 2:
        input.insert(pos, 1, static_cast<char>(rng() % 256));
        break;
      default:
        if (!input.empty()) {
          const size_t from = rng() % input.size();
          input.insert(pos, input.substr(from, 1 + rng() % 8));
        }
        break;
    }
  }
  return input;
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> inputs;
  long mutations = 0;
  for (int i = 1; i < argc; i++) {
    if (std::strcmp(argv[i], "--mutations") == 0 && i + 1 < argc) {
      mutations = std::atol(argv[++i]);
      continue;
    }
    std::ifstream file(argv[i], std::ios::binary);
    if (!file) {
      std::fprintf(stderr, "cannot read %s\n", argv[i]);
      return 2;
    }
    inputs.emplace_back(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
  }
  if (inputs.empty()) {
    inputs.emplace_back();
  }
  for (const auto& input : inputs) {
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(input.data()), input.size());
  }
  std::mt19937 rng(12345);
  for (long m = 0; m < mutations; m++) {
    const std::string input = mutate(inputs[rng() % inputs.size()], rng);
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(input.data()), input.size());
  }
  std::printf("ran %zu inputs and %ld mutations\n", inputs.size(), mutations);
  return 0;
}
