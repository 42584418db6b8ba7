# simloc camera dataset (docs/formats.md, Images/Datasets)
format: simloc-camera-dataset
version: 1
scenario: "scenarios/office_image_db.yaml"
world: "worlds/office.yaml"
seed: 3
rate_hz: 2
images: 4
rgb: camera/rgb
depth: camera/depth
depth_scale_m_per_unit: 0.001
poses: camera/poses.tum
calibration: camera/calibration.yaml
sweeps: 1
sensors:
  frames: {world: "ENU (REP-103)", base: "chassis footprint centre on the wheel-contact plane", camera: "optical: z forward, x right, y down"}
  versions: {simloc: "0.1.0"}
  laser: {rate_hz: 75, beams: 181, fov_deg: 180, max_range_m: 80, range_noise_m: 0.01, file: scans.bin, sweeps: laser/sweeps, T_base_pantilt: {xyz: [0.170000, 0.000000, 0.430000], qxyzw: [0.000000000, 0.000000000, 0.000000000, 1.000000000]}, T_pantilt_laser: {xyz: [0.000000, 0.000000, 0.060000], qxyzw: [0.000000000, 0.000000000, 0.000000000, 1.000000000]}}
  imu: {rate_hz: 200, file: imu.csv, T_base_imu: {xyz: [0.000000, 0.000000, 0.000000], qxyzw: [0.000000000, 0.000000000, 0.000000000, 1.000000000]}}
  odometry: {rate_hz: 50, file: odometry.tum}
  groundtruth: {rate_hz: 50, file: groundtruth.tum}
  camera: {rate_hz: 2, width: 8, height: 6, on_pan_tilt: false, T_base_camera: {xyz: [0.250000, 0.000000, 0.330000], qxyzw: [0.500000000, -0.500000000, 0.500000000, -0.500000000]}}
