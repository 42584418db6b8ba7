// Map builders: the localizer's maps made from the simulated world. An aerial survey gives the COAG paper's
// 2.5-D elevation map (highest surface per cell, with a configurable aerial-LIDAR error); vertical probes with
// every crossing give the exact multi-level MLS truth; points from a simulated mapping run give the MLS map a
// ground robot would build. Random errors are counter-based hashes of (seed, cell or shape), so a map depends
// on the seed only, never on the thread count.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "localizer/map/elevation_map.h"
#include "localizer/map/mls_map.h"
#include "sim/world/world_description.h"
#include "sim/world/world_raycaster.h"

namespace simloc::sim {

// A grid of cell_m cells covering the world's horizontal bounds. Throws InputError when cell_m is not > 0.
MapGrid GridCoveringWorld(const WorldDescription& world, double cell_m);

// Aerial LIDAR survey: the top surface per cell only (canopies closed over their trunks, nothing under
// bridges and eaves), then the survey's errors. Defaults: an airborne-LiDAR DSM of about USGS 3DEP quality
// level 2 (docs/maps.md, "Aerial survey error model", for the sources): 0.25 m cells, edges smoothed by the
// gridding of ~0.7 m-spaced pulses (Gaussian, sigma 0.35 m), 0.15 m vertical noise, a 0.3 m / -0.2 m
// misregistration and half the thin objects (poles, thin trunks) missed.
struct AerialSurveyParams {
  double cell_m = 0.25;
  int samples_per_axis = 3;               // samples x samples probes per cell, at the sub-cell centres
  // Gaussian blur of the top surface before the noise [m] (0: none): a DSM interpolated from pulses spaced
  // ~0.7 m apart turns every wall and canopy edge into a ramp about one pulse spacing wide.
  double edge_smoothing_sigma_m = 0.35;
  double height_noise_sigma_m = 0.15;     // Gaussian, independent per cell
  double offset_x_m = 0.3;                // misregistration: the map shows at x what the world has at x - offset
  double offset_y_m = -0.2;
  double miss_thin_probability = 0.5;     // per thin shape
  double thin_max_width_m = 0.3;          // shapes narrower than this in x and y are thin
  uint64_t seed = 0;

  // The same survey without any error.
  static AerialSurveyParams Exact(double cell_m = 0.25);
  void Validate() const;  // InputError for bad values
};

ElevationMap BuildAerialElevationMap(const WorldRaycaster& world, const AerialSurveyParams& params, int threads = 0);

// Exact multi-level truth from vertical probes with all crossings. A height of a cell is solid where more than
// half of its probes are inside a shape or under the terrain, so vertical faces lie at the nearest cell border
// (unbiased) rather than a cell out; shapes narrower than 2 cells (poles) keep the any-probe rule, or a majority
// would lose them. Every level (decks, eaves, canopies over trunks) is kept. Cells where a shape's solid ends
// get a face box (face_samples_per_axis): the solid there is the union of the fine probes' and lies inside
// their bounding box above the ground.
struct GeometryMlsParams {
  double cell_m = 0.1;
  // Probes per cell side, at the sub-cell centres (odd: one sits at the cell centre and a straight face's
  // majority flips exactly at the centre).
  int samples_per_axis = 3;
  double terrain_depth_m = 0.1;  // the terrain is a surface: its interval is [h - terrain_depth_m, h]
  // Face boxes (builder v5, MlsFaceBox): in a cell where a shape's solid ends (its probes, or those of the 8
  // cells around it, disagree on whether a shape stands above the ground) this many probes per side find the
  // solid's horizontal extent inside the cell, so that the face lies where it is (to half a probe spacing, 5 mm
  // at 0.1 m cells) and a thin pole gets its width. 0: none (builder v4's maps).
  int face_samples_per_axis = 10;
  // Also give faces under an overhang that all the probes around them lie under (a wall under a ceiling, a trunk
  // under its canopy) a box, up to the overhang (MlsFaceBox::z_top_m). Off: on the campus it moved the building
  // walls' share within 0.1 m from 97.1 % to 95.1 % (not understood yet), on the office it helped the chairs and
  // coat stand and hurt the posters and the printer (docs/maps.md, "Agreement with the simulator's exact laser").
  bool face_boxes_under_overhangs = false;
  MlsMapParams map;
  void Validate() const;
};

MlsMap BuildMlsFromGeometry(const WorldRaycaster& world, const GeometryMlsParams& params, int threads = 0);

// Occupied intervals along one vertical probe at (x, y) from z_top_m down to z_bottom_m: solids as
// [leaving, entering] pairs, the terrain as [h - terrain_depth_m, h]; nothing below the terrain.
std::vector<ZInterval> VerticalIntervals(const WorldRaycaster& world, double x_m, double y_m, double z_top_m,
                                         double z_bottom_m, double terrain_depth_m);

// MLS map from world-frame points (a mapping run's scans): points binned into cells, clustered per cell by the
// gap threshold into patches (top = highest point, depth down to the lowest, variance of the heights).
struct PointsMlsParams {
  double cell_m = 0.1;
  std::optional<MapGrid> grid;  // default: the points' bounding box
  MlsMapParams map;
};

MlsMap BuildMlsFromPoints(const std::vector<Eigen::Vector3f>& points_world, const PointsMlsParams& params);

}  // namespace simloc::sim
