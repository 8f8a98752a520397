// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Groot2Publisher out of memory: a request its server thread cannot
// allocate for costs that request (answered with an error), not the
// program. The binary's operator new is counting_allocator's, which can
// fail every allocation of the other threads.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <thread>

#include "counting_allocator.h"
#include "groot2_client.h"

using canopy_test::mainTree;
using namespace groot2_test;

namespace {
class Groot2OutOfMemory : public Groot2Fixture {};
}  // namespace

// The bad_alloc escaped the server thread: std::terminate.
TEST_F(Groot2OutOfMemory, ARequestTheServerCannotAllocateForIsAnsweredWithAnError) {
  load(mainTree(R"(<Sequence><SyncAction name="a"/></Sequence>)"));
  ASSERT_FALSE(ok('T').empty());  // the server's buffers have their room
  Parts reply;
  {
    canopy_test::OtherThreadsOutOfMemory no_memory;
    reply = client->request('T');
    EXPECT_GT(canopy_test::OtherThreadsOutOfMemory::failures(), 0u);
  }
  EXPECT_EQ(reply, (Parts{"error", "out of memory"}));
  // With memory again, the next requests are answered as before.
  const Parts tree_xml = ok('T');
  ASSERT_EQ(tree_xml.size(), 1u);
  EXPECT_NE(tree_xml[0].find("SyncAction"), std::string::npos);
  EXPECT_EQ(ok('S').size(), 1u);
}

namespace {
constexpr int kHung = -1;

// Runs `work` in a child process, which ends with the code `work` gives to
// _exit(). Returns that code, -signal when a signal ended the child, or
// kHung when it had not ended after 20 s (it is then killed).
int inChild(const std::function<void()>& work) {
  const pid_t pid = fork();
  if (pid == 0) {
    work();
    _exit(0);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return kHung;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}
}  // namespace

// Out of memory inside libzmq's zmq_socket(), a std::bad_alloc thrown through
// it left a socket half registered with the context, whose termination in the
// failed constructor then waited for it for good (a hang, with Debian 12's
// libzmq 4.3.4 at the 11th allocation). Each allocation of the constructor
// fails once, in a child process (_exit: no LeakSanitizer pass there, as a
// context abandoned this way is leaked on purpose). The constructor throws a
// bad_alloc or an ENOMEM zmq::error_t, or libzmq's own assertions abort the
// child (documented, docs/observability.md); no child hangs.
TEST(Groot2OutOfMemoryConstruction, AConstructorOutOfMemoryThrowsOrAbortsButNeverHangs) {
#if defined(__SANITIZE_THREAD__)
  // ThreadSanitizer ends a child of a multi-threaded process (the clients'
  // ZeroMQ context of the other tests) that starts threads, as libzmq does.
  GTEST_SKIP() << "fork() and new threads in the child: not under ThreadSanitizer";
#endif
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  const BT::Tree tree = factory.createTreeFromText(
      mainTree(R"(<Sequence><SyncAction name="a"/></Sequence>)"));
  unsigned port = 0;
  startPublisher(tree, port).reset();  // a free pair, for every child
  enum : int {
    kCompleted = 0,
    kOutOfMemory = 10,
    kOtherError = 11,
    kSilent = 12,
    kPortTaken = 13
  };
  size_t out_of_memory = 0;
  size_t aborted = 0;
  int port_changes = 0;
  bool completed = false;
  for (size_t n = 1; n < 2000 && !completed; n++) {
    const int end = inChild([&] {
      bool reached = false;
      try {
        reached = canopy_test::failNthAllocation(
            n, [&] { const BT::Groot2Publisher publisher(tree, port); });
      } catch (const std::bad_alloc&) {
        _exit(kOutOfMemory);
      } catch (const zmq::error_t& error) {
        if (error.num() == EADDRINUSE) {
          _exit(kPortTaken);  // another test binary took the pair meanwhile
        }
        _exit(error.num() == ENOMEM ? kOutOfMemory : kOtherError);
      } catch (...) {
        _exit(kOtherError);
      }
      // Reached and not thrown: the failure was absorbed (a cache); fine
      // only if the publisher worked, which its constructor returning says.
      _exit(reached ? kSilent : kCompleted);
    });
    ASSERT_NE(end, kHung) << "allocation " << n << " failing: the constructor hung";
    if (end == kPortTaken && port_changes < 20) {
      port_changes++;
      startPublisher(tree, port).reset();  // another free pair, and this n again
      n--;
      continue;
    }
    if (end == -SIGABRT) {
      aborted++;  // libzmq's own assertion or "FATAL ERROR: OUT OF MEMORY"
      continue;
    }
    ASSERT_TRUE(end == kCompleted || end == kOutOfMemory || end == kSilent)
        << "allocation " << n << " failing: child ended with " << end;
    out_of_memory += end == kOutOfMemory ? 1 : 0;
    completed = end == kCompleted;
  }
  EXPECT_TRUE(completed) << "the constructor never completed";
  EXPECT_GT(out_of_memory, 10u) << aborted << " aborted";
}
