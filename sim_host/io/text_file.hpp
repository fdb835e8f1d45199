#pragma once
// Reads a whole input file into memory, with the errors every reader of an
// outside file reports the same way: "PATH: file: expected a readable file,
// got ..." (a directory, the system's reason, a read error) as a
// cli::InputError, so the command exits 3 naming the file. A reader passes
// its own size limit; a larger file (or stream) is refused with
// "PATH: file: expected at most N bytes, got ..." before it fills memory.
#include <cstddef>
#include <cstdio>
#include <limits>
#include <string>

namespace sextant::io {

inline constexpr std::size_t kNoSizeLimit = std::numeric_limits<std::size_t>::max();

std::string read_text_file(const std::string& path, std::size_t max_bytes = kNoSizeLimit);

enum class ReadStatus { ok, read_error, too_large };

// Appends everything left in `file` to `text` (C stdio: no iostream buffers
// to get wrong), stopping with too_large once `text` would exceed max_bytes.
// For standard input, which has no path.
ReadStatus read_all(std::FILE* file, std::string& text, std::size_t max_bytes = kNoSizeLimit);

// The message of a refused size: "NAME: file: expected at most N bytes, got ...".
std::string too_large_message(const std::string& name, std::size_t max_bytes, const std::string& got);

}  // namespace sextant::io
