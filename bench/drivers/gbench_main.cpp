// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Google Benchmark driver over the case table. Built twice:
//   canopy_bench         timings
//   canopy_bench_allocs  the same with alloc_probe_counting.cpp: adds
//                        allocs_per_step / bytes_per_step, and for create/N
//                        retained_bytes / peak_bytes (do not quote its times).
// Usage: canopy_bench [--benchmark_* flags] [case ...]
// Without cases, runs every default case (`canopy_bench_instr list`); a case
// may use any size, e.g. `canopy_bench sequence/50000`.
#include <benchmark/benchmark.h>

#include <exception>
#include <map>
#include <string>
#include <vector>

#include "common/alloc_probe.h"
#include "common/workload.h"

namespace canopy_bench {

namespace {
// Nodes per step, counted once per case (gbench runs a case several times).
double nodesOf(const std::string& name, const Workload& workload) {
  static std::map<std::string, double> cache;
  auto found = cache.find(name);
  if (found == cache.end()) {
    found = cache.emplace(name, countNodesPerStep(name, workload)).first;
  }
  return found->second;
}

// For creation: heap held by one created tree, and the peak while creating it.
void measureRetained(benchmark::State& state, Workload& workload) {
  resetAllocPeak();
  const AllocSnapshot before = allocSnapshot();
  workload.step();
  const AllocSnapshot after = allocSnapshot();
  workload.settle();
  state.counters["retained_bytes"] = static_cast<double>(after.live - before.live);
  state.counters["peak_bytes"] = static_cast<double>(after.peak - before.live);
}

void measureCase(benchmark::State& state, const std::string& name) {
  WorkloadPtr workload = makeCase(name);
  const double nodes = nodesOf(name, *workload);
  for (int i = 0; i < workload->warmUpSteps(); ++i) {
    workload->step();
  }
  workload->settle();
  if (workload->creates_trees && allocCountingEnabled()) {
    measureRetained(state, *workload);
  }
  const AllocSnapshot before = allocSnapshot();
  for (auto _ : state) {
    benchmark::DoNotOptimize(workload->step());
    if (workload->creates_trees) {
      state.PauseTiming();  // tree destruction is not part of creation
      workload->settle();
      state.ResumeTiming();
    }
  }
  const AllocSnapshot after = allocSnapshot();
  workload->settle();
  const auto steps = static_cast<double>(state.iterations());
  state.counters["nodes"] = nodes;
  if (allocCountingEnabled()) {
    state.counters["allocs_per_step"] =
        static_cast<double>(after.allocs - before.allocs) / steps;
    state.counters["bytes_per_step"] =
        static_cast<double>(after.bytes - before.bytes) / steps;
  }
}

// Set by a case that failed: the run then exits with 1 (ctest's smoke tests
// and run.py see it).
bool g_failed = false;

// A case that throws is reported as an error; the other cases still run.
void runCase(benchmark::State& state, const std::string& name) {
  try {
    measureCase(state, name);
  } catch (const std::exception& error) {
    g_failed = true;
    state.SkipWithError(error.what());
  }
}
}  // namespace

}  // namespace canopy_bench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);  // removes the --benchmark_* flags it knows
  std::vector<std::string> names(argv + 1, argv + argc);
  if (names.empty()) {
    names = canopy_bench::defaultCaseNames();
  }
  for (const auto& name : names) {
    auto* bench = benchmark::RegisterBenchmark(
        name.c_str(),
        [name](benchmark::State& state) { canopy_bench::runCase(state, name); });
    if (name.rfind("create/", 0) == 0) {
      bench->Unit(benchmark::kMicrosecond);
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return canopy_bench::g_failed ? 1 : 0;
}
