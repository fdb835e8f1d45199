// Bad .POMDP files: each file in tests/data/pomdp/bad/ states, in its first
// comment lines, the error it must produce:
//   # expect-line: N
//   # expect-field: FIELD
//   # expect-message: a fragment of what follows "FIELD: "
// and the reader must throw InputError "FILE:N: FIELD: ...fragment...".
// Adding a case is adding a file. Bad input must never crash or hang (the
// host-asan preset runs this suite under AddressSanitizer and UBSan).
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "io/pomdp_file.hpp"
#include "io/text_file.hpp"

namespace {

// The whole file (C stdio: GCC's -Wnull-dereference trips over inlined
// iostream buffers at -O2).
std::string read_text(const std::string& path) {
  std::string text;
  std::FILE* file = std::fopen(path.c_str(), "rb");
  REQUIRE(file != nullptr);
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0) text.append(buffer, n);
  std::fclose(file);
  return text;
}

struct Expectation {
  int line = 0;
  std::string field;
  std::string message;
};

// Reads the "# expect-...: " lines of a corpus file.
Expectation read_expectation(const std::filesystem::path& path) {
  Expectation e;
  const std::string all = read_text(path.string());
  std::size_t start = 0;
  while (start < all.size()) {
    std::size_t end = all.find('\n', start);
    if (end == std::string::npos) end = all.size();
    const std::string text = all.substr(start, end - start);
    start = end + 1;
    const auto value = [&](const std::string& key) -> std::string {
      const std::string prefix = "# " + key + ": ";
      return text.rfind(prefix, 0) == 0 ? text.substr(prefix.size()) : std::string();
    };
    if (const std::string v = value("expect-line"); !v.empty()) e.line = std::stoi(v);
    if (const std::string v = value("expect-field"); !v.empty()) e.field = v;
    if (const std::string v = value("expect-message"); !v.empty()) e.message = v;
  }
  return e;
}

std::vector<std::filesystem::path> corpus() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(SEXTANT_SOURCE_DIR) + "/tests/data/pomdp/bad")) {
    if (entry.path().extension() == ".pomdp") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The reader's message for `path`, or "" when it (wrongly) accepts the file.
std::string error_of(const std::string& path) {
  try {
    (void)sextant::io::read_cassandra_pomdp(path);
  } catch (const sextant::cli::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("the bad-file corpus is there and every file says what it expects") {
  const std::vector<std::filesystem::path> files = corpus();
  CHECK(files.size() >= 25);
  for (const auto& path : files) {
    INFO(path.string());
    const Expectation e = read_expectation(path);
    CHECK(e.line > 0);
    CHECK(!e.field.empty());
    CHECK(!e.message.empty());
  }
}

TEST_CASE("every bad file fails with FILE:LINE: FIELD: and the expected message") {
  for (const auto& path : corpus()) {
    const Expectation e = read_expectation(path);
    const std::string message = error_of(path.string());
    INFO(path.filename().string());
    INFO("message: " << message);
    const std::string prefix = path.string() + ":" + std::to_string(e.line) + ": " + e.field + ": ";
    CHECK(message.rfind(prefix, 0) == 0);
    CHECK(message.find(e.message, prefix.size()) != std::string::npos);
  }
}

TEST_CASE("an empty file and a directory are input errors too") {
  CHECK_THROWS_WITH_AS(sextant::io::parse_cassandra_pomdp("", "empty.pomdp"),
                       doctest::Contains("empty.pomdp:1: file: expected a Cassandra .POMDP file"),
                       sextant::cli::InputError);
  const std::string dir = std::string(SEXTANT_SOURCE_DIR) + "/tests/data/pomdp/bad";
  CHECK(error_of(dir).rfind(dir + ": file: expected a readable file", 0) == 0);
}

TEST_CASE("every prefix of a good file fails cleanly or parses; none crashes") {
  // Truncation at every byte of Tiger: the reader either accepts a complete
  // prefix or throws an InputError naming the file. Anything else (another
  // exception type, a crash under the sanitizers) fails the test.
  const std::string text = read_text(std::string(SEXTANT_SOURCE_DIR) + "/examples/tiger.pomdp");
  REQUIRE(text.size() > 100);
  int accepted = 0;
  for (std::size_t n = 0; n <= text.size(); ++n) {
    try {
      const sextant::io::PomdpTables m = sextant::io::parse_cassandra_pomdp(text.substr(0, n), "prefix.pomdp");
      CHECK(sextant::validate(m.view()) == sextant::Status::ok);
      ++accepted;
    } catch (const sextant::cli::InputError& e) {
      CHECK(std::string(e.what()).rfind("prefix.pomdp:", 0) == 0);
    }
  }
  CHECK(accepted >= 1);  // at least the whole file
}

TEST_CASE("single-byte corruptions of a good file never crash") {
  const std::string text = read_text(std::string(SEXTANT_SOURCE_DIR) + "/examples/tiger.pomdp");
  const char replacements[] = {'\0', ':', '*', '#', '-', '9', 'x', '\n', ' ', '.'};
  for (std::size_t i = 0; i < text.size(); i += 3) {
    for (char c : replacements) {
      std::string broken = text;
      broken[i] = c;
      try {
        const sextant::io::PomdpTables m = sextant::io::parse_cassandra_pomdp(broken, "broken.pomdp");
        CHECK(sextant::validate(m.view()) == sextant::Status::ok);  // accepted means valid
      } catch (const sextant::cli::InputError& e) {
        CHECK(std::string(e.what()).rfind("broken.pomdp:", 0) == 0);
      }
    }
  }
}

TEST_CASE("a file larger than kMaxFileBytes is refused before it is read") {
  const std::string path = (std::filesystem::temp_directory_path() / "sextant_test_huge.pomdp").string();
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    REQUIRE(f != nullptr);
    std::fclose(f);
  }
  std::filesystem::resize_file(path, sextant::io::kMaxFileBytes + 1);  // sparse: no disk used
  CHECK(error_of(path) == path + ": file: expected at most 1073741824 bytes, got 1073741825");
  std::filesystem::remove(path);
}

TEST_CASE("a stream longer than its limit is refused as it is read") {
  // Standard input and files without a size (pipes) are counted while read.
  std::FILE* f = std::tmpfile();
  REQUIRE(f != nullptr);
  const std::string chunk(100000, '#');
  for (int i = 0; i < 3; ++i) std::fwrite(chunk.data(), 1, chunk.size(), f);
  std::rewind(f);
  std::string text;
  CHECK(sextant::io::read_all(f, text, 250000) == sextant::io::ReadStatus::too_large);
  CHECK(text.size() <= 250000);
  std::rewind(f);
  text.clear();
  CHECK(sextant::io::read_all(f, text, 300000) == sextant::io::ReadStatus::ok);
  CHECK(text.size() == 300000);
  std::fclose(f);
}
