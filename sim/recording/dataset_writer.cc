#include "sim/recording/dataset_writer.h"

#include <cmath>
#include <cstdio>
#include <opencv2/core/persistence.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "localizer/common/atomic_file.h"
#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "sim/common/ply.h"

namespace simloc::sim {
namespace {

void Commit(const std::filesystem::path& tmp, const std::filesystem::path& path) { CommitTempFile(tmp, path, "--out"); }

void WriteImage(const std::filesystem::path& path, const cv::Mat& image) {
  // OpenCV picks the encoder from the extension, so the temporary keeps it.
  const std::filesystem::path tmp = UniqueTempPath(path, /*keep_extension=*/true);
  bool ok = false;
  try {
    // zlib level 4: most of level 9's size at a fraction of its time (OpenCV's default is 1).
    ok = cv::imwrite(tmp.string(), image, {cv::IMWRITE_PNG_COMPRESSION, 4});
  } catch (const cv::Exception& e) {
    throw InputError(path.string(), 0, "--out", std::string("cannot write the image: ") + e.what());
  }
  if (!ok) throw InputError(path.string(), 0, "--out", "cannot write the image (missing folder or bad extension?)");
  Commit(tmp, path);
}

std::string FrameName(int index, const char* ext) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%06d%s", index, ext);
  return buf;
}

}  // namespace

void WriteRgbPng(const std::filesystem::path& path, int width_px, int height_px, const std::vector<uint8_t>& rgb) {
  const cv::Mat view(height_px, width_px, CV_8UC3, const_cast<uint8_t*>(rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(view, bgr, cv::COLOR_RGB2BGR);
  WriteImage(path, bgr);
}

void WriteDepthPng(const std::filesystem::path& path, int width_px, int height_px, const std::vector<float>& depth_m) {
  cv::Mat mm(height_px, width_px, CV_16U);
  for (int r = 0; r < height_px; ++r) {
    for (int c = 0; c < width_px; ++c) {
      const double d = depth_m[static_cast<std::size_t>(r) * width_px + c] * 1000.0;
      mm.at<uint16_t>(r, c) = (d > 0.0 && d < 65535.5) ? static_cast<uint16_t>(std::lround(d)) : 0;
    }
  }
  WriteImage(path, mm);
}

void WriteCalibrationYaml(const std::filesystem::path& path, const CameraIntrinsics& k,
                          const Eigen::Isometry3d& T_base_camera) {
  const std::filesystem::path tmp = UniqueTempPath(path, /*keep_extension=*/true);
  try {
    cv::FileStorage fs(tmp.string(), cv::FileStorage::WRITE);
    if (!fs.isOpened()) throw InputError(path.string(), 0, "--out", "cannot open the calibration file");
    fs << "image_width" << k.width_px << "image_height" << k.height_px;
    fs << "camera_matrix" << cv::Mat(cv::Matx33d(k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1));
    fs << "distortion_model" << "plumb_bob";
    fs << "distortion_coefficients" << cv::Mat(cv::Matx<double, 1, 5>(k.k1, k.k2, k.p1, k.p2, k.k3));
    cv::Mat T(4, 4, CV_64F);
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) T.at<double>(r, c) = T_base_camera.matrix()(r, c);
    }
    fs << "T_base_camera" << T;
    fs << "pixel_centre_convention" << "integer (OpenCV): pixel (col,row) has its centre at u=col, v=row";
    fs.release();
  } catch (const cv::Exception& e) {
    throw InputError(path.string(), 0, "--out", std::string("cannot write the calibration: ") + e.what());
  }
  Commit(tmp, path);
}

DatasetWriter::DatasetWriter(const std::filesystem::path& dir, const DatasetInfo& info) : dir_(dir), info_(info) {
  std::error_code ec;
  std::filesystem::create_directories(dir_ / "camera" / "rgb", ec);
  std::filesystem::create_directories(dir_ / "camera" / "depth", ec);
  if (ec || !std::filesystem::is_directory(dir_ / "camera" / "depth")) {
    throw InputError(dir_.string(), 0, "--out", "cannot create the dataset folders");
  }
  poses_ = std::make_unique<AtomicFile>(dir_ / "camera" / "poses.tum", "--out");
  poses_->out() << "# timestamp tx ty tz qx qy qz qw (T_world_camera, optical frame: z forward, x right, y down)\n";
}

DatasetWriter::~DatasetWriter() {
  if (!finished_) {
    try {
      Finish();
    } catch (...) {
      // Destructors must not throw; an explicit Finish() reports the error.
    }
  }
}

void DatasetWriter::Add(const Image& image, const Eigen::Isometry3d& T_world_base) {
  AddWithCameraPose(image, T_world_base * image.T_base_camera);
}

void DatasetWriter::AddWithCameraPose(const Image& image, const Eigen::Isometry3d& T_world_camera) {
  const int w = image.intrinsics.width_px, h = image.intrinsics.height_px;
  if (!calibration_written_) {
    WriteCalibrationYaml(dir_ / "camera" / "calibration.yaml", image.intrinsics, image.T_base_camera);
    calibration_written_ = true;
  }
  WriteRgbPng(dir_ / "camera" / "rgb" / FrameName(count_, ".png"), w, h, image.rgb);
  if (!image.depth_m.empty()) WriteDepthPng(dir_ / "camera" / "depth" / FrameName(count_, ".png"), w, h, image.depth_m);
  poses_->out() << TumLine(image.stamp_s, T_world_camera);
  poses_->out().flush();
  ++count_;
}

void DatasetWriter::Finish() {
  if (finished_) return;
  finished_ = true;
  poses_->Commit();
  AtomicFile meta(dir_ / "meta.yaml", "--out");
  {
    std::ofstream& out = meta.out();
    out << "# simloc camera dataset (docs/formats.md, Images/Datasets)\n"
        << "format: simloc-camera-dataset\nversion: 1\n"
        << "scenario: \"" << info_.scenario << "\"\n"
        << "world: \"" << info_.world << "\"\n"
        << "seed: " << info_.seed << "\n"
        << "rate_hz: " << info_.rate_hz << "\n"
        << "images: " << count_ << "\n"
        << "rgb: camera/rgb\ndepth: camera/depth\ndepth_scale_m_per_unit: 0.001\n"
        << "poses: camera/poses.tum\ncalibration: camera/calibration.yaml\n";
    if (!info_.sensors_yaml.empty()) {
      out << "sweeps: " << info_.sweeps << "\n" << "sensors:\n" << info_.sensors_yaml;
    }
  }
  meta.Commit();
}

SweepPlySink::SweepPlySink(const std::filesystem::path& dir) : dir_(dir / "laser" / "sweeps") {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw InputError(dir_.string(), 0, "--out", "cannot create folder: " + ec.message());
}

void SweepPlySink::OnLaserScan(const LaserScan& scan, const ScanTruth& truth) {
  // The pan/tilt unit numbers its half-sweeps (LaserScan::sweep_index), so a sweep ends where that number
  // changes. Splitting on the encoder's direction instead cut a fixed tilt into a "sweep" at every reversal
  // of the encoder's noise (27 files in 3 s).
  if (have_index_ && scan.sweep_index != last_sweep_index_) Flush();
  have_index_ = true;
  last_sweep_index_ = scan.sweep_index;
  const Eigen::Isometry3d T_world_laser = truth.T_world_base * truth.T_base_laser;
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    if (scan.max_range[i]) continue;
    const double a = scan.angles_rad[i];
    const Eigen::Vector3d p_laser = scan.ranges_m[i] * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    points_world_m_.push_back((T_world_laser * p_laser).cast<float>());
  }
}

void SweepPlySink::Flush() {
  if (points_world_m_.empty()) return;
  char name[32];
  std::snprintf(name, sizeof(name), "%06d.ply", count_);
  PlyMesh cloud;
  cloud.comment = "simloc tilt sweep, world frame, metres";
  cloud.vertices_m = std::move(points_world_m_);
  WritePly(dir_ / name, cloud, "--out");
  points_world_m_.clear();
  ++count_;
}

void SweepPlySink::Finish() { Flush(); }

void CameraDatasetSink::OnImage(const Image& image, const Eigen::Isometry3d& T_world_camera) {
  writer_.AddWithCameraPose(image, T_world_camera);
}

}  // namespace simloc::sim
