// COAG sweep assembly and Algorithm 1 (see coag_features.h).
#include "localizer/coag/coag_features.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "localizer/common/input_error.h"

namespace simloc {
namespace {

// Roll then pitch about fixed axes (REP-103, yaw left out): the base's attitude against the level frame.
Eigen::Matrix3d RollPitch(bool valid, double roll_rad, double pitch_rad) {
  if (!valid) return Eigen::Matrix3d::Identity();
  return (Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// The highest sweep point per cell of a level 2-D grid around the laser (CoagParams::under_surface_*).
class OverheadGrid {
 public:
  OverheadGrid(const LevelSweep& sweep, const CoagParams& p)
      : cell_(p.under_surface_cell_m),
        n_(static_cast<int>(std::ceil(2.0 * p.under_surface_radius_m / p.under_surface_cell_m))),
        x0_(sweep.polar_origin_level_m.x() - 0.5 * n_ * cell_),
        y0_(sweep.polar_origin_level_m.y() - 0.5 * n_ * cell_),
        top_(static_cast<std::size_t>(n_) * n_, -std::numeric_limits<float>::infinity()) {
    for (const SweepPoint& pt : sweep.points) {
      const int c = Cell(pt.p_level_m.x(), pt.p_level_m.y());
      if (c >= 0) top_[c] = std::max(top_[c], static_cast<float>(pt.p_level_m.z()));
    }
    // Spread each cell's top over its neighbours within k cells (a square max filter, one pass per axis).
    spread_cells_ = static_cast<int>(std::ceil(p.under_surface_spread_m / cell_ - 1e-9));
    const int k = spread_cells_;
    if (k > 0) {
      std::vector<float> tmp(top_.size());
      for (int axis = 0; axis < 2; ++axis) {
        for (int j = 0; j < n_; ++j)
          for (int i = 0; i < n_; ++i) {
            float m = -std::numeric_limits<float>::infinity();
            for (int d = std::max(0, i - k); d <= std::min(n_ - 1, i + k); ++d)
              m = std::max(m, top_[axis == 0 ? j * n_ + d : d * n_ + j]);
            tmp[axis == 0 ? j * n_ + i : i * n_ + j] = m;
          }
        top_.swap(tmp);
      }
    }
  }
  // True when a cell on the horizontal path from `from` to `to` whose every contributing point is farther than
  // end_margin from `to` (so never `to`'s own column) holds a point higher than the beam there (the beam's highest within
  // one cell along the path) plus clearance.
  bool PassesUnder(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double clearance_m, double end_margin_m) const {
    const double len = std::hypot(to.x() - from.x(), to.y() - from.y());
    if (len <= 0.0) return false;
    const double step = 0.5 * cell_;
    const double slope = (to.z() - from.z()) / len;
    // Cell centre to the point: margin + the spread's and half a cell's diagonal, so no point that counts for the cell is
    // within end_margin of the beam's point.
    const double keep_out = end_margin_m + (spread_cells_ * M_SQRT2 + M_SQRT1_2) * cell_;
    int last = -1;
    for (double s = 0.0; s <= len; s += step) {
      const double t = s / len;
      const double x = from.x() + t * (to.x() - from.x()), y = from.y() + t * (to.y() - from.y());
      const int c = Cell(x, y);
      if (c < 0 || c == last) continue;
      last = c;
      const double cx = x0_ + (c % n_ + 0.5) * cell_, cy = y0_ + (c / n_ + 0.5) * cell_;
      if (std::hypot(cx - to.x(), cy - to.y()) < keep_out) continue;
      const double beam_z = from.z() + slope * std::clamp(slope > 0.0 ? s + cell_ : s - cell_, 0.0, len);
      if (top_[c] > beam_z + clearance_m) return true;
    }
    return false;
  }

 private:
  int Cell(double x, double y) const {
    const int i = static_cast<int>(std::floor((x - x0_) / cell_)), j = static_cast<int>(std::floor((y - y0_) / cell_));
    if (i < 0 || j < 0 || i >= n_ || j >= n_) return -1;
    return j * n_ + i;
  }
  double cell_;
  int n_;
  int spread_cells_ = 0;
  double x0_, y0_;
  std::vector<float> top_;
};

}  // namespace

const char* CoagClassName(CoagClass c) {
  switch (c) {
    case CoagClass::kCO: return "CO";
    case CoagClass::kPCO: return "PCO";
    case CoagClass::kNCO: return "NCO";
    case CoagClass::kUN: return "UN";
  }
  return "?";
}

void CoagParams::ValidateOrThrow() const {
  if (!(partition_rad > 0.0) || partition_rad > M_PI)
    throw InputError("", 0, "coag.partition_deg", "must be in (0, 180] deg");
  if (!(epsilon_m > 0.0) || !std::isfinite(epsilon_m)) throw InputError("", 0, "coag.epsilon_m", "must be a finite number > 0");
  if (!(min_range_m >= 0.0)) throw InputError("", 0, "coag.min_range_m", "must be >= 0");
  bool any = false;
  for (bool u : use_class) any = any || u;
  if (!any) throw InputError("", 0, "coag.classes", "must name at least one of CO, PCO, NCO, UN");
  if (!(min_co_run_points >= 1 && min_co_run_points <= 1000))
    throw InputError("", 0, "coag.min_co_run_points", "must be in [1, 1000]");
  if (!(under_surface_cell_m >= 0.05 && under_surface_cell_m <= 10.0))
    throw InputError("", 0, "coag.under_surface_cell_m", "must be in [0.05, 10] m");
  if (!(under_surface_clearance_m >= 0.0 && std::isfinite(under_surface_clearance_m)))
    throw InputError("", 0, "coag.under_surface_clearance_m", "must be a finite number >= 0");
  if (!(under_surface_end_margin_m >= 0.0 && std::isfinite(under_surface_end_margin_m)))
    throw InputError("", 0, "coag.under_surface_end_margin_m", "must be a finite number >= 0");
  if (!(under_surface_radius_m >= under_surface_cell_m && under_surface_radius_m <= 200.0))
    throw InputError("", 0, "coag.under_surface_radius_m", "must be in [cell, 200] m");
  if (!(under_surface_spread_m >= 0.0 && under_surface_spread_m <= 10.0))
    throw InputError("", 0, "coag.under_surface_spread_m", "must be in [0, 10] m");
  if (!(min_pco_rise_deg >= 0.0 && min_pco_rise_deg <= 90.0))
    throw InputError("", 0, "coag.min_pco_rise_deg", "must be in [0, 90] deg");
}

LevelSweep AssembleLevelSweep(std::span<const LaserScan> scans, const UpdateContext& context, double min_range_m) {
  if (!context.scans.empty() && context.scans.size() != scans.size())
    throw std::invalid_argument("AssembleLevelSweep: context.scans must be empty or one per scan");
  LevelSweep sweep;
  const Eigen::Matrix3d R_level_base_now = RollPitch(context.attitude_valid, context.roll_rad, context.pitch_rad);
  sweep.T_level_base.linear() = R_level_base_now;
  // Algorithm 1 walks the tilts from level upwards ("for theta_tilt = 0 to theta_tilt,min"), whichever way
  // the unit moved: a continuous sweep alternates up and down, and a downward half-sweep taken in time order
  // would turn every comparison of lines 13-20 around (a low wall before a building would end PCO or NCO,
  // a deck's underside CO). So the scans go in order of their boresight's elevation in the base frame (the
  // tilt; the planar odometry motion does not change it), lowest first; equal tilts keep their time order.
  std::vector<std::size_t> order(scans.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  auto elevation = [&](std::size_t s) { return scans[s].T_base_laser.linear()(2, 0); };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return elevation(a) < elevation(b); });
  for (const std::size_t s : order) {
    const LaserScan& scan = scans[s];
    // The scan's level frame is the update's moved by the planar odometry; its base is tilted in it by the
    // IMU attitude at the scan. Without a context the scan was taken at the update.
    Eigen::Isometry3d T_level_laser;
    if (context.scans.empty()) {
      T_level_laser = sweep.T_level_base * scan.T_base_laser;
    } else {
      const ScanMotion& m = context.scans[s];
      Eigen::Isometry3d T_levelthen_basethen = Eigen::Isometry3d::Identity();
      T_levelthen_basethen.linear() = RollPitch(m.attitude_valid, m.roll_rad, m.pitch_rad);
      // scan.T_base_laser = T_update_scan * T_basethen_laser (the localizer moved it).
      T_level_laser = m.T_update_scan * T_levelthen_basethen * m.T_update_scan.inverse() * scan.T_base_laser;
    }
    const Eigen::Vector3d origin = T_level_laser.translation();
    const std::size_t n = std::min(scan.angles_rad.size(), scan.ranges_m.size());
    for (std::size_t b = 0; b < n; ++b) {
      if (b < scan.max_range.size() && scan.max_range[b]) continue;
      const double r = scan.ranges_m[b];
      if (!(r >= min_range_m) || !std::isfinite(r) || r >= scan.max_range_m) continue;
      const double a = scan.angles_rad[b];
      SweepPoint p;
      p.p_level_m = T_level_laser * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.0);
      p.origin_level_m = origin;
      p.stamp_s = scan.stamp_s;
      p.scan = static_cast<int>(s);
      p.beam = static_cast<int>(b);
      sweep.points.push_back(p);
    }
    if (s + 1 == scans.size()) sweep.polar_origin_level_m = origin;  // the last scan in time
  }
  return sweep;
}

std::vector<CoagFeature> ExtractCoagFeatures(const LevelSweep& sweep, const CoagParams& params) {
  params.ValidateOrThrow();
  const int num_partitions = static_cast<int>(std::ceil(2.0 * M_PI / params.partition_rad - 1e-9));
  struct State {
    int n = 0;       // points seen (Algorithm 1, lines 5-8)
    int np = -1;     // nearest point
    double r_np = 0;
    CoagClass c = CoagClass::kUN;
    int run_low = -1;  // lowest point of the run of same-r points ending at np (lines 15-17 extend it)
    int run_high = -1;  // highest point of that run
    int run_n = 0;
    bool run_overhang = false;  // the run began at a line 18-20 step
  };
  std::vector<State> state(num_partitions);
  // Algorithm 1 takes one sensing point per tilt and partition (lines 3-9); a scan with several beams in a
  // partition gives it its nearest one (smallest r), so the comparisons follow the tilt order.
  struct Candidate {
    int scan = -1, point = -1;
    double r = 0;
  };
  std::vector<Candidate> candidate(num_partitions);
  const double eps = params.epsilon_m;
  auto classify = [&](int k) {  // feeds partition k's candidate to its state (lines 10-22)
    const Candidate& cand = candidate[k];
    if (cand.point < 0) return;
    State& st = state[k];
    const double r = cand.r;
    auto z_of = [&](int point) { return sweep.points[point].p_level_m.z(); };
    if (st.n++ == 0) {  // lines 10-11
      st.np = cand.point;
      st.r_np = r;
      st.c = CoagClass::kUN;
      st.run_low = st.run_high = cand.point;
      st.run_n = 1;
      st.run_overhang = false;
    } else if (r > st.r_np + eps) {  // lines 13-14
      st.c = CoagClass::kCO;
    } else if (std::abs(r - st.r_np) < eps) {  // lines 15-17
      st.c = CoagClass::kPCO;
      st.np = cand.point;
      st.r_np = r;
      if (z_of(cand.point) < z_of(st.run_low)) st.run_low = cand.point;
      if (z_of(cand.point) > z_of(st.run_high)) st.run_high = cand.point;
      ++st.run_n;
    } else if (r < st.r_np - eps) {  // lines 18-20
      st.c = CoagClass::kNCO;
      st.np = cand.point;
      st.r_np = r;
      st.run_low = st.run_high = cand.point;
      st.run_n = 1;
      st.run_overhang = true;
    }
  };
  const Eigen::Vector3d& o = sweep.polar_origin_level_m;
  for (std::size_t i = 0; i < sweep.points.size(); ++i) {
    const Eigen::Vector3d d = sweep.points[i].p_level_m - o;
    const double r = std::hypot(d.x(), d.y());
    const double phi = std::atan2(d.y(), d.x());  // [-pi, pi]
    const int k = std::clamp(static_cast<int>(std::floor((phi + M_PI) / params.partition_rad)), 0, num_partitions - 1);
    Candidate& cand = candidate[k];
    const int scan = sweep.points[i].scan;
    if (cand.scan == scan) {
      if (r < cand.r) cand = Candidate{scan, static_cast<int>(i), r};
      continue;
    }
    classify(k);
    cand = Candidate{scan, static_cast<int>(i), r};
  }
  for (int k = 0; k < num_partitions; ++k) classify(k);
  std::vector<CoagFeature> features;
  for (int k = 0; k < num_partitions; ++k) {
    const State& st = state[k];
    if (st.n == 0) continue;
    CoagFeature f;
    f.point = st.np;
    f.beam_point = params.beam_point == CoagParams::BeamPoint::kRunLowest ? st.run_low : st.np;
    f.run_points = st.run_n;
    f.overhang_run = st.run_overhang;
    f.cls = st.c;
    if (params.overhang_run_is_nco && f.cls == CoagClass::kPCO && st.run_overhang) f.cls = CoagClass::kNCO;
    if (f.cls == CoagClass::kCO && st.run_n < params.min_co_run_points) f.cls = CoagClass::kUN;
    {
      const auto elev = [&](int point) {
        const Eigen::Vector3d d = sweep.points[point].p_level_m - o;
        return std::atan2(d.z(), std::hypot(d.x(), d.y()));
      };
      f.run_rise_deg = (elev(st.run_high) - elev(st.run_low)) * 180.0 / M_PI;
    }
    // (off at 0: the rise of a run whose points have the same height can come out a hair below 0)
    if (params.min_pco_rise_deg > 0.0 && f.cls == CoagClass::kPCO && f.run_rise_deg < params.min_pco_rise_deg)
      f.cls = CoagClass::kUN;
    f.partition = k;
    f.points_in_partition = st.n;
    const Eigen::Vector3d d = sweep.points[st.np].p_level_m - o;
    f.r_m = std::hypot(d.x(), d.y());
    f.phi_rad = std::atan2(d.y(), d.x());
    f.z_m = d.z();
    features.push_back(f);
  }
  if (params.under_surface_is_nco) {
    const OverheadGrid grid(sweep, params);
    for (CoagFeature& f : features) {
      if (f.cls != CoagClass::kCO && f.cls != CoagClass::kPCO) continue;
      const SweepPoint& b = sweep.points[f.beam_point];
      f.under_surface =
          grid.PassesUnder(b.origin_level_m, b.p_level_m, params.under_surface_clearance_m, params.under_surface_end_margin_m);
      if (f.under_surface) f.cls = CoagClass::kNCO;
    }
  }
  return features;
}

}  // namespace simloc
