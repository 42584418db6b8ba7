// BeamSet: the beams of one measurement update as plain data, in the base frame of the update, whatever sensor or
// how many scans they came from (one scan, or every scan of a tilt sweep). Measurement models consume it
// (MeasurementModel::PredictRanges / ScoreBeams / LogLikelihoods), so the weighting of particles, an
// information-gain computation and a beam classifier (COAG) all see the same beams. Structure of arrays, one
// entry per beam; directions are unit vectors.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/StdVector>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "localizer/common/messages.h"

namespace simloc {

struct BeamSet {
  static constexpr int16_t kNoLabel = -1;

  std::vector<Eigen::Vector3d> origin_base_m;  // laser origin of the beam in the update's base frame
  std::vector<Eigen::Vector3d> direction_base;  // unit direction in the same frame (to float precision)
  // Measured range [m]; NaN for a beam that was not measured (a hypothetical beam of an information-gain
  // computation), which the models cast to max_range_m.
  std::vector<float> range_m;
  std::vector<uint8_t> no_return;  // 1: nothing within the scan's max range (or a dropout)
  std::vector<int16_t> label;      // a class (COAG), kNoLabel when unclassified
  std::vector<double> stamp_s;     // time of the scan the beam belongs to
  std::vector<int32_t> scan;       // index of that scan in the update's scans
  // The same geometry as the scans gave it: direction in the laser frame per beam, and each scan's laser pose
  // in the base frame (origin_base_m = T_base_laser[scan].translation(), direction_base = its rotation times
  // direction_laser). Models cast with T_world_base * T_base_laser[scan] and direction_laser, the arithmetic
  // of the per-scan hot loop, so their rays do not depend on how the set was built.
  std::vector<Eigen::Vector3d> direction_laser;
  std::vector<Eigen::Isometry3d, Eigen::aligned_allocator<Eigen::Isometry3d>> T_base_laser;  // per scan
  // The smallest max range of the scans the beams came from [m] (a reading at or beyond it is "no return").
  double max_range_m = std::numeric_limits<double>::infinity();
  double update_stamp_s = 0.0;  // stamp of the update: the last scan's

  std::size_t size() const { return range_m.size(); }
  bool empty() const { return range_m.empty(); }
  // Appends beam `beam` of `scan`, the update's scan number scan_index (sets T_base_laser[scan_index]).
  void AddFromScan(const LaserScan& scan, int scan_index, int beam);
  // Appends a beam from origin_base_m along direction_base (unit) as a scan of its own; range NaN: unmeasured.
  void AddBeam(const Eigen::Vector3d& origin_base_m, const Eigen::Vector3d& direction_base, float range_m,
               bool no_return, double stamp_s);
};

// The beams of the update's scans are numbered one after the other: beam b of scans[s] is number
// FirstBeamOfScans(scans)[s] + b (the result has scans.size() + 1 entries, the last is the total). Every
// scan's T_base_laser must already be in the update's base frame.
std::vector<int> FirstBeamOfScans(std::span<const LaserScan> scans);
// The beams numbered `numbers` (ascending) of `scans`; max_range_m is the smallest max range of all scans.
BeamSet BeamSetFromScans(std::span<const LaserScan> scans, std::span<const int> numbers);
// Every beam of every scan.
BeamSet BeamSetFromScans(std::span<const LaserScan> scans);

}  // namespace simloc
