#include "io/text_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "io/input_error.hpp"

namespace sextant::io {

ReadStatus read_all(std::FILE* file, std::string& text, std::size_t max_bytes) {
  char buffer[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0) {
    if (n > max_bytes - std::min(max_bytes, text.size())) return ReadStatus::too_large;
    text.append(buffer, n);
  }
  return std::ferror(file) == 0 ? ReadStatus::ok : ReadStatus::read_error;
}

std::string too_large_message(const std::string& name, std::size_t max_bytes, const std::string& got) {
  return name + ": file: expected at most " + std::to_string(max_bytes) + " bytes, got " + got;
}

std::string read_text_file(const std::string& path, std::size_t max_bytes) {
  const std::string prefix = path + ": file: expected a readable file, got ";
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw cli::InputError(prefix + "a directory");
  std::string text;
  // Reserving the whole size up front matters: growing the string by
  // doubling touched (and page-faulted) twice the memory and took 2/3 of the
  // time of reading a 43 MB file on this machine.
  if (const auto size = std::filesystem::file_size(path, ec); !ec) {
    if (size > max_bytes) throw cli::InputError(too_large_message(path, max_bytes, std::to_string(size)));
    text.reserve(static_cast<std::size_t>(size));
  }
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) throw cli::InputError(prefix + "'" + std::strerror(errno) + "'");
  const ReadStatus status = read_all(file, text, max_bytes);
  std::fclose(file);
  // A file that grew, or one without a size (a pipe, a device).
  if (status == ReadStatus::too_large) throw cli::InputError(too_large_message(path, max_bytes, "more"));
  if (status != ReadStatus::ok) throw cli::InputError(prefix + "a read error");
  return text;
}

}  // namespace sextant::io
