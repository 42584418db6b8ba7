// COAG features (Kwon & Song, "COAG feature for outdoor localization with an elevation map", Sections 3.2-3.3):
// the points of one tilt sweep put into one level local frame (IMU roll and pitch, odometry motion during the
// sweep), then Algorithm 1 per partition of alpha in the polar angle phi: the nearest point of the partition and
// its class, CO (commonly observed from air and ground), PCO (potentially so), NCO (not) or UN (unknown).
//
// Tie rules where the paper leaves a choice (docs/coag.md):
// - The comparison loop of Algorithm 1 starts at the second point (the paper writes i = 1, which would compare
//   the first point with itself and make every single-point partition PCO, against its own text: "that sensing
//   point will remain as a UN point").
// - |r_i - r_np| == epsilon exactly matches none of lines 13, 15, 18: the class and the nearest point stay.
// - The class is the one the last matching comparison set (the paper's loop overwrites C_np each time).
// - Algorithm 1 takes one point per tilt and partition (its lines 3-9); where one scan puts several beams into
//   a partition (1 deg beams, 2 deg partitions, and the beams' azimuth drifts with tilt under roll), the
//   scan's nearest of them (smallest r) is that point. Scans are taken in tilt order from the lowest
//   elevation up, as the paper's loop runs from 0 deg to -45 deg (up), also for the downward half of a
//   continuous sweep, which arrives in the opposite time order. No-return beams and readings under
//   min_range_m are not sensing points.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/StdVector>
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "localizer/common/messages.h"
#include "localizer/filter/measurement_model.h"

namespace simloc {

enum class CoagClass : int16_t { kCO = 0, kPCO = 1, kNCO = 2, kUN = 3 };
inline constexpr int kNumCoagClasses = 4;
const char* CoagClassName(CoagClass c);  // "CO", "PCO", "NCO", "UN"

struct CoagParams {
  double partition_rad = 2.0 * M_PI / 180.0;  // alpha: width of one partition in phi [rad]
  // epsilon: two horizontal ranges closer than this count as the same vertical surface [m]. Default 0.1 m:
  // 7 sigma of the difference of two 1 cm-noise readings, plus room for the few cm a wall's r moves within
  // one 2 deg partition; small enough that the underside of an overhang 3.5 m or more above the laser, whose r
  // shrinks by >= 0.12 m per 1 deg tilt step up to 45 deg, stays NCO (docs/coag.md).
  double epsilon_m = 0.1;
  double min_range_m = 0.1;  // shorter readings are not sensing points (robot self-hits)
  // Which classes the measurement model uses (index = CoagClass); default CO and PCO, as the paper.
  std::array<bool, kNumCoagClasses> use_class = {true, true, false, false};
  // Which point of a feature's partition its beam goes to (a model choice of ours, not the paper's; docs/coag.md,
  // "The feature's beam"). kNearest: the nearest point itself, as the paper (for PCO and CO that is the top of
  // the nearest vertical surface, since line 17 moves it up the surface). kRunLowest: the lowest point of the
  // run of points within epsilon of the nearest point's r that ends at it (the same surface, same r): an
  // aerial DSM smooths and lowers the top edges of what it maps and drops thin parts such as railings, so a
  // beam at the very top of a surface often passes over the map's column and is predicted at maximum range;
  // lower down the same surface it hits the column's face.
  enum class BeamPoint { kNearest, kRunLowest };
  BeamPoint beam_point = BeamPoint::kRunLowest;
  // A stricter PCO test (ours, not the paper's; docs/coag.md, "Undersides and grazing ground"). A same-r run
  // that began at a line 18-20 step (a nearer point above farther ones: the lower edge of an overhang, e.g. a
  // tree canopy's rounded underside seen from beside it) is a surface hanging over free space, which an aerial
  // map closes down to the ground; lines 15-17 would call it PCO like a wall. true: such a feature stays NCO.
  bool overhang_run_is_nco = false;
  // CO features whose nearest surface was hit by fewer than this many tilts (run_points) become UN: a surface
  // seen by one tilt only is thinner than one tilt step at its range (a grazing hit on rising ground, a curb,
  // a rail), which a DSM's vertical noise or resolution misses. 1: the paper (every CO kept).
  int min_co_run_points = 1;
  // A test of the beam's path (ours, not the paper's; docs/coag.md, "Beams under a surface the sweep saw",
  // session 10). A top-surface (aerial) map holds in each cell at least the highest thing there, so a beam
  // that passes under a surface the sweep itself saw above its path (a canopy, an eave, a deck) ends in that
  // column on the map, short of its point. The sweep's points go into a level 2-D grid (cell under_surface_cell_m,
  // within under_surface_radius_m of the laser) of the highest point per cell; a CO or PCO feature becomes NCO
  // when some cell on its beam's horizontal path, all of whose points are farther than
  // under_surface_end_margin_m from the beam's own point (so never that point's column: the surface it hits
  // rises above it there), holds a point higher than the beam at that cell (its highest within one cell along
  // the path) plus under_surface_clearance_m. Uses the whole sweep's points: the beams at 90 deg to the heading
  // cannot see above themselves, but other partitions' tilts may see the canopy over their path.
  bool under_surface_is_nco = false;
  double under_surface_cell_m = 0.5;
  double under_surface_clearance_m = 0.5;
  double under_surface_end_margin_m = 0.5;
  double under_surface_radius_m = 20.0;
  // Each cell's highest point also counts for the cells within this distance (a square max filter): the
  // sweep sees a canopy's underside only a few metres ahead and behind, not over the beams at 90 deg to the
  // heading, and the survey's edge blur and misregistration widen the map's column. 0: the cell's own points.
  double under_surface_spread_m = 0.0;
  // A PCO feature whose same-r run rises by less than this elevation angle seen from the laser [deg] becomes UN
  // (ours, session 10): in the partitions at 90 deg to the heading every tilt re-measures the same horizontal
  // ray, so a run there is no evidence of a vertical surface. 0: off (the paper).
  double min_pco_rise_deg = 0.0;
  void ValidateOrThrow() const;  // InputError
};

// One sensing point of a sweep in the level local frame L: origin at the base at the update, x along the
// base's heading projected on the level plane, z up (gravity from the IMU).
struct SweepPoint {
  Eigen::Vector3d p_level_m;       // the point
  Eigen::Vector3d origin_level_m;  // the laser origin at its scan
  double stamp_s = 0.0;
  int scan = 0;  // index in the update's scans
  int beam = 0;  // index in that scan
};

struct LevelSweep {
  std::vector<SweepPoint> points;  // tilt order: by each scan's elevation in the base frame, lowest first
  // Base frame at the update in L: pure roll/pitch rotation (identity when the attitude is not known).
  Eigen::Isometry3d T_level_base = Eigen::Isometry3d::Identity();
  // Origin of (r, phi, z): the laser origin of the last scan in time (the one nearest the update).
  Eigen::Vector3d polar_origin_level_m = Eigen::Vector3d::Zero();
};

// The sensing points of `scans` (one update's, T_base_laser already moved into the update's base frame) in L.
// context.scans[i] gives scan i's planar motion and IMU attitude; an empty context means every scan was taken
// at the update, level. Throws std::invalid_argument when context.scans is neither empty nor one per scan.
LevelSweep AssembleLevelSweep(std::span<const LaserScan> scans, const UpdateContext& context, double min_range_m);

struct CoagFeature {
  int point = 0;       // index into LevelSweep::points of the nearest point
  int beam_point = 0;  // the point the feature's beam goes to (CoagParams::beam_point)
  int run_points = 1;  // points of the same-surface run ending at the nearest point (1: the nearest alone)
  bool overhang_run = false;  // that run began at a line 18-20 step (a nearer point above farther ones)
  bool under_surface = false;  // its beam passes under a surface the sweep saw (CoagParams::under_surface_is_nco)
  double run_rise_deg = 0.0;   // elevation angle from the run's lowest to its highest point, seen from the laser
  CoagClass cls = CoagClass::kUN;
  int partition = 0;
  int points_in_partition = 0;  // n of Algorithm 1: scans that put a point into the partition
  double r_m = 0.0, phi_rad = 0.0, z_m = 0.0;  // the nearest point, polar about polar_origin_level_m
};

// Algorithm 1 over all partitions in one pass over the points (O(n) time, O(2 pi / alpha) memory); one
// feature per non-empty partition, in partition order. With under_surface_is_nco, plus one pass over the points
// into the grid and a walk of each CO/PCO beam's path through it (O(n + cells + features * path cells)).
std::vector<CoagFeature> ExtractCoagFeatures(const LevelSweep& sweep, const CoagParams& params);

}  // namespace simloc
