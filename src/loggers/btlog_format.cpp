// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "loggers/btlog_format.h"

#include <fstream>
#include <limits>
#include <optional>
#include <string>

#include "behaviortree_cpp/loggers/btlog_reader.h"
#include "util/read_file.h"

namespace BT {

namespace detail {

void appendLittleEndian(std::string& out, uint64_t value, size_t bytes) {
  for (size_t i = 0; i < bytes; i++) {
    out.push_back(static_cast<char>((value >> (8 * i)) & 0xFF));
  }
}

uint64_t readLittleEndian(const unsigned char* in, size_t bytes) {
  uint64_t value = 0;
  for (size_t i = 0; i < bytes; i++) {
    value |= static_cast<uint64_t>(in[i]) << (8 * i);
  }
  return value;
}

void appendBtLogHeader(std::string& out, const std::string& tree_xml,
                       int64_t start_time_us) {
  out.append(kBtLogMagic);
  out.push_back(static_cast<char>(kBtLogVersion));
  appendLittleEndian(out, static_cast<uint32_t>(tree_xml.size()), 4);
  out.append(tree_xml);
  appendLittleEndian(out, static_cast<uint64_t>(start_time_us), 8);
}

}  // namespace detail

BtLog ParseBtLog(const std::string& bytes, const std::string& name) {
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const size_t header = detail::kBtLogMagic.size() + 1 + 4;
  const auto fail = [&name](size_t offset, const char* what) {
    throw RuntimeError("Invalid .btlog file ", name, " at byte ", std::to_string(offset),
                       ": ", what);
  };
  const size_t magic = detail::kBtLogMagic.size();
  if (bytes.size() < magic || bytes.compare(0, magic, detail::kBtLogMagic) != 0) {
    fail(0, "not a BTCPP4-FileLogger2 file");
  }
  // The reason names the first field that is wrong or cut short.
  if (bytes.size() == magic) {
    fail(magic, "the header is truncated (no format version)");
  }
  if (data[magic] != detail::kBtLogVersion) {
    fail(magic, "unsupported format version");
  }
  if (bytes.size() < header) {
    fail(magic + 1, "the header is truncated (in the tree XML's length)");
  }
  const size_t xml_size = detail::readLittleEndian(data + header - 4, 4);
  if (bytes.size() - header < xml_size) {
    fail(header, "the tree XML is truncated (shorter than its length)");
  }
  if (bytes.size() - header - xml_size < 8) {
    fail(header + xml_size, "the start time is truncated");
  }
  BtLog log;
  log.tree_xml = bytes.substr(header, xml_size);
  size_t offset = header + xml_size;
  log.start_time_us = static_cast<int64_t>(detail::readLittleEndian(data + offset, 8));
  offset += 8;
  log.transitions.reserve((bytes.size() - offset) / detail::kTransitionRecordSize);
  while (offset + detail::kTransitionRecordSize <= bytes.size()) {
    BtLog::Transition t;
    t.time_us = detail::readLittleEndian(data + offset, 6);
    t.uid = static_cast<uint16_t>(detail::readLittleEndian(data + offset + 6, 2));
    const unsigned status = data[offset + 8];
    if (status > static_cast<unsigned>(NodeStatus::SKIPPED)) {
      fail(offset + 8, "invalid status byte");
    }
    t.status = static_cast<NodeStatus>(status);
    log.transitions.push_back(t);
    offset += detail::kTransitionRecordSize;
  }
  return log;
}

namespace {
// A bound on what a pipe or a device that never ends (/dev/zero) can make
// the reader hold. Not on a regular file: its size bounds the read, and a
// logger writes 256 MiB in a few hours of a large tree (≈29.8 million
// transitions; the cap made such logs unreadable by the tools).
constexpr size_t kMaxStreamedBtLogBytes = size_t(256) << 20;
}  // namespace

BtLog ReadBtLog(const std::filesystem::path& filepath) {
  std::error_code ec;
  const bool regular = std::filesystem::is_regular_file(filepath, ec);
  const size_t limit =
      regular ? std::numeric_limits<size_t>::max() : kMaxStreamedBtLogBytes;
  if (regular) {
    // A file that does not start with the magic is refused before it is
    // read whole (a 1 GiB file took 18 s and 1.3 GB of memory to be told it
    // is no log). Only a regular file: a pipe's bytes cannot be read twice.
    std::ifstream head_stream(filepath, std::ios::binary);
    std::string head(detail::kBtLogMagic.size(), '\0');
    head_stream.read(head.data(), static_cast<std::streamsize>(head.size()));
    if (head_stream.gcount() == static_cast<std::streamsize>(head.size()) &&
        head != detail::kBtLogMagic) {
      ParseBtLog(head, filepath.string());  // throws the error of the magic
    }
  }
  std::string problem;
  const std::optional<std::string> bytes = detail::tryReadFile(filepath, limit, problem);
  if (!bytes) {
    throw RuntimeError("Cannot open the .btlog file ", filepath.string(), ": ", problem);
  }
  return ParseBtLog(*bytes, filepath.string());
}

}  // namespace BT
