// Beam sets from laser scans.
#include "localizer/common/beam_set.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace simloc {

void BeamSet::AddFromScan(const LaserScan& scan, int scan_index, int beam) {
  if (beam < 0 || beam >= static_cast<int>(std::min(scan.angles_rad.size(), scan.ranges_m.size())))
    throw std::out_of_range("BeamSet::AddFromScan: beam index outside the scan");
  if (scan_index < 0) throw std::out_of_range("BeamSet::AddFromScan: negative scan index");
  if (static_cast<int>(T_base_laser.size()) <= scan_index) T_base_laser.resize(scan_index + 1, scan.T_base_laser);
  T_base_laser[scan_index] = scan.T_base_laser;
  // The beam lies in the laser's x-y plane; a rotation keeps its unit length. cos and sin of the float angle
  // (float precision, as the scan stores it), as the beam model always computed them.
  const float a = scan.angles_rad[beam];
  direction_laser.emplace_back(std::cos(a), std::sin(a), 0.0);
  origin_base_m.push_back(scan.T_base_laser.translation());
  direction_base.push_back(scan.T_base_laser.linear() * direction_laser.back());
  range_m.push_back(scan.ranges_m[beam]);
  no_return.push_back(beam < static_cast<int>(scan.max_range.size()) && scan.max_range[beam] ? 1 : 0);
  label.push_back(kNoLabel);
  stamp_s.push_back(scan.stamp_s);
  this->scan.push_back(scan_index);
  max_range_m = std::min(max_range_m, scan.max_range_m);
}

void BeamSet::AddBeam(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, float range, bool no_ret,
                      double stamp) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = origin;
  T_base_laser.push_back(T);
  direction_laser.push_back(direction);
  origin_base_m.push_back(origin);
  direction_base.push_back(direction);
  range_m.push_back(range);
  no_return.push_back(no_ret ? 1 : 0);
  label.push_back(kNoLabel);
  stamp_s.push_back(stamp);
  scan.push_back(static_cast<int32_t>(T_base_laser.size()) - 1);
}

std::vector<int> FirstBeamOfScans(std::span<const LaserScan> scans) {
  std::vector<int> first(scans.size() + 1, 0);
  for (std::size_t s = 0; s < scans.size(); ++s)
    first[s + 1] = first[s] + static_cast<int>(std::min(scans[s].angles_rad.size(), scans[s].ranges_m.size()));
  return first;
}

BeamSet BeamSetFromScans(std::span<const LaserScan> scans, std::span<const int> numbers) {
  BeamSet beams;
  for (const LaserScan& scan : scans) beams.max_range_m = std::min(beams.max_range_m, scan.max_range_m);
  if (!scans.empty()) beams.update_stamp_s = scans.back().stamp_s;
  for (const LaserScan& scan : scans) beams.T_base_laser.push_back(scan.T_base_laser);
  const std::vector<int> first = FirstBeamOfScans(scans);
  std::size_t s = 0;
  int previous = -1;
  for (int g : numbers) {
    if (g <= previous || g >= first.back()) throw std::out_of_range("BeamSetFromScans: beam numbers must ascend inside the scans");
    previous = g;
    while (g >= first[s + 1]) ++s;
    beams.AddFromScan(scans[s], static_cast<int>(s), g - first[s]);
  }
  return beams;
}

BeamSet BeamSetFromScans(std::span<const LaserScan> scans) {
  const std::vector<int> first = FirstBeamOfScans(scans);
  std::vector<int> all(static_cast<std::size_t>(first.back()));
  for (int i = 0; i < first.back(); ++i) all[i] = i;
  return BeamSetFromScans(scans, all);
}

}  // namespace simloc
