// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "common/tree_workload.h"

#include <cstdio>
#include <system_error>

#include <fcntl.h>   // open() of /dev/null
#include <unistd.h>  // dup, dup2, getpid

#include "common/bench_nodes.h"
#include "common/xml_text.h"

namespace canopy_bench {

TreeWorkload::TreeWorkload(double nodes_per_tick) {
  nodes_per_step = nodes_per_tick;
  registerBenchNodes(factory_);
}

TreeWorkload::~TreeWorkload() {
  loggers_.clear();  // flushes and unsubscribes while the tree still exists
  tree_ = BT::Tree();
  for (const auto& path : temp_files_) {
    std::error_code ignored;
    for (const char* suffix : {"", "-journal", "-wal", "-shm"}) {
      std::filesystem::remove(path.string() + suffix, ignored);
    }
  }
  if (saved_stdout_ >= 0) {
    std::fflush(stdout);
    ::dup2(saved_stdout_, 1);
    ::close(saved_stdout_);
  }
}

void TreeWorkload::build(const std::string& xml_text, const Seed& seed) {
  auto blackboard = BT::Blackboard::create();
  if (seed) {
    seed(*blackboard);
  }
  tree_ = factory_.createTreeFromText(xml_text, blackboard);
}

void TreeWorkload::attach(std::shared_ptr<BT::StatusChangeLogger> logger) {
  loggers_.push_back(std::move(logger));
}

std::filesystem::path TreeWorkload::tempFile(const std::string& extension) {
  static int serial = 0;
  auto path = std::filesystem::temp_directory_path() /
              ("canopy_bench_" + std::to_string(::getpid()) + "_" +
               std::to_string(serial++) + extension);
  temp_files_.push_back(path);
  return path;
}

void TreeWorkload::silenceStdout() {
  if (saved_stdout_ >= 0) {
    return;
  }
  std::fflush(stdout);
  const int null_fd = ::open("/dev/null", O_WRONLY);
  if (null_fd < 0) {
    return;  // keep printing: slower, still correct
  }
  saved_stdout_ = ::dup(1);
  ::dup2(null_fd, 1);
  ::close(null_fd);
}

bool TreeWorkload::installCountingHook(const std::function<void()>& hook) {
  for (const auto& subtree : tree_.subtrees) {
    for (const auto& node : subtree->nodes) {
      node->setPostTickFunction([hook](BT::TreeNode&, BT::NodeStatus) {
        hook();
        return BT::NodeStatus::IDLE;  // IDLE: keep the node's own result
      });
    }
  }
  return true;
}

std::unique_ptr<TreeWorkload> makeSequenceOf(const std::string& leaf, int count,
                                             const TreeWorkload::Seed& seed) {
  auto workload = std::make_unique<TreeWorkload>(count + 1.0);
  workload->build(xml::document(xml::element("Sequence", "", xml::repeated(leaf, count))),
                  seed);
  return workload;
}

size_t countTreeNodes(const BT::Tree& tree) {
  size_t count = 0;
  for (const auto& subtree : tree.subtrees) {
    count += subtree->nodes.size();
  }
  return count;
}

}  // namespace canopy_bench
