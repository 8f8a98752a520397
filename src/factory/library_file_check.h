// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// What to check in a plugin's file before dlopen() is given it.
#pragma once

#include <string>

namespace BT::detail {

/// Why dlopen() must not be given `path`, or an empty string when it may.
///
/// dlopen() blocks forever opening a FIFO, and glibc's loader maps the
/// segments of a truncated ELF file past its end: the first touch of those
/// pages ends the program with SIGBUS. Both are caught here: the file must be
/// a regular file, and every loadable segment of a native ELF file must lie
/// within it. Anything else (a missing file, a file that is not ELF, another
/// ELF class) is left to dlopen(), whose error says what is wrong. A name
/// without '/' is searched by dlopen() in the library path and not checked.
/// The file can still change between this check and dlopen().
std::string unloadableLibraryReason(const std::string& path);

}  // namespace BT::detail
