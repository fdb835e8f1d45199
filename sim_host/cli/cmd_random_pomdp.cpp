#include "cli_common.hpp"
namespace sextant::cli {
int cmd_random_pomdp(int, char**) { return kExitFailure; }
}
