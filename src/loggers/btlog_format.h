// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The .btlog layout (docs/formats/btlog.md), shared by FileLogger2, its
// reader and the Groot2 transition recorder (same 9-byte records).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "behaviortree_cpp/basic_types.h"

namespace BT::detail {

inline constexpr std::string_view kBtLogMagic = "BTCPP4-FileLogger2";
inline constexpr uint8_t kBtLogVersion = 1;
inline constexpr size_t kTransitionRecordSize = 9;

/// Appends magic, version, XML length, XML and the start time (all little-endian).
void appendBtLogHeader(std::string& out, const std::string& tree_xml,
                       int64_t start_time_us);

/// A 9-byte record: 48-bit time offset (µs), 16-bit UID, status byte, all
/// little-endian. Inline: loggers write one per transition, on the tick thread.
inline void writeTransitionRecord(unsigned char* out, uint64_t time_us, uint16_t uid,
                                  NodeStatus status) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  // The host order is the file's: two stores instead of eight byte shifts.
  const uint64_t time_and_uid = (time_us & 0xFFFFFFFFFFFFull) | (uint64_t(uid) << 48);
  std::memcpy(out, &time_and_uid, 8);
#else
  for (size_t i = 0; i < 6; i++) {
    out[i] = static_cast<unsigned char>((time_us >> (8 * i)) & 0xFF);
  }
  out[6] = static_cast<unsigned char>(uid & 0xFF);
  out[7] = static_cast<unsigned char>(uid >> 8);
#endif
  out[8] = static_cast<unsigned char>(status);
}

void appendLittleEndian(std::string& out, uint64_t value, size_t bytes);
uint64_t readLittleEndian(const unsigned char* in, size_t bytes);

}  // namespace BT::detail
