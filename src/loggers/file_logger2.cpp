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

  // Called by the writer thread and by flush(), one at a time.
  void drain() {
    std::lock_guard<std::mutex> lock(file_mutex);
    queue.drain([this](const unsigned char* bytes, size_t size) {
      file.write(reinterpret_cast<const char*>(bytes),
                 static_cast<std::streamsize>(size));
    });
    file.flush();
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
  _p->queue.push(kRecordSize, [&](unsigned char* out) {
    writeRecordAt(out, absolute, _p->start_us, node.UID(), status);
    return kRecordSize;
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
  // Transition times are absolute: relative or not, the record holds the
  // offset from T0, as callback() computes it.
  // Plain locals: the records are written through unsigned char*, which may
  // alias anything, so members would be reloaded after every store.
  const TreeNode* const* const node_of_uid = _p->node_of_uid.data();
  const size_t uid_count = _p->node_of_uid.size();
  const int64_t start_us = _p->start_us;
  constexpr size_t kPerPush = detail::ChunkQueue::kChunkBytes / kRecordSize;
  detail::withTimeOf(stamps, [&](auto time_of) {
    for (const detail::Transition* from = first; from != first + count;) {
      const detail::Transition* to =
          from + std::min<size_t>(kPerPush, first + count - from);
      _p->queue.push((to - from) * kRecordSize, [&](unsigned char* out) {
        unsigned char* const start = out;
        for (const detail::Transition* t = from; t != to; ++t) {
          const uint16_t uid = t->node->UID();
          if (uid >= uid_count || node_of_uid[uid] != t->node ||
              (t->status == NodeStatus::IDLE && !idle_too)) {
            continue;  // another observer's node, or a filtered change
          }
          writeRecordAt(out, time_of(*t), start_us, uid, t->status);
          out += kRecordSize;
        }
        return static_cast<size_t>(out - start);
      });
      from = to;
    }
  });
}

void FileLogger2::flush() {
  deliverRecordedTransitions();
  _p->drain();
}

}  // namespace BT
