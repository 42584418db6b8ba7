// simloc place build | query | eval, and simloc bench place: the camera place-recognition database of the
// coarse-to-fine localizer (localizer/place_recognition/). `build` turns a camera dataset (simloc dataset) into a
// place database file, `query` retrieves the top 3 for one PNG, `eval` measures retrieval against ground truth
// on a query dataset, `bench place` times the query stages. Formats: docs/formats.md, "Place database files".
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "localizer/place_recognition/place_database.h"
#include "localizer/place_recognition/place_recognizer.h"
#include "localizer/place_recognition/retrieval_truth.h"
#include "sim/bench/machine_load.h"
#include "sim/cli/bench_report.h"
#include "sim/cli/commands.h"
#include "sim/recording/dataset_loader.h"

namespace simloc::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct BuildOptions {
  std::string dataset, out, features = "sift";
  int words = 2048, max_features = 1000, iterations = 12;
  double image_scale = 0.5;  // the CLI default (docs/place_recognition.md, "Speed"); FeatureParams keeps 1
  bool equalize = false;
  uint64_t seed = 1;
  bool json = false;
};

struct QueryOptions {
  std::string score = "inner_product";
  bool no_rerank = false;
  bool normalize = false;
  int shortlist = 10;
  int cv_threads = -1;  // bench only: cv::setNumThreads (-1: OpenCV's default)
  bool json = false;
};

PlaceQueryParams QueryParamsFrom(const QueryOptions& o) {
  PlaceQueryParams q;
  q.score = ParseSimilarityScore(o.score);
  q.rerank = !o.no_rerank;
  q.shortlist = o.shortlist;
  q.normalize = o.normalize;
  return q;
}

double Yaw(const Eigen::Isometry3d& T) { return RpyFromRotation(T.linear()).yaw_rad; }

void RunBuild(const BuildOptions& o) {
  const auto t0 = Clock::now();
  const sim::Dataset ds = sim::LoadDataset(o.dataset);
  if (ds.frames.empty()) throw InputError(o.dataset, 0, "dataset", "the dataset has no images");
  PlaceDatabaseParams p;
  try {
    p.features.type = ParseFeatureType(o.features);
  } catch (const InputError& e) {
    throw InputError("<command line>", 0, "--features", e.reason());
  }
  p.features.max_features = o.max_features;
  p.features.image_scale = o.image_scale;
  p.features.equalize = o.equalize;
  p.vocabulary.words = o.words;
  p.vocabulary.iterations = o.iterations;
  p.vocabulary.seed = o.seed;
  p.vocabulary.max_train_descriptors = std::max(p.vocabulary.max_train_descriptors, o.words);
  try {
    p.ValidateOrThrow();
  } catch (const InputError& e) {
    throw InputError("<command line>", 0, "--" + e.key(), e.reason());
  }
  PlaceDatabaseBuilder builder(p);
  for (std::size_t i = 0; i < ds.frames.size(); ++i) builder.Add(sim::LoadDatasetImage(ds, i), ds.frames[i].T_world_camera);
  const double extract_s = std::chrono::duration<double>(Clock::now() - t0).count();
  const PlaceDatabase db = builder.Finish();
  SavePlaceDatabase(db, o.out, "--out");
  const double total_s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::size_t features = 0, with_depth = 0;
  for (const PlaceImage& im : db.images) {
    features += im.keypoints.size();
    for (float d : im.depth_m) with_depth += d > 0;
  }
  nlohmann::json j = {{"database", o.out},           {"dataset", o.dataset},
                      {"features", o.features},      {"images", db.images.size()},
                      {"words", db.vocabulary->size()}, {"keypoints", features},
                      {"keypoints_with_depth", with_depth}, {"extract_s", extract_s},
                      {"total_s", total_s}};
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("%s: %zu images, %s, %d words, %zu keypoints (%zu with depth); %.1f s\n", o.out.c_str(),
                db.images.size(), o.features.c_str(), db.vocabulary->size(), features, with_depth, total_s);
  }
}

nlohmann::json CandidateJson(const PlaceDatabase& db, const PlaceCandidate& c) {
  const Eigen::Vector3d b = c.T_world_base.translation();
  const Eigen::Vector3d dbc = db.images[c.image].T_world_camera.translation();
  return {{"image", c.image},
          {"image_stamp_s", db.images[c.image].stamp_s},
          {"score", c.score},
          {"matches", c.matches},
          {"inliers", c.inliers},
          {"pose_source", PoseSourceName(c.source)},
          {"essential_inliers", c.relative.essential_inliers},
          {"pnp_inliers", c.relative.pnp_inliers},
          {"direction_disagreement_deg", c.relative.direction_disagreement_rad < 0 ? -1.0 : RadToDeg(c.relative.direction_disagreement_rad)},
          {"db_camera_xyz_m", {dbc.x(), dbc.y(), dbc.z()}},
          {"base_xyz_m", {b.x(), b.y(), b.z()}},
          {"base_yaw_deg", RadToDeg(Yaw(c.T_world_base))}};
}

void RunQuery(const std::string& file, const std::string& png, const QueryOptions& o) {
  const PlaceDatabase db = LoadPlaceDatabase(file, "database");
  const cv::Mat grey = cv::imread(png, cv::IMREAD_GRAYSCALE);
  if (grey.empty()) throw InputError(png, 0, "image", "missing or unreadable image");
  if (grey.cols != db.intrinsics.width_px || grey.rows != db.intrinsics.height_px)
    throw InputError(png, 0, "image", "size differs from the database camera (" + std::to_string(db.intrinsics.width_px) +
                                          "x" + std::to_string(db.intrinsics.height_px) + ")");
  PlaceQueryParams q;
  try {
    q = QueryParamsFrom(o);
    q.ValidateOrThrow();
  } catch (const InputError& e) {
    throw InputError("<command line>", 0, "--" + e.key(), e.reason());
  }
  const PlaceQueryResult r = QueryPlace(db, grey, db.T_base_camera, q);
  if (o.json) {
    nlohmann::json j = {{"image", png}, {"features", r.features}, {"top", nlohmann::json::array()}};
    for (const PlaceCandidate& c : r.top) j["top"].push_back(CandidateJson(db, c));
    j["ms"] = {{"extract", r.timings.extract_ms}, {"assign", r.timings.assign_ms}, {"score", r.timings.score_ms},
               {"rerank", r.timings.rerank_ms}, {"pose", r.timings.pose_ms}, {"total", r.timings.total_ms()}};
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("%s: %d features; top %zu (%s%s)\n", png.c_str(), r.features, r.top.size(), o.score.c_str(),
              q.rerank ? ", re-ranked" : "");
  for (std::size_t i = 0; i < r.top.size(); ++i) {
    const PlaceCandidate& c = r.top[i];
    const Eigen::Vector3d b = c.T_world_base.translation();
    std::printf("  %zu. image %d  score %.5f  inliers %d/%d  pose %s: base x %.2f y %.2f yaw %.1f deg\n", i + 1, c.image,
                c.score, c.inliers, c.matches, PoseSourceName(c.source), b.x(), b.y(), RadToDeg(Yaw(c.T_world_base)));
  }
  std::printf("%.1f ms\n", r.timings.total_ms());
}

// --- eval ----------------------------------------------------------------------------------------------------
struct EvalOptions {
  std::string db_dataset, queries, out_json;
  int stride_px = 16;
  int shortlist = 10;
  bool normalize = false;
  bool json = false;
};

void RunEval(const std::string& file, const EvalOptions& o) {
  const PlaceDatabase db = LoadPlaceDatabase(file, "database");
  const sim::Dataset dbs = sim::LoadDataset(o.db_dataset);
  const sim::Dataset qs = sim::LoadDataset(o.queries);
  if (dbs.frames.size() != db.images.size())
    throw InputError(o.db_dataset, 0, "--db-dataset", "has " + std::to_string(dbs.frames.size()) +
                                                          " images, the database " + std::to_string(db.images.size()));
  const int nq = static_cast<int>(qs.frames.size()), nd = static_cast<int>(db.images.size());
  // Ground truth per query: pose within 1 m / 30 deg, 1.5 m / 45 deg, co-visibility.
  std::vector<std::vector<char>> truth_1(nq, std::vector<char>(nd)), truth_15(nq, std::vector<char>(nd)),
      truth_cov(nq, std::vector<char>(nd));
  std::vector<std::vector<Eigen::Vector3d>> qpoints(nq);
  CovisibilityParams cov;
  cov.stride_px = o.stride_px;
  for (int q = 0; q < nq; ++q) {
    qpoints[q] = SampleWorldPoints(sim::LoadDatasetImage(qs, q), qs.frames[q].T_world_camera, cov.stride_px);
    for (int d = 0; d < nd; ++d) {
      truth_1[q][d] = WithinPose(qs.frames[q].T_world_camera, db.images[d].T_world_camera, 1.0, DegToRad(30));
      truth_15[q][d] = WithinPose(qs.frames[q].T_world_camera, db.images[d].T_world_camera, 1.5, DegToRad(45));
    }
  }
  for (int d = 0; d < nd; ++d) {
    const Image dimg = sim::LoadDatasetImage(dbs, d);
    for (int q = 0; q < nq; ++q)
      truth_cov[q][d] = CovisibleShare(qpoints[q], dimg, dbs.frames[d].T_world_camera, cov) >= cov.min_share;
  }
  const auto any = [](const std::vector<char>& v) { return std::any_of(v.begin(), v.end(), [](char c) { return c != 0; }); };
  const std::vector<std::pair<std::string, const std::vector<std::vector<char>>*>> kinds = {
      {"pose_1m_30deg", &truth_1}, {"pose_1.5m_45deg", &truth_15}, {"covisible", &truth_cov}};
  nlohmann::json j = {{"database", file}, {"queries", o.queries}, {"query_images", nq}, {"database_images", nd},
                      {"features", FeatureTypeName(db.params.features.type)}, {"words", db.vocabulary->size()},
                      {"image_scale", db.params.features.image_scale},
                      {"equalize", db.params.features.equalize}, {"shortlist", o.shortlist},
                      {"normalize", o.normalize}};
  for (const auto& [name, t] : kinds) {
    int n = 0;
    for (int q = 0; q < nq; ++q) n += any((*t)[q]);
    j["queries_with_a_correct_image"][name] = n;
  }
  std::vector<Image> qimages;
  for (int q = 0; q < nq; ++q) qimages.push_back(sim::LoadDatasetImage(qs, q));
  for (const SimilarityScore score : {SimilarityScore::kInnerProduct, SimilarityScore::kMinFrequency}) {
    for (const bool rerank : {false, true}) {
      PlaceQueryParams p;
      p.score = score;
      p.rerank = rerank;
      p.shortlist = o.shortlist;
      p.normalize = o.normalize;
      nlohmann::json row = {{"score", SimilarityScoreName(score)}, {"rerank", rerank},
                            {"shortlist", o.shortlist}, {"normalize", o.normalize}};
      std::vector<int> top1(kinds.size(), 0), top3(kinds.size(), 0);
      std::vector<double> pos_err, yaw_err;
      double total_ms = 0;
      for (int q = 0; q < nq; ++q) {
        const PlaceQueryResult r = QueryPlace(db, qimages[q], p);
        total_ms += r.timings.total_ms();
        for (std::size_t k = 0; k < kinds.size(); ++k) {
          const std::vector<char>& t = (*kinds[k].second)[q];
          if (!r.top.empty() && t[r.top[0].image]) ++top1[k];
          bool hit = false;
          for (const PlaceCandidate& c : r.top) hit = hit || t[c.image];
          top3[k] += hit;
        }
        if (!r.top.empty() && r.top[0].source == PoseSource::kPnp && truth_1[q][r.top[0].image]) {
          const Eigen::Isometry3d& T = qs.frames[q].T_world_camera;
          pos_err.push_back((r.top[0].T_world_camera.translation() - T.translation()).head<2>().norm());
          yaw_err.push_back(std::abs(RadToDeg(std::remainder(OpticalHeading(r.top[0].T_world_camera) - OpticalHeading(T), 2 * std::numbers::pi))));
        }
      }
      for (std::size_t k = 0; k < kinds.size(); ++k) {
        row[kinds[k].first] = {{"top1", top1[k]}, {"top3", top3[k]},
                               {"top1_share", static_cast<double>(top1[k]) / nq}, {"top3_share", static_cast<double>(top3[k]) / nq}};
      }
      const auto median = [](std::vector<double> v) {
        if (v.empty()) return -1.0;
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
      };
      row["top1_pnp_correct"] = pos_err.size();
      row["top1_pnp_position_error_median_m"] = median(pos_err);
      row["top1_pnp_heading_error_median_deg"] = median(yaw_err);
      row["query_ms_mean"] = total_ms / nq;
      j["configs"].push_back(row);
    }
  }
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("%s on %s: %d queries, %d database images (%s, %d words)\n", file.c_str(), o.queries.c_str(), nq, nd,
              FeatureTypeName(db.params.features.type), db.vocabulary->size());
  for (const auto& [name, t] : kinds)
    std::printf("  queries with a correct image (%s): %d\n", name.c_str(), j["queries_with_a_correct_image"][name].get<int>());
  for (const auto& row : j["configs"]) {
    std::printf("  %-13s rerank %-5s", row["score"].get<std::string>().c_str(), row["rerank"].get<bool>() ? "on" : "off");
    for (const auto& [name, t] : kinds)
      std::printf("  %s top1 %d top3 %d", name.c_str(), row[name]["top1"].get<int>(), row[name]["top3"].get<int>());
    std::printf("  pnp err median %.2f m\n", row["top1_pnp_position_error_median_m"].get<double>());
  }
}

// --- bench place ---------------------------------------------------------------------------------------------
void RunBench(const std::string& file, const std::string& queries, const QueryOptions& o) {
  const PlaceDatabase db = LoadPlaceDatabase(file, "database");
  const sim::Dataset qs = sim::LoadDataset(queries);
  std::vector<Image> images;
  for (std::size_t i = 0; i < qs.frames.size(); ++i) images.push_back(sim::LoadDatasetImage(qs, i));
  if (images.empty()) throw InputError(queries, 0, "queries", "the dataset has no images");
  const PlaceQueryParams p = QueryParamsFrom(o);
  if (o.cv_threads >= 0) cv::setNumThreads(o.cv_threads);
  std::vector<double> ex, as, sc, rr, po, tot, cpu;
  sim::MachineLoadMeter meter;
  for (const Image& im : images) {
    // Process CPU time (all threads) of the whole query: unlike the wall times, it hardly depends on the load.
    const std::clock_t c0 = std::clock();
    const PlaceQueryResult r = QueryPlace(db, im, p);
    cpu.push_back(1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    ex.push_back(r.timings.extract_ms);
    as.push_back(r.timings.assign_ms);
    sc.push_back(r.timings.score_ms);
    rr.push_back(r.timings.rerank_ms);
    po.push_back(r.timings.pose_ms);
    tot.push_back(r.timings.total_ms());
  }
  const sim::MachineLoad load = meter.Finish();
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  nlohmann::json j = {{"benchmark", "place"},
                      {"database", file},
                      {"queries", queries},
                      {"images", images.size()},
                      {"database_images", db.images.size()},
                      {"features", FeatureTypeName(db.params.features.type)},
                      {"words", db.vocabulary->size()},
                      {"score", o.score},
                      {"rerank", p.rerank},
                      {"image_scale", db.params.features.image_scale},
                      {"equalize", db.params.features.equalize},
                      {"cv_threads", cv::getNumThreads()},
                      {"median_ms",
                       {{"extract", median(ex)}, {"assign", median(as)}, {"score", median(sc)},
                        {"rerank", median(rr)}, {"pose", median(po)}, {"total", median(tot)}}},
                      {"max_total_ms", *std::max_element(tot.begin(), tot.end())},
                      {"median_cpu_ms_total", median(cpu)}};
  AddMachineLoadJson(j, load);
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("%s: %zu queries on %zu images (%s, %d words, image scale %.2f, %d OpenCV threads)\n", file.c_str(),
              images.size(), db.images.size(), FeatureTypeName(db.params.features.type), db.vocabulary->size(),
              db.params.features.image_scale, cv::getNumThreads());
  std::printf("median ms: extract %.1f  assign %.1f  score %.2f  rerank %.1f  pose %.1f  total %.1f (CPU %.1f)\n",
              median(ex), median(as), median(sc), median(rr), median(po), median(tot), median(cpu));
  std::printf("%s\n", MachineLoadLine(load).c_str());
}

void AddQueryOptions(CLI::App* c, QueryOptions& o) {
  c->add_option("--score", o.score, "inner_product (Eq. 5) or min_frequency (Eq. 6)")
      ->check(CLI::IsMember({"inner_product", "min_frequency"}));
  c->add_flag("--no-rerank", o.no_rerank, "Rank by score only (no orientation re-ranking)");
  c->add_flag("--normalize", o.normalize, "Unit-length model vectors before scoring (L2 for Eq. 5, L1 for Eq. 6)");
  c->add_option("--shortlist", o.shortlist, "Images re-ranked")->check(CLI::Range(3, 1000));
  c->add_flag("--json", o.json, "Machine-readable output");
}

}  // namespace

void RegisterPlaceCommands(CLI::App& app, CLI::App& bench, CliContext& ctx) {
  CLI::App* place = app.add_subcommand("place", "Camera place recognition: build and query a place database");
  place->require_subcommand(1);

  auto bo = std::make_shared<BuildOptions>();
  CLI::App* build = place->add_subcommand("build", "Build a place database file from a camera dataset (simloc dataset)");
  build->add_option("dataset", bo->dataset, "Dataset folder")->required();
  build->add_option("--out", bo->out, "Place database file to write")->required();
  build->add_option("--features", bo->features, "sift (default) or orb")->check(CLI::IsMember({"sift", "orb"}));
  build->add_option("--words", bo->words, "Vocabulary size (default 2048)");
  build->add_option("--max-features", bo->max_features, "Features per image (default 1000)");
  build->add_option("--image-scale", bo->image_scale,
                    "Detector input scale in (0.1, 1] (default 0.5: SIFT doubles its input, so 0.5 works on the camera's resolution)");
  build->add_flag("--equalize", bo->equalize, "Local contrast equalisation (CLAHE) before detection");
  build->add_option("--iterations", bo->iterations, "k-means / k-majority iterations (default 12)");
  build->add_option("--seed", bo->seed, "Vocabulary seed (default 1)");
  build->add_flag("--json", bo->json, "Machine-readable summary");
  build->callback([bo, &ctx] {
    RunBuild(*bo);
    ctx.exit_code = 0;
  });

  auto qfile = std::make_shared<std::string>(), qpng = std::make_shared<std::string>();
  auto qo = std::make_shared<QueryOptions>();
  CLI::App* query = place->add_subcommand("query", "Top 3 database images for one image, with scores and estimated poses");
  query->add_option("database", *qfile, "Place database file")->required();
  query->add_option("image", *qpng, "PNG taken with the database's camera")->required();
  AddQueryOptions(query, *qo);
  query->callback([=, &ctx] {
    RunQuery(*qfile, *qpng, *qo);
    ctx.exit_code = 0;
  });

  auto efile = std::make_shared<std::string>();
  auto eo = std::make_shared<EvalOptions>();
  CLI::App* eval = place->add_subcommand(
      "eval", "Retrieval top-1/top-3 on a query dataset against pose and co-visibility ground truth, "
              "both scores, re-ranking on and off");
  eval->add_option("database", *efile, "Place database file")->required();
  eval->add_option("--db-dataset", eo->db_dataset, "The dataset the database was built from (for its depth)")->required();
  eval->add_option("--queries", eo->queries, "Query dataset folder")->required();
  eval->add_option("--stride", eo->stride_px, "Co-visibility: query depth sampled every N px")->check(CLI::Range(1, 256));
  eval->add_option("--shortlist", eo->shortlist, "Images re-ranked (default 10)")->check(CLI::Range(3, 1000));
  eval->add_flag("--normalize", eo->normalize, "Unit-length model vectors before scoring (L2 for Eq. 5, L1 for Eq. 6)");
  eval->add_flag("--json", eo->json, "Machine-readable output");
  eval->callback([=, &ctx] {
    RunEval(*efile, *eo);
    ctx.exit_code = 0;
  });

  auto bfile = std::make_shared<std::string>(), bq = std::make_shared<std::string>();
  auto bopt = std::make_shared<QueryOptions>();
  CLI::App* bp = bench.add_subcommand("place", "Per-stage query time of place recognition over a query dataset (medians)");
  bp->add_option("database", *bfile, "Place database file")->required();
  bp->add_option("queries", *bq, "Query dataset folder")->required();
  AddQueryOptions(bp, *bopt);
  bp->add_option("--cv-threads", bopt->cv_threads, "OpenCV threads (cv::setNumThreads; 0 or 1: none, default: OpenCV's)")
      ->check(CLI::Range(0, 64));
  bp->callback([=, &ctx] {
    RunBench(*bfile, *bq, *bopt);
    ctx.exit_code = 0;
  });
}

}  // namespace simloc::cli
