// simloc validate commands.
#include "sim/cli/commands.h"

namespace simloc::cli {

void RegisterValidateCommands(CLI::App& /*app*/, CLI::App& /*bench*/, CliContext& /*ctx*/) {}

}  // namespace simloc::cli
