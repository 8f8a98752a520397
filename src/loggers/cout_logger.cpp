// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "behaviortree_cpp/loggers/bt_cout_logger.h"
#include "types/status_text.h"

namespace BT {

// Subscribes in the body, once the object is complete: subscribed from the
// base's constructor, a tree ticking on another thread could call callback()
// before this class's vtable and members exist (a pure virtual call).
StdCoutLogger::StdCoutLogger(const BT::Tree& tree) {
  try {
    subscribeToTreeChanges(tree.rootNode());
  } catch (...) {
    // Out of memory part-way: detached here, while the members exist. The
    // base's destructor detached it only after `line_` was freed, and a tick
    // on another thread meanwhile wrote from the freed buffer.
    unsubscribeFromTreeChanges();
    throw;
  }
}

StdCoutLogger::~StdCoutLogger() { unsubscribeFromTreeChanges(); }

namespace {

// "[<seconds>.<3 decimals>]: " exactly as 12 §3 prints it: the seconds as a
// double, rounded by printf. (Rounding the integer nanoseconds instead gave
// another last digit on about one line in 11,500, where the double of a
// half millisecond falls just below it: 1.0005 s printed 1.001, not 1.000.)
void appendStamp(std::string& line, Duration timestamp) {
  const double seconds = std::chrono::duration<double>(timestamp).count();
  char buffer[48];
  const int length = std::snprintf(buffer, sizeof(buffer), "[%.3f]: ", seconds);
  if (length > 0) {
    line.append(buffer, std::min(static_cast<size_t>(length), sizeof(buffer) - 1));
  }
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
