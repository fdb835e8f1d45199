#pragma once
// Reads a whole input file into memory, with the errors every reader of an
// outside file reports the same way: "PATH: file: expected a readable file,
// got ..." (a directory, the system's reason, a read error) as a
// cli::InputError, so the command exits 3 naming the file.
#include <string>

namespace sextant::io {

std::string read_text_file(const std::string& path);

}  // namespace sextant::io
