// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "common/workload.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace canopy_bench {

namespace {
// countNodesPerStep() counts about this many node ticks (at most 1000 steps):
// enough to average a tick loop over several episodes, cheap under callgrind.
constexpr long kCountedNodeTicks = 100000;

const CaseFamily* findFamily(const std::string& name) {
  for (const auto& family : allFamilies()) {
    if (family.name == name) {
      return &family;
    }
  }
  return nullptr;
}
}  // namespace

const FamilyList& allFamilies() {
  static const FamilyList families = [] {
    FamilyList out;
    addTickOverheadFamilies(out);
    addPortFamilies(out);
    addScriptingFamilies(out);
    addLoggerFamilies(out);
    addLargeTreeFamilies(out);
    addTickLoopFamilies(out);
    addCreationFamilies(out);
    return out;
  }();
  return families;
}

std::vector<std::string> defaultCaseNames() {
  std::vector<std::string> names;
  for (const auto& family : allFamilies()) {
    for (int size : family.default_sizes) {
      names.push_back(family.name + "/" + std::to_string(size));
    }
  }
  return names;
}

WorkloadPtr makeCase(const std::string& case_name) {
  const auto slash = case_name.rfind('/');
  if (slash == std::string::npos) {
    throw std::invalid_argument("case '" + case_name + "': expected <family>/<size>");
  }
  const CaseFamily* family = findFamily(case_name.substr(0, slash));
  if (family == nullptr) {
    throw std::invalid_argument("case '" + case_name + "': unknown family (see `list`)");
  }
  const std::string size_text = case_name.substr(slash + 1);
  char* end = nullptr;
  const long size = std::strtol(size_text.c_str(), &end, 10);
  if (size_text.empty() || *end != '\0' || size < 1 || size > 1000000) {
    throw std::invalid_argument("case '" + case_name + "': size must be 1..1000000");
  }
  return family->make(static_cast<int>(size));
}

double countNodesPerStep(const std::string& case_name, const Workload& workload) {
  if (workload.nodes_per_step > 0) {
    return workload.nodes_per_step;
  }
  auto probe = makeCase(case_name);
  for (int i = 0; i < probe->warmUpSteps(); ++i) {
    probe->step();
  }
  long calls = 0;
  if (!probe->installCountingHook([&calls] { ++calls; })) {
    return 0;
  }
  probe->step();
  long steps = 1;
  const long wanted =
      std::min(1000L, std::max(1L, kCountedNodeTicks / std::max(1L, calls)));
  for (; steps < wanted; ++steps) {
    probe->step();
  }
  probe->settle();
  return static_cast<double>(calls) / steps;
}

}  // namespace canopy_bench
