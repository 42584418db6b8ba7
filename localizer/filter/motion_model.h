// Odometry motion model for 6-DOF particles on a 3-D map. The planar part is Thrun's
// sample_motion_model_odometry (Probabilistic Robotics, Table 5.6): the odometry increment between two scans
// is decomposed into rot1, trans, rot2 and each is perturbed with variance alpha1..alpha4 and applied in each
// particle's own heading. The vertical part follows the map: z snaps to the drivable surface (Map::
// GroundHeights) nearest the particle's previous z, so a particle on a bridge deck stays on it and one in the
// underpass stays under it. Roll and pitch come either from the IMU's absolute angles (the COAG choice: only
// x, y, z, yaw are estimated) or from the terrain normal under the particle.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <vector>

#include "localizer/map/map.h"
#include "localizer/common/particle.h"

namespace simloc {

struct OdometryMotionParams {
  // Thrun's alphas: rot noise from rot [rad^2/rad^2], rot noise from trans [rad^2/m^2], trans noise from
  // trans [m^2/m^2], trans noise from rot [m^2/rad^2]. Defaults cover the skid-steer Pioneer's slip.
  double alpha1 = 0.05;
  double alpha2 = 0.005;
  double alpha3 = 0.05;
  double alpha4 = 0.005;
  // Extra isotropic jitter per update [m], [rad] so a converged cloud never collapses to one point.
  double jitter_xy_m = 0.01;
  double jitter_yaw_rad = 0.002;
  // Below this translation the heading of the motion (rot1) is meaningless and set to 0 [m].
  double min_trans_for_heading_m = 0.01;
  void ValidateOrThrow() const;
};

// How z, roll and pitch follow the map.
struct TerrainFollowParams {
  bool use_imu_attitude = true;     // roll/pitch from the IMU, else from the terrain normal
  double attitude_sigma_rad = 0.005;  // noise added to the IMU angles per particle
  double normal_probe_m = 0.25;     // half the baseline for the terrain-normal finite differences
  // A particle whose nearest surface is farther than this from its previous z (or that has no surface under
  // it) is off the drivable area: it keeps its z and gets off_surface_log_penalty added to its log-weight.
  // On a map that holds only top surfaces (Map::TopSurfaceOnly, an aerial elevation map) a surface more than
  // this far ABOVE the particle is an overhang the map cannot see under (the robot drives beneath a canopy):
  // the particle keeps its z without a penalty, since penalising it would push the cloud out from under every
  // tree along a route.
  double max_step_m = 0.5;
  double off_surface_log_penalty = -3.0;
};

// The planar increment of the odometry between two readings, as Thrun's three motions.
struct OdometryIncrement {
  double rot1_rad = 0.0;
  double trans_m = 0.0;  // negative when the robot drove backwards
  double rot2_rad = 0.0;
};

OdometryIncrement DecomposeOdometry(const Eigen::Isometry3d& T_odom_base_prev, const Eigen::Isometry3d& T_odom_base_now,
                                    double min_trans_for_heading_m = 0.01);

// Samples the planar motion for every particle (x, y, yaw). Wheel odometry measures distance along the
// ground, so the translation is projected onto the plane by the particle's cos(pitch).
void SampleOdometryMotion(const OdometryMotionParams& params, const OdometryIncrement& increment,
                          ParticleSet& particles, std::mt19937_64& rng);

// Attitude source for FollowTerrain: the IMU's last absolute angles, when available.
struct ImuAttitude {
  bool valid = false;
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
};

// Roll/pitch [rad] of a base with heading yaw_rad standing at (x, y) near height z_m, from the surfaces
// nearest z_m at +-probe along and across the heading. Missing samples count as flat.
Eigen::Vector2d TerrainRollPitch(const Map& map, double x_m, double y_m, double z_m, double yaw_rad, double probe_m);

// The surface in `heights` nearest z_m, or nullopt when empty.
std::optional<double> NearestSurface(const std::vector<double>& heights, double z_m);

// Sets z (nearest drivable surface to the previous z), roll and pitch of every particle; adds the
// off-surface penalty to the log-weight of particles without a surface within max_step_m. Returns the
// number of such particles.
int FollowTerrain(const Map& map, const TerrainFollowParams& params, const ImuAttitude& imu, ParticleSet& particles,
                  std::mt19937_64& rng);

}  // namespace simloc
