// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/loggers/bt_file_logger_v2.h"

#include <algorithm>
#include <typeinfo>

#include "behaviortree_cpp/xml_parsing.h"
#include "loggers/btlog_format.h"
#include "loggers/chunk_queue.h"
#include "loggers/known_nodes.h"
#include "loggers/log_file.h"
#include "loggers/record_queue.h"
#include "loggers/staged_transitions.h"
#include "node/observer_list.h"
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

// Stages at `next` the changes of [from, to) this logger shows: a node of
// its tree (checked by address unless the caller knows every node of the
// batch is, see loggers/known_nodes.h), and not a change to
// IDLE unless kIdleToo. Returns the end; a stamp too far from `base` stops it
// there, in `stopped`.
template <bool kIdleToo, bool kCheckNodes>
unsigned char* stageChanges(const detail::Transition* from, const detail::Transition* to,
                            int64_t base, const TreeNode* const* node_of_uid, size_t uid_count,
                            unsigned char* next, const detail::Transition*& stopped) {
  for (const detail::Transition* t = from; t != to; ++t) {
    const uint16_t uid = t->node->UID();
    const NodeStatus status = t->status;
    if ((kCheckNodes && (uid >= uid_count || node_of_uid[uid] != t->node)) ||
        (!kIdleToo && status == NodeStatus::IDLE)) {
      continue;  // another observer's node, or a filtered change
    }
    uint32_t offset;
    if (__builtin_expect(
            !detail::stampOffset(t->timestamp.time_since_epoch().count(), base, offset), 0)) {
      stopped = t;
      break;
    }
    next = detail::putStaged(next, detail::stagedChange(offset, uid, status));
  }
  return next;
}

}  // namespace

struct FileLogger2::PImpl {
  detail::LogFile file{"FileLogger2", "transitions"};
  int64_t start_us = 0;  // T0: times in records are offsets from it
  detail::ChunkQueue queue;
  std::mutex file_mutex;
  detail::PeriodicWriter writer;
  std::vector<const TreeNode*> node_of_uid;  // the logged tree's nodes
  detail::KnownNodes known_nodes;  // whether node_of_uid covers a batch
  std::vector<unsigned char> records;        // one chunk's records (drain only)

  // Called by the writer thread and by flush(), one at a time.
  void drain() {
    std::lock_guard<std::mutex> lock(file_mutex);
    queue.drain([this](const unsigned char* bytes, size_t size) {
      format(bytes, bytes + size);
      file.writeRecords(reinterpret_cast<const char*>(records.data()), records.size(),
                        kRecordSize);
    });
  }

  // The .btlog records of one chunk of staged changes (staged_transitions.h),
  // in `records`.
  void format(const unsigned char* in, const unsigned char* end) {
    records.clear();
    while (in < end) {
      detail::StagedGroup group;
      in = detail::takeStaged(in, group);
      const detail::TransitionStamps stamps = detail::stampsOf(group);
      const size_t first = records.size();
      records.resize(first + size_t(group.count) * kRecordSize);
      unsigned char* out = records.data() + first;
      for (uint32_t i = 0; i < group.count; i++, out += kRecordSize) {
        detail::StagedChange change;
        in = detail::takeStaged(in, change);
        const int64_t stamp = static_cast<int64_t>(static_cast<uint64_t>(group.base_stamp) +
                                                   detail::stampOffsetOf(change));
        const Duration absolute = stamps.tsc_counts
                                      ? detail::timeOfCount(stamps, static_cast<uint64_t>(stamp))
                                      : Duration(stamp);
        writeRecordAt(out, absolute, start_us, detail::uidOf(change), detail::statusOf(change));
      }
    }
  }
};

FileLogger2::FileLogger2(const Tree& tree, std::filesystem::path const& filepath)
    : _p(std::make_unique<PImpl>()) {
  if (filepath.extension() != ".btlog") {
    throw RuntimeError("FileLogger2: the file extension must be [.btlog]");
  }
  // Everything that can refuse the tree (an empty one) before the open,
  // which truncates the file: a logger that throws leaves it as it was.
  std::string header;
  detail::appendBtLogHeader(header, detail::writeTreeXmlForObservers(tree), 0);
  // Opened before the link lock below is taken: an open may block (a FIFO,
  // a slow file system), and every attach, detach and node destruction of
  // the process waits for that lock.
  if (const std::string error = _p->file.open(filepath); !error.empty()) {
    throw RuntimeError("problem opening file in FileLogger2 ('", filepath.string(),
                       "'): ", error);
  }
  {
    // The nodes' contexts, the tree's clock and the subscription are read
    // as one: Tree::setClock on the tick thread replaces them under this
    // lock (a logger built on another thread read a freed context).
    const detail::LinkScope link;
    for (const auto& subtree : tree.subtrees) {
      for (const auto& node : subtree->nodes) {
        if (node->UID() >= _p->node_of_uid.size()) {
          _p->node_of_uid.resize(size_t(node->UID()) + 1, nullptr);
        }
        const TreeNode*& known = _p->node_of_uid[node->UID()];
        if (known == node.get()) {
          continue;  // listed twice
        }
        if (known != nullptr) {
          _p->known_nodes.sharedUID();
        }
        known = node.get();
        _p->known_nodes.indexed(tree, *node);
      }
    }
    _p->known_nodes.settle(tree);
    // T0 and the record times come from the same clock (the tree's), so the
    // offsets are consistent whatever the platform's clocks do.
    const auto& clock = tree.context() ? tree.context()->clock()
                                       : detail::TreeContext::standalone()->clock();
    _p->start_us = std::chrono::duration_cast<std::chrono::microseconds>(
                       clock.toTimePoint(clock.observerNow()).time_since_epoch())
                       .count();
    enableTransitionToIdle(true);
    try {
      subscribeToTreeChanges(tree.rootNode());
    } catch (...) {
      unsubscribeFromTreeChanges();  // from the nodes it reached (see below)
      throw;
    }
  }
  // Outside the lock too. Changes meanwhile wait in the queue: only the
  // writer, started below, writes records.
  header.resize(header.size() - 8);
  detail::appendLittleEndian(header, static_cast<uint64_t>(_p->start_us), 8);
  try {
    _p->file.writeHeader(header.data(), header.size());
    // The most one chunk of staged changes makes: the writer never grows it.
    _p->records.reserve(detail::ChunkQueue::kChunkBytes / sizeof(detail::StagedChange) *
                        kRecordSize);
    _p->writer.start(
        std::chrono::milliseconds(10), [this] { _p->drain(); }, "FileLogger2");
  } catch (...) {
    // ~FileLogger2 does not run for a constructor that throws, and _p goes
    // before the base's destructor unsubscribes: a tick meanwhile would
    // reach a freed _p.
    unsubscribeFromTreeChanges();
    throw;
  }
}

FileLogger2::~FileLogger2() {
  unsubscribeFromTreeChanges();
  _p->writer.stop();  // writes the last records
  _p->file.reportLost();
}

void FileLogger2::callback(Duration timestamp, const TreeNode& node, NodeStatus /*prev*/,
                           NodeStatus status) {
  // The timestamp type setting is ignored: records are always offsets from
  // T0, so a relative time goes back to an absolute one first.
  const Duration absolute =
      relativeTimestamps() ? timestamp + firstTimestamp().time_since_epoch() : timestamp;
  detail::StagedGroup group = detail::stagedGroupOf(detail::TransitionStamps{}, absolute.count());
  group.count = 1;
  const detail::StagedChange change = detail::stagedChange(0, node.UID(), status);
  _p->queue.push(sizeof group + sizeof change, [&](unsigned char* out) {
    return static_cast<size_t>(detail::putStaged(detail::putStaged(out, group), change) -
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
        (relativeTimestamps() ? firstTimestamp().time_since_epoch() : Duration{}) -
        clockShift(stamps.context);
    for (const detail::Transition* t = first; t != first + count; ++t) {
      const uint16_t uid = t->node->UID();
      if (uid < _p->node_of_uid.size() && _p->node_of_uid[uid] == t->node &&
          (t->status != NodeStatus::IDLE || idle_too)) {
        callback(detail::timeOf(stamps, *t) - origin, *t->node, t->prev, t->status);
      }
    }
    return;
  }
  // The stamps stay as recorded (absolute: relative or not, the record holds
  // the offset from T0, as callback() computes it); the writer thread
  // converts them and packs the records. Plain locals: the changes are
  // written through unsigned char*, which may alias anything, so members
  // would be reloaded after every store.
  const TreeNode* const* const node_of_uid = _p->node_of_uid.data();
  const size_t uid_count = _p->node_of_uid.size();
  // The loop for this batch, chosen once: checking the nodes unless every
  // change is of one of this logger's (loggers/known_nodes.h), and keeping
  // the changes to IDLE or not.
  using Stage = unsigned char* (*)(const detail::Transition*, const detail::Transition*,
                                   int64_t, const TreeNode* const*, size_t, unsigned char*,
                                   const detail::Transition*&);
  static constexpr Stage kStages[2][2] = {
      {stageChanges<false, false>, stageChanges<true, false>},
      {stageChanges<false, true>, stageChanges<true, true>}};
  const Stage stage = kStages[_p->known_nodes.coverBatch(stamps) ? 0 : 1][idle_too ? 1 : 0];
  const int64_t shift =
      std::chrono::duration_cast<std::chrono::nanoseconds>(clockShift(stamps.context))
          .count();
  constexpr size_t kPerPush = (detail::ChunkQueue::kChunkBytes - sizeof(detail::StagedGroup)) /
                              sizeof(detail::StagedChange);
  for (const detail::Transition* from = first; from != first + count;) {
    const detail::Transition* to = from + std::min<size_t>(kPerPush, first + count - from);
    // A push is one group; a stamp too far from the group's base (the first
    // change's) ends it, and the next push starts a group at that change.
    const detail::Transition* resume = to;
    _p->queue.push(sizeof(detail::StagedGroup) + (to - from) * sizeof(detail::StagedChange),
                   [&](unsigned char* out) {
                     const int64_t base = from->timestamp.time_since_epoch().count();
                     unsigned char* const changes = out + sizeof(detail::StagedGroup);
                     unsigned char* const end =
                         stage(from, to, base, node_of_uid, uid_count, changes, resume);
                     if (end == changes) {
                       return size_t{0};  // nothing shown: no empty group for the writer
                     }
                     detail::StagedGroup group = detail::stagedGroupOf(stamps, base);
                     if (shift != 0) {
                       // A replaced clock (abstract_logger.h): the stamps are
                       // the new clock's, T0 was the old one's.
                       (group.tsc_counts ? group.base_ns : group.base_stamp) += shift;
                     }
                     group.count =
                         static_cast<uint32_t>((end - changes) / sizeof(detail::StagedChange));
                     detail::putStaged(out, group);
                     return static_cast<size_t>(end - out);
                   });
    from = resume;
  }
}

void FileLogger2::flush() {
  deliverRecordedTransitions();
  _p->drain();
}

}  // namespace BT
