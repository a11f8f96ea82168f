#pragma once
/// @file text_file.hpp
/// Reading a small user text file (via points) safely: a directory, a read error, an endless
/// source (/dev/zero, a FIFO) or binary data is an error with a message, never an unbounded
/// read; and echoing a piece of such input in a message without flooding the terminal.

#include <cstddef>
#include <string>
#include <string_view>

namespace flatarm::cli {

/// Largest user text file read (the cap --params and --waypoints share): 1 MiB.
inline constexpr std::size_t kMaxTextFileBytes = std::size_t(1) << 20;

/// Reads all of `path` into `text` (at most kMaxTextFileBytes + 1 bytes are ever read). A
/// leading UTF-8 byte order mark is dropped. Fails with a message naming `option` and the
/// path for a missing, unreadable or non-regular-and-endless file, a directory, a file larger
/// than the cap, or one holding a NUL byte (binary).
bool read_text_file(const std::string& path, const char* option, std::string& text, std::string& error);

/// `text` for a message: bytes outside printable ASCII as \xHH, at most `max_bytes` of the
/// input shown, then "... (N bytes)".
std::string shown_text(std::string_view text, std::size_t max_bytes = 60);

}  // namespace flatarm::cli
