# Active-MCL paper, Fig. 3: tracking error on the campus 284 m loop against a fixed tilt (passive), with the
# active policy's runs as the reference (docs/active.md). Tilt sign: positive tilts the beam DOWN (project
# convention), so the paper's "3 deg down" is tilt_deg 3. Exact geometry MLS map; for the map from a mapping
# run's scans set localizer.map.build.source: scans (active_fig3_scans_map.yaml).
# The active runs are their own sweep (active_fig3_active.yaml): its algorithm has no tilt_deg key to set.
# Full size: 9 tilts x 10 seeds here plus 10 active seeds, runs of a few minutes each on 2 cores.
#   simloc sweep scenarios/sweeps/active_fig3.yaml --out runs/sweeps/active_fig3 --jobs 2
#   simloc sweep scenarios/sweeps/active_fig3_active.yaml --out runs/sweeps/active_fig3_active --jobs 2
name: active_fig3
scenarios: [campus_tracking]
configurations:
  - {name: passive_up15, set: {localizer.algorithm.tilt_deg: -15}}
  - {name: passive_up10, set: {localizer.algorithm.tilt_deg: -10}}
  - {name: passive_up5, set: {localizer.algorithm.tilt_deg: -5}}
  - {name: passive_0, set: {localizer.algorithm.tilt_deg: 0}}
  - {name: passive_down3, set: {localizer.algorithm.tilt_deg: 3}}
  - {name: passive_down5, set: {localizer.algorithm.tilt_deg: 5}}
  - {name: passive_down8, set: {localizer.algorithm.tilt_deg: 8}}
  - {name: passive_down10, set: {localizer.algorithm.tilt_deg: 10}}
  - {name: passive_down15, set: {localizer.algorithm.tilt_deg: 15}}
seeds: 1-10
timeout_s: 7200
metrics:
  position_error_mean_m: position_error_m.mean
  position_error_max_m: position_error_m.max
  yaw_error_mean_deg: yaw_error_deg.mean
