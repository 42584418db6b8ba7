// Feature extraction with OpenCV's SIFT and ORB detectors.
#include "localizer/place_recognition/features.h"

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "localizer/common/input_error.h"

namespace simloc {

const char* FeatureTypeName(FeatureType type) { return type == FeatureType::kSift ? "sift" : "orb"; }

FeatureType ParseFeatureType(const std::string& name) {
  if (name == "sift") return FeatureType::kSift;
  if (name == "orb") return FeatureType::kOrb;
  throw InputError("", 0, "features", "unknown feature type '" + name + "' (known: sift, orb)");
}

void FeatureParams::ValidateOrThrow() const {
  if (max_features < 10 || max_features > 100000)
    throw InputError("", 0, "max_features", "must be in [10, 100000]");
  if (!(image_scale > 0.1 && image_scale <= 1.0)) throw InputError("", 0, "image_scale", "must be in (0.1, 1]");
}

cv::Mat GreyFromImage(const Image& image) {
  const int w = image.intrinsics.width_px, h = image.intrinsics.height_px;
  if (w <= 0 || h <= 0 || image.rgb.size() != static_cast<std::size_t>(w) * h * 3)
    throw std::invalid_argument("GreyFromImage: rgb must hold width * height * 3 bytes");
  const cv::Mat rgb(h, w, CV_8UC3, const_cast<uint8_t*>(image.rgb.data()));
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  return grey;
}

ImageFeatures ExtractFeatures(const cv::Mat& grey, const FeatureParams& params) {
  params.ValidateOrThrow();
  if (grey.empty() || grey.type() != CV_8UC1) throw std::invalid_argument("ExtractFeatures: need an 8-bit grey image");
  cv::Ptr<cv::Feature2D> detector;
  if (params.type == FeatureType::kSift)
    detector = cv::SIFT::create(params.max_features);
  else
    detector = cv::ORB::create(params.max_features);
  ImageFeatures f;
  cv::Mat input = grey;
  if (params.equalize) {
    const cv::Ptr<cv::CLAHE> clahe = cv::createCLAHE(2.0, cv::Size(8, 8));
    clahe->apply(grey, input);
  }
  const double s = params.image_scale;
  if (s < 1.0) {
    cv::Mat small;
    cv::resize(input, small, cv::Size(), s, s, cv::INTER_AREA);
    detector->detectAndCompute(small, cv::noArray(), f.keypoints, f.descriptors);
    // Pixel centres: x_full + 0.5 = (x_small + 0.5) / s.
    const float inv = static_cast<float>(1.0 / s);
    for (cv::KeyPoint& kp : f.keypoints) {
      kp.pt.x = (kp.pt.x + 0.5f) * inv - 0.5f;
      kp.pt.y = (kp.pt.y + 0.5f) * inv - 0.5f;
      kp.size *= inv;
    }
  } else {
    detector->detectAndCompute(input, cv::noArray(), f.keypoints, f.descriptors);
  }
  if (f.descriptors.empty()) {
    f.keypoints.clear();
    f.descriptors = cv::Mat(0, params.type == FeatureType::kSift ? 128 : 32,
                            params.type == FeatureType::kSift ? CV_32F : CV_8U);
  }
  return f;
}

}  // namespace simloc
