// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The .btlog layout (docs/formats/btlog.md), shared by FileLogger2, its
// reader and the Groot2 transition recorder (same 9-byte records).
#pragma once

#include <cstdint>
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

/// A 9-byte record: 48-bit time offset (µs), 16-bit UID, status byte.
void writeTransitionRecord(unsigned char* out, uint64_t time_us, uint16_t uid,
                           NodeStatus status);

void appendLittleEndian(std::string& out, uint64_t value, size_t bytes);
uint64_t readLittleEndian(const unsigned char* in, size_t bytes);

}  // namespace BT::detail
