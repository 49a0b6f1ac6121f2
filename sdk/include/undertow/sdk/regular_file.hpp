// The one way every reader opens a file named by a user: a configuration, a
// data file, a mesh, a model file. Only a regular file of bounded size gets
// through; a FIFO or /dev/stdin would block a reader forever, /dev/zero would
// fill memory, and a folder is a mistake worth naming as such.
#pragma once

#include <cstdint>
#include <string>

namespace undertow {

// Bytes of a file read whole into memory (a JSON configuration, a model
// file, a station series).
inline constexpr std::uintmax_t kSmallFileBytesMax = 64ull << 20;
// Bytes of a data file streamed by a reader (CSV grids and records, NetCDF).
inline constexpr std::uintmax_t kDataFileBytesMax = 16ull << 30;

// Throws undertow::Error "<what> '<path>': <why>" unless path names a
// regular file of at most max_bytes. The check is made on the opened file
// (open without blocking, then fstat), not on the name alone.
void require_regular_file(const std::string &path, const char *what,
                          std::uintmax_t max_bytes = kDataFileBytesMax);

// The whole file, after the same checks.
std::string read_regular_file(const std::string &path, const char *what,
                              std::uintmax_t max_bytes = kSmallFileBytesMax);

} // namespace undertow
