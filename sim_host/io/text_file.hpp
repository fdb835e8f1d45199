#pragma once
// Reads a whole input file into memory, with the errors every reader of an
// outside file reports the same way: "PATH: file: expected a readable file,
// got ..." (a directory, the system's reason, a read error) as a
// cli::InputError, so the command exits 3 naming the file.
#include <cstdio>
#include <string>

namespace sextant::io {

std::string read_text_file(const std::string& path);

// Appends everything left in `file` to `text` (C stdio: no iostream buffers
// to get wrong); false on a read error. For standard input, which has no path.
bool read_all(std::FILE* file, std::string& text);

}  // namespace sextant::io
