// simloc map commands.
#include "sim/cli/commands.h"

namespace simloc::cli {

void RegisterMapCommands(CLI::App& /*app*/, CLI::App& /*bench*/, CliContext& /*ctx*/) {}

}  // namespace simloc::cli
