// Robot files (robots/*.yaml) -> RobotDescription, parsed strictly (unknown keys, wrong types, bad ranges throw
// InputError with file, line and key). A scenario's `sensors:` section overrides part of a robot through the
// same parser code path (ApplyRobotOverrides), so both accept exactly the same keys. Format: docs/formats.md,
// section "Robot files".
#pragma once

#include <filesystem>
#include <string>

#include "sim/robot/robot_description.h"
#include "sim/common/yaml_reader.h"

namespace simloc::sim {

// Loads a robot file; every key is optional and defaults to the Pioneer 3-AT values in robot_description.h.
RobotDescription LoadRobot(const std::filesystem::path& path);
// Same from text; `name` stands in for the file name in errors.
RobotDescription LoadRobotFromString(const std::string& yaml, const std::string& name = "<string>");

// Applies the keys present in `section` (same layout as a robot file: body, wheels, limits, pan_tilt, laser, imu,
// odometry, camera) on top of `robot`, then validates the result. Keys not present keep their values.
void ApplyRobotOverrides(RobotDescription& robot, const YamlReader& section);

// Throws InputError (file = robot.source) when the parameters are inconsistent (e.g. tilt_min > tilt_max).
void ValidateRobot(const RobotDescription& robot);

}  // namespace simloc::sim
