// Recorder: a RunSink that writes a run to a folder: groundtruth.tum, odometry.tum, estimate.tum (with a
// localizer), imu.csv, scans.bin (+ optional scans.csv), points.ply and run.json (formats: docs/formats.md,
// "Output files"). Every file is an AtomicFile (localizer/common/atomic_file.h) renamed to its final name
// only by Close(), so a crash or an exception never leaves a half-written file under its final name; streams
// are flushed about every 5 simulated seconds so a long run's temporaries hold nearly everything if it dies.
// It needs no JSON library: callers serialise, the recorder writes the text.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "sim/scenario/run_sink.h"

namespace simloc::sim {

struct RecorderOptions {
  bool scans = true;       // scans.bin
  bool scans_csv = false;  // scans.csv, one row per beam (large)
  bool points_ply = true;  // points.ply
  bool estimate = false;   // estimate.tum
};

// scans.bin layout constants (docs/formats.md).
inline constexpr char kScanFileMagic[8] = {'S', 'L', 'S', 'C', 'A', 'N', '0', '1'};
inline constexpr uint32_t kScanFileVersion = 1;

class Recorder final : public RunSink {
 public:
  // Creates `dir` if needed. Throws InputError when it cannot be created or written.
  Recorder(const std::filesystem::path& dir, const RecorderOptions& options);
  ~Recorder() override;  // without Close(): removes the temporaries, leaves no final files
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  void OnGroundTruth(double stamp_s, const Eigen::Isometry3d& T_world_base) override;
  void OnLaserScan(const LaserScan& scan, const ScanTruth& truth) override;
  void OnImu(const Imu& imu) override;
  void OnOdometry(const Odometry& odometry, const Eigen::Isometry3d& T_world_odom) override;
  void OnEstimate(const PoseEstimate& estimate) override;

  // Finishes every file and renames it to its final name.
  void Close();
  // Writes DIR/name atomically.
  void WriteText(const std::string& name, const std::string& text) const;
  // Writes DIR/name atomically as pretty-printed JSON: `json` is any value with dump(indent), such as an
  // nlohmann::json, so this header needs no JSON library.
  template <typename Json>
  void WriteJson(const std::string& name, const Json& json) const {
    WriteText(name, json.dump(2) + "\n");
  }

  const std::filesystem::path& dir() const { return dir_; }
  int64_t points_written() const;

 private:
  struct Impl;
  std::filesystem::path dir_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace simloc::sim
