// simloc `bench features`: keypoints per image of a camera dataset (ORB or SIFT), to check that the
// detectors find enough structure in the rendered pictures.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "localizer/common/input_error.h"
#include "sim/bench/machine_load.h"
#include "sim/cli/bench_report.h"
#include "sim/cli/commands.h"
#include "sim/recording/dataset_loader.h"

namespace simloc::cli {
namespace {

struct FeatureStats {
  std::vector<int> counts;  // per image, in dataset order
  double seconds = 0.0;
};

// Nearest-rank percentile of an ascending vector.
int Percentile(const std::vector<int>& sorted, double p) {
  const std::size_t n = sorted.size();
  const auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(n)));
  return sorted[std::min(n - 1, rank == 0 ? 0 : rank - 1)];
}

void RunBenchFeatures(const std::string& dir, const std::string& detector_name, bool json) {
  const sim::Dataset dataset = sim::LoadDataset(dir);
  if (dataset.frames.empty()) throw InputError(dir, 0, "images", "the dataset has no images");
  // ORB capped at 2000 (a typical place-recognition setting); SIFT uncapped with OpenCV's default thresholds.
  cv::Ptr<cv::Feature2D> detector;
  if (detector_name == "orb") {
    detector = cv::ORB::create(2000);
  } else {
    detector = cv::SIFT::create();
  }
  FeatureStats stats;
  const sim::MachineLoadMeter meter;
  const auto t0 = std::chrono::steady_clock::now();
  for (const sim::DatasetFrame& f : dataset.frames) {
    const cv::Mat gray = cv::imread(f.rgb_file.string(), cv::IMREAD_GRAYSCALE);
    if (gray.empty()) throw InputError(f.rgb_file.string(), 0, "rgb", "cannot read the image");
    std::vector<cv::KeyPoint> keypoints;
    detector->detect(gray, keypoints);
    stats.counts.push_back(static_cast<int>(keypoints.size()));
  }
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const sim::MachineLoad load = meter.Finish();

  std::vector<int> sorted = stats.counts;
  std::sort(sorted.begin(), sorted.end());
  double mean = 0.0;
  for (int c : sorted) mean += c;
  mean /= static_cast<double>(sorted.size());
  const std::size_t argmin = static_cast<std::size_t>(
      std::min_element(stats.counts.begin(), stats.counts.end()) - stats.counts.begin());
  const int below_100 = static_cast<int>(std::count_if(sorted.begin(), sorted.end(), [](int c) { return c < 100; }));
  const int n = static_cast<int>(sorted.size());
  if (json) {
    nlohmann::json j;
    j["benchmark"] = "features";
    j["dataset"] = dataset.dir.string();
    j["detector"] = detector_name;
    j["max_features"] = detector_name == "orb" ? 2000 : 0;
    j["width"] = dataset.intrinsics.width_px;
    j["height"] = dataset.intrinsics.height_px;
    j["images"] = n;
    j["min"] = sorted.front();
    j["p5"] = Percentile(sorted, 5);
    j["median"] = Percentile(sorted, 50);
    j["p95"] = Percentile(sorted, 95);
    j["max"] = sorted.back();
    j["mean"] = mean;
    j["images_below_100"] = below_100;
    j["min_image"] = argmin;
    j["ms_per_image"] = 1000.0 * stats.seconds / n;
    j["counts"] = stats.counts;
    AddMachineLoadJson(j, load);
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("%s: %d images %dx%d, %s%s\n", dataset.dir.string().c_str(), n, dataset.intrinsics.width_px,
                dataset.intrinsics.height_px, detector_name.c_str(), detector_name == "orb" ? " (nfeatures 2000)" : "");
    std::printf("keypoints per image: min %d  p5 %d  median %d  p95 %d  max %d  mean %.1f  (%d images below 100; fewest in image %zu)\n",
                sorted.front(), Percentile(sorted, 5), Percentile(sorted, 50), Percentile(sorted, 95), sorted.back(), mean,
                below_100, argmin);
    std::printf("%.1f ms per image\n", 1000.0 * stats.seconds / n);
    std::printf("%s\n", MachineLoadLine(load).c_str());
  }
}

}  // namespace

void RegisterFeatureCommands(CLI::App& /*app*/, CLI::App& bench, CliContext& ctx) {
  struct FeatureOptions {
    std::string dir;
    std::string detector = "orb";
    bool json = false;
  };
  auto fo = std::make_shared<FeatureOptions>();
  CLI::App* bench_features = bench.add_subcommand("features", "Keypoints per image of a camera dataset (ORB or SIFT): distribution");
  bench_features->add_option("dataset", fo->dir, "Dataset folder written by `simloc dataset`")->required();
  bench_features->add_option("--detector", fo->detector, "orb (nfeatures 2000) or sift")->check(CLI::IsMember({"orb", "sift"}));
  bench_features->add_flag("--json", fo->json, "Machine-readable output (with the per-image counts)");
  bench_features->callback([fo, &ctx] {
    RunBenchFeatures(fo->dir, fo->detector, fo->json);
    ctx.exit_code = 0;
  });
}

}  // namespace simloc::cli
