// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include <cstdio>
#include <iostream>

#include "behaviortree_cpp/loggers/bt_cout_logger.h"
#include "types/status_text.h"

namespace BT {

StdCoutLogger::StdCoutLogger(const BT::Tree& tree)
    : StatusChangeLogger(tree.rootNode()) {}

StdCoutLogger::~StdCoutLogger() { unsubscribeFromTreeChanges(); }

namespace {

// "[<seconds>.<3 decimals>]: " from integer milliseconds, rounded to the
// nearest (printf's "%.3f" costs a thousand instructions per line).
void appendStamp(std::string& line, Duration timestamp) {
  int64_t ns = timestamp.count();
  const bool negative = ns < 0;
  if (negative) {
    ns = -ns;
  }
  const int64_t ms = (ns + 500000) / 1000000;
  char buffer[32];
  const int length = std::snprintf(buffer, sizeof(buffer), "[%s%lld.%03d]: ", negative ? "-" : "",
                                   static_cast<long long>(ms / 1000), static_cast<int>(ms % 1000));
  line.append(buffer, static_cast<size_t>(length));
}

}  // namespace

void StdCoutLogger::callback(Duration timestamp, const TreeNode& node,
                             NodeStatus prev_status, NodeStatus status) {
  constexpr size_t kNameWidth = 25;
  line_.clear();
  appendStamp(line_, timestamp);
  const std::string& name = node.name();
  line_ += name;
  if (name.size() < kNameWidth) {
    line_.append(kNameWidth - name.size(), ' ');
  }
  line_ += ' ';
  line_ += detail::coloredStatusText(prev_status);
  line_ += " -> ";
  line_ += detail::coloredStatusText(status);
  line_ += '\n';
  // One write and a flush per line, as std::endl did: the console shows each
  // change as it happens.
  std::cout.write(line_.data(), static_cast<std::streamsize>(line_.size()));
  std::cout.flush();
}

void StdCoutLogger::flush() { std::cout << std::flush; }

}  // namespace BT
