// The simloc command line: each file in sim/cli/ registers its own subcommands here.
// Callbacks set ctx.exit_code: 0 success, 1 a failed expectation, 2 bad input or usage (InputError).
#pragma once

#include <CLI/CLI.hpp>

namespace simloc::cli {

struct CliContext {
  int exit_code = 0;
};

// `app` is the top-level app; `bench` is the `simloc bench` subcommand that benchmarks hang under.
void RegisterValidateCommands(CLI::App& app, CLI::App& bench, CliContext& ctx);  // validate
void RegisterRunCommands(CLI::App& app, CLI::App& bench, CliContext& ctx);       // run, bench sim, bench mcl
void RegisterMapCommands(CLI::App& app, CLI::App& bench, CliContext& ctx);       // map ..., bench raycast
void RegisterRenderCommands(CLI::App& app, CLI::App& bench, CliContext& ctx);    // render, world ..., dataset, bench render
void RegisterMclCommands(CLI::App& app, CLI::App& bench, CliContext& ctx);       // bench mcl
void RegisterPhysicsCommands(CLI::App& app, CLI::App& bench, CliContext& ctx);   // bench physics
void RegisterCoagCommands(CLI::App& app, CLI::App& bench, CliContext& ctx);      // coag table, bench coag
void RegisterSweepCommands(CLI::App& app, CLI::App& bench, CliContext& ctx);     // sweep, sweep merge
void RegisterActiveCommands(CLI::App& app, CLI::App& bench, CliContext& ctx);    // bench active
void RegisterPlaceCommands(CLI::App& app, CLI::App& bench, CliContext& ctx);     // place ..., bench place
void RegisterFeatureCommands(CLI::App& app, CLI::App& bench, CliContext& ctx);   // bench features
void RegisterPeopleCommands(CLI::App& app, CLI::App& bench, CliContext& ctx);    // bench people

}  // namespace simloc::cli
