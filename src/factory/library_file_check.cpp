// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "factory/library_file_check.h"

#include <elf.h>
#include <fcntl.h>
#include <link.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <vector>

namespace BT::detail {

namespace {

// Closes the descriptor on every way out.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) {
      ::close(fd_);
    }
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

// pread() of exactly `size` bytes (retried on EINTR and short reads).
bool readAt(int fd, void* out, size_t size, off_t offset) {
  auto* bytes = static_cast<char*>(out);
  while (size > 0) {
    const ssize_t got = ::pread(fd, bytes, size, offset);
    if (got < 0 && errno == EINTR) {
      continue;
    }
    if (got <= 0) {
      return false;
    }
    bytes += got;
    size -= static_cast<size_t>(got);
    offset += got;
  }
  return true;
}

#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
constexpr unsigned char kNativeData = ELFDATA2LSB;
#else
constexpr unsigned char kNativeData = ELFDATA2MSB;
#endif
constexpr unsigned char kNativeClass = sizeof(void*) == 8 ? ELFCLASS64 : ELFCLASS32;

// `end` bytes needed, `size` present: the message of a file cut short.
std::string truncatedReason(uint64_t end, uint64_t size) {
  return "the file is truncated (" + std::to_string(size) +
         " bytes; its loadable segments need " + std::to_string(end) + ")";
}

}  // namespace

std::string unloadableLibraryReason(const std::string& path) {
  if (path.find('/') == std::string::npos) {
    return {};
  }
  // The type first, without opening: opening a device runs its driver (a
  // tty, a watchdog), and a FIFO's open waits for a writer. (stat follows
  // symbolic links, as dlopen() does.)
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    return {};  // dlopen() says why it cannot be opened
  }
  if (!S_ISREG(info.st_mode)) {
    return S_ISDIR(info.st_mode) ? "it is a directory" : "it is not a regular file";
  }
  // O_NONBLOCK and O_NOCTTY: the file may have been replaced since.
  const FileDescriptor file(
      ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY));
  if (file.get() < 0 || ::fstat(file.get(), &info) != 0) {
    return {};
  }
  if (!S_ISREG(info.st_mode)) {
    return "it is not a regular file";
  }
  const auto size = static_cast<uint64_t>(info.st_size);
  ElfW(Ehdr) header{};
  if (size < sizeof(header) || !readAt(file.get(), &header, sizeof(header), 0) ||
      std::memcmp(header.e_ident, ELFMAG, SELFMAG) != 0 ||
      header.e_ident[EI_CLASS] != kNativeClass ||
      header.e_ident[EI_DATA] != kNativeData ||
      header.e_phentsize != sizeof(ElfW(Phdr)) || header.e_phnum == PN_XNUM) {
    // Not a native ELF file, or one whose count of program headers is
    // elsewhere (PN_XNUM): dlopen() judges it by itself.
    return {};
  }
  const uint64_t table_size = uint64_t{header.e_phnum} * sizeof(ElfW(Phdr));
  if (header.e_phoff > size || table_size > size - header.e_phoff) {
    return "the file is truncated (" + std::to_string(size) +
           " bytes; its program headers lie past its end)";
  }
  std::vector<ElfW(Phdr)> segments(header.e_phnum);
  if (!segments.empty() &&
      !readAt(file.get(), segments.data(), segments.size() * sizeof(ElfW(Phdr)),
              static_cast<off_t>(header.e_phoff))) {
    return {};
  }
  // The end of the furthest segment, so that the message says how large
  // the file must be.
  uint64_t needed = 0;
  for (const auto& segment : segments) {
    if (segment.p_type != PT_LOAD || segment.p_filesz == 0) {
      continue;  // (a segment of no file bytes, .bss alone, maps none)
    }
    const uint64_t offset = segment.p_offset;
    const uint64_t length = segment.p_filesz;
    // (offset + length can wrap on a corrupt header.)
    needed =
        std::max(needed, offset > UINT64_MAX - length ? UINT64_MAX : offset + length);
  }
  if (needed > size) {
    return truncatedReason(needed, size);
  }
  return {};
}

}  // namespace BT::detail
