// simloc render commands.
#include "sim/cli/commands.h"

namespace simloc::cli {

void RegisterRenderCommands(CLI::App& /*app*/, CLI::App& /*bench*/, CliContext& /*ctx*/) {}

}  // namespace simloc::cli
