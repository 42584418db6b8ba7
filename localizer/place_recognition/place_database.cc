// Database building and the place database file.
#include "localizer/place_recognition/place_database.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <zlib.h>

#include "localizer/common/atomic_file.h"
#include "localizer/common/input_error.h"

namespace simloc {
namespace {

constexpr char kMagic[8] = {'S', 'L', 'P', 'L', 'A', 'C', 'E', '\0'};
constexpr uint32_t kVersion = 2;  // 2 added the feature image scale; version 1 files (scale 1) still load
constexpr std::size_t kHeaderBytes = 32;  // magic 8, version u32, reserved u32, payload bytes u64, crc32 u32, pad u32

class Writer {
 public:
  template <typename T>
  void Put(const T& v) {
    buf_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void Bytes(const void* p, std::size_t n) { buf_.append(static_cast<const char*>(p), n); }
  void Pose(const Eigen::Isometry3d& T) {
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) Put<double>(T.matrix()(r, c));
  }
  void MatBytes(const cv::Mat& m) {
    Put<int32_t>(m.rows);
    Put<int32_t>(m.cols);
    Put<int32_t>(m.type());
    const cv::Mat c = m.isContinuous() ? m : m.clone();
    Bytes(c.data, c.total() * c.elemSize());
  }
  const std::string& str() const { return buf_; }

 private:
  std::string buf_;
};

class Reader {
 public:
  Reader(const char* data, std::size_t size, std::string path, std::string key)
      : data_(data), size_(size), path_(std::move(path)), key_(std::move(key)) {}
  template <typename T>
  T Get(const char* what) {
    T v;
    Need(sizeof(T), what);
    std::memcpy(&v, data_ + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  void Need(std::size_t n, const char* what) {
    if (n > size_ - pos_) Fail(std::string("truncated payload while reading ") + what);
  }
  Eigen::Isometry3d Pose(const char* what) {
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m(r, c) = Get<double>(what);
    Eigen::Isometry3d T;
    T.matrix() = m;
    return T;
  }
  cv::Mat MatBytes(const char* what, int expected_type, int expected_cols) {
    const int rows = Get<int32_t>(what), cols = Get<int32_t>(what), type = Get<int32_t>(what);
    if (rows < 0 || cols != expected_cols || type != expected_type) Fail(std::string("bad matrix shape in ") + what);
    cv::Mat m(rows, cols, type);
    const std::size_t n = m.total() * m.elemSize();
    Need(n, what);
    if (n) std::memcpy(m.data, data_ + pos_, n);
    pos_ += n;
    return m;
  }
  int Count(const char* what, int max) {
    const int32_t n = Get<int32_t>(what);
    if (n < 0 || n > max) Fail(std::string("implausible count in ") + what);
    return n;
  }
  bool AtEnd() const { return pos_ == size_; }
  [[noreturn]] void Fail(const std::string& reason) const { throw InputError(path_, 0, key_, reason); }

 private:
  const char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  std::string path_, key_;
};

float DepthAt(const Image& image, const cv::Point2f& pt) {
  const int w = image.intrinsics.width_px, h = image.intrinsics.height_px;
  if (image.depth_m.size() != static_cast<std::size_t>(w) * h) return 0.0f;
  const int col = static_cast<int>(std::lround(pt.x)), row = static_cast<int>(std::lround(pt.y));
  if (col < 0 || row < 0 || col >= w || row >= h) return 0.0f;
  const float z = image.depth_m[static_cast<std::size_t>(row) * w + col];
  return std::isfinite(z) && z > 0.0f ? z : 0.0f;
}

int DescriptorCols(FeatureType t) { return t == FeatureType::kSift ? 128 : 32; }
int DescriptorType(FeatureType t) { return t == FeatureType::kSift ? CV_32F : CV_8U; }

}  // namespace

void PlaceDatabaseParams::ValidateOrThrow() const {
  features.ValidateOrThrow();
  vocabulary.ValidateOrThrow();
}

PlaceDatabaseBuilder::PlaceDatabaseBuilder(const PlaceDatabaseParams& params) : params_(params) {
  params_.ValidateOrThrow();
}

void PlaceDatabaseBuilder::Add(const Image& image, const Eigen::Isometry3d& T_world_camera) {
  if (!intrinsics_) {
    intrinsics_ = image.intrinsics;
    T_base_camera_ = image.T_base_camera;
  } else if (image.intrinsics.width_px != intrinsics_->width_px || image.intrinsics.height_px != intrinsics_->height_px ||
             image.intrinsics.fx_px != intrinsics_->fx_px || image.intrinsics.fy_px != intrinsics_->fy_px) {
    throw std::invalid_argument("PlaceDatabaseBuilder::Add: all images must share one camera");
  }
  PlaceImage p;
  p.stamp_s = image.stamp_s;
  p.T_world_camera = T_world_camera;
  ImageFeatures f = ExtractFeatures(GreyFromImage(image), params_.features);
  p.keypoints = std::move(f.keypoints);
  p.descriptors = std::move(f.descriptors);
  p.depth_m.reserve(p.keypoints.size());
  for (const cv::KeyPoint& kp : p.keypoints) p.depth_m.push_back(DepthAt(image, kp.pt));
  images_.push_back(std::move(p));
}

PlaceDatabase PlaceDatabaseBuilder::Finish() {
  cv::Mat all;
  for (const PlaceImage& p : images_)
    if (!p.descriptors.empty()) all.push_back(p.descriptors);
  if (all.rows < 2) throw std::invalid_argument("PlaceDatabaseBuilder::Finish: no features in the images");
  PlaceDatabase db;
  db.params = params_;
  db.intrinsics = *intrinsics_;
  db.T_base_camera = T_base_camera_;
  db.vocabulary = std::make_unique<Vocabulary>(Vocabulary::Train(all, params_.features.type, params_.vocabulary));
  for (PlaceImage& p : images_) p.words = db.vocabulary->Assign(p.descriptors);
  db.images = std::move(images_);
  images_.clear();
  RebuildIndex(db);
  return db;
}

void RebuildIndex(PlaceDatabase& db) {
  std::vector<std::vector<int>> words;
  for (const PlaceImage& p : db.images) words.push_back(p.words);
  db.index = std::make_unique<InvertedIndex>(db.vocabulary->size(), words);
}

void SavePlaceDatabase(const PlaceDatabase& db, const std::filesystem::path& path, const std::string& key) {
  if (!db.vocabulary) throw std::invalid_argument("SavePlaceDatabase: no vocabulary");
  Writer w;
  const PlaceDatabaseParams& p = db.params;
  w.Put<int32_t>(static_cast<int32_t>(p.features.type));
  w.Put<int32_t>(p.features.max_features);
  w.Put<double>(p.features.image_scale);
  w.Put<int32_t>(p.features.equalize ? 1 : 0);
  w.Put<int32_t>(p.vocabulary.words);
  w.Put<int32_t>(p.vocabulary.max_train_descriptors);
  w.Put<int32_t>(p.vocabulary.iterations);
  w.Put<int32_t>(p.vocabulary.kdtree_trees);
  w.Put<int32_t>(p.vocabulary.kdtree_checks);
  w.Put<uint64_t>(p.vocabulary.seed);
  const CameraIntrinsics& k = db.intrinsics;
  w.Put<int32_t>(k.width_px);
  w.Put<int32_t>(k.height_px);
  for (double v : {k.fx_px, k.fy_px, k.cx_px, k.cy_px, k.k1, k.k2, k.p1, k.p2, k.k3}) w.Put<double>(v);
  w.Pose(db.T_base_camera);
  w.MatBytes(db.vocabulary->centers());
  w.Put<int32_t>(static_cast<int32_t>(db.images.size()));
  for (const PlaceImage& im : db.images) {
    w.Put<double>(im.stamp_s);
    w.Pose(im.T_world_camera);
    w.Put<int32_t>(static_cast<int32_t>(im.keypoints.size()));
    for (std::size_t i = 0; i < im.keypoints.size(); ++i) {
      const cv::KeyPoint& kp = im.keypoints[i];
      for (float v : {kp.pt.x, kp.pt.y, kp.angle, kp.size, kp.response}) w.Put<float>(v);
      w.Put<int32_t>(kp.octave);
      w.Put<float>(im.depth_m[i]);
      w.Put<int32_t>(im.words[i]);
    }
    w.MatBytes(im.descriptors);
  }
  const std::string& payload = w.str();
  char header[kHeaderBytes] = {};
  std::memcpy(header, kMagic, 8);
  const uint32_t version = kVersion, reserved = 0;
  const uint64_t payload_bytes = payload.size();
  const uint32_t crc = static_cast<uint32_t>(
      crc32_z(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(payload.data()), payload.size()));
  std::memcpy(header + 8, &version, 4);
  std::memcpy(header + 12, &reserved, 4);
  std::memcpy(header + 16, &payload_bytes, 8);
  std::memcpy(header + 24, &crc, 4);
  AtomicFile file(path, key);
  file.Write(header, kHeaderBytes);
  file.Write(payload.data(), payload.size());
  file.Commit();
}

PlaceDatabase LoadPlaceDatabase(const std::filesystem::path& path, const std::string& key) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, key, "cannot open place database file");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string data = ss.str();
  const auto fail = [&](const std::string& reason) { throw InputError(path.string(), 0, key, reason); };
  if (data.size() < kHeaderBytes) fail("too short for a place database header (truncated?)");
  if (std::memcmp(data.data(), kMagic, 8) != 0) fail("not a simloc place database (bad magic)");
  uint32_t version, crc;
  uint64_t payload_bytes;
  std::memcpy(&version, data.data() + 8, 4);
  std::memcpy(&payload_bytes, data.data() + 16, 8);
  std::memcpy(&crc, data.data() + 24, 4);
  if (version != kVersion && version != 1)
    fail("unsupported place database version " + std::to_string(version) + " (this build reads 1 and " +
         std::to_string(kVersion) + ")");
  if (payload_bytes != data.size() - kHeaderBytes) fail("payload size does not match the header (truncated?)");
  const char* payload = data.data() + kHeaderBytes;
  const uint32_t actual =
      static_cast<uint32_t>(crc32_z(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(payload), payload_bytes));
  if (actual != crc) fail("checksum mismatch: the file is corrupted");

  Reader r(payload, payload_bytes, path.string(), key);
  PlaceDatabase db;
  PlaceDatabaseParams& p = db.params;
  const int32_t type = r.Get<int32_t>("feature type");
  if (type != 0 && type != 1) r.Fail("unknown feature type");
  p.features.type = static_cast<FeatureType>(type);
  p.features.max_features = r.Get<int32_t>("params");
  p.features.image_scale = version >= 2 ? r.Get<double>("params") : 1.0;
  if (version >= 2) {
    const int32_t eq = r.Get<int32_t>("params");
    if (eq != 0 && eq != 1) r.Fail("bad stored params: equalize must be 0 or 1");
    p.features.equalize = eq == 1;
  }
  p.vocabulary.words = r.Get<int32_t>("params");
  p.vocabulary.max_train_descriptors = r.Get<int32_t>("params");
  p.vocabulary.iterations = r.Get<int32_t>("params");
  p.vocabulary.kdtree_trees = r.Get<int32_t>("params");
  p.vocabulary.kdtree_checks = r.Get<int32_t>("params");
  p.vocabulary.seed = r.Get<uint64_t>("params");
  try {
    p.ValidateOrThrow();
  } catch (const InputError& e) {
    r.Fail("bad stored params: " + e.key() + " " + e.reason());
  }
  CameraIntrinsics& k = db.intrinsics;
  k.width_px = r.Get<int32_t>("intrinsics");
  k.height_px = r.Get<int32_t>("intrinsics");
  for (double* v : {&k.fx_px, &k.fy_px, &k.cx_px, &k.cy_px, &k.k1, &k.k2, &k.p1, &k.p2, &k.k3}) *v = r.Get<double>("intrinsics");
  db.T_base_camera = r.Pose("T_base_camera");
  const FeatureType ft = p.features.type;
  cv::Mat centers = r.MatBytes("vocabulary", DescriptorType(ft), DescriptorCols(ft));
  if (centers.rows < 1) r.Fail("empty vocabulary");
  db.vocabulary = std::make_unique<Vocabulary>(ft, centers, p.vocabulary);
  const int n_images = r.Count("image count", 10000000);
  db.images.resize(n_images);
  for (PlaceImage& im : db.images) {
    im.stamp_s = r.Get<double>("image");
    im.T_world_camera = r.Pose("image pose");
    const int n = r.Count("keypoint count", 10000000);
    im.keypoints.resize(n);
    im.depth_m.resize(n);
    im.words.resize(n);
    for (int i = 0; i < n; ++i) {
      cv::KeyPoint& kp = im.keypoints[i];
      kp.pt.x = r.Get<float>("keypoint");
      kp.pt.y = r.Get<float>("keypoint");
      kp.angle = r.Get<float>("keypoint");
      kp.size = r.Get<float>("keypoint");
      kp.response = r.Get<float>("keypoint");
      kp.octave = r.Get<int32_t>("keypoint");
      im.depth_m[i] = r.Get<float>("keypoint");
      im.words[i] = r.Get<int32_t>("keypoint");
      if (im.words[i] < 0 || im.words[i] >= centers.rows) r.Fail("word out of the vocabulary");
    }
    im.descriptors = r.MatBytes("descriptors", DescriptorType(ft), DescriptorCols(ft));
    if (im.descriptors.rows != n) r.Fail("descriptor count differs from the keypoint count");
  }
  if (!r.AtEnd()) r.Fail("trailing bytes after the last image");
  RebuildIndex(db);
  return db;
}

}  // namespace simloc
