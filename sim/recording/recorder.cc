// Run output files: TUM trajectories, IMU CSV, the compact scan file, the PLY point cloud, JSON.
#include "sim/recording/recorder.h"

#include <bit>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <vector>

#include "localizer/common/atomic_file.h"
#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "sim/common/ply.h"

namespace simloc::sim {
namespace {

static_assert(std::endian::native == std::endian::little, "the binary formats are written little-endian as-is");

std::string Format(const char* fmt, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof(buf), fmt, args...);
  return buf;
}

}  // namespace

struct Recorder::Impl {
  RecorderOptions options;
  AtomicFile groundtruth, odometry, imu;
  std::optional<AtomicFile> estimate, scans, scans_csv;
  std::optional<PlyPointStream> points;
  int64_t points_committed = 0;  // points.ply's count, kept after Close() drops the stream
  int64_t scan_index = 0;
  int beams = -1;
  // The estimate is stamped with the latest odometry, and scans come faster than odometry, so several scans
  // can give the same stamp. One row per stamp (the latest estimate for it) keeps estimate.tum a time series:
  // the row waits here until a later stamp arrives or the file closes.
  std::optional<PoseEstimate> pending_estimate;
  double last_flush_s = 0.0;

  Impl(const std::filesystem::path& dir, const RecorderOptions& o)
      : options(o), groundtruth(dir / "groundtruth.tum"), odometry(dir / "odometry.tum"), imu(dir / "imu.csv") {
    groundtruth.out() << "# ground truth T_world_base: t x y z qx qy qz qw\n";
    odometry.out() << "# wheel odometry T_world_odom * T_odom_base: t x y z qx qy qz qw\n";
    imu.out() << "t_s,gyro_x_rps,gyro_y_rps,gyro_z_rps,acc_x_mps2,acc_y_mps2,acc_z_mps2,roll_rad,pitch_rad\n";
    if (o.estimate) {
      estimate.emplace(dir / "estimate.tum");
      estimate->out() << "# localizer estimate T_world_base: t x y z qx qy qz qw\n";
    }
    if (o.scans) scans.emplace(dir / "scans.bin");
    if (o.scans_csv) {
      scans_csv.emplace(dir / "scans.csv");
      scans_csv->out() << "scan,t_s,tilt_rad,pan_rad,beam,angle_rad,range_m,max_range\n";
    }
    if (o.points_ply) points.emplace(dir / "points.ply", "simloc scan points, world frame, from ground truth", "scan");
  }

  void Flush() {
    for (AtomicFile* f : {&groundtruth, &odometry, &imu}) f->out().flush();
    for (std::optional<AtomicFile>* f : {&estimate, &scans, &scans_csv}) {
      if (*f) (*f)->out().flush();
    }
    if (points) points->Flush();
  }
};

Recorder::Recorder(const std::filesystem::path& dir, const RecorderOptions& options) : dir_(dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string(), 0, "", "cannot create output folder: " + ec.message());
  impl_ = std::make_unique<Impl>(dir, options);
}

Recorder::~Recorder() = default;

int64_t Recorder::points_written() const {
  return impl_->points ? impl_->points->count() : impl_->points_committed;
}

void Recorder::OnGroundTruth(double stamp_s, const Eigen::Isometry3d& T_world_base) {
  impl_->groundtruth.out() << TumLine(stamp_s, T_world_base);
  if (stamp_s - impl_->last_flush_s >= 5.0) {
    impl_->last_flush_s = stamp_s;
    impl_->Flush();
  }
}

void Recorder::OnOdometry(const Odometry& odometry, const Eigen::Isometry3d& T_world_odom) {
  impl_->odometry.out() << TumLine(odometry.stamp_s, T_world_odom * odometry.T_odom_base);
}

void Recorder::OnEstimate(const PoseEstimate& estimate) {
  Impl& m = *impl_;
  if (!m.estimate || !estimate.valid) return;
  if (m.pending_estimate && estimate.stamp_s != m.pending_estimate->stamp_s) {
    m.estimate->out() << TumLine(m.pending_estimate->stamp_s, m.pending_estimate->T_world_base);
  }
  m.pending_estimate = estimate;
}

void Recorder::OnImu(const Imu& imu) {
  const Eigen::Vector3d& w = imu.angular_velocity_rps;
  const Eigen::Vector3d& a = imu.linear_acceleration_mps2;
  impl_->imu.out() << Format("%.6f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f\n", imu.stamp_s, w.x(), w.y(), w.z(),
                             a.x(), a.y(), a.z(), imu.roll_rad, imu.pitch_rad);
}

void Recorder::OnLaserScan(const LaserScan& scan, const ScanTruth& truth) {
  Impl& m = *impl_;
  const int n = static_cast<int>(scan.ranges_m.size());
  if (m.scans) {
    if (m.beams < 0) {
      // Header, written at the first scan because only then is the beam count known.
      m.scans->Write(kScanFileMagic, sizeof(kScanFileMagic));
      m.scans->Put<uint32_t>(kScanFileVersion);
      m.scans->Put<uint32_t>(static_cast<uint32_t>(n));
      m.scans->Put<double>(scan.max_range_m);
      m.scans->Write(scan.angles_rad.data(), sizeof(float) * n);
    } else if (n != m.beams) {
      throw std::logic_error("scans.bin: the beam count changed between scans");
    }
    m.scans->Put<double>(scan.stamp_s);
    m.scans->Put<double>(scan.tilt_rad);
    m.scans->Put<double>(scan.pan_rad);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) m.scans->Put<double>(scan.T_base_laser.matrix()(r, c));
    }
    m.scans->Write(scan.ranges_m.data(), sizeof(float) * n);
    m.scans->Write(scan.max_range.data(), n);
  }
  m.beams = n;
  if (m.scans_csv) {
    for (int i = 0; i < n; ++i) {
      m.scans_csv->out() << Format("%lld,%.6f,%.6f,%.6f,%d,%.6f,%.4f,%d\n", static_cast<long long>(m.scan_index),
                                   scan.stamp_s, scan.tilt_rad, scan.pan_rad, i, scan.angles_rad[i],
                                   scan.ranges_m[i], static_cast<int>(scan.max_range[i]));
    }
  }
  if (m.points) {
    const Eigen::Isometry3d T_world_laser = truth.T_world_base * truth.T_base_laser;
    const uint32_t index = static_cast<uint32_t>(m.scan_index);
    for (int i = 0; i < n; ++i) {
      if (scan.max_range[i]) continue;
      const double a = scan.angles_rad[i];
      const double r = scan.ranges_m[i];
      const Eigen::Vector3d p = T_world_laser * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.0);
      m.points->Add(p.cast<float>(), index);
    }
  }
  ++m.scan_index;
}

void Recorder::Close() {
  Impl& m = *impl_;
  m.groundtruth.Commit();
  m.odometry.Commit();
  m.imu.Commit();
  if (m.estimate) {
    if (m.pending_estimate) m.estimate->out() << TumLine(m.pending_estimate->stamp_s, m.pending_estimate->T_world_base);
    m.pending_estimate.reset();
    m.estimate->Commit();
  }
  if (m.scans) {
    if (m.beams < 0) {
      // No scan at all: still a valid file with zero beams and no records.
      m.scans->Write(kScanFileMagic, sizeof(kScanFileMagic));
      m.scans->Put<uint32_t>(kScanFileVersion);
      m.scans->Put<uint32_t>(0);
      m.scans->Put<double>(0.0);
    }
    m.scans->Commit();
  }
  if (m.scans_csv) m.scans_csv->Commit();
  if (m.points) {
    m.points->Commit();
    m.points_committed = m.points->count();
    m.points.reset();
  }
}

void Recorder::WriteText(const std::string& name, const std::string& text) const {
  WriteFileAtomically(dir_ / name, text);
}

}  // namespace simloc::sim
