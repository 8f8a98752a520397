// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A Groot2Publisher whose threads cannot all be started (a thread limit, a
// full process table) throws and leaves nothing running: pthread_create is
// interposed here and made to fail for the publisher's server thread, then
// for its heartbeat's. ZeroMQ's own threads are not counted: libzmq aborts
// the program when it cannot start them (docs/observability.md).
#include <dlfcn.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <pthread.h>
#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <system_error>

#include "behaviortree_cpp/bt_factory.h"
#include "groot2_client.h"

namespace {
std::atomic<int> g_fail_on_call{0};  // 0: never
std::atomic<int> g_calls{0};         // threads started but ZeroMQ's

bool startsInLibzmq(void* (*start)(void*)) {
  Dl_info info{};
  return dladdr(reinterpret_cast<void*>(start), &info) != 0 &&
         info.dli_fname != nullptr && std::strstr(info.dli_fname, "libzmq") != nullptr;
}
}  // namespace

// GCC's sanitizer runtimes are shared libraries after the executable, so
// the real function found next is their interceptor. Clang links them into
// the executable, where this definition would replace the interceptor.
#if !defined(__clang__)
#if defined(__SANITIZE_THREAD__)
extern "C" void __tsan_ignore_thread_begin();
extern "C" void __tsan_ignore_thread_end();

namespace {
// Under ThreadSanitizer, libzmq's own threads (its I/O and reaper threads)
// start with their memory accesses ignored. libzmq is not built with TSan:
// what a socket's owner hands its I/O thread goes through queues TSan cannot
// see, and when that thread reads it through libstdc++ (an endpoint string
// compared or formatted) no frame is libzmq's, so tests/tsan.supp cannot
// match the report. Our publisher's code never runs on those threads; the
// test binary's counting operator new does (libzmq allocates through it),
// and touches only atomics and thread-locals. Synchronisation is still
// recorded there, so the ordering between our own threads is kept.
//
// libzmq starts all its threads through one routine, with its own argument:
// kept here, no allocation in pthread_create (the out-of-memory tests count
// allocations) and no per-thread record to reuse.
std::atomic<void* (*)(void*)> g_zmq_routine{nullptr};

struct IgnoredThread {  // ended also when the thread ends by unwinding (pthread_exit)
  IgnoredThread() { __tsan_ignore_thread_begin(); }
  ~IgnoredThread() { __tsan_ignore_thread_end(); }  // TSan requires it ended
  IgnoredThread(const IgnoredThread&) = delete;
  IgnoredThread& operator=(const IgnoredThread&) = delete;
};

void* startIgnored(void* argument) {
  const IgnoredThread ignored;
  return g_zmq_routine.load()(argument);
}
}  // namespace
#endif

extern "C" int pthread_create(pthread_t* thread, const pthread_attr_t* attributes,
                              void* (*start)(void*), void* argument) noexcept {
  using Create = int (*)(pthread_t*, const pthread_attr_t*, void* (*)(void*), void*);
  static const auto real = reinterpret_cast<Create>(dlsym(RTLD_NEXT, "pthread_create"));
  const bool zmq_thread = startsInLibzmq(start);
  const int fail_on = g_fail_on_call.load();
  if (fail_on > 0 && !zmq_thread && g_calls.fetch_add(1) + 1 == fail_on) {
    return EAGAIN;
  }
#if defined(__SANITIZE_THREAD__)
  void* (*expected)(void*) = nullptr;
  if (zmq_thread &&
      (g_zmq_routine.compare_exchange_strong(expected, start) || expected == start)) {
    return real(thread, attributes, &startIgnored, argument);
  }
#endif
  return real(thread, attributes, start, argument);
}
#endif

TEST(Groot2PublisherStart, ThrowsAndStopsWhatItStarted_WhenAThreadCannotBeStarted) {
#if defined(__clang__)
  GTEST_SKIP() << "pthread_create is interposed with GCC's runtime layout only";
#endif
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(R"(
    <root BTCPP_format="4"><BehaviorTree ID="Main"><AlwaysSuccess/></BehaviorTree></root>)");
  // The server's thread first, the heartbeat's second (then nothing else).
  g_calls = 0;
  g_fail_on_call = 1000;
  unsigned port = 0;
  groot2_test::startPublisher(tree, port).reset();
  g_fail_on_call = 0;
  ASSERT_EQ(g_calls.load(), 2);

  for (const int fail_on : {2, 1}) {
    g_calls = 0;
    g_fail_on_call = fail_on;
    try {
      groot2_test::startPublisher(tree, port);
      ADD_FAILURE() << "no exception when thread " << fail_on << " cannot start";
    } catch (const std::system_error& error) {
      EXPECT_EQ(error.code().value(), EAGAIN) << error.what();
      const std::string expected = fail_on == 1 ? "server" : "heartbeat";
      EXPECT_NE(std::string(error.what())
                    .find("Groot2Publisher: cannot start the " + expected + " thread"),
                std::string::npos)
          << error.what();
    }
    g_fail_on_call = 0;
  }
  // Nothing was left bound or running: the last port tried serves again.
  auto publisher = std::make_unique<BT::Groot2Publisher>(tree, port);
  groot2_test::Client client(port);
  EXPECT_FALSE(client.request('T').empty());
  EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::SUCCESS);
}

// A port in use is still a zmq::error_t with EADDRINUSE (4.x's callers catch
// it to try the next port), and its text now says which socket and port:
// ZeroMQ's own was only "Address already in use".
TEST(Groot2PublisherStart, APortInUseIsAZmqErrorNamingTheSocketAndThePort) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(
      R"(<root BTCPP_format="4"><BehaviorTree ID="M"><AlwaysSuccess/></BehaviorTree></root>)");
  unsigned port = 0;
  const auto first = groot2_test::startPublisher(tree, port);
  try {
    BT::Groot2Publisher second(tree, port);
    FAIL() << "no exception";
  } catch (const zmq::error_t& err) {
    EXPECT_EQ(err.num(), EADDRINUSE);
    EXPECT_EQ(
        std::string(err.what()),
        "Groot2Publisher: cannot bind its server (request/reply) socket to TCP port " +
            std::to_string(port) + ": Address already in use");
  }
  // The first one still answers: the failed one took nothing from it.
  groot2_test::Client client(port);
  EXPECT_FALSE(client.request('T').empty());
}

// No descriptor left for ZeroMQ's context: still a zmq::error_t with its
// code, and a text that says what could not be made (ZeroMQ's own was only
// "Too many open files").
TEST(Groot2PublisherStart, NoDescriptorForTheContextIsAZmqErrorNamingThePublisher) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(
      R"(<root BTCPP_format="4"><BehaviorTree ID="M"><AlwaysSuccess/></BehaviorTree></root>)");
  {
    // UBSan's check of a dynamic type needs descriptors the first time it
    // meets the type (it probes the memory through a pipe): a publisher made
    // and destroyed first leaves nothing for it to check below.
    unsigned port = 0;
    groot2_test::startPublisher(tree, port);
  }
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_NOFILE, &saved), 0);
  // The lowest free descriptor as the limit: the next descriptor this
  // process opens (the context's event descriptor) is refused.
  const int probe = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  ASSERT_GE(probe, 0);
  ::close(probe);
  rlimit lowered = saved;
  lowered.rlim_cur = static_cast<rlim_t>(probe);
  ASSERT_EQ(::setrlimit(RLIMIT_NOFILE, &lowered), 0);
  std::exception_ptr error;
  try {
    BT::Groot2Publisher publisher(tree, 1666);
  } catch (...) {
    error = std::current_exception();  // looked at once UBSan has descriptors again
  }
  ASSERT_EQ(::setrlimit(RLIMIT_NOFILE, &saved), 0);
  ASSERT_TRUE(error) << "no exception";
  int code = 0;
  std::string text;
  try {
    std::rethrow_exception(error);
  } catch (const zmq::error_t& err) {
    code = err.num();
    text = err.what();
  }
  EXPECT_EQ(code, EMFILE);
  EXPECT_EQ(
      text,
      "Groot2Publisher: cannot create its ZeroMQ context and sockets: Too many open "
      "files");
}
