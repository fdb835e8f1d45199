#include "cli_common.hpp"
namespace sextant::cli {
int cmd_exact(int, char**) { return kExitFailure; }
}
