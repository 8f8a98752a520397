// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/loggers/bt_file_logger_v2.h"

#include <algorithm>
#include <fstream>
#include <typeinfo>

#include "behaviortree_cpp/xml_parsing.h"
#include "loggers/btlog_format.h"
#include "loggers/chunk_queue.h"
#include "loggers/record_queue.h"
#include "loggers/staged_transitions.h"
#include "node/transition_stamps.h"
#include "node/tree_context.h"

namespace BT {

namespace {

constexpr size_t kRecordSize = detail::kTransitionRecordSize;

// The record of one change at `out`: `absolute` is its time since the
// clock's epoch, the record holds the offset from T0 (`start_us`) in µs,
// never negative. One truncation to µs, whichever path calls it.
inline void writeRecordAt(unsigned char* out, Duration absolute, int64_t start_us,
                          uint16_t uid, NodeStatus status) {
  const int64_t offset =
      std::chrono::duration_cast<std::chrono::microseconds>(absolute).count() - start_us;
  detail::writeTransitionRecord(out, static_cast<uint64_t>(offset > 0 ? offset : 0), uid,
                                status);
}

}  // namespace

struct FileLogger2::PImpl {
  std::ofstream file;
  int64_t start_us = 0;  // T0: times in records are offsets from it
  detail::ChunkQueue queue;
  std::mutex file_mutex;
  detail::PeriodicWriter writer;
  std::vector<const TreeNode*> node_of_uid;  // the logged tree's nodes
  std::vector<unsigned char> records;        // one chunk's records (drain only)

  // Called by the writer thread and by flush(), one at a time.
  void drain() {
    std::lock_guard<std::mutex> lock(file_mutex);
    queue.drain([this](const unsigned char* bytes, size_t size) {
      format(bytes, bytes + size);
      file.write(reinterpret_cast<const char*>(records.data()),
                 static_cast<std::streamsize>(records.size()));
    });
    file.flush();
  }

  // The .btlog records of one chunk of staged changes (staged_transitions.h),
  // in `records`. A change of a node this logger does not know is dropped
  // here, as the tick thread dropped it before.
  void format(const unsigned char* in, const unsigned char* end) {
    records.clear();
    while (in < end) {
      detail::StagedBatch batch;
      in = detail::takeStaged(in, batch);
      const detail::TransitionStamps stamps = detail::stampsOf(batch);
      for (uint32_t i = 0; i < batch.count; i++) {
        detail::StagedTransition change;
        in = detail::takeStaged(in, change);
        if (change.uid >= node_of_uid.size() || node_of_uid[change.uid] != change.node) {
          continue;  // another observer's node
        }
        const Duration absolute =
            stamps.tsc_counts
                ? detail::timeOfCount(stamps, static_cast<uint64_t>(change.time))
                : Duration(change.time);
        records.resize(records.size() + kRecordSize);
        writeRecordAt(records.data() + records.size() - kRecordSize, absolute, start_us,
                      change.uid, static_cast<NodeStatus>(change.status));
      }
    }
  }
};

FileLogger2::FileLogger2(const Tree& tree, std::filesystem::path const& filepath)
    : _p(std::make_unique<PImpl>()) {
  if (filepath.extension() != ".btlog") {
    throw RuntimeError("FileLogger2: the file extension must be [.btlog]");
  }
  _p->file.open(filepath, std::ios::binary | std::ios::trunc);
  if (!_p->file) {
    throw RuntimeError("problem opening file in FileLogger2");
  }
  // T0 and the record times come from the same clock (the tree's), so the
  // offsets are consistent whatever the platform's clocks do.
  const auto& clock = tree.context() ? tree.context()->clock()
                                     : detail::TreeContext::standalone()->clock();
  std::string header;
  detail::appendBtLogHeader(header, WriteTreeToXML(tree, true, true), 0);
  _p->start_us = std::chrono::duration_cast<std::chrono::microseconds>(
                     clock.toTimePoint(clock.observerNow()).time_since_epoch())
                     .count();
  header.resize(header.size() - 8);
  detail::appendLittleEndian(header, static_cast<uint64_t>(_p->start_us), 8);
  _p->file.write(header.data(), static_cast<std::streamsize>(header.size()));
  _p->file.flush();

  for (const auto& subtree : tree.subtrees) {
    for (const auto& node : subtree->nodes) {
      if (node->UID() >= _p->node_of_uid.size()) {
        _p->node_of_uid.resize(size_t(node->UID()) + 1, nullptr);
      }
      _p->node_of_uid[node->UID()] = node.get();
    }
  }
  // The most one chunk of staged changes makes: the writer never grows it.
  _p->records.reserve(detail::ChunkQueue::kChunkBytes / sizeof(detail::StagedTransition) *
                      kRecordSize);
  enableTransitionToIdle(true);
  subscribeToTreeChanges(tree.rootNode());
  _p->writer.start(std::chrono::milliseconds(10), [this] { _p->drain(); });
}

FileLogger2::~FileLogger2() {
  unsubscribeFromTreeChanges();
  _p->writer.stop();  // writes the last records
}

void FileLogger2::callback(Duration timestamp, const TreeNode& node, NodeStatus /*prev*/,
                           NodeStatus status) {
  // The timestamp type setting is ignored: records are always offsets from
  // T0, so a relative time goes back to an absolute one first.
  const Duration absolute =
      relativeTimestamps() ? timestamp + firstTimestamp().time_since_epoch() : timestamp;
  detail::StagedBatch batch{};
  batch.count = 1;
  const detail::StagedTransition change{&node, absolute.count(), node.UID(),
                                        static_cast<uint8_t>(status)};
  _p->queue.push(sizeof batch + sizeof change, [&](unsigned char* out) {
    return static_cast<size_t>(detail::putStaged(detail::putStaged(out, batch), change) -
                               out);
  });
}

bool FileLogger2::batchesTransitions() const {
  return typeid(*this) == typeid(FileLogger2);
}

void FileLogger2::onTransitions(const detail::Transition* first, size_t count,
                                const detail::TransitionStamps& stamps) {
  if (closed() || !enabled()) {
    return;
  }
  const bool idle_too = showsTransitionToIdle();
  if (!batchesTransitions()) {
    // A subclass built while another thread ticked (see TreeObserver's
    // onTransitions): its callback() per change, late but complete.
    const Duration origin =
        relativeTimestamps() ? firstTimestamp().time_since_epoch() : Duration{};
    for (const detail::Transition* t = first; t != first + count; ++t) {
      const uint16_t uid = t->node->UID();
      if (uid < _p->node_of_uid.size() && _p->node_of_uid[uid] == t->node &&
          (t->status != NodeStatus::IDLE || idle_too)) {
        callback(detail::timeOf(stamps, *t) - origin, *t->node, t->prev, t->status);
      }
    }
    return;
  }
  // The times stay as recorded (absolute: relative or not, the record holds
  // the offset from T0, as callback() computes it); the writer thread
  // converts them, checks the nodes and packs the records.
  constexpr size_t kPerPush = (detail::ChunkQueue::kChunkBytes - sizeof(detail::StagedBatch)) /
                              sizeof(detail::StagedTransition);
  detail::StagedBatch batch = detail::stagedBatchOf(stamps);
  for (const detail::Transition* from = first; from != first + count;) {
    const detail::Transition* to = from + std::min<size_t>(kPerPush, first + count - from);
    _p->queue.push(sizeof batch + (to - from) * sizeof(detail::StagedTransition),
                   [&](unsigned char* out) {
                     unsigned char* next = out + sizeof batch;
                     uint32_t staged = 0;
                     for (const detail::Transition* t = from; t != to; ++t) {
                       if (t->status == NodeStatus::IDLE && !idle_too) {
                         continue;  // a filtered change
                       }
                       next = detail::putStaged(
                           next, detail::StagedTransition{
                                     t->node, t->timestamp.time_since_epoch().count(),
                                     t->node->UID(), static_cast<uint8_t>(t->status)});
                       staged++;
                     }
                     batch.count = staged;
                     detail::putStaged(out, batch);
                     return static_cast<size_t>(next - out);
                   });
    from = to;
  }
}

void FileLogger2::flush() {
  deliverRecordedTransitions();
  _p->drain();
}

}  // namespace BT
