// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Reading a whole file that a user names: a tree, an included tree, a .btlog.
// The name may be a directory, a device or a pipe that never ends
// (/dev/zero), so the read is bounded and says why it failed.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace BT::detail {

/// The file's bytes, or nullopt with `problem` saying why: the system's
/// reason when it cannot be opened ("No such file or directory"), "it is a
/// directory", "it is larger than N MiB" (more than `max_bytes`), "it is
/// too large to be read into memory" (larger than the machine's memory),
/// "there is not enough memory to read it" (a std::bad_alloc while reading;
/// one while opening the stream goes on to the caller),
/// or "it cannot be read".
std::optional<std::string> tryReadFile(const std::filesystem::path& path, size_t max_bytes,
                                       std::string& problem);

}  // namespace BT::detail
