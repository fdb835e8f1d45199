#pragma once
// The errors of outside input, thrown by the host's readers and turned into
// the command line's exit codes by cli::run_guarded (docs/cli.md): a reader
// needs only this header, not the command-line parser.
#include <stdexcept>

namespace sextant::cli {

// A problem with an input file. what() is the whole message:
// "FILE:LINE: FIELD: expected ...".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Options that parse one by one but do not go together (e.g. a problem and
// an input it does not read). what() is the whole message.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sextant::cli
