// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <chrono>
#include <memory>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/loggers/abstract_logger.h"
#include "behaviortree_cpp/loggers/groot2_protocol.h"

namespace BT {

/// Lets Groot2 (or any client of the protocol in docs/formats/groot2.md)
/// monitor a tree over ZeroMQ: a request server on `server_port` (REQ/REP framing) and a
/// publisher on `server_port + 1` (PUB) for breakpoint notifications. It can
/// show the tree, its statuses and blackboards, record transitions, pause
/// the tree at breakpoints and inject results into nodes.
///
/// The tick thread only updates a status buffer; requests are served by a
/// background thread. Breakpoints block the tick thread until the client
/// releases them, the client stops polling for longer than the heartbeat
/// delay, or the publisher is destroyed. The publisher must not outlive the
/// tree. Available when Canopy is built with BTCPP_GROOT_INTERFACE.
class Groot2Publisher : public StatusChangeLogger {
 public:
  /// Binds tcp://*:server_port and tcp://*:server_port+1; a zmq::error_t
  /// (e.g. EADDRINUSE) propagates when a port is taken.
  Groot2Publisher(const BT::Tree& tree, unsigned server_port = 1667);
  ~Groot2Publisher() override;

  Groot2Publisher(const Groot2Publisher&) = delete;
  Groot2Publisher& operator=(const Groot2Publisher&) = delete;

  /// How long without any request before the client is considered gone and
  /// every hook is disabled (default 5000 ms).
  void setMaxHeartbeatDelay(std::chrono::milliseconds delay);
  std::chrono::milliseconds maxHeartbeatDelay() const;

 private:
  void callback(Duration timestamp, const TreeNode& node, NodeStatus prev_status,
                NodeStatus status) override;
  void flush() override;
  void nodeDestroyed(const TreeNode& node) override;

  struct PImpl;
  std::unique_ptr<PImpl> _p;
};

}  // namespace BT
