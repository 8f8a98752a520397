// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// RecordQueue, the tick thread's hand-over to SqliteLogger's and
// MinitraceLogger's writers: records come out whole and in order across
// chunks, and the chunks are reused.
#include "loggers/record_queue.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using Queue = BT::detail::RecordQueue<std::string>;

std::vector<std::string> numbered(size_t from, size_t count) {
  std::vector<std::string> out;
  for (size_t i = from; i < from + count; i++) {
    out.push_back("record number " + std::to_string(i) + " long enough for the heap");
  }
  return out;
}

TEST(RecordQueue, ABacklogOfSeveralChunksComesOutWholeAndInOrder) {
  Queue queue;
  const size_t count = 3 * Queue::kChunkRecords + 5;
  const std::vector<std::string> records = numbered(0, count);
  for (const std::string& record : records) {
    queue.push(record);
  }
  std::vector<std::string> out{"left from an earlier batch"};
  queue.takeInto(out);
  EXPECT_EQ(out, records);
  queue.takeInto(out);
  EXPECT_TRUE(out.empty());
}

TEST(RecordQueue, RecordsPushedAfterADrainFollowInOrder) {
  Queue queue;
  std::vector<std::string> out;
  for (int round = 0; round < 4; round++) {
    // Each round crosses a chunk boundary at another place.
    const size_t count = Queue::kChunkRecords + 1000 * size_t(round);
    const std::vector<std::string> records = numbered(size_t(round) * 100000, count);
    for (const std::string& record : records) {
      queue.push(record);
    }
    queue.takeInto(out);
    EXPECT_EQ(out, records) << "round " << round;
  }
}

}  // namespace
