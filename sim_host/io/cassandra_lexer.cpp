#include "io/cassandra_lexer.hpp"

#include <cstdio>

#include "io/input_error.hpp"
#include "io/pomdp_file.hpp"

namespace sextant::io {
namespace {

bool is_space(unsigned char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

// Ends a token: whitespace, ':' and the start of a comment.
bool is_delimiter(unsigned char c) { return is_space(c) || c == ':' || c == '#'; }

bool is_number_start(unsigned char c) { return (c >= '0' && c <= '9') || c == '.' || c == '+' || c == '-'; }

bool is_word_start(unsigned char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c >= 0x80;
}

// Control characters (and DEL) are never text: a binary file or a stray byte.
bool is_control(unsigned char c) { return (c < 0x20 && !is_space(c)) || c == 0x7f; }

}  // namespace

CassandraLexer::CassandraLexer(std::string_view text, const std::string& file) : text_(text), file_(file) {}

const Token& CassandraLexer::peek(std::size_t ahead) {
  while (buffered_ <= ahead) buffer_[buffered_++] = scan();
  return buffer_[ahead];
}

Token CassandraLexer::next() {
  const Token token = peek(0);
  for (std::size_t i = 1; i < buffered_; ++i) buffer_[i - 1] = buffer_[i];
  --buffered_;
  if (token.kind != TokenKind::end) last_line_ = token.line;
  return token;
}

void CassandraLexer::fail_character(unsigned char c) const {
  char code[8];
  std::snprintf(code, sizeof code, "0x%02x", c);
  throw cli::InputError(file_ + ":" + std::to_string(line_) +
                        ": text: expected a word, a number, ':', '*' or '#', got the character " +
                        (c >= 0x20 && c < 0x7f ? "'" + std::string(1, static_cast<char>(c)) + "'" : std::string(code)));
}

Token CassandraLexer::scan() {
  // Skip whitespace and comments.
  while (pos_ < text_.size()) {
    const auto c = static_cast<unsigned char>(text_[pos_]);
    if (c == '\n') {
      ++line_;
      ++pos_;
    } else if (is_space(c)) {
      ++pos_;
    } else if (c == '#') {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    } else {
      break;
    }
  }
  if (pos_ >= text_.size()) return Token{TokenKind::end, {}, line_};

  const std::size_t start = pos_;
  const auto first = static_cast<unsigned char>(text_[pos_]);
  if (first == ':') {
    ++pos_;
    return Token{TokenKind::colon, text_.substr(start, 1), line_};
  }
  if (is_control(first)) fail_character(first);
  if (!is_number_start(first) && !is_word_start(first) && first != '*') fail_character(first);

  while (pos_ < text_.size() && !is_delimiter(static_cast<unsigned char>(text_[pos_]))) {
    const auto c = static_cast<unsigned char>(text_[pos_]);
    if (is_control(c)) fail_character(c);
    ++pos_;
  }
  const std::string_view text = text_.substr(start, pos_ - start);
  if (text.size() > kMaxTokenBytes) {
    throw cli::InputError(file_ + ":" + std::to_string(line_) + ": text: expected words and numbers of at most " +
                          std::to_string(kMaxTokenBytes) + " characters, got one of " + std::to_string(text.size()) +
                          " starting " + describe(Token{TokenKind::word, text, line_}));
  }
  if (first == '*') {
    // "*" alone is the wildcard; "*x" is a typo the parser reports in context.
    return Token{text.size() == 1 ? TokenKind::star : TokenKind::word, text, line_};
  }
  return Token{is_number_start(first) ? TokenKind::number : TokenKind::word, text, line_};
}

std::string describe(const Token& token) {
  if (token.kind == TokenKind::end) return "end of file";
  constexpr std::size_t kShown = 40;
  std::string shown(token.text.substr(0, kShown));
  if (token.text.size() > kShown) shown += "...";
  return "'" + shown + "'";
}

}  // namespace sextant::io
