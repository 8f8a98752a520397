// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The public BT::TimerQueue<> (spec 07 §5): handlers run on its thread after
// their delay; cancelling is asynchronous, and a cancelled handler is still
// called, with aborted=true, also when the queue is destroyed.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <future>
#include <mutex>
#include <thread>

#include "behaviortree_cpp/utils/timer_queue.h"

namespace {

using namespace std::chrono_literals;

TEST(TimerQueue, RunsAHandlerAfterItsDelay_AndCancelAbortsAPendingOne) {
  BT::TimerQueue<> queue;
  std::promise<bool> fired;
  std::promise<bool> cancelled;
  queue.add(5ms, [&fired](bool aborted) { fired.set_value(aborted); });
  const uint64_t id = queue.add(10s, [&cancelled](bool aborted) { cancelled.set_value(aborted); });
  EXPECT_FALSE(fired.get_future().get());  // ran, not aborted
  EXPECT_EQ(queue.cancel(id), 1u);
  EXPECT_TRUE(cancelled.get_future().get());  // called, aborted
  EXPECT_EQ(queue.cancel(id), 0u);            // no longer pending
}

TEST(TimerQueue, DestroyingTheQueueCallsEveryPendingHandlerAborted) {
  // 4.x cancels everything and joins its thread, which runs the handlers
  // with aborted=true first; dropping them broke the promises they held.
  std::atomic<int> aborted_calls{0};
  std::future<bool> result;
  {
    BT::TimerQueue<> queue;
    for (int i = 0; i < 5; ++i) {
      queue.add(10s, [&aborted_calls](bool aborted) { aborted_calls += aborted ? 1 : 0; });
    }
    auto promise = std::make_shared<std::promise<bool>>();
    result = promise->get_future();
    queue.add(10s, [promise](bool aborted) { promise->set_value(aborted); });
  }
  EXPECT_EQ(aborted_calls.load(), 5);
  ASSERT_EQ(result.wait_for(0s), std::future_status::ready);
  EXPECT_TRUE(result.get());
}

TEST(TimerQueue, AHandlerArmedWhileTheQueueIsDestroyedIsCalledAborted) {
  // A periodic handler re-arms itself unless aborted. Running while the queue
  // is destroyed, it arms one more: the destructor dropped that one uncalled,
  // breaking the promise it held.
  std::future<bool> rearmed;
  std::promise<void> started;
  std::atomic<bool> leaving{false};
  {
    BT::TimerQueue<> queue;
    auto promise = std::make_shared<std::promise<bool>>();
    rearmed = promise->get_future();
    queue.add(1ms, [&, promise](bool aborted) {
      if (aborted) {
        return;
      }
      started.set_value();
      while (!leaving) {
        std::this_thread::yield();
      }
      // Long enough for the destructor to be draining (were it not yet, the
      // timer below would be cancelled by it, and called aborted all the same).
      std::this_thread::sleep_for(50ms);
      queue.add(10s,
                [promise](bool again_aborted) { promise->set_value(again_aborted); });
    });
    started.get_future().wait();
    leaving = true;
  }
  ASSERT_EQ(rearmed.wait_for(0s), std::future_status::ready);
  EXPECT_TRUE(rearmed.get());
}

TEST(TimerQueue, AHandlerThatAlwaysReArmsDoesNotKeepTheDestructorRunning) {
  // Re-arming whatever it is told: called aborted while the queue drains, it
  // arms again, and each such timer called aborted at once ran it again, for
  // ever. The one it arms from an aborted call is dropped, as in 4.x (a hang
  // here is ctest's timeout).
  std::atomic<int> aborted_calls{0};
  std::atomic<int> calls{0};
  // With a 0 ms period, the timer armed from the aborted call, once armed as
  // a timer, fired before the destructor could see the queue idle, and its
  // re-arm was called aborted again: for ever too.
  for (const std::chrono::milliseconds period : {10000ms, 0ms}) {
    SCOPED_TRACE(period.count());
    calls = 0;
    aborted_calls = 0;
    {
      std::function<void(bool)> tick;  // outlives the queue, whose handlers use it
      BT::TimerQueue<> queue;
      tick = [&](bool aborted) {
        calls++;
        aborted_calls += aborted ? 1 : 0;
        if (aborted_calls < 1000) {  // a regression fails here instead of hanging
          queue.add(period, tick);
        }
      };
      queue.add(10s, tick);  // pending when the queue is destroyed: nothing runs before
    }
    EXPECT_EQ(calls.load(), 1);
    EXPECT_EQ(aborted_calls.load(), 1);
  }
}

TEST(TimerQueue, CancelDoesNotWaitForARunningHandler) {
  // The handler waits for a mutex the cancelling thread holds: a cancel that
  // waited for the handler would never return.
  BT::TimerQueue<> queue;
  std::mutex shared;
  std::promise<void> started;
  std::atomic<bool> finished{false};
  std::unique_lock<std::mutex> held(shared);
  const uint64_t id = queue.add(1ms, [&](bool) {
    started.set_value();
    std::lock_guard<std::mutex> lock(shared);
    finished = true;
  });
  started.get_future().wait();
  EXPECT_EQ(queue.cancel(id), 0u);  // already running: not pending
  EXPECT_EQ(queue.cancelAll(), 0u);
  EXPECT_FALSE(finished.load());
  held.unlock();
  // The destructor waits for it.
}

}  // namespace
