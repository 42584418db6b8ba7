// simloc validate FILE...: loads world, robot and scenario files fully (a scenario's localizer and expect
// sections included, without building its map) and reports the first error of each.
// The kind of a file is told by its top-level keys (a scenario has `world`, `controller` or `duration_s`; a
// world has `terrain`, `objects`, `materials`, `paths`, `scatter` or `lighting`; a robot has `body`, `wheels`,
// `limits`, `laser`, `imu`, `odometry`, `camera` or `pan_tilt`), else by its folder's name (containing
// "scenario", "world" or "robot", e.g. scenarios/ or tests/data/bad_worlds/).
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "localizer/common/input_error.h"
#include "sim/cli/commands.h"
#include "sim/robot/robot_loader.h"
#include "sim/evaluation/evaluation_sections.h"
#include "sim/scenario/scenario.h"
#include "sim/sensors/camera_sensor.h"
#include "sim/world/world_loader.h"
#include "sim/common/yaml_reader.h"

namespace simloc::cli {
namespace {

enum class FileKind { kWorld, kRobot, kScenario };

std::optional<FileKind> KindFromKeys(const std::filesystem::path& file) {
  std::optional<sim::YamlReader> r;
  try {
    r = sim::YamlReader::LoadFile(file);
  } catch (const InputError&) {
    return std::nullopt;  // unreadable or malformed: the folder decides, and the loader reports the error
  }
  auto any = [&](std::initializer_list<const char*> keys) {
    for (const char* k : keys) {
      if (r->Has(k)) return true;
    }
    return false;
  };
  if (any({"world", "controller", "duration_s"})) return FileKind::kScenario;
  if (any({"terrain", "objects", "materials", "paths", "scatter", "lighting"})) return FileKind::kWorld;
  if (any({"body", "wheels", "limits", "laser", "imu", "odometry", "camera", "pan_tilt"})) return FileKind::kRobot;
  return std::nullopt;
}

std::optional<FileKind> KindFromFolder(const std::filesystem::path& file) {
  const std::string folder = std::filesystem::absolute(file).parent_path().filename().string();
  if (folder.find("scenario") != std::string::npos) return FileKind::kScenario;
  if (folder.find("world") != std::string::npos) return FileKind::kWorld;
  if (folder.find("robot") != std::string::npos) return FileKind::kRobot;
  return std::nullopt;
}

// The checks the camera makes when a run creates it (so `validate` fails where `run` would).
void CheckCamera(const sim::RobotDescription& robot) {
  if (!robot.camera.enabled) return;
  const std::string source = robot.source.empty() ? std::string("robot") : robot.source;
  sim::CameraIntrinsicsFromParams(robot.camera, source);
  sim::CameraResponseFromParams(robot.camera).ValidateOrThrow(source);
}

// Loads one file; returns a one-line summary. Throws InputError.
std::string Validate(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw InputError(file.string(), 0, "", "file not found");
  std::optional<FileKind> kind = KindFromKeys(file);
  if (!kind) kind = KindFromFolder(file);
  if (!kind) {
    // Loading it as a world gives a precise error for malformed YAML; otherwise the kind is unknowable.
    sim::YamlReader::LoadFile(file);
    throw InputError(file.string(), 0, "",
                     "cannot tell whether this is a world, robot or scenario file (no telling top-level key, "
                     "and the folder name says neither)");
  }
  switch (*kind) {
    case FileKind::kWorld: {
      const sim::WorldDescription w = sim::LoadWorld(file);
      return "world '" + w.name + "', " + std::to_string(w.shapes.size()) + " shapes, " +
             std::to_string(w.paths.size()) + " paths";
    }
    case FileKind::kRobot: {
      const sim::RobotDescription r = sim::LoadRobot(file);
      CheckCamera(r);
      return "robot '" + r.name + "'";
    }
    case FileKind::kScenario: {
      const sim::Scenario s = sim::LoadScenario(file);
      CheckCamera(s.robot);
      std::string summary = "scenario '" + s.name + "' (world '" + s.world.name + "', robot '" + s.robot.name +
                            "', " + sim::ControllerKindName(s.controller.kind) + ")";
      // The localizer and expectation sections too, short of building the map.
      if (const auto sections = sim::ParseEvaluationSections(s)) {
        const LocalizerSpec spec = sim::LocalizerSpecFromConfig(sections->localizer);
        const MclParams& mcl = spec.mcl;
        summary += ", localizer: " + spec.algorithm + ", " + std::to_string(mcl.filter.num_particles) + " particles, " +
                   (mcl.init == MclParams::InitMode::kGlobal ? "global" : "tracking") + ", " +
                   std::to_string(sections->expectations.size()) + " expectations";
      }
      return summary;
    }
  }
  return "";
}

}  // namespace

void RegisterValidateCommands(CLI::App& app, CLI::App& /*bench*/, CliContext& ctx) {
  CLI::App* cmd = app.add_subcommand("validate", "Load world, robot and scenario files fully; report errors (exit 2)");
  auto files = std::make_shared<std::vector<std::string>>();
  cmd->add_option("files", *files, "World, robot or scenario YAML files")->required();
  cmd->callback([files, &ctx] {
    for (const std::string& f : *files) {
      try {
        const std::string summary = Validate(f);
        std::cout << "ok: " << f << " (" << summary << ")\n";
      } catch (const InputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        ctx.exit_code = 2;
      }
    }
  });
}

}  // namespace simloc::cli
