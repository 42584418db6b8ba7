// simloc: one program for the simulator, the localizer tested against it, and their tools.
#include <cstdio>
#include <exception>
#include <iostream>

#include "localizer/common/input_error.h"
#include "sim/cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"simloc: a Bullet robot simulator and a 6-DOF Monte Carlo localizer tested in closed loop"};
  app.set_version_flag("--version", SIMLOC_VERSION);
  app.require_subcommand(1);
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks that print figures (use --json for machine-readable)");
  bench->require_subcommand(1);

  simloc::cli::CliContext ctx;
  simloc::cli::RegisterValidateCommands(app, *bench, ctx);
  simloc::cli::RegisterRunCommands(app, *bench, ctx);
  simloc::cli::RegisterMapCommands(app, *bench, ctx);
  simloc::cli::RegisterRenderCommands(app, *bench, ctx);
  simloc::cli::RegisterMclCommands(app, *bench, ctx);
  simloc::cli::RegisterPhysicsCommands(app, *bench, ctx);
  simloc::cli::RegisterCoagCommands(app, *bench, ctx);
  simloc::cli::RegisterSweepCommands(app, *bench, ctx);
  simloc::cli::RegisterActiveCommands(app, *bench, ctx);
  simloc::cli::RegisterPlaceCommands(app, *bench, ctx);
  simloc::cli::RegisterFeatureCommands(app, *bench, ctx);
  simloc::cli::RegisterPeopleCommands(app, *bench, ctx);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;  // usage errors are bad input
  } catch (const simloc::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 3;
  }
  return ctx.exit_code;
}
