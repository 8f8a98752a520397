// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/loggers/bt_file_logger_v2.h"

#include <array>
#include <fstream>

#include "behaviortree_cpp/xml_parsing.h"
#include "loggers/btlog_format.h"
#include "loggers/record_queue.h"
#include "node/tree_context.h"

namespace BT {

using Record = std::array<unsigned char, detail::kTransitionRecordSize>;

struct FileLogger2::PImpl {
  std::ofstream file;
  int64_t start_us = 0;  // T0: times in records are offsets from it
  detail::RecordQueue<Record> queue;
  std::vector<Record> batch;  // guarded by file_mutex
  std::mutex file_mutex;
  detail::PeriodicWriter writer;

  // Called by the writer thread and by flush(): the lock covers `batch` too.
  void drain() {
    std::lock_guard<std::mutex> lock(file_mutex);
    queue.takeInto(batch);
    if (!batch.empty()) {
      file.write(reinterpret_cast<const char*>(batch.data()),
                 static_cast<std::streamsize>(batch.size() * sizeof(Record)));
    }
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
  // The timestamp type setting is ignored: records are always offsets from T0.
  const int64_t absolute_us =
      std::chrono::duration_cast<std::chrono::microseconds>(timestamp).count() +
      (relativeTimestamps() ? std::chrono::duration_cast<std::chrono::microseconds>(
                                  firstTimestamp().time_since_epoch())
                                  .count()
                            : 0);
  const int64_t offset = absolute_us - _p->start_us;
  Record record;
  detail::writeTransitionRecord(
      record.data(), static_cast<uint64_t>(offset > 0 ? offset : 0), node.UID(), status);
  _p->queue.push(record);
}

void FileLogger2::flush() { _p->drain(); }

}  // namespace BT
