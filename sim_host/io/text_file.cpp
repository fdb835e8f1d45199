#include "io/text_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "cli_common.hpp"

namespace sextant::io {

bool read_all(std::FILE* file, std::string& text) {
  char buffer[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0) text.append(buffer, n);
  return std::ferror(file) == 0;
}

std::string read_text_file(const std::string& path) {
  const std::string prefix = path + ": file: expected a readable file, got ";
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw cli::InputError(prefix + "a directory");
  std::string text;
  // Reserving the whole size up front matters: growing the string by
  // doubling touched (and page-faulted) twice the memory and took 2/3 of the
  // time of reading a 43 MB file on this machine.
  if (const auto size = std::filesystem::file_size(path, ec); !ec) text.reserve(static_cast<std::size_t>(size));
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) throw cli::InputError(prefix + "'" + std::strerror(errno) + "'");
  const bool ok = read_all(file, text);
  std::fclose(file);
  if (!ok) throw cli::InputError(prefix + "a read error");
  return text;
}

}  // namespace sextant::io
