// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Hands records from the tick thread to a logger's writer thread. push() is
// a short critical section under an EntryMutex (one atomic instruction each
// way, no notification: the writer wakes on its own every few milliseconds)
// into a vector whose capacity is reused, so logging allocates nothing in
// steady state and the tick thread never waits for the disk.
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "behaviortree_cpp/utils/entry_mutex.h"

namespace BT::detail {

template <typename Record>
class RecordQueue {
 public:
  void push(Record record) {
    std::lock_guard<EntryMutex> lock(mutex_);
    pending_.push_back(std::move(record));
  }
  /// Appends several records in one critical section: `fill(pending)`
  /// push_backs them into the queue's vector.
  template <typename Fill>
  void pushBatch(Fill&& fill) {
    std::lock_guard<EntryMutex> lock(mutex_);
    fill(pending_);
  }
  /// Moves the pending records into `out` (cleared first; the buffers are
  /// exchanged). Call from one thread at a time.
  void takeInto(std::vector<Record>& out) {
    out.clear();
    // The buffer handed to the tick thread is at least as large as any it
    // has filled before, so push() only allocates when a batch is bigger
    // than every earlier one: never, in a steady state. The reservation is
    // made here, on the writer's side, outside the lock.
    if (out.capacity() < largest_capacity_) {
      out.reserve(largest_capacity_);
    }
    {
      std::lock_guard<EntryMutex> lock(mutex_);
      out.swap(pending_);
    }
    if (out.capacity() > largest_capacity_) {
      largest_capacity_ = out.capacity();
    }
  }

 private:
  EntryMutex mutex_;
  std::vector<Record> pending_;
  size_t largest_capacity_ = 0;  // used by takeInto() only
};

/// A thread that calls `drain()` every `period` and once more when stopped.
class PeriodicWriter {
 public:
  PeriodicWriter() = default;
  ~PeriodicWriter() { stop(); }
  PeriodicWriter(const PeriodicWriter&) = delete;
  PeriodicWriter& operator=(const PeriodicWriter&) = delete;

  void start(std::chrono::milliseconds period, std::function<void()> drain) {
    drain_ = std::move(drain);
    thread_ = std::thread([this, period] {
      std::unique_lock<std::mutex> lock(mutex_);
      while (!stopping_) {
        cv_.wait_for(lock, period);
        lock.unlock();
        drain_();
        lock.lock();
      }
    });
  }

  /// Stops the thread after a last drain. Idempotent.
  void stop() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stopping_ || !thread_.joinable()) {
        stopping_ = true;
        return;
      }
      stopping_ = true;
    }
    cv_.notify_all();
    thread_.join();
    drain_();
  }

 private:
  std::function<void()> drain_;
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool stopping_ = false;
};

}  // namespace BT::detail
