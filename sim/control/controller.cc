// Pure pursuit, velocity scripts and stop-scan-go.
#include "sim/control/controller.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace simloc::sim {
namespace {

double YawOf(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d x = T.linear().col(0);
  return std::atan2(x.y(), x.x());
}

class VelocityScript final : public Controller {
 public:
  VelocityScript(std::vector<VelocitySegment> script, const DriveLimits& limits)
      : script_(std::move(script)), limits_(limits) {}

  ControllerOutput Update(const ControllerInput& input) override {
    ControllerOutput out;
    double t_end = 0.0;
    for (const VelocitySegment& seg : script_) {
      t_end += seg.duration_s;
      if (input.t_s < t_end) {
        out.v_mps = std::clamp(seg.v_mps, -limits_.max_speed_mps, limits_.max_speed_mps);
        out.omega_rps = std::clamp(seg.omega_rps, -limits_.max_yaw_rate_rps, limits_.max_yaw_rate_rps);
        return out;
      }
    }
    done_ = true;
    return out;
  }
  bool done() const override { return done_; }

 private:
  std::vector<VelocitySegment> script_;
  DriveLimits limits_;
  bool done_ = false;
};

// Follows the route and, each time route progress passes the next multiple of every_m, brakes to a stand,
// asks for one tilt sweep and waits for it before going on.
class StopScanGo final : public Controller {
 public:
  StopScanGo(const RouteSpec& route, double every_m, const DriveLimits& limits)
      : follower_(route, limits), every_m_(every_m), next_stop_m_(every_m) {}

  ControllerOutput Update(const ControllerInput& input) override {
    ControllerOutput out;
    switch (phase_) {
      case Phase::kDriving:
        out = follower_.Update(input);
        if (!follower_.done() && follower_.route_progress_m() >= next_stop_m_) {
          phase_ = Phase::kStopping;
          stop_started_s_ = input.t_s;
          out = ControllerOutput{};
        }
        break;
      case Phase::kStopping:
        // Standing still (or given up waiting after 3 s, e.g. on a slope) before the sweep starts.
        if (std::abs(input.speed_mps) < 0.02 || input.t_s - stop_started_s_ > 3.0) {
          phase_ = Phase::kScanning;
          out.scanning = true;
        }
        break;
      case Phase::kScanning:
        out.scanning = true;
        if (input.scan_complete) {
          out.scanning = false;
          phase_ = Phase::kDriving;
          while (next_stop_m_ <= follower_.route_progress_m()) next_stop_m_ += every_m_;
          ++stops_done_;
        }
        break;
    }
    return out;
  }
  bool done() const override { return phase_ == Phase::kDriving && follower_.done(); }
  double route_progress_m() const override { return follower_.route_progress_m(); }

 private:
  enum class Phase { kDriving, kStopping, kScanning };
  PurePursuit follower_;
  double every_m_;
  double next_stop_m_;
  Phase phase_ = Phase::kDriving;
  double stop_started_s_ = 0.0;
  int stops_done_ = 0;
};

}  // namespace

const char* ControllerKindName(ControllerSpec::Kind kind) {
  switch (kind) {
    case ControllerSpec::Kind::kWaypoints: return "waypoints";
    case ControllerSpec::Kind::kVelocityScript: return "velocity_script";
    case ControllerSpec::Kind::kStopScanGo: return "stop_scan_go";
  }
  return "?";
}

std::unique_ptr<Controller> MakeController(const ControllerSpec& spec, const DriveLimits& limits) {
  switch (spec.kind) {
    case ControllerSpec::Kind::kWaypoints: return std::make_unique<PurePursuit>(spec.route, limits);
    case ControllerSpec::Kind::kVelocityScript: return std::make_unique<VelocityScript>(spec.script, limits);
    case ControllerSpec::Kind::kStopScanGo: return std::make_unique<StopScanGo>(spec.route, spec.every_m, limits);
  }
  return nullptr;
}

PurePursuit::PurePursuit(const RouteSpec& route, const DriveLimits& limits) : route_(route), limits_(limits) {
  pts_ = route_.points_m;
  if (route_.loop && pts_.size() >= 2 && (pts_.front() - pts_.back()).norm() > 1e-9) pts_.push_back(pts_.front());
  cum_m_.assign(pts_.size(), 0.0);
  for (std::size_t i = 1; i < pts_.size(); ++i) cum_m_[i] = cum_m_[i - 1] + (pts_[i] - pts_[i - 1]).norm();
  lap_length_m_ = cum_m_.empty() ? 0.0 : cum_m_.back();
  if (pts_.size() < 2 || lap_length_m_ <= 0.0) done_ = true;
}

double PurePursuit::total_length_m() const {
  if (!route_.loop) return lap_length_m_;
  if (route_.laps <= 0) return std::numeric_limits<double>::infinity();
  return lap_length_m_ * route_.laps;
}

Eigen::Vector2d PurePursuit::PointAt(double s_m) const {
  double s = s_m;
  if (route_.loop) {
    s = std::fmod(s_m, lap_length_m_);
    if (s < 0) s += lap_length_m_;
  }
  s = std::clamp(s, 0.0, lap_length_m_);
  const auto it = std::upper_bound(cum_m_.begin(), cum_m_.end(), s);
  const std::size_t j = std::min<std::size_t>(std::max<std::ptrdiff_t>(it - cum_m_.begin(), 1), pts_.size() - 1);
  const double seg = cum_m_[j] - cum_m_[j - 1];
  const double u = seg > 0 ? (s - cum_m_[j - 1]) / seg : 0.0;
  return pts_[j - 1] + u * (pts_[j] - pts_[j - 1]);
}

// Unwrapped arc length of the route point nearest to p among those with s in [s_lo, s_hi].
double PurePursuit::ProjectInWindow(const Eigen::Vector2d& p, double s_lo, double s_hi) const {
  double best_s = s_lo;
  double best_d2 = std::numeric_limits<double>::infinity();
  const int lap_lo = route_.loop ? static_cast<int>(std::floor(s_lo / lap_length_m_)) : 0;
  const int lap_hi = route_.loop ? static_cast<int>(std::floor(s_hi / lap_length_m_)) : 0;
  for (int lap = lap_lo; lap <= lap_hi; ++lap) {
    const double base = lap * lap_length_m_;
    for (std::size_t j = 1; j < pts_.size(); ++j) {
      const double a = std::max(base + cum_m_[j - 1], s_lo);
      const double b = std::min(base + cum_m_[j], s_hi);
      if (a > b) continue;
      const double seg = cum_m_[j] - cum_m_[j - 1];
      if (seg <= 0) continue;
      const Eigen::Vector2d dir = (pts_[j] - pts_[j - 1]) / seg;
      const double u = std::clamp((p - pts_[j - 1]).dot(dir) + base + cum_m_[j - 1], a, b);
      const Eigen::Vector2d q = pts_[j - 1] + (u - base - cum_m_[j - 1]) * dir;
      const double d2 = (p - q).squaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best_s = u;
      }
    }
  }
  return best_s;
}

ControllerOutput PurePursuit::Update(const ControllerInput& input) {
  ControllerOutput out;
  if (done_) {
    v_prev_mps_ = 0.0;
    return out;
  }
  const Eigen::Vector2d pos = input.T_world_base.translation().head<2>();
  const double total = total_length_m();
  // Progress only moves forward, inside a short window: a loop's start and end, or a route crossing itself,
  // can then never be confused.
  const double s_hi = std::min(total, progress_m_ + std::max(3.0, 3.0 * route_.lookahead_m));
  progress_m_ = std::max(progress_m_, ProjectInWindow(pos, std::max(0.0, progress_m_ - 0.5), s_hi));
  const double remaining = total - progress_m_;
  const Eigen::Vector2d end_point = PointAt(total);
  if (std::isfinite(total) && remaining < route_.goal_tolerance_m &&
      (pos - end_point).norm() < 2.0 * route_.goal_tolerance_m + 0.2) {
    done_ = true;
    v_prev_mps_ = 0.0;
    return out;
  }

  const Eigen::Vector2d target = PointAt(std::min(total, progress_m_ + route_.lookahead_m));
  const double yaw = YawOf(input.T_world_base);
  const Eigen::Vector2d d = target - pos;
  const double x_r = std::cos(yaw) * d.x() + std::sin(yaw) * d.y();
  const double y_r = -std::sin(yaw) * d.x() + std::cos(yaw) * d.y();
  const double dist = std::hypot(x_r, y_r);
  const double alpha = std::atan2(y_r, x_r);
  const double max_omega = 0.8 * limits_.max_yaw_rate_rps;

  double v = std::min(route_.speed_mps, limits_.max_speed_mps);
  double omega = 0.0;
  double curvature = 0.0;
  const bool turn_on_spot = std::abs(alpha) > 0.5 * std::numbers::pi;
  if (turn_on_spot) {
    // Target behind: turn on the spot towards it (a skid-steer robot can).
    v = 0.0;
    omega = std::copysign(std::min(max_omega, 1.5 * std::abs(alpha)), alpha);
  } else {
    if (std::isfinite(total)) v = std::min(v, std::sqrt(2.0 * 0.5 * limits_.max_accel_mps2 * std::max(0.0, remaining)) + 0.05);
    curvature = dist > 1e-6 ? 2.0 * std::sin(alpha) / dist : 0.0;
    if (std::abs(v * curvature) > max_omega) v = max_omega / std::abs(curvature);
  }
  const double dv = limits_.max_accel_mps2 * input.dt_s;
  v = std::clamp(v, v_prev_mps_ - dv, v_prev_mps_ + dv);
  // The curvature, not the yaw rate, is what keeps the robot on the route while it speeds up.
  if (!turn_on_spot) omega = v * curvature;
  v_prev_mps_ = v;
  out.v_mps = v;
  out.omega_rps = omega;
  return out;
}

}  // namespace simloc::sim
