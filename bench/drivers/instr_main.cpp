// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Instruction-count driver and plain command-line runner over the case table.
//
//   canopy_bench_instr list [-v]                 default case names (-v: with summaries)
//   canopy_bench_instr <case> <rounds>           warm up, then run <rounds> steps inside
//                                                canopy_bench_measured_steps(); prints
//                                                one row
//   canopy_bench_instr table [rounds] [case...]  runs cases natively (default: all, 1000
//                                                rounds; create/N: rounds/100), prints a
//                                                table
//
// Under callgrind, count only the measured loop:
//   valgrind --tool=callgrind --collect-atstart=no
//            --toggle-collect=canopy_bench_measured_steps canopy_bench_instr sequence/100
//            2000
// Ir / rounds = instructions per step; warm-up, creation of the case and
// (for create/N) destruction of the created trees stay outside.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "common/workload.h"

// Stable, unmangled and never inlined: the name given to --toggle-collect.
extern "C" __attribute__((noinline)) long canopy_bench_measured_steps(
    canopy_bench::Workload* workload, long rounds) {
  long sum = 0;
  for (long i = 0; i < rounds; ++i) {
    sum += workload->step();
  }
  return sum;
}

namespace canopy_bench {

namespace {
struct Row {
  std::string name;
  double nodes = 0;
  long rounds = 0;
  double ns_per_step = 0;
  long status_sum = 0;
};

const char* const kRowFormat = "%-26s %12.1f %10ld %14.1f %10.2f %12ld\n";

void printHeader() {
  std::printf("%-26s %12s %10s %14s %10s %12s\n", "case", "nodes/step", "rounds",
              "ns/step", "ns/node", "status_sum");
}

void printRow(const Row& row) {
  std::printf(kRowFormat, row.name.c_str(), row.nodes, row.rounds, row.ns_per_step,
              row.nodes > 0 ? row.ns_per_step / row.nodes : 0.0, row.status_sum);
  std::fflush(stdout);
}

Row runOne(const std::string& name, long rounds) {
  WorkloadPtr workload = makeCase(name);
  Row row;
  row.name = name;
  row.rounds = rounds;
  row.nodes = countNodesPerStep(name, *workload);
  for (int i = 0; i < workload->warmUpSteps(); ++i) {
    workload->step();
  }
  workload->settle();
  workload->prepare(rounds);
  const auto start = std::chrono::steady_clock::now();
  row.status_sum = canopy_bench_measured_steps(workload.get(), rounds);
  const auto stop = std::chrono::steady_clock::now();
  workload->settle();
  row.ns_per_step = std::chrono::duration<double, std::nano>(stop - start).count() /
                    static_cast<double>(rounds);
  return row;
}

int list(bool verbose) {
  for (const auto& family : allFamilies()) {
    for (int size : family.default_sizes) {
      const std::string name = family.name + "/" + std::to_string(size);
      if (verbose) {
        std::printf("%-26s %s\n", name.c_str(), family.summary.c_str());
      } else {
        std::printf("%s\n", name.c_str());
      }
    }
  }
  return 0;
}

int table(long rounds, std::vector<std::string> names) {
  if (names.empty()) {
    names = defaultCaseNames();
  }
  printHeader();
  int failures = 0;
  for (const auto& name : names) {
    const bool creation = name.rfind("create/", 0) == 0;
    try {
      printRow(runOne(name, creation ? std::max(1L, rounds / 100) : rounds));
    } catch (const std::exception& error) {
      std::fprintf(stderr, "%s: %s\n", name.c_str(), error.what());
      ++failures;
    }
  }
  return failures == 0 ? 0 : 1;
}

int usage() {
  std::fprintf(stderr,
               "usage: canopy_bench_instr list [-v]\n"
               "       canopy_bench_instr <case> <rounds>\n"
               "       canopy_bench_instr table [rounds] [case ...]\n");
  return 2;
}
}  // namespace

}  // namespace canopy_bench

int main(int argc, char** argv) {
  using namespace canopy_bench;
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty()) {
      return usage();
    }
    if (args[0] == "list") {
      return list(args.size() > 1 && args[1] == "-v");
    }
    if (args[0] == "table") {
      long rounds = 1000;
      size_t first_case = 1;
      if (args.size() > 1 && std::strtol(args[1].c_str(), nullptr, 10) > 0) {
        rounds = std::strtol(args[1].c_str(), nullptr, 10);
        first_case = 2;
      }
      return table(rounds, {args.begin() + static_cast<long>(first_case), args.end()});
    }
    if (args.size() != 2 || std::strtol(args[1].c_str(), nullptr, 10) < 1) {
      return usage();
    }
    printHeader();
    printRow(runOne(args[0], std::strtol(args[1].c_str(), nullptr, 10)));
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "canopy_bench_instr: %s\n", error.what());
    return 1;
  }
}
