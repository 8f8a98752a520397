// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// StrCat / StrAppend: concatenate string-like pieces with a single allocation.
#pragma once

#include <string>
#include <string_view>

namespace BT {

namespace detail {
inline void appendPieces(std::string& dest, std::initializer_list<std::string_view> pieces) {
  size_t extra = 0;
  for (const auto& piece : pieces) {
    extra += piece.size();
  }
  dest.reserve(dest.size() + extra);
  for (const auto& piece : pieces) {
    dest.append(piece.data(), piece.size());
  }
}
}  // namespace detail

/// Appends every string-like argument to `dest`. Never throws except std::bad_alloc.
template <typename... Pieces>
void StrAppend(std::string& dest, const Pieces&... pieces) {
  detail::appendPieces(dest, {std::string_view(pieces)...});
}

/// The 4.x (abseil) form: `StrAppend(&dest, pieces...)`.
template <typename... Pieces>
void StrAppend(std::string* dest, const Pieces&... pieces) {
  detail::appendPieces(*dest, {std::string_view(pieces)...});
}

/// Returns the concatenation of every string-like argument.
template <typename... Pieces>
std::string StrCat(const Pieces&... pieces) {
  std::string out;
  detail::appendPieces(out, {std::string_view(pieces)...});
  return out;
}

}  // namespace BT
