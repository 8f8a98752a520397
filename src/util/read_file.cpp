// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "util/read_file.h"

#include <cerrno>
#include <fstream>
#include <memory>
#include <new>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

namespace BT::detail {

namespace {

std::string tooLarge(size_t max_bytes) {
  return "it is larger than " + std::to_string(max_bytes >> 20) + " MiB";
}

}  // namespace

std::optional<std::string> tryReadFile(const std::filesystem::path& path, size_t max_bytes,
                                       std::string& problem) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    problem = "it is a directory";
    return std::nullopt;
  }
  errno = 0;
  std::ifstream stream(path, std::ios::binary);
  if (!stream) {
    // (error_code's message, not strerror: trees may load on several threads.)
    problem = errno != 0 ? std::error_code(errno, std::generic_category()).message()
                         : "it cannot be opened";
    return std::nullopt;
  }
  // In blocks up to the bound: a device or a pipe may never end. A regular
  // file's size is known: reserved, the string does not grow by doubling
  // (a log of hundreds of MiB needed twice its size on the way). A file too
  // large for the memory is a reason like the others, not std::bad_alloc.
  std::string bytes;
  try {
    if (std::filesystem::is_regular_file(path, ec)) {
      const auto size = std::filesystem::file_size(path, ec);
      // Larger than the machine's memory: said at once. Reserved, it made
      // a sanitizer's allocator abort instead of throwing bad_alloc (a
      // 2 TiB sparse file), and read, a sparse file's zeros took hours.
      // Larger than the bound: said at once too, not after reading up to it.
      if (!ec && size > max_bytes) {
        problem = tooLarge(max_bytes);
        return std::nullopt;
      }
      const long pages = ::sysconf(_SC_PHYS_PAGES);
      const long page_size = ::sysconf(_SC_PAGE_SIZE);
      if (!ec && pages > 0 && page_size > 0 &&
          size / static_cast<uintmax_t>(page_size) >= static_cast<uintmax_t>(pages)) {
        problem = "it is too large to be read into memory";
        return std::nullopt;
      }
      if (!ec) {
        bytes.reserve(static_cast<size_t>(size));
      }
    }
    // On the heap: 64 KiB on the stack made a file load need more stack
    // than a small thread has (a text load needs 9 KiB).
    constexpr size_t kBlock = 64 * 1024;
    const std::unique_ptr<char[]> block(new char[kBlock]);
    while (stream) {
      errno = 0;  // what a failing read() leaves is the reason given below
      stream.read(block.get(), kBlock);
      bytes.append(block.get(), static_cast<size_t>(stream.gcount()));
      if (bytes.size() > max_bytes) {
        problem = tooLarge(max_bytes);
        return std::nullopt;
      }
    }
  } catch (const std::bad_alloc&) {
    std::string().swap(bytes);  // the memory back first: the reason allocates too
    // Not "too large": a file of a few bytes fails so when memory runs out.
    problem = "there is not enough memory to read it";
    return std::nullopt;
  } catch (const std::length_error&) {
    std::string().swap(bytes);
    problem = "it is too large to be read into memory";
    return std::nullopt;
  }
  if (stream.bad()) {
    problem = errno != 0 ? std::error_code(errno, std::generic_category()).message()
                         : "it cannot be read";
    return std::nullopt;
  }
  return bytes;
}

}  // namespace BT::detail
