#include "sim/recording/dataset_loader.h"

#include <cstdio>
#include <fstream>
#include <opencv2/core/persistence.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "localizer/common/input_error.h"
#include "sim/common/yaml_reader.h"
#include "sim/recording/output_folder.h"

namespace simloc::sim {
namespace {

CameraIntrinsics ReadCalibration(const std::filesystem::path& file, Eigen::Isometry3d* T_base_camera) {
  if (!std::filesystem::exists(file)) throw InputError(file.string(), 0, "calibration", "file not found");
  CameraIntrinsics k;
  try {
    cv::FileStorage fs(file.string(), cv::FileStorage::READ);
    if (!fs.isOpened()) throw InputError(file.string(), 0, "calibration", "cannot open");
    // The header of each matrix first: OpenCV allocates rows x cols before it reads the data, so a hostile
    // size would allocate gigabytes (fuzz finding, tests/data/bad_datasets/calibration_huge_matrix).
    for (const char* key : {"camera_matrix", "distortion_coefficients", "T_base_camera"}) {
      const cv::FileNode node = fs[key];
      if (node.isMap()) {
        const int rows = static_cast<int>(node["rows"]), cols = static_cast<int>(node["cols"]);
        if (rows < 0 || cols < 0 || static_cast<long>(rows) * cols > 16)
          throw InputError(file.string(), 0, key, "a matrix of " + std::to_string(rows) + " x " +
                                                     std::to_string(cols) + " is far larger than a calibration needs");
      }
    }
    cv::Mat K, D, T;
    fs["camera_matrix"] >> K;
    fs["distortion_coefficients"] >> D;
    fs["T_base_camera"] >> T;
    fs["image_width"] >> k.width_px;
    fs["image_height"] >> k.height_px;
    if (K.rows != 3 || K.cols != 3) throw InputError(file.string(), 0, "camera_matrix", "expected a 3x3 matrix");
    if (D.total() != 5) throw InputError(file.string(), 0, "distortion_coefficients", "expected 5 coefficients");
    if (T.rows != 4 || T.cols != 4) throw InputError(file.string(), 0, "T_base_camera", "expected a 4x4 matrix");
    if (k.width_px < 1 || k.height_px < 1) throw InputError(file.string(), 0, "image_width", "must be positive");
    // The matrices may be stored with any element type (`dt`); read them as doubles, never a double out of a
    // smaller element (that reads past the matrix).
    K.convertTo(K, CV_64F);
    D.convertTo(D, CV_64F);
    T.convertTo(T, CV_64F);
    k.fx_px = K.at<double>(0, 0);
    k.fy_px = K.at<double>(1, 1);
    k.cx_px = K.at<double>(0, 2);
    k.cy_px = K.at<double>(1, 2);
    const cv::Mat d = D.reshape(1, 1);
    k.k1 = d.at<double>(0);
    k.k2 = d.at<double>(1);
    k.p1 = d.at<double>(2);
    k.p2 = d.at<double>(3);
    k.k3 = d.at<double>(4);
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) T_base_camera->matrix()(r, c) = T.at<double>(r, c);
    }
  } catch (const InputError&) {
    throw;
  } catch (const cv::Exception& e) {
    throw InputError(file.string(), 0, "calibration", std::string("malformed: ") + e.what());
  } catch (const std::exception& e) {
    // OpenCV's parser also throws standard exceptions: a matrix without `data` gave std::length_error (fuzz
    // finding, tests/data/bad_datasets/calibration_matrix_without_data).
    throw InputError(file.string(), 0, "calibration", std::string("malformed: ") + e.what());
  }
  return k;
}

}  // namespace

Dataset LoadDataset(const std::filesystem::path& dir) {
  Dataset ds;
  ds.dir = dir;
  RequireCompleteFolder(dir, "camera dataset");
  const YamlReader meta = YamlReader::LoadFile(dir / "meta.yaml");
  if (meta.Get<std::string>("format") != "simloc-camera-dataset") meta.Fail("format", "not a simloc camera dataset");
  if (meta.Get<int>("version") != 1) meta.Fail("version", "unsupported version (this reader knows 1)");
  ds.info.scenario = meta.Get<std::string>("scenario", "");
  ds.info.world = meta.Get<std::string>("world", "");
  ds.info.seed = meta.Get<uint64_t>("seed", 0);
  ds.info.rate_hz = meta.Get<double>("rate_hz", 0.0);
  const int images = meta.Get<int>("images");
  const std::filesystem::path rgb_dir = dir / meta.Get<std::string>("rgb");
  const std::filesystem::path depth_dir = dir / meta.Get<std::string>("depth");
  const double depth_scale = meta.GetPositive("depth_scale_m_per_unit");
  if (std::abs(depth_scale - 0.001) > 1e-12) meta.Fail("depth_scale_m_per_unit", "only millimetres (0.001) are supported");
  const std::filesystem::path poses_file = dir / meta.Get<std::string>("poses");
  const std::filesystem::path calib_file = dir / meta.Get<std::string>("calibration");
  ds.info.sweeps = meta.Get<int>("sweeps", 0);
  if (const std::optional<YamlReader> sensors = meta.OptionalChild("sensors")) {
    // Rates are what a reader needs to line the streams up; the extrinsics and frames are for people and tools.
    for (const std::string& key : sensors->Keys()) {
      const YamlReader sensor = sensors->Child(key);
      const double rate = sensor.Get<double>("rate_hz", 0.0);
      if (key == "laser") ds.info.laser_rate_hz = rate;
      if (key == "imu") ds.info.imu_rate_hz = rate;
      if (key == "odometry") ds.info.odometry_rate_hz = rate;
    }
  }
  meta.Finish();

  ds.intrinsics = ReadCalibration(calib_file, &ds.T_base_camera);

  std::ifstream poses(poses_file);
  if (!poses) throw InputError(poses_file.string(), 0, "poses", "file not found");
  std::string line;
  int line_no = 0;
  while (std::getline(poses, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    double t, x, y, z, qx, qy, qz, qw;
    if (!(in >> t >> x >> y >> z >> qx >> qy >> qz >> qw)) {
      throw InputError(poses_file.string(), line_no, "pose", "expected 't x y z qx qy qz qw'");
    }
    DatasetFrame f;
    f.stamp_s = t;
    f.T_world_camera.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
    f.T_world_camera.translation() = Eigen::Vector3d(x, y, z);
    char name[32];
    std::snprintf(name, sizeof(name), "%06zu.png", ds.frames.size());
    f.rgb_file = rgb_dir / name;
    if (std::filesystem::exists(depth_dir / name)) f.depth_file = depth_dir / name;
    ds.frames.push_back(f);
  }
  if (static_cast<int>(ds.frames.size()) != images) {
    throw InputError((dir / "meta.yaml").string(), 0, "images",
                     "says " + std::to_string(images) + " but poses.tum has " + std::to_string(ds.frames.size()));
  }
  return ds;
}

Image LoadDatasetImage(const Dataset& ds, std::size_t index) {
  if (index >= ds.frames.size()) throw std::out_of_range("dataset frame index");
  const DatasetFrame& f = ds.frames[index];
  Image image;
  image.stamp_s = f.stamp_s;
  image.intrinsics = ds.intrinsics;
  image.T_base_camera = ds.T_base_camera;
  const int w = ds.intrinsics.width_px, h = ds.intrinsics.height_px;
  const cv::Mat bgr = cv::imread(f.rgb_file.string(), cv::IMREAD_COLOR);
  if (bgr.empty()) throw InputError(f.rgb_file.string(), 0, "rgb", "missing or unreadable image");
  if (bgr.cols != w || bgr.rows != h) throw InputError(f.rgb_file.string(), 0, "rgb", "size differs from the calibration");
  image.rgb.resize(static_cast<std::size_t>(w) * h * 3);
  cv::Mat rgb(h, w, CV_8UC3, image.rgb.data());
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  if (!f.depth_file.empty()) {
    const cv::Mat mm = cv::imread(f.depth_file.string(), cv::IMREAD_UNCHANGED);
    if (mm.empty() || mm.type() != CV_16U || mm.cols != w || mm.rows != h) {
      throw InputError(f.depth_file.string(), 0, "depth", "expected a 16-bit PNG of the image size");
    }
    image.depth_m.resize(static_cast<std::size_t>(w) * h);
    for (int r = 0; r < h; ++r) {
      for (int c = 0; c < w; ++c) image.depth_m[static_cast<std::size_t>(r) * w + c] = mm.at<uint16_t>(r, c) * 0.001f;
    }
  }
  return image;
}

}  // namespace simloc::sim
