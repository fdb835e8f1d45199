// The Cassandra .POMDP reader (docs/pomdp-format.md). One pass over the token
// stream; every error names FILE:LINE: FIELD and says what was expected and
// what the file had instead.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <unordered_map>

#include "io/cassandra_lexer.hpp"
#include "io/cassandra_rewards.hpp"
#include "io/input_error.hpp"
#include "io/pomdp_file.hpp"
#include "io/text_file.hpp"

namespace sextant::io {
namespace {

constexpr double kRowTolerance = 1e-6;

// Cassandra's lexer reserves these words; a name may not be one of them.
constexpr std::string_view kReserved[] = {"discount", "values",  "states",   "actions", "observations",
                                          "start",    "include", "exclude",  "T",       "O",
                                          "R",        "uniform", "identity", "reset",   "reward",
                                          "cost"};

bool is_reserved(std::string_view word) {
  return std::find(std::begin(kReserved), std::end(kReserved), word) != std::end(kReserved);
}

std::string format_number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", x);
  return buffer;
}

bool is_statement_keyword(std::string_view w) {
  return w == "discount" || w == "values" || w == "states" || w == "actions" || w == "observations" || w == "start" ||
         w == "T" || w == "O" || w == "R";
}

bool is_integer_literal(std::string_view text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// Any usual decimal float syntax: 1, -2, +.5, 3., 1e-3, 2.5E+4. Rejects what
// from_chars would stop early on ("1.2.3", "0x1p3", "1,5") and non-finite values.
bool parse_double(std::string_view text, double& value) {
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
    if (!text.empty() && (text.front() == '+' || text.front() == '-')) return false;
  }
  if (text.empty()) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && std::isfinite(value);
}

// One of the three name spaces: states, actions, observations.
struct NameSpace {
  NameSpace(const char* keyword_name, const char* singular_name, int capacity)
      : keyword(keyword_name), singular(singular_name), cap(capacity) {}

  const char* keyword;   // "states"
  const char* singular;  // "state"
  int cap;
  int count = -1;  // -1: not declared yet
  int line = 0;    // where it was declared
  std::vector<std::string> names;
  std::unordered_map<std::string, int> index;

  std::string label(int i, const char* role = nullptr) const {
    const std::string who = role ? role : singular;
    if (!names.empty()) return who + " '" + names[static_cast<std::size_t>(i)] + "'";
    return who + " " + std::to_string(i);
  }
};

// What a state/action/observation position of a statement selects: [first, last).
struct Target {
  int first = 0;
  int last = 0;
  bool star = false;
};

// What a T: and an O: statement fill, and what tells them apart. Both write
// rows of probabilities, one per (action, state), over the columns of `cols`:
// next states for T, observations for O. Their forms are the same; they
// differ in a row's extra word ('reset': T only), in what 'identity' needs
// and in the words of their messages, which the bad-file corpus pins.
struct RowStatement {
  const char* keyword;         // "T", "O"
  std::vector<double>& table;  // [(a * S + s) * cols + c]
  std::vector<int>& lines;     // per (a, s) row: the last line that wrote it, 0 = never
  const NameSpace& cols;
  const char* col_role;     // a column in messages: "next state", "observation"
  const char* cols_plural;  // "next states", "observations"
  const char* matrix_note;  // after "a S x C matrix"
  bool reset_row;           // a row may be 'reset' (the start distribution)
};

struct Numbers {
  std::vector<double> values;  // the first `expected` numbers
  std::size_t count = 0;       // how many numbers there were in all
};

class Parser {
 public:
  Parser(std::string_view text, const std::string& file) : file_(file), lex_(text, file) {}

  PomdpTables run();

 private:
  [[noreturn]] void fail(int line, const std::string& field, const std::string& message) const {
    throw cli::InputError(file_ + ":" + std::to_string(line) + ": " + field + ": " + message);
  }
  int line_of(const Token& t) const { return t.kind == TokenKind::end ? lex_.last_line() : t.line; }

  bool at_list_end();
  void expect_colon(const std::string& field);
  double read_number(const std::string& field);
  double read_probability(const std::string& field);
  Target read_target(const NameSpace& space, const std::string& field, const char* role = nullptr);
  std::string target_text(const NameSpace& space, const Target& t, const char* role = nullptr) const {
    return t.star ? std::string(role ? role : space.singular) + " *" : space.label(t.first, role);
  }
  // Reads all the numbers that follow (so that too many is reported here, not
  // as a confusing error at the next statement). Probabilities are checked
  // one by one; `entry_field(i)` names entry i in a message.
  Numbers read_numbers(std::size_t expected, bool probabilities,
                       const std::function<std::string(std::size_t)>& entry_field);
  [[noreturn]] void fail_count(int line, const std::string& field, const std::string& expected, std::size_t got);

  void parse_discount(const Token& keyword);
  void parse_values(const Token& keyword);
  void parse_declaration(const Token& keyword, NameSpace& space);
  void parse_start(const Token& keyword);
  // T: and O: statements (RowStatement says which).
  void parse_rows(const Token& keyword, const RowStatement& st);
  RowStatement transitions() {
    return {"T", transition_, transition_line_, states_, "next state", "next states", "", true};
  }
  RowStatement observations() {
    return {"O",           observation_,   observation_line_,          observations_,
            "observation", "observations", ", states by observations", false};
  }
  void parse_reward(const Token& keyword);
  void require_declarations(const Token& keyword);
  void allocate_tables(int line, const std::string& field);
  // That every row of a T: or O: table sums to 1.
  void check_rows(const RowStatement& st) const;
  // Counts the table cells a statement writes. Wildcard statements can each
  // cover a whole table; a file repeating them would take hours, so the total
  // is capped (kCellBudgetFactor times the tables plus kCellBudgetExtra: far
  // beyond any real file).
  void charge(int line, const std::string& field, std::uint64_t cells);
  void set_rewards(int line, const std::string& field, const Target& a, const Target& s, int s_next, int z,
                   double value);

  std::size_t S() const { return static_cast<std::size_t>(states_.count); }
  std::size_t A() const { return static_cast<std::size_t>(actions_.count); }
  std::size_t Z() const { return static_cast<std::size_t>(observations_.count); }

  const std::string& file_;
  CassandraLexer lex_;
  NameSpace states_{"states", "state", kMaxStates};
  NameSpace actions_{"actions", "action", kMaxActions};
  NameSpace observations_{"observations", "observation", kMaxObservations};
  int discount_line_ = 0;
  int values_line_ = 0;
  int start_line_ = 0;
  double discount_ = 1.0;
  bool cost_ = false;
  std::vector<double> start_;
  std::vector<double> transition_;
  std::vector<double> observation_;
  std::vector<int> transition_line_;   // per (a, s) row: the last line that wrote it, 0 = never
  std::vector<int> observation_line_;  // per (a, s') row
  std::optional<CassandraRewards> rewards_;
  std::uint64_t cells_written_ = 0;
  std::uint64_t cell_budget_ = 0;
};

std::uint64_t span(const Target& t) { return static_cast<std::uint64_t>(t.last - t.first); }

bool Parser::at_list_end() {
  // A list of names or states ends at anything that is not a name or an
  // index, at a statement keyword (even without its ':', which is then
  // reported as missing), and at a word followed by ':' (an unknown
  // statement, reported as such rather than swallowed as a name).
  const Token& t = lex_.peek(0);
  if (t.kind == TokenKind::number || t.kind == TokenKind::star) return false;
  if (t.kind != TokenKind::word) return true;
  if (is_statement_keyword(t.text)) return true;
  return lex_.peek(1).kind == TokenKind::colon;
}

void Parser::expect_colon(const std::string& field) {
  const Token t = lex_.next();
  if (t.kind != TokenKind::colon) fail(line_of(t), field, "expected ':', got " + describe(t));
}

double Parser::read_number(const std::string& field) {
  const Token t = lex_.next();
  double value = 0.0;
  if (t.kind != TokenKind::number) fail(line_of(t), field, "expected a number, got " + describe(t));
  if (!parse_double(t.text, value)) fail(t.line, field, "expected a finite number, got " + describe(t));
  return value;
}

double Parser::read_probability(const std::string& field) {
  const Token t = lex_.peek();
  const double p = read_number(field);
  if (!(p >= 0.0 && p <= 1.0)) fail(t.line, field, "expected a probability in [0, 1], got " + describe(t));
  return p;
}

Target Parser::read_target(const NameSpace& space, const std::string& field, const char* role) {
  const Token t = lex_.next();
  if (t.kind == TokenKind::star) return Target{0, space.count, true};
  if (t.kind == TokenKind::number && is_integer_literal(t.text) && t.text.size() <= 9) {
    int i = 0;
    std::from_chars(t.text.data(), t.text.data() + t.text.size(), i);
    if (i < space.count) return Target{i, i + 1, false};
  }
  if (t.kind == TokenKind::word) {
    const auto it = space.index.find(std::string(t.text));
    if (it != space.index.end()) return Target{it->second, it->second + 1, false};
  }
  const std::string who = role ? role : space.singular;
  std::string expected = "expected ";
  if (!space.names.empty()) expected += (who.front() == 'a' || who.front() == 'o' ? "an " : "a ") + who + " name, ";
  expected += "an index in [0, " + std::to_string(space.count - 1) + "] or '*'";
  std::string why;
  if (t.kind == TokenKind::word) {
    why = space.names.empty() ? " (the " + std::string(space.keyword) + " were declared by count: use indices)"
                              : " (no such " + std::string(space.singular) + ")";
  }
  fail(line_of(t), field, expected + ", got " + describe(t) + why);
}

Numbers Parser::read_numbers(std::size_t expected, bool probabilities,
                             const std::function<std::string(std::size_t)>& entry_field) {
  Numbers out;
  out.values.reserve(expected);
  while (lex_.peek().kind == TokenKind::number) {
    const Token t = lex_.next();
    if (out.count < expected) {
      double v = 0.0;
      if (!parse_double(t.text, v))
        fail(t.line, entry_field(out.count), "expected a finite number, got " + describe(t));
      if (probabilities && !(v >= 0.0 && v <= 1.0)) {
        fail(t.line, entry_field(out.count), "expected a probability in [0, 1], got " + describe(t));
      }
      out.values.push_back(v);
    }
    ++out.count;
  }
  return out;
}

void Parser::fail_count(int line, const std::string& field, const std::string& expected, std::size_t got) {
  const Token& t = lex_.peek();
  std::string what = std::to_string(got) + (got == 1 ? " number" : " numbers");
  if (got == 0) what = describe(t);
  else if (got < 99 && t.kind == TokenKind::end) what += " and then end of file";
  fail(line, field, "expected " + expected + ", got " + what);
}

void Parser::parse_discount(const Token& keyword) {
  const std::string field = "discount";
  if (discount_line_) {
    fail(keyword.line, field,
         "expected one 'discount:', got a second one (the first is at line " + std::to_string(discount_line_) + ")");
  }
  discount_line_ = keyword.line;
  expect_colon(field);
  const Token t = lex_.peek();
  discount_ = read_number(field);
  if (!(discount_ > 0.0 && discount_ <= 1.0)) fail(t.line, field, "expected a number in (0, 1], got " + describe(t));
}

void Parser::parse_values(const Token& keyword) {
  const std::string field = "values";
  if (values_line_) {
    fail(keyword.line, field,
         "expected one 'values:', got a second one (the first is at line " + std::to_string(values_line_) + ")");
  }
  values_line_ = keyword.line;
  expect_colon(field);
  const Token t = lex_.next();
  if (t.kind == TokenKind::word && t.text == "reward") {
    cost_ = false;
  } else if (t.kind == TokenKind::word && t.text == "cost") {
    cost_ = true;
  } else {
    fail(line_of(t), field, "expected 'reward' or 'cost', got " + describe(t));
  }
}

void Parser::parse_declaration(const Token& keyword, NameSpace& space) {
  const std::string field = space.keyword;
  if (space.count >= 0) {
    fail(keyword.line, field,
         "expected one '" + field + ":', got a second one (the first is at line " + std::to_string(space.line) + ")");
  }
  space.line = keyword.line;
  expect_colon(field);
  const std::string range = "[1, " + std::to_string(space.cap) + "]";
  const Token first = lex_.peek();
  if (first.kind == TokenKind::number) {
    lex_.next();
    if (!is_integer_literal(first.text) || first.text.size() > 9 || std::stoi(std::string(first.text)) < 1 ||
        std::stoi(std::string(first.text)) > space.cap) {
      fail(first.line, field,
           "expected a count in " + range + " or a list of names, got " + describe(first) +
               (is_integer_literal(first.text) && first.text.size() > 1 ? " (at most " + std::to_string(space.cap) + ")"
                                                                        : ""));
    }
    space.count = std::stoi(std::string(first.text));
    if (!at_list_end()) {
      fail(lex_.peek().line, field,
           "expected a count or a list of names, not both, got " + describe(lex_.peek()) + " after the count");
    }
  } else {
    while (!at_list_end()) {
      const Token t = lex_.next();
      const std::string name(t.text);
      if (t.kind != TokenKind::word || name.front() == '*') {
        fail(t.line, field,
             "expected a name (a letter or '_' first), got " + describe(t) +
                 (t.kind == TokenKind::number ? " (a count must come alone)" : ""));
      }
      if (is_reserved(name))
        fail(t.line, field, "expected a name that is not a keyword of the format, got " + describe(t));
      const auto [it, inserted] = space.index.emplace(name, static_cast<int>(space.names.size()));
      if (!inserted) {
        fail(t.line, field,
             "expected distinct names, got " + describe(t) + " twice (first as " + std::string(space.singular) + " " +
                 std::to_string(it->second) + ")");
      }
      space.names.push_back(name);
      if (static_cast<int>(space.names.size()) > space.cap) {
        fail(t.line, field, "expected at most " + std::to_string(space.cap) + " names, got more");
      }
    }
    if (space.names.empty())
      fail(keyword.line, field, "expected a count in " + range + " or a list of names, got " + describe(lex_.peek()));
    space.count = static_cast<int>(space.names.size());
  }
  if (states_.count > 0 && actions_.count > 0 && observations_.count > 0) allocate_tables(keyword.line, field);
}

void Parser::allocate_tables(int line, const std::string& field) {
  const std::uint64_t s = S(), a = A(), z = Z();
  const std::uint64_t entries = a * s * s + a * s * z + s * a;
  if (entries > kMaxTableEntries) {
    fail(line, field,
         "expected at most 2^27 = " + std::to_string(kMaxTableEntries) + " table entries (A*S*S + A*S*Z + S*A), got " +
             std::to_string(entries) + " (S = " + std::to_string(s) + ", A = " + std::to_string(a) +
             ", Z = " + std::to_string(z) + ")");
  }
  start_.assign(S(), 1.0 / static_cast<double>(S()));
}

void Parser::require_declarations(const Token& keyword) {
  for (const NameSpace* space : {&states_, &actions_, &observations_}) {
    if (space->count < 0) {
      fail(keyword.line, std::string(keyword.text),
           "expected '" + std::string(space->keyword) + ":' to be declared before the first " +
               std::string(keyword.text) + ":, got no '" + std::string(space->keyword) + ":' so far");
    }
  }
  if (transition_.empty()) {
    transition_.assign(A() * S() * S(), 0.0);
    observation_.assign(A() * S() * Z(), 0.0);
    transition_line_.assign(A() * S(), 0);
    observation_line_.assign(A() * S(), 0);
    cell_budget_ = kCellBudgetFactor * (A() * S() * S() + A() * S() * Z() + S() * A()) + kCellBudgetExtra;
    rewards_.emplace(states_.count, actions_.count, observations_.count,
                     kMaxTableEntries - (A() * S() * S() + A() * S() * Z() + S() * A()));
  }
}

void Parser::parse_start(const Token& keyword) {
  std::string field = "start";
  if (const Token& t = lex_.peek(); t.kind != TokenKind::colon) {
    if (t.kind != TokenKind::word || (t.text != "include" && t.text != "exclude")) {
      fail(line_of(t), field, "expected ':', 'include:' or 'exclude:' after 'start', got " + describe(t));
    }
    field += " " + std::string(t.text);
  }
  require_declarations(keyword);
  if (start_line_) {
    fail(keyword.line, field,
         "expected one start distribution, got a second one (the first is at line " + std::to_string(start_line_) +
             ")");
  }
  start_line_ = keyword.line;
  if (field != "start") {
    lex_.next();
    expect_colon(field);
    std::vector<char> listed(S(), 0);
    bool any = false;
    bool all = false;  // a '*' lists every state (marked once at the end: a list of many '*' stays linear)
    while (!at_list_end()) {
      const Target t = read_target(states_, field);
      if (t.star) all = true;
      else listed[static_cast<std::size_t>(t.first)] = 1;
      any = true;
    }
    if (all) std::fill(listed.begin(), listed.end(), 1);
    if (!any) fail(line_of(lex_.peek()), field, "expected a list of states, got " + describe(lex_.peek()));
    const bool include = field == "start include";
    const auto n = static_cast<std::size_t>(std::count(listed.begin(), listed.end(), include ? 1 : 0));
    if (n == 0) fail(keyword.line, field, "expected at least one state left to start in, got none");
    for (std::size_t s = 0; s < S(); ++s) {
      start_[s] = (listed[s] != 0) == include ? 1.0 / static_cast<double>(n) : 0.0;
    }
    return;
  }
  expect_colon(field);
  const Token first = lex_.peek();
  if (first.kind == TokenKind::word && first.text == "uniform") {
    lex_.next();
    return;  // already uniform
  }
  if (first.kind == TokenKind::word || first.kind == TokenKind::star) {
    const Target t = read_target(states_, field);
    if (t.star)
      fail(first.line, field, "expected a state, a distribution, 'uniform', 'include:' or 'exclude:', got '*'");
    std::fill(start_.begin(), start_.end(), 0.0);
    start_[static_cast<std::size_t>(t.first)] = 1.0;
    return;
  }
  if (first.kind == TokenKind::number && S() > 1 && is_integer_literal(first.text) &&
      lex_.peek(1).kind != TokenKind::number) {
    const Target t = read_target(states_, field);  // "start: 3": a state index
    std::fill(start_.begin(), start_.end(), 0.0);
    start_[static_cast<std::size_t>(t.first)] = 1.0;
    return;
  }
  const Numbers numbers =
      read_numbers(S(), true, [&](std::size_t i) { return field + ": " + states_.label(static_cast<int>(i)); });
  if (numbers.count != S()) {
    fail_count(first.line, field,
               std::to_string(S()) + " probabilities (one per state), 'uniform', a state, 'include:' or 'exclude:'",
               numbers.count);
  }
  double sum = 0.0;
  for (double p : numbers.values) sum += p;
  if (std::fabs(sum - 1.0) > kRowTolerance) {
    fail(first.line, field, "sums to " + format_number(sum) + ", expected 1 within 1e-6");
  }
  start_ = numbers.values;
}

void Parser::parse_rows(const Token& keyword, const RowStatement& st) {
  require_declarations(keyword);
  const std::string keyword_text = st.keyword;
  expect_colon(keyword_text);
  const Target a = read_target(actions_, keyword_text + ": action");
  std::string field = keyword_text + ": " + target_text(actions_, a);
  const std::size_t C = static_cast<std::size_t>(st.cols.count);
  const auto write_row = [&](int act, int s, const std::vector<double>& row, int line) {
    charge(line, field, C);
    const std::size_t r = static_cast<std::size_t>(act) * S() + static_cast<std::size_t>(s);
    std::copy(row.begin(), row.end(), st.table.begin() + static_cast<std::ptrdiff_t>(r * C));
    st.lines[r] = line;
  };
  if (lex_.peek().kind != TokenKind::colon) {
    // T: a  or  O: a  followed by a matrix (rows: states, reached for O), 'uniform' or 'identity'.
    const Token t = lex_.peek();
    std::vector<double> row(C);
    if (t.kind == TokenKind::word && (t.text == "uniform" || t.text == "identity")) {
      lex_.next();
      if (t.text == "identity" && C != S()) {  // only O can have other columns than states
        fail(t.line, field,
             "expected as many " + std::string(st.cols.keyword) + " as states for 'identity', got " +
                 std::to_string(C) + " " + st.cols.keyword + " and " + std::to_string(S()) + " states");
      }
      for (int act = a.first; act < a.last; ++act) {
        for (std::size_t s = 0; s < S(); ++s) {
          if (t.text == "uniform") std::fill(row.begin(), row.end(), 1.0 / static_cast<double>(C));
          else {
            std::fill(row.begin(), row.end(), 0.0);
            row[s] = 1.0;
          }
          write_row(act, static_cast<int>(s), row, t.line);
        }
      }
      return;
    }
    const Numbers m = read_numbers(S() * C, true, [&](std::size_t i) {
      return field + ", " + states_.label(static_cast<int>(i / C)) + ", " +
             st.cols.label(static_cast<int>(i % C), st.col_role);
    });
    if (m.count != S() * C) {
      fail_count(t.line, field,
                 std::to_string(S() * C) + " numbers (a " + std::to_string(S()) + " x " + std::to_string(C) +
                     " matrix" + st.matrix_note + "), 'uniform' or 'identity'",
                 m.count);
    }
    for (int act = a.first; act < a.last; ++act) {
      for (std::size_t s = 0; s < S(); ++s) {
        std::copy(m.values.begin() + static_cast<std::ptrdiff_t>(s * C),
                  m.values.begin() + static_cast<std::ptrdiff_t>((s + 1) * C), row.begin());
        write_row(act, static_cast<int>(s), row, t.line);
      }
    }
    return;
  }
  lex_.next();
  const Target s = read_target(states_, field + ": state");
  field += ", " + target_text(states_, s);
  if (lex_.peek().kind == TokenKind::colon) {
    // T: a : s : s' p  or  O: a : s' : z p
    lex_.next();
    const Target c = read_target(st.cols, field + ": " + st.col_role, st.col_role);
    field += ", " + target_text(st.cols, c, st.col_role);
    const int line = lex_.peek().line;
    const double p = read_probability(field);
    charge(line, field, span(a) * span(s) * span(c));
    for (int act = a.first; act < a.last; ++act) {
      for (int st_index = s.first; st_index < s.last; ++st_index) {
        const std::size_t r = static_cast<std::size_t>(act) * S() + static_cast<std::size_t>(st_index);
        for (int col = c.first; col < c.last; ++col) st.table[r * C + static_cast<std::size_t>(col)] = p;
        st.lines[r] = line;
      }
    }
    return;
  }
  // T: a : s  or  O: a : s'  followed by a row, 'uniform' or (T only) 'reset'.
  const Token t = lex_.peek();
  std::vector<double> row;
  if (t.kind == TokenKind::word && (t.text == "uniform" || (st.reset_row && t.text == "reset"))) {
    lex_.next();
    row = t.text == "uniform" ? std::vector<double>(C, 1.0 / static_cast<double>(C)) : start_;
  } else {
    Numbers r = read_numbers(C, true, [&](std::size_t i) {
      return field + ", " + st.cols.label(static_cast<int>(i), st.col_role);
    });
    if (r.count != C) {
      fail_count(t.line, field,
                 std::to_string(C) + " probabilities (one per " + st.col_role + ")" +
                     (st.reset_row ? ", 'uniform' or 'reset'" : " or 'uniform'"),
                 r.count);
    }
    row = std::move(r.values);
  }
  for (int act = a.first; act < a.last; ++act) {
    for (int st_index = s.first; st_index < s.last; ++st_index) write_row(act, st_index, row, t.line);
  }
}

static_assert(kCellBudgetExtra == std::uint64_t{1} << 24, "the message below says 2^24");

void Parser::charge(int line, const std::string& field, std::uint64_t cells) {
  cells_written_ += cells;
  if (cells_written_ > cell_budget_) {
    fail(line, field,
         "expected statements that write at most " + std::to_string(cell_budget_) + " table cells in all (" +
             std::to_string(kCellBudgetFactor) +
             " times the tables, plus 2^24), got more (wildcard statements repeated)");
  }
}

void Parser::set_rewards(int line, const std::string& field, const Target& a, const Target& s, int s_next, int z,
                         double value) {
  const std::uint64_t per_pair = s_next < 0 && z < 0 ? 1 : (s_next < 0 ? S() : 1) * (z < 0 ? Z() : 1);
  charge(line, field, span(a) * span(s) * per_pair);
  for (int act = a.first; act < a.last; ++act) {
    for (int st = s.first; st < s.last; ++st) {
      if (!rewards_->set(act, st, s_next, z, value)) {
        fail(line, field,
             "expected rewards that fit in 2^27 table entries with T and O, got more (rewards that depend on s' "
             "or o are kept per (a, s) pair: S or S*Z values each)");
      }
    }
  }
}

void Parser::parse_reward(const Token& keyword) {
  require_declarations(keyword);
  expect_colon("R");
  const Target a = read_target(actions_, "R: action");
  std::string field = "R: " + target_text(actions_, a);
  expect_colon(field);
  const Target s = read_target(states_, field + ": state");
  field += ", " + target_text(states_, s);
  if (lex_.peek().kind != TokenKind::colon) {
    // R: a : s  followed by an S x Z matrix (rows: next states, columns: observations).
    const Token t = lex_.peek();
    const Numbers m = read_numbers(S() * Z(), false, [&](std::size_t i) {
      return field + ", " + states_.label(static_cast<int>(i / Z()), "next state") + ", " +
             observations_.label(static_cast<int>(i % Z()));
    });
    if (m.count != S() * Z()) {
      fail_count(t.line, field,
                 "':' or " + std::to_string(S() * Z()) + " numbers (a " + std::to_string(S()) + " x " +
                     std::to_string(Z()) + " matrix, next states by observations)",
                 m.count);
    }
    for (std::size_t sn = 0; sn < S(); ++sn) {
      for (std::size_t o = 0; o < Z(); ++o) {
        set_rewards(t.line, field, a, s, static_cast<int>(sn), static_cast<int>(o), m.values[sn * Z() + o]);
      }
    }
    return;
  }
  lex_.next();
  const Target sn = read_target(states_, field + ": next state", "next state");
  const int sn_index = sn.star ? -1 : sn.first;
  field += ", " + target_text(states_, sn, "next state");
  if (lex_.peek().kind != TokenKind::colon) {
    // R: a : s : s'  followed by a row over observations.
    const Token t = lex_.peek();
    const Numbers r = read_numbers(Z(), false, [&](std::size_t i) {
      return field + ", " + observations_.label(static_cast<int>(i));
    });
    if (r.count != Z())
      fail_count(t.line, field, "':' or " + std::to_string(Z()) + " numbers (one per observation)", r.count);
    for (int n = sn.first; n < sn.last; ++n) {
      for (std::size_t o = 0; o < Z(); ++o) set_rewards(t.line, field, a, s, n, static_cast<int>(o), r.values[o]);
    }
    return;
  }
  lex_.next();
  const Target z = read_target(observations_, field + ": observation");
  field += ", " + target_text(observations_, z);
  const int line = lex_.peek().line;
  const double value = read_number(field);
  set_rewards(line, field, a, s, sn_index, z.star ? -1 : z.first, value);
}

void Parser::check_rows(const RowStatement& st) const {
  const auto C = static_cast<std::size_t>(st.cols.count);
  for (int a = 0; a < actions_.count; ++a) {
    for (int s = 0; s < states_.count; ++s) {
      const std::size_t r = static_cast<std::size_t>(a) * S() + static_cast<std::size_t>(s);
      double sum = 0.0;
      for (std::size_t c = 0; c < C; ++c) sum += st.table[r * C + c];
      if (std::fabs(sum - 1.0) <= kRowTolerance) continue;
      const std::string field = std::string(st.keyword) + ": " + actions_.label(a) + ", " + states_.label(s);
      if (st.lines[r] == 0) {
        fail(lex_.last_line(), field,
             "expected a row of probabilities over the " + std::string(st.cols_plural) +
                 " summing to 1, got no entries for this row");
      }
      fail(st.lines[r], field, "row sums to " + format_number(sum) + ", expected 1 within 1e-6");
    }
  }
}

PomdpTables Parser::run() {
  if (lex_.peek().kind == TokenKind::end) {
    fail(1, "file",
         "expected a Cassandra .POMDP file (states:, actions:, observations:, T:, O:, R:), got an empty file");
  }
  while (lex_.peek().kind != TokenKind::end) {
    const Token t = lex_.next();
    if (t.kind != TokenKind::word || !is_statement_keyword(t.text)) {
      fail(t.line, "statement",
           "expected one of discount:, values:, states:, actions:, observations:, start:, T:, O:, R:, got " +
               describe(t) + (t.kind == TokenKind::number ? " (too many numbers for the statement before?)" : ""));
    }
    if (t.text != "start" && lex_.peek().kind != TokenKind::colon) {
      fail(t.line, std::string(t.text),
           "expected ':' after '" + std::string(t.text) + "', got " + describe(lex_.peek()));
    }
    if (t.text == "discount") parse_discount(t);
    else if (t.text == "values") parse_values(t);
    else if (t.text == "states") parse_declaration(t, states_);
    else if (t.text == "actions") parse_declaration(t, actions_);
    else if (t.text == "observations") parse_declaration(t, observations_);
    else if (t.text == "start") parse_start(t);
    else if (t.text == "T") parse_rows(t, transitions());
    else if (t.text == "O") parse_rows(t, observations());
    else parse_reward(t);
  }
  for (const NameSpace* space : {&states_, &actions_, &observations_}) {
    if (space->count < 0) {
      fail(lex_.last_line(), space->keyword,
           "expected the declaration '" + std::string(space->keyword) +
               ":' (a count or a list of names), got end of file");
    }
  }
  Token none;
  none.text = "T";
  none.line = lex_.last_line();
  require_declarations(none);  // a file without any T: still gets its tables (and fails below)
  check_rows(transitions());
  check_rows(observations());

  PomdpTables out;
  out.num_states = states_.count;
  out.num_actions = actions_.count;
  out.num_observations = observations_.count;
  out.discount = discount_;
  out.reward = rewards_->reduce(transition_, observation_, cost_);
  out.transition = std::move(transition_);
  out.observation = std::move(observation_);
  out.initial_belief = std::move(start_);
  out.state_names = std::move(states_.names);
  out.action_names = std::move(actions_.names);
  out.observation_names = std::move(observations_.names);
  return out;
}

}  // namespace

PomdpTables parse_cassandra_pomdp(std::string_view text, const std::string& name_for_messages) {
  return Parser(text, name_for_messages).run();
}

PomdpTables read_cassandra_pomdp(const std::string& path) {
  if (path == "-") {
    std::string text;
    const ReadStatus status = read_all(stdin, text, kMaxFileBytes);
    if (status == ReadStatus::too_large) throw cli::InputError(too_large_message("<stdin>", kMaxFileBytes, "more"));
    if (status != ReadStatus::ok) throw cli::InputError("<stdin>: file: expected a readable input, got a read error");
    return parse_cassandra_pomdp(text, "<stdin>");
  }
  return parse_cassandra_pomdp(read_text_file(path, kMaxFileBytes), path);
}

}  // namespace sextant::io
