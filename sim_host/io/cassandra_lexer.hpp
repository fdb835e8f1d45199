#pragma once
// Tokens of the Cassandra .POMDP format. The format is free-form (newlines
// mean nothing; Cassandra's own parser is a yacc grammar), so the reader works
// on a token stream: words, numbers, ':' and '*'. '#' starts a comment that
// runs to the end of the line. Every token remembers its line for messages.
//
// The lexer streams over the text with a small look-ahead instead of
// tokenising everything up front: a large file (millions of numbers) would
// otherwise need a token array several times its own size.
#include <array>
#include <cstddef>
#include <string>
#include <string_view>

namespace sextant::io {

enum class TokenKind { end, colon, star, number, word };

struct Token {
  TokenKind kind = TokenKind::end;
  std::string_view text;  // a view into the lexer's text
  int line = 0;
};

class CassandraLexer {
 public:
  // `file` names the input in messages; both must outlive the lexer.
  CassandraLexer(std::string_view text, const std::string& file);

  // The token `ahead` positions from the current one (ahead < kLookahead).
  const Token& peek(std::size_t ahead = 0);
  Token next();

  // The line of the last token returned by next() (1 before the first):
  // where "got end of file" is reported, so the message points at the last
  // thing the file said rather than past it.
  int last_line() const { return last_line_; }

  static constexpr std::size_t kLookahead = 3;

 private:
  Token scan();
  [[noreturn]] void fail_character(unsigned char c) const;

  std::string_view text_;
  const std::string& file_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int last_line_ = 1;
  std::array<Token, kLookahead> buffer_{};
  std::size_t buffered_ = 0;
};

// How a token reads in "got ..." (quoted and shortened; "end of file").
std::string describe(const Token& token);

}  // namespace sextant::io
