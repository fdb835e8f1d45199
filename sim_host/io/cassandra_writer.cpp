// Writes PomdpTables as a Cassandra .POMDP file with every number explicit.
// Numbers use the shortest text that reads back to the same double
// (std::to_chars), so write -> read is exact and the file stays readable.
#include <charconv>
#include <stdexcept>

#include "io/pomdp_file.hpp"

namespace sextant::io {
namespace {

void append_number(std::string& out, double x) {
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, x);
  if (error != std::errc()) throw std::runtime_error("write_cassandra_pomdp: cannot format a number");
  out.append(buffer, end);
}

void append_row(std::string& out, const double* row, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (i) out += ' ';
    append_number(out, row[i]);
  }
  out += '\n';
}

void append_declaration(std::string& out, const char* keyword, int count, const std::vector<std::string>& names) {
  out += keyword;
  out += ':';
  if (names.empty()) {
    out += ' ';
    out += std::to_string(count);
  } else {
    for (const std::string& name : names) {
      out += ' ';
      out += name;
    }
  }
  out += '\n';
}

void check_sizes(const PomdpTables& m) {
  const auto S = static_cast<std::size_t>(m.num_states);
  const auto A = static_cast<std::size_t>(m.num_actions);
  const auto Z = static_cast<std::size_t>(m.num_observations);
  const bool ok = m.num_states > 0 && m.num_actions > 0 && m.num_observations > 0 && m.transition.size() == A * S * S &&
                  m.observation.size() == A * S * Z && m.reward.size() == S * A && m.initial_belief.size() == S &&
                  (m.state_names.empty() || m.state_names.size() == S) &&
                  (m.action_names.empty() || m.action_names.size() == A) &&
                  (m.observation_names.empty() || m.observation_names.size() == Z);
  if (!ok) throw std::invalid_argument("write_cassandra_pomdp: table sizes do not match the dimensions");
}

}  // namespace

std::string write_cassandra_pomdp(const PomdpTables& m, std::string_view header_comment) {
  check_sizes(m);
  const auto S = static_cast<std::size_t>(m.num_states);
  const auto Z = static_cast<std::size_t>(m.num_observations);
  std::string out;
  out.reserve(m.transition.size() * 20 + m.observation.size() * 20 + 4096);

  // Each line of the header comment becomes a '# ' line.
  while (!header_comment.empty()) {
    const std::size_t eol = header_comment.find('\n');
    out += "# ";
    out += header_comment.substr(0, eol);
    out += '\n';
    header_comment = eol == std::string_view::npos ? std::string_view{} : header_comment.substr(eol + 1);
  }

  out += "discount: ";
  append_number(out, m.discount);
  out += "\nvalues: reward\n";
  append_declaration(out, "states", m.num_states, m.state_names);
  append_declaration(out, "actions", m.num_actions, m.action_names);
  append_declaration(out, "observations", m.num_observations, m.observation_names);
  out += "start: ";
  append_row(out, m.initial_belief.data(), S);

  for (int a = 0; a < m.num_actions; ++a) {
    out += "\nT: " + m.action_label(a) + '\n';
    for (std::size_t s = 0; s < S; ++s) append_row(out, &m.transition[(static_cast<std::size_t>(a) * S + s) * S], S);
  }
  for (int a = 0; a < m.num_actions; ++a) {
    out += "\nO: " + m.action_label(a) + '\n';
    for (std::size_t s = 0; s < S; ++s) append_row(out, &m.observation[(static_cast<std::size_t>(a) * S + s) * Z], Z);
  }
  out += '\n';
  for (int a = 0; a < m.num_actions; ++a) {
    for (int s = 0; s < m.num_states; ++s) {
      out += "R: " + m.action_label(a) + " : " + m.state_label(s) + " : * : * ";
      append_number(out, m.reward[static_cast<std::size_t>(s) * static_cast<std::size_t>(m.num_actions) +
                                  static_cast<std::size_t>(a)]);
      out += '\n';
    }
  }
  return out;
}

}  // namespace sextant::io
