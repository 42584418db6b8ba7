// CoarseToFineLocalizer: the coarse-to-fine localizer of the paper (camera place recognition that injects
// pointed particles into the laser MCL), built on one MclLocalizer, not a second filter loop. After every
// update it checks the ESS and the weight-entropy change (ImageTriggerParams); when triggered, its
// ImageRequestPolicy asks the robot for one image. When the image arrives, place recognition (QueryPlace)
// gives the top 3 database images and the robot pose each implies (relative pose); N - ESS pointed particles
// (pointed_particles.h, 6:3:1, Gaussian within 1.5 m, headings from the relative pose) are sampled around
// them at the image's time, moved by the odometry from the image to the last update (the filter's particles
// live at that time and the next prediction carries both forward), and injected with the average log-weight
// once the recognition latency has passed. Candidates with too few orientation inliers are dropped; when none
// is left the recognition failed and the next trigger tries again.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <random>

#include "localizer/mcl/image_request_policy.h"
#include "localizer/mcl/mcl_localizer.h"
#include "localizer/mcl/pointed_particles.h"
#include "localizer/place_recognition/place_recognizer.h"

namespace simloc {

struct CoarseToFineParams {
  std::filesystem::path database_file;  // a place database (simloc place build); loaded by the factory
  PlaceQueryParams query;
  ImageTriggerParams trigger;
  PointedParticleParams pointed;
  int min_inliers = 12;        // a candidate needs this many orientation-consistent matches
  double latency_s = 0.1;      // the proposals are injected at the first scan this long after the image
  int min_injected = 10;       // inject at least this many (N - ESS can be tiny right after a resampling)
  void ValidateOrThrow() const;
};

class CoarseToFineLocalizer final : public Localizer {
 public:
  CoarseToFineLocalizer(std::shared_ptr<const Map> map, const MclParams& mcl, const CoarseToFineParams& params,
                        std::shared_ptr<const PlaceDatabase> database);

  void OnOdometry(const Odometry& odometry) override;
  void OnImu(const Imu& imu) override { mcl_.OnImu(imu); }
  void OnLaserScan(const LaserScan& scan) override;
  void OnImage(const Image& image) override;

  PoseEstimate Estimate() const override { return mcl_.Estimate(); }
  SensingRequest NextRequest() const override { return mcl_.NextRequest(); }
  std::vector<UpdateDiagnostics> TakeDiagnostics() override;
  void SetUpdateObserver(UpdateObserver observer) override { observer_ = std::move(observer); }

  // Counters for tests and reports.
  int images_requested() const { return images_requested_; }
  int recognitions_failed() const { return recognitions_failed_; }
  int injections() const { return injections_; }

 private:
  void OnUpdate(const UpdateDiagnostics& d, const ParticleSet& particles, const PoseEstimate& estimate);

  CoarseToFineParams params_;
  std::shared_ptr<const PlaceDatabase> db_;
  MclLocalizer mcl_;
  ImageRequestPolicy* policy_ = nullptr;  // owned by mcl_
  UpdateObserver observer_;
  std::mt19937_64 rng_;

  std::optional<Odometry> latest_odometry_;
  Eigen::Isometry3d T_odom_base_at_update_ = Eigen::Isometry3d::Identity();
  std::optional<double> last_entropy_;
  double last_ess_ = 0.0;
  int last_n_ = 0;
  int last_request_update_ = -1000000;
  bool awaiting_image_ = false;

  struct Pending {
    double due_s;
    Eigen::Isometry3d T_odom_base_at_image;
    std::vector<PlanarPose> poses;
    int count;
  };
  std::optional<Pending> pending_;
  std::map<int, int> injected_before_update_;  // update index -> particles injected before it
  int images_requested_ = 0, recognitions_failed_ = 0, injections_ = 0;
};

}  // namespace simloc
