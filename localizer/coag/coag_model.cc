// The COAG measurement model (see coag_model.h).
#include "localizer/coag/coag_model.h"

#include <algorithm>

namespace simloc {

CoagSweepResult ClassifySweep(std::span<const LaserScan> scans, const UpdateContext& context, const CoagParams& params) {
  CoagSweepResult out;
  out.sweep = AssembleLevelSweep(scans, context, params.min_range_m);
  out.features = ExtractCoagFeatures(out.sweep, params);
  for (const LaserScan& scan : scans) out.beams.max_range_m = std::min(out.beams.max_range_m, scan.max_range_m);
  if (!scans.empty()) out.beams.update_stamp_s = scans.back().stamp_s;
  // Beams in the update's base frame: the level frame turned back by the attitude at the update.
  const Eigen::Isometry3d T_base_level = out.sweep.T_level_base.inverse();
  for (const CoagFeature& f : out.features) {
    const SweepPoint& p = out.sweep.points[f.beam_point];
    const Eigen::Vector3d origin = T_base_level * p.origin_level_m;
    const Eigen::Vector3d to = T_base_level * p.p_level_m - origin;
    const double range = to.norm();
    out.beams.AddBeam(origin, to / range, static_cast<float>(range), false, p.stamp_s);
    out.beams.label.back() = static_cast<int16_t>(f.cls);
  }
  return out;
}

CoagModel::CoagModel(std::shared_ptr<const Map> map, const BeamModelParams& beam, const CoagParams& coag)
    : beam_(std::move(map), beam), coag_(coag) {
  coag_.ValidateOrThrow();
}

BeamSet CoagModel::SelectBeams(std::span<const LaserScan> scans) const { return SelectBeams(scans, UpdateContext{}); }

BeamSet CoagModel::SelectBeams(std::span<const LaserScan> scans, const UpdateContext& context) const {
  const CoagSweepResult all = ClassifySweep(scans, context, coag_);
  BeamSet used;
  used.max_range_m = all.beams.max_range_m;
  used.update_stamp_s = all.beams.update_stamp_s;
  for (std::size_t j = 0; j < all.beams.size(); ++j) {
    if (!coag_.use_class[all.beams.label[j]]) continue;
    used.AddBeam(all.beams.origin_base_m[j], all.beams.direction_base[j], all.beams.range_m[j], false,
                 all.beams.stamp_s[j]);
    used.label.back() = all.beams.label[j];
  }
  return used;
}

}  // namespace simloc
