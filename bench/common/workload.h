// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The case table every benchmark driver shares. A case is "<family>/<size>"
// (e.g. sequence/1000); its family builds a Workload, and every driver
// (Google Benchmark, allocation counting, the callgrind instruction driver)
// measures the same Workload::step(), so times, allocations and instruction
// counts always describe the same tree.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace canopy_bench {

/// One benchmark case, built and ready: step() is the unit every driver measures.
/// Not thread-safe; drivers use it from one thread.
class Workload {
 public:
  virtual ~Workload() = default;

  /// The measured unit: one root tick, one tick-loop iteration or one tree
  /// creation. Returns a value the drivers accumulate (so nothing is elided).
  /// Throws whatever the library throws; a benchmark case never should.
  virtual int step() = 0;

  /// Untimed cleanup after a batch of steps (creation: drops the created trees).
  virtual void settle() {}

  /// Called (untimed) before `rounds` steps are measured in one batch, so
  /// that what the steps keep is made room for first (creation: the vector
  /// of created trees would otherwise grow inside the measured region).
  virtual void prepare(long /*rounds*/) {}

  /// Steps run (and settled) before anything is measured: RUNNING nodes
  /// start, lazy caches fill.
  virtual int warmUpSteps() const { return 16; }

  /// executeTick() calls per step, or nodes per created tree. 0 means "count
  /// them": see countNodesPerStep().
  double nodes_per_step = 0;

  /// True when step() creates a tree instead of ticking one.
  bool creates_trees = false;

  /// Installs `hook` as post-tick callback of every node this workload ticks
  /// (used on a throw-away instance only: hooks change the tick path).
  /// Returns false when the workload cannot be counted that way.
  virtual bool installCountingHook(const std::function<void()>& /*hook*/) {
    return false;
  }
};

using WorkloadPtr = std::unique_ptr<Workload>;

/// A parametrised set of cases: `<name>/<size>` for any size >= 1.
struct CaseFamily {
  std::string name;                // e.g. "sequence"
  std::string summary;             // one line, printed by `list -v`
  std::vector<int> default_sizes;  // the sizes run by default
  std::function<WorkloadPtr(int size)> make;
};

using FamilyList = std::vector<CaseFamily>;

/// Every family of every workload folder. Built on first use; thread-safe.
const FamilyList& allFamilies();

/// "<family>/<size>" for each family and default size, in table order.
std::vector<std::string> defaultCaseNames();

/// Builds the workload of `case_name`. Throws std::invalid_argument naming
/// the case when the family is unknown or the size is not an integer >= 1.
WorkloadPtr makeCase(const std::string& case_name);

/// Nodes per step of `workload` (built from `case_name`): its declared value,
/// or, when 0, the average number of executeTick() calls per step counted on
/// a second instance with post-tick hooks over a few steps after warm-up.
double countNodesPerStep(const std::string& case_name, const Workload& workload);

// Registration functions, one per workload folder (defined there).
void addTickOverheadFamilies(FamilyList& out);
void addPortFamilies(FamilyList& out);
void addScriptingFamilies(FamilyList& out);
void addLoggerFamilies(FamilyList& out);
void addLargeTreeFamilies(FamilyList& out);
void addTickLoopFamilies(FamilyList& out);
void addCreationFamilies(FamilyList& out);

}  // namespace canopy_bench
