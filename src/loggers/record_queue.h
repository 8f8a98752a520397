// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Hands records from the tick thread to a logger's writer thread. push() is
// a short critical section under an EntryMutex (one atomic instruction each
// way, no notification: the writer wakes on its own every few milliseconds)
// into a chunk of reserved capacity, so logging allocates nothing in steady
// state and the tick thread never waits for the disk.
//
// Chunks, not one vector: a vector is copied whenever it grows, so a writer
// that fell behind (a slow disk, a locked SQLite file, a pipe nobody reads)
// made every growth copy the whole backlog on the tick thread: ticks of
// hundreds of milliseconds once millions of records were waiting. A full
// chunk is only linked into a list (as ChunkQueue does for bytes), and the
// writer hands the chunks back for reuse.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <functional>
#include <iterator>
#include <mutex>
#include <new>
#include <thread>
#include <vector>

#include "behaviortree_cpp/utils/entry_mutex.h"
#include "loggers/chunk_lists.h"
#include "util/start_thread.h"

namespace BT::detail {

template <typename Record>
class RecordQueue {
 public:
  static constexpr size_t kChunkRecords = 4096;

  RecordQueue() {
    full_.reserve(kListRoom);
    taken_.reserve(kListRoom);
    spare_.reserve(kListRoom);
    current_.reserve(kChunkRecords);
    spare_.emplace_back().reserve(kChunkRecords);
  }

  void push(Record record) {
    std::lock_guard<EntryMutex> lock(mutex_);
    // Full, or taken by the writer (empty, no capacity): the next chunk.
    if (current_.size() == kChunkRecords || current_.capacity() == 0) {
      startChunk();
    }
    current_.push_back(std::move(record));
  }

  /// How many records wait (none allocated: a destructor reports them lost).
  size_t pending() {
    std::lock_guard<EntryMutex> lock(mutex_);
    size_t count = current_.size();
    for (const auto* list : {&full_, &taken_}) {
      for (const auto& chunk : *list) {
        count += chunk.size();
      }
    }
    return count;
  }

  /// Moves the pending records into `out` (cleared first), in order. Call
  /// from one thread at a time (the writer's). Out of memory (std::bad_alloc
  /// for `out`), the records stay queued, in order, for the next call.
  void takeInto(std::vector<Record>& out) {
    out.clear();
    {
      std::lock_guard<EntryMutex> lock(mutex_);
      takeFullChunks(taken_, full_);  // shells left by a failure are empty chunks
      if (!current_.empty()) {
        // The next push takes a spare (or makes the chunk): no allocation
        // here, under the lock the tick thread waits for.
        taken_.push_back(std::move(current_));
        current_ = std::vector<Record>();
      }
    }
    size_t count = 0;
    for (const auto& chunk : taken_) {
      count += chunk.size();
    }
    out.reserve(count);
    for (auto& chunk : taken_) {
      // One range insert: plain records are copied as one block.
      out.insert(out.end(), std::make_move_iterator(chunk.begin()),
                 std::make_move_iterator(chunk.end()));
      chunk.clear();  // moved-from shells; the records' memory goes with `out`
    }
    std::lock_guard<EntryMutex> lock(mutex_);
    for (auto& chunk : taken_) {
      try {
        spare_.push_back(std::move(chunk));
      } catch (const std::bad_alloc&) {  // NOLINT(bugprone-empty-catch): a spare less
      }
    }
    taken_.clear();
  }

 private:
  static constexpr size_t kListRoom = 16;

  // Under the lock. A spare chunk, or a new one: the backlog is deeper than
  // ever before (one chunk's allocation, never a copy of the backlog).
  std::vector<Record> takeSpare() {
    std::vector<Record> chunk;
    if (!spare_.empty()) {
      chunk = std::move(spare_.back());
      spare_.pop_back();
    }
    chunk.reserve(kChunkRecords);
    return chunk;
  }

  void startChunk() {
    if (!current_.empty()) {
      full_.push_back(std::move(current_));
    }
    current_ = takeSpare();
  }

  EntryMutex mutex_;
  std::vector<Record> current_;
  std::vector<std::vector<Record>> full_;
  std::vector<std::vector<Record>> spare_;
  std::vector<std::vector<Record>> taken_;  // takeInto() only
};

/// A thread that calls `drain()` every `period` and once more when stopped.
class PeriodicWriter {
 public:
  PeriodicWriter() = default;
  ~PeriodicWriter() { stop(); }
  PeriodicWriter(const PeriodicWriter&) = delete;
  PeriodicWriter& operator=(const PeriodicWriter&) = delete;

  /// `owner` names the logger in the report of a drain that throws.
  void start(std::chrono::milliseconds period, std::function<void()> drain,
             const char* owner) {
    drain_ = std::move(drain);
    owner_ = owner;
    thread_ = startThread(owner, "writer", [this, period] {
      std::unique_lock<std::mutex> lock(mutex_);
      while (!stopping_) {
        cv_.wait_for(lock, period);
        lock.unlock();
        drainReporting();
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
    // The last drain: nothing tries again after it, so its failure is
    // always told (the owner reports what it could not write).
    failing_ = false;
    drainReporting("the last write failed");
  }

 private:
  // A thread's function and a destructor have nobody to throw to (an escape
  // ended the program): what a drain throws (out of memory) is reported, and
  // the next drain tries again. The drains report the records they lose.
  // Once per run of failures: the writer tries every period.
  void drainReporting(
      const char* failure = "writing failed (tried again until it works)") noexcept {
    try {
      drain_();
      failing_ = false;
      return;
    } catch (const std::exception& err) {
      if (!failing_) {
        std::fprintf(stderr, "%s: %s: %s\n", owner_, failure, err.what());
      }
    } catch (...) {
      if (!failing_) {
        std::fprintf(stderr, "%s: %s\n", owner_, failure);
      }
    }
    failing_ = true;
  }

  std::function<void()> drain_;
  const char* owner_ = "logger";
  bool failing_ = false;  // the writer thread's, then stop()'s (after the join)
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool stopping_ = false;
};

}  // namespace BT::detail
