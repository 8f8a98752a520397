// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A minimal Groot2 for the tests: a ZeroMQ REQ client for the request port,
// a SUB socket for breakpoint notifications, and a fixture that runs a
// Groot2Publisher on a free pair of ports.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>
#include <zmq.hpp>
#include <zmq_addon.hpp>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/loggers/groot2_publisher.h"
#include "test_nodes.h"

namespace groot2_test {

using Parts = std::vector<std::string>;
using std::chrono::milliseconds;

inline zmq::context_t& clientContext() {
  static zmq::context_t context;
  return context;
}

/// Constructs a publisher on the first free pair of ports from a base that
/// depends on the process id (test binaries may run in parallel).
inline std::unique_ptr<BT::Groot2Publisher> startPublisher(const BT::Tree& tree,
                                                           unsigned& port) {
  const unsigned base = 28000 + static_cast<unsigned>(getpid() % 500) * 4;
  for (unsigned attempt = 0; attempt < 200; attempt++) {
    port = base + attempt * 2;
    try {
      return std::make_unique<BT::Groot2Publisher>(tree, port);
    } catch (const zmq::error_t& err) {
      if (err.num() != EADDRINUSE) {
        throw;
      }
    }
  }
  throw std::runtime_error("no free port pair for the Groot2 publisher");
}

/// The 6-byte request header: protocol, type, unique id (LE).
inline std::string requestHeader(char type, uint32_t unique_id, uint8_t protocol = 2) {
  std::string out;
  out.push_back(static_cast<char>(protocol));
  out.push_back(type);
  for (int i = 0; i < 4; i++) {
    out.push_back(static_cast<char>((unique_id >> (8 * i)) & 0xFF));
  }
  return out;
}

inline uint8_t byteAt(const std::string& buffer, size_t i) {
  return static_cast<uint8_t>(buffer.at(i));
}

inline uint32_t readU32(const std::string& buffer, size_t offset) {
  uint32_t value = 0;
  for (int i = 0; i < 4; i++) {
    value |= uint32_t(byteAt(buffer, offset + i)) << (8 * i);
  }
  return value;
}

/// A REQ client. A request that gets no reply within the timeout returns no
/// parts (and the socket is recreated, as REQ cannot send twice in a row).
class Client {
 public:
  explicit Client(unsigned port, int timeout_ms = 5000)
      : endpoint_("tcp://127.0.0.1:" + std::to_string(port)), timeout_ms_(timeout_ms) {
    connect();
  }

  /// Sends `parts` as one multipart message and returns the reply's parts.
  Parts send(const Parts& parts) {
    for (size_t i = 0; i < parts.size(); i++) {
      const auto flags =
          i + 1 < parts.size() ? zmq::send_flags::sndmore : zmq::send_flags::none;
      if (!socket_->send(zmq::buffer(parts[i]), flags)) {
        connect();
        return {};
      }
    }
    std::vector<zmq::message_t> reply;
    if (!zmq::recv_multipart(*socket_, std::back_inserter(reply))) {
      connect();
      return {};
    }
    Parts out;
    for (const auto& part : reply) {
      out.push_back(part.to_string());
    }
    return out;
  }

  /// A request of `type` with a fresh unique id (kept in lastId()).
  Parts request(char type, std::optional<std::string> payload = std::nullopt) {
    last_id_ = static_cast<uint32_t>(rng_());
    Parts parts{requestHeader(type, last_id_)};
    if (payload) {
      parts.push_back(*payload);
    }
    return send(parts);
  }

  uint32_t lastId() const { return last_id_; }

  /// Closes the socket at once (linger 0), dropping anything unsent/unread.
  void close() { socket_.reset(); }

 private:
  void connect() {
    socket_ = std::make_unique<zmq::socket_t>(clientContext(), zmq::socket_type::req);
    socket_->set(zmq::sockopt::linger, 0);
    socket_->set(zmq::sockopt::rcvtimeo, timeout_ms_);
    socket_->set(zmq::sockopt::sndtimeo, timeout_ms_);
    socket_->connect(endpoint_);
  }

  std::string endpoint_;
  int timeout_ms_;
  std::unique_ptr<zmq::socket_t> socket_;
  std::mt19937 rng_{std::random_device{}()};
  uint32_t last_id_ = 0;
};

/// A SUB socket on the publisher's notification port, subscribed to all.
class Subscriber {
 public:
  explicit Subscriber(unsigned port) : socket_(clientContext(), zmq::socket_type::sub) {
    socket_.set(zmq::sockopt::linger, 0);
    socket_.set(zmq::sockopt::subscribe, "");
    socket_.connect("tcp://127.0.0.1:" + std::to_string(port + 1));
  }

  /// The next message, or nothing within `timeout`.
  std::optional<Parts> receive(milliseconds timeout) {
    socket_.set(zmq::sockopt::rcvtimeo, static_cast<int>(timeout.count()));
    std::vector<zmq::message_t> message;
    if (!zmq::recv_multipart(socket_, std::back_inserter(message))) {
      return std::nullopt;
    }
    Parts out;
    for (const auto& part : message) {
      out.push_back(part.to_string());
    }
    return out;
  }

  /// Discards every message already received.
  void drain() {
    while (receive(milliseconds(0))) {
    }
  }

 private:
  zmq::socket_t socket_;
};

/// Polls `predicate` until it holds or `timeout` passes.
inline bool waitUntil(const std::function<bool()>& predicate,
                      milliseconds timeout = milliseconds(5000)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!predicate()) {
    if (std::chrono::steady_clock::now() > deadline) {
      return false;
    }
    std::this_thread::sleep_for(milliseconds(1));
  }
  return true;
}

/// Runs `action` on another thread; aborts the test binary if it does not
/// return within `timeout` (a deadlock must fail, not hang the test run).
inline void finishWithin(milliseconds timeout, const char* what,
                         const std::function<void()>& action) {
  std::atomic<bool> done{false};
  std::thread worker([&] {
    action();
    done = true;
  });
  if (!waitUntil([&] { return done.load(); }, timeout)) {
    std::fprintf(stderr, "deadlock: %s did not return within %lld ms\n", what,
                 static_cast<long long>(timeout.count()));
    std::abort();
  }
  worker.join();
}

/// One tickExactlyOnce() of a tree on its own thread.
class TickThread {
 public:
  explicit TickThread(BT::Tree& tree)
      : thread_([this, &tree] {
          result_ = tree.tickExactlyOnce();
          done_ = true;
        }) {}
  ~TickThread() { join(); }

  bool done() const { return done_.load(); }
  bool waitDone(milliseconds timeout = milliseconds(5000)) const {
    return waitUntil([this] { return done(); }, timeout);
  }
  /// Joins; aborts if the tick is still blocked after a while.
  void join() {
    if (!thread_.joinable()) {
      return;
    }
    if (!waitDone(milliseconds(10000))) {
      std::fprintf(stderr, "deadlock: the tick thread is still blocked\n");
      std::abort();
    }
    thread_.join();
  }
  BT::NodeStatus result() const { return result_.load(); }

 private:
  std::atomic<bool> done_{false};
  std::atomic<BT::NodeStatus> result_{BT::NodeStatus::IDLE};
  std::thread thread_;
};

/// A hook object for `I` (position 0 PRE / 1 POST, mode 0 BREAKPOINT / 1 REPLACE).
inline std::string hookJson(uint16_t uid, int position, int mode,
                            const std::string& desired_status, bool once = false,
                            bool enabled = true) {
  return "{\"uid\":" + std::to_string(uid) + ",\"position\":" + std::to_string(position) +
         ",\"mode\":" + std::to_string(mode) +
         ",\"enabled\":" + (enabled ? "true" : "false") +
         ",\"once\":" + (once ? "true" : "false") + ",\"desired_status\":\"" +
         desired_status + "\"}";
}

constexpr int kPre = 0;
constexpr int kPost = 1;
constexpr int kBreakpoint = 0;
constexpr int kReplace = 1;

/// A tree with a publisher on a free port and a client connected to it.
class Groot2Fixture : public ::testing::Test {
 protected:
  Groot2Fixture() { canopy_test::registerTestNodes(factory); }

  void load(const std::string& xml) {
    tree = factory.createTreeFromText(xml);
    publisher = startPublisher(tree, port);
    client = std::make_unique<Client>(port);
  }

  void TearDown() override {
    client.reset();
    publisher.reset();  // releases a breakpoint a failed test left blocked
    ticker.reset();
  }

  uint16_t uidOf(const std::string& name) {
    auto* node = canopy_test::findNode<BT::TreeNode>(tree, name);
    EXPECT_NE(node, nullptr) << name;
    return node != nullptr ? node->UID() : 0;
  }

  /// A request that must succeed: returns the parts after the reply header.
  Parts ok(char type, std::optional<std::string> payload = std::nullopt) {
    Parts reply = client->request(type, std::move(payload));
    EXPECT_FALSE(reply.empty()) << "no reply to '" << type << "'";
    if (reply.empty()) {
      return {};
    }
    EXPECT_EQ(reply[0].size(), 22u) << "'" << type << "' got: " << reply[0] << " "
                                    << (reply.size() > 1 ? reply[1] : "");
    return Parts(reply.begin() + 1, reply.end());
  }

  /// Makes `sub` receive everything the publisher sends from now on. A
  /// subscription reaches the PUB socket some time after connect (the slow
  /// joiner problem), so tick with a REPLACE hook that changes nothing on
  /// `probe_uid` (it announces itself at every tick) until an `N` arrives.
  void syncSubscriber(Subscriber& sub, uint16_t probe_uid) {
    ok('I', hookJson(probe_uid, kPre, kReplace, "SKIPPED"));
    bool joined = false;
    for (int i = 0; i < 250 && !joined; i++) {
      tree.tickExactlyOnce();
      joined = sub.receive(milliseconds(20)).has_value();
    }
    ASSERT_TRUE(joined) << "the SUB socket never received a notification";
    ok('R', "{\"uid\":" + std::to_string(probe_uid) + ",\"position\":0}");
    sub.drain();
  }

  BT::BehaviorTreeFactory factory;
  BT::Tree tree;
  unsigned port = 0;
  std::unique_ptr<BT::Groot2Publisher> publisher;
  std::unique_ptr<Client> client;
  std::unique_ptr<TickThread> ticker;
};

}  // namespace groot2_test
