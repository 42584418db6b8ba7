// simloc run commands.
#include "sim/cli/commands.h"

namespace simloc::cli {

void RegisterRunCommands(CLI::App& /*app*/, CLI::App& /*bench*/, CliContext& /*ctx*/) {}

}  // namespace simloc::cli
