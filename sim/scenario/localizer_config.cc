// Strict parsing of the scenario's `localizer:` and `expect:` sections.
#include "sim/scenario/localizer_config.h"

#include <cmath>
#include <cstdlib>
#include <string>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "sim/common/data_paths.h"
#include "sim/scenario/drivable_ground_config.h"
#include "sim/scenario/scenario_runner.h"

namespace simloc::sim {
namespace {

// Rethrows a params validator's complaint with the section's file and line.
template <typename F>
void ValidateAt(const YamlReader& section, F&& validate) {
  try {
    validate();
  } catch (const InputError& e) {
    section.Fail(e.key(), e.reason());
  }
}

void ParseMap(const YamlReader& r, const Scenario& scenario, MapSpec& spec) {
  const bool has_file = r.Has("file"), has_build = r.Has("build");
  if (has_file == has_build) r.FailHere("give exactly one of `file` or `build`");
  if (has_file) {
    const std::filesystem::path f = r.Get<std::string>("file");
    spec.file = f.is_absolute() ? f : r.Directory() / f;
    if (!std::filesystem::exists(spec.file)) r.Fail("file", "map file not found: " + spec.file.string());
  } else {
    const YamlReader b = r.Child("build");
    spec.kind = b.GetEnum("kind", {"mls", "elevation"}, "mls");
    spec.source = b.GetEnum("source", {"geometry", "aerial", "scans"}, spec.kind == "mls" ? "geometry" : "aerial");
    spec.cell_m = b.GetPositive("cell_m", spec.kind == "mls" ? 0.1 : 0.25);
    if (spec.cell_m < 0.02 || spec.cell_m > 5.0) b.Fail("cell_m", "must be in [0.02, 5] m");
    if (const std::optional<std::string> mapping = b.Optional<std::string>("scenario")) {
      if (spec.source != "scans") b.Fail("scenario", "a mapping scenario is only for `source: scans`");
      spec.mapping_scenario_file = ResolveDataFile(*mapping, "scenarios", b.Directory());
      if (!std::filesystem::is_regular_file(spec.mapping_scenario_file))
        b.Fail("scenario", "unknown mapping scenario '" + *mapping + "' (no " + spec.mapping_scenario_file.string() + ")");
    }
    if (spec.source == "scans") {
      if (spec.kind != "mls") b.Fail("source", "scans build MLS maps: use `kind: mls`");
      if (spec.mapping_scenario_file.empty())
        b.Fail("source", "`source: scans` needs `scenario: S`, the mapping run whose scans make the map");
      if (b.Has("world")) b.Fail("world", "a map from scans is of its mapping scenario's world");
    }
    if (const std::optional<std::string> world = b.Optional<std::string>("world")) {
      spec.world_file = ResolveDataFile(*world, "worlds", b.Directory());
      if (!std::filesystem::is_regular_file(spec.world_file))
        b.Fail("world", "unknown world '" + *world + "' (no " + spec.world_file.string() + ")");
    }
    if (spec.world_file.empty()) {
      // The map covers the world's bounds; the builder refuses more than 4e8 cells. Say so here, at this key
      // (simloc validate runs this), not later as a map-builder error without a file.
      const Eigen::AlignedBox3d box = scenario.world.Bounds();
      const double cells = std::ceil(box.sizes().x() / spec.cell_m) * std::ceil(box.sizes().y() / spec.cell_m);
      if (!box.isEmpty() && cells > 4e8) {
        b.Fail("cell_m", "a " + std::to_string(static_cast<long>(box.sizes().x())) + " x " +
                             std::to_string(static_cast<long>(box.sizes().y())) + " m world at this cell size needs " +
                             std::to_string(static_cast<long long>(cells)) + " cells (at most 4e8)");
      }
    }
    b.Finish();
  }
  if (auto dir = r.Optional<std::string>("cache_dir")) {
    const std::filesystem::path d = *dir;
    spec.cache_dir = d.is_absolute() ? d : r.Directory() / d;
  } else {
    spec.cache_dir = DefaultMapCacheDir();
  }
  (void)scenario;
  r.Finish();
}

// algorithm.coag: {partition_deg, epsilon_m, min_range_m, classes: [CO, PCO, NCO, UN], beam_point,
//                  overhang_run_is_nco, min_co_run_points, under_surface_is_nco, under_surface_cell_m,
//                  under_surface_clearance_m, under_surface_end_margin_m, under_surface_radius_m, under_surface_spread_m,
//                  min_pco_rise_deg}.
void ParseCoag(const YamlReader& r, CoagParams& c) {
  c.partition_rad = DegToRad(r.GetInRange("partition_deg", 0.1, 180.0, RadToDeg(c.partition_rad)));
  c.epsilon_m = r.GetPositive("epsilon_m", c.epsilon_m);
  c.min_range_m = r.GetNonNegative("min_range_m", c.min_range_m);
  c.beam_point = r.GetEnum("beam_point", {"run_lowest", "nearest"}, "run_lowest") == "nearest"
                     ? CoagParams::BeamPoint::kNearest
                     : CoagParams::BeamPoint::kRunLowest;
  c.overhang_run_is_nco = r.Get<bool>("overhang_run_is_nco", c.overhang_run_is_nco);
  c.min_co_run_points = r.GetIntInRange("min_co_run_points", 1, 1000, c.min_co_run_points);
  c.under_surface_is_nco = r.Get<bool>("under_surface_is_nco", c.under_surface_is_nco);
  c.under_surface_cell_m = r.GetInRange("under_surface_cell_m", 0.05, 10.0, c.under_surface_cell_m);
  c.under_surface_clearance_m = r.GetNonNegative("under_surface_clearance_m", c.under_surface_clearance_m);
  c.under_surface_end_margin_m = r.GetNonNegative("under_surface_end_margin_m", c.under_surface_end_margin_m);
  c.under_surface_radius_m = r.GetInRange("under_surface_radius_m", 0.05, 200.0, c.under_surface_radius_m);
  c.under_surface_spread_m = r.GetInRange("under_surface_spread_m", 0.0, 10.0, c.under_surface_spread_m);
  c.min_pco_rise_deg = r.GetInRange("min_pco_rise_deg", 0.0, 90.0, c.min_pco_rise_deg);
  if (r.Has("classes")) {
    const YamlReader list = r.Child("classes");
    if (!list.IsSequence()) r.Fail("classes", "expected a list such as [CO, PCO]");
    c.use_class = {false, false, false, false};
    for (const YamlReader& item : list.Items()) {
      const std::string name = item.As<std::string>();
      bool known = false;
      for (int k = 0; k < kNumCoagClasses; ++k)
        if (name == CoagClassName(static_cast<CoagClass>(k))) c.use_class[k] = known = true;
      if (!known) r.Fail("classes", "unknown COAG class '" + name + "' (known: CO, PCO, NCO, UN)");
    }
  }
  ValidateAt(r, [&] { c.ValidateOrThrow(); });
  r.Finish();
}

void ParseC2f(const YamlReader& r, CoarseToFineParams& c) {
  const std::filesystem::path f = r.Get<std::string>("database");
  c.database_file = f.is_absolute() ? f : DefaultPlaceCacheDir() / f;
  if (!std::filesystem::exists(c.database_file))
    r.Fail("database", "place database not found: " + c.database_file.string() +
                           " (build it with scripts/experiments/place_db.sh or `simloc place build`)");
  c.query.score = r.GetEnum("score", {"inner_product", "min_frequency"}, "inner_product") == "inner_product"
                      ? SimilarityScore::kInnerProduct
                      : SimilarityScore::kMinFrequency;
  c.query.rerank = r.Get<bool>("rerank", c.query.rerank);
  c.query.normalize = r.Get<bool>("normalize", c.query.normalize);
  c.query.shortlist = r.Get<int>("shortlist", c.query.shortlist);
  c.min_inliers = r.Get<int>("min_inliers", c.min_inliers);
  c.latency_s = r.GetNonNegative("latency_s", c.latency_s);
  c.min_injected = r.Get<int>("min_injected", c.min_injected);
  if (auto t = r.OptionalChild("trigger")) {
    c.trigger.ess_fraction = t->GetInRange("ess_fraction", 0.0, 1.0, c.trigger.ess_fraction);
    c.trigger.entropy_change_nats = t->GetNonNegative("entropy_change_nats", c.trigger.entropy_change_nats);
    c.trigger.min_updates_between = t->Get<int>("min_updates_between", c.trigger.min_updates_between);
    c.trigger.while_tracking = t->Get<bool>("while_tracking", c.trigger.while_tracking);
    t->Finish();
  }
  if (auto p = r.OptionalChild("pointed")) {
    if (auto sh = p->OptionalVector("shares", 3)) c.pointed.shares = {(*sh)[0], (*sh)[1], (*sh)[2]};
    c.pointed.sigma_xy_m = p->GetPositive("sigma_xy_m", c.pointed.sigma_xy_m);
    c.pointed.radius_m = p->GetPositive("radius_m", c.pointed.radius_m);
    c.pointed.sigma_yaw_rad = DegToRad(p->GetNonNegative("sigma_yaw_deg", RadToDeg(c.pointed.sigma_yaw_rad)));
    p->Finish();
  }
  ValidateAt(r, [&] { c.ValidateOrThrow(); });
  r.Finish();
}

void ParseMixture(const YamlReader& r, MixtureParams& m) {
  m.phi = r.GetInRange("phi", 0.0, 1.0, m.phi);
  m.grid_xy_m = r.GetPositive("grid_xy_m", m.grid_xy_m);
  m.grid_yaw_deg = r.GetPositive("grid_yaw_deg", m.grid_yaw_deg);
  m.dual_candidates = r.Get<int>("dual_candidates", m.dual_candidates);
  m.density_bin_xy_m = r.GetPositive("density_bin_xy_m", m.density_bin_xy_m);
  m.density_bin_yaw_deg = r.GetPositive("density_bin_yaw_deg", m.density_bin_yaw_deg);
  m.density_floor = r.GetPositive("density_floor", m.density_floor);
  ValidateAt(r, [&] { m.ValidateOrThrow(); });
  r.Finish();
}

// kind: active -> the active tilt policy (docs/active.md): the action set, the gain mode and its limits; the
// laser geometry comes from the robot file (the calibration a real robot would give).
void ParseActive(const YamlReader& r, const Scenario& scenario, LocalizerConfig& c) {
  ActiveTiltParams& a = c.active;
  c.algorithm = "active_mcl";
  if (r.Has("tilts_deg")) {
    a.tilts_rad.clear();
    for (const YamlReader& item : r.Child("tilts_deg").Items()) {
      const double deg = item.As<double>();
      if (!(std::abs(deg) <= 90.0)) r.Fail("tilts_deg", "every tilt must be in [-90, 90] deg");
      a.tilts_rad.push_back(DegToRad(deg));
    }
    if (a.tilts_rad.empty()) r.Fail("tilts_deg", "needs at least one tilt");
  }
  a.initial_tilt_rad = DegToRad(r.GetInRange("initial_tilt_deg", -90, 90, 0.0));
  a.gain.mode = r.GetEnum("gain", {"fast", "exact"}, "fast") == "exact" ? InformationGainParams::Mode::kExact
                                                                       : InformationGainParams::Mode::kFast;
  a.gain.beams_per_action = r.Get<int>("beams_per_action", a.gain.beams_per_action);
  a.gain.max_source_clusters = r.Get<int>("max_source_clusters", a.gain.max_source_clusters);
  a.gain.max_clusters = r.Get<int>("max_clusters", a.gain.max_clusters);
  a.gain.particle_casts = r.Get<int>("particle_casts", a.gain.particle_casts);
  a.gain.refine_mass = r.Get<double>("refine_mass", a.gain.refine_mass);
  a.gain.refine_max_particles = r.Get<int>("refine_max_particles", a.gain.refine_max_particles);
  a.shared_attitude = r.GetEnum("attitude", {"shared", "particles"}, "shared") == "shared";
  a.laser.T_base_pantilt = scenario.robot.pan_tilt.T_base_pantilt;
  a.laser.T_pantilt_laser = scenario.robot.pan_tilt.T_pantilt_laser;
  a.laser.beams = scenario.robot.laser.beams;
  a.laser.fov_rad = scenario.robot.laser.fov_rad;
  a.laser.max_range_m = scenario.robot.laser.max_range_m;
  for (double t : a.tilts_rad)
    if (t < scenario.robot.pan_tilt.tilt_min_rad - 1e-9 || t > scenario.robot.pan_tilt.tilt_max_rad + 1e-9)
      r.Fail("tilts_deg", "tilt " + std::to_string(RadToDeg(t)) + " deg is outside the robot's tilt range");
  ValidateAt(r, [&] { a.ValidateOrThrow(); });
  r.Finish();
}

void ParseAlgorithm(const YamlReader& r, const Scenario& scenario, LocalizerConfig& config) {
  MclParams& p = config.mcl;
  const std::string kind = r.GetEnum("kind", {"passive", "active", "coag", "c2f", "mixture"}, "passive");
  if (kind == "active") {
    ParseActive(r, scenario, config);
    return;
  }
  if (kind == "c2f" || kind == "mixture") config.algorithm = kind;
  if (kind == "c2f") ParseC2f(r.Child("c2f"), config.c2f);
  if (kind == "mixture") {
    if (auto m = r.OptionalChild("mixture")) ParseMixture(*m, config.mixture);
  }
  if (kind == "coag") {
    // COAG classifies whole sweeps: a sweep is required, and the update waits for each half-sweep.
    if (!r.Has("sweep")) r.FailHere("kind coag needs a `sweep` (its features come from a tilt sweep)");
    config.algorithm = "coag";
    p.update_trigger = MclParams::UpdateTrigger::kSweep;
    p.max_scans_per_update = 1000;
    if (auto c = r.OptionalChild("coag")) ParseCoag(*c, config.coag);
  }
  const bool has_tilt = r.Has("tilt_deg"), has_sweep = r.Has("sweep");
  if (has_tilt && has_sweep) r.FailHere("give either `tilt_deg` or `sweep`, not both");
  if (has_sweep) {
    const YamlReader s = r.Child("sweep");
    TiltSweep sweep;
    sweep.from_rad = DegToRad(s.GetInRange("from_deg", -90, 90, 0.0));
    sweep.to_rad = DegToRad(s.GetInRange("to_deg", -90, 90, -45.0));
    sweep.rate_rps = DegToRad(s.GetPositive("rate_deg_s", 30.0));
    if (sweep.from_rad == sweep.to_rad) s.Fail("to_deg", "must differ from from_deg");
    s.Finish();
    p.sensing = SensingRequest{};
    p.sensing.sweep = sweep;
  } else {
    p.sensing = SensingRequest{};
    p.sensing.tilt_rad = DegToRad(r.GetInRange("tilt_deg", -90, 90, 0.0));
  }
  r.Finish();
}

void ParseInit(const YamlReader& r, MclParams& p) {
  const bool has_tracking = r.Has("tracking"), has_global = r.Has("global");
  if (has_tracking == has_global) r.FailHere("give exactly one of `tracking` or `global`");
  if (has_tracking) {
    const YamlReader t = r.Child("tracking");
    p.init = MclParams::InitMode::kTracking;
    p.init_sigma_xy_m = t.GetNonNegative("sigma_xy_m", 0.3);
    p.init_sigma_yaw_rad = DegToRad(t.GetNonNegative("sigma_yaw_deg", 5.0));
    t.Finish();
  } else {
    const YamlReader g = r.Child("global");
    p.init = MclParams::InitMode::kGlobal;
    if (auto region = g.OptionalVector("region", 4)) {
      const Eigen::VectorXd& v = *region;
      if (!(v[2] > v[0] && v[3] > v[1])) g.Fail("region", "must be [x0, y0, x1, y1] with x1 > x0 and y1 > y0");
      p.global_region = MapBounds{v[0], v[1], v[2], v[3]};
    }
    g.Finish();
  }
  r.Finish();
}

void ParseMotion(const YamlReader& r, OdometryMotionParams& m) {
  m.alpha1 = r.GetNonNegative("alpha1", m.alpha1);
  m.alpha2 = r.GetNonNegative("alpha2", m.alpha2);
  m.alpha3 = r.GetNonNegative("alpha3", m.alpha3);
  m.alpha4 = r.GetNonNegative("alpha4", m.alpha4);
  m.jitter_xy_m = r.GetNonNegative("jitter_xy_m", m.jitter_xy_m);
  m.jitter_yaw_rad = DegToRad(r.GetNonNegative("jitter_yaw_deg", RadToDeg(m.jitter_yaw_rad)));
  r.Finish();
}

void ParseBeam(const YamlReader& r, BeamModelParams& b, std::string& preset) {
  preset = r.GetEnum("preset", {"mls", "coag"}, "mls");
  if (preset == "coag") b = CoagBeamModelParams();
  b.sigma_m = r.GetPositive("sigma_m", b.sigma_m);
  b.alpha_hit = r.GetNonNegative("alpha_hit", b.alpha_hit);
  b.alpha_short = r.GetNonNegative("alpha_short", b.alpha_short);
  b.lambda_short_per_m = r.GetPositive("lambda_short_per_m", b.lambda_short_per_m);
  b.alpha_rand = r.GetNonNegative("alpha_rand", b.alpha_rand);
  b.alpha_max = r.GetNonNegative("alpha_max", b.alpha_max);
  b.max_beams = r.Get<int>("max_beams", b.max_beams);
  b.max_range_m = r.GetPositive("max_range_m", b.max_range_m);
  b.min_range_m = r.GetNonNegative("min_range_m", b.min_range_m);
  b.log_likelihood_scale = r.GetPositive("log_likelihood_scale", b.log_likelihood_scale);
  b.truncate_sigmas = r.GetNonNegative("truncate_sigmas", b.truncate_sigmas);
  ValidateAt(r, [&] { b.ValidateOrThrow(); });
  r.Finish();
}

// The likelihood-field model's keys, shared by `field_start:` and `noise.field:` (the caller finishes `r`).
void ParseFieldModel(const YamlReader& r, LikelihoodFieldModelParams& m) {
  m.sigma_m = r.GetPositive("sigma_m", m.sigma_m);
  m.alpha_hit = r.GetNonNegative("alpha_hit", m.alpha_hit);
  m.alpha_rand = r.GetPositive("alpha_rand", m.alpha_rand);
  m.max_beams = r.Get<int>("max_beams", m.max_beams);
  m.max_range_m = r.GetPositive("max_range_m", m.max_range_m);
  m.min_range_m = r.GetNonNegative("min_range_m", m.min_range_m);
  m.log_likelihood_scale = r.GetPositive("log_likelihood_scale", m.log_likelihood_scale);
  m.field.resolution_m = r.GetPositive("resolution_m", m.field.resolution_m);
  m.field.truncation_m = r.GetPositive("truncation_m", m.field.truncation_m);
}

// `recovery:` (KidnapRecovery, docs/formats.md): on unless `enabled: false`.
void ParseRecovery(const YamlReader& r, MclParams& p) {
  const bool enabled = r.Get<bool>("enabled", true);
  KidnapRecovery k;
  k.particles = r.Get<int>("particles", k.particles);
  if (k.particles < 1 || k.particles > 5'000'000)
    r.Fail("particles", "must be an integer in [1, 5000000], got " + std::to_string(k.particles));
  if (auto region = r.OptionalVector("region", 4)) {
    const Eigen::VectorXd& v = *region;
    if (!(v[2] > v[0] && v[3] > v[1])) r.Fail("region", "must be [x0, y0, x1, y1] with x1 > x0 and y1 > y0");
    k.region = MapBounds{v[0], v[1], v[2], v[3]};
  }
  if (r.Has("radius_m")) {
    if (k.region) r.Fail("radius_m", "give either `region` or `radius_m`, not both");
    k.radius_m = r.GetInRange("radius_m", 1e-3, 1e4, 10.0);
  }
  if (auto b = r.OptionalChild("beam")) {
    BeamModelParams beam = p.beam;
    std::string preset;
    ParseBeam(*b, beam, preset);
    k.beam = beam;
  }
  if (auto a = r.OptionalChild("anneal")) {
    k.anneal.min_gain = a->GetPositive("min_gain", k.anneal.min_gain);
    k.anneal.max_gain = a->GetPositive("max_gain", k.anneal.max_gain);
    k.anneal.ess_fraction = a->GetPositive("ess_fraction", k.anneal.ess_fraction);
    ValidateAt(*a, [&] { k.anneal.ValidateOrThrow(); });
    a->Finish();
  }
  k.max_spread_m = r.GetPositive("max_spread_m", k.max_spread_m);
  k.max_updates = r.Get<int>("max_updates", k.max_updates);
  if (k.max_updates < 1 || k.max_updates > 100000)
    r.Fail("max_updates", "must be an integer in [1, 100000], got " + std::to_string(k.max_updates));
  k.retry_after_updates = r.Get<int>("retry_after_updates", k.retry_after_updates);
  if (k.retry_after_updates < 0 || k.retry_after_updates > 100000)
    r.Fail("retry_after_updates", "must be an integer in [0, 100000], got " + std::to_string(k.retry_after_updates));
  ValidateAt(r, [&] { k.ValidateOrThrow(); });
  r.Finish();
  if (enabled) p.recovery = k;
}

}  // namespace

std::filesystem::path DefaultPlaceCacheDir() {
  if (const char* env = std::getenv("SIMLOC_PLACE_CACHE"); env && *env) return env;
  return DataDirectory() / "build" / "place_cache";
}

std::filesystem::path DefaultMapCacheDir() {
  if (const char* env = std::getenv("SIMLOC_MAP_CACHE"); env && *env) return env;
  return DataDirectory() / "build" / "map_cache";
}

LocalizerConfig ParseLocalizerConfig(const YamlReader& section, const Scenario& scenario) {
  if (!section.IsMap()) section.FailHere("expected a mapping");
  LocalizerConfig c;
  MclParams& p = c.mcl;
  ParseMap(section.Child("map"), scenario, c.map);
  if (auto a = section.OptionalChild("algorithm")) ParseAlgorithm(*a, scenario, c);
  p.filter.num_particles = section.Get<int>("particles", 1000);
  if (p.filter.num_particles < 1 || p.filter.num_particles > 5'000'000)
    section.Fail("particles", "must be in [1, 5000000]");
  ParseInit(section.Child("init"), p);
  if (auto noise = section.OptionalChild("noise")) {
    if (auto m = noise->OptionalChild("motion")) ParseMotion(*m, p.filter.motion);
    if (auto b = noise->OptionalChild("beam")) ParseBeam(*b, p.beam, c.beam_preset);
    if (auto f = noise->OptionalChild("field")) {
      // The likelihood-field model for the whole run (MclParams::field) instead of the beam model.
      if (noise->Has("beam")) noise->Fail("field", "give either `beam` or `field` (the run's model), not both");
      if (c.algorithm != "mcl")
        noise->Fail("field", "the likelihood-field model is for `algorithm: {kind: passive}` (its model is built in)");
      LikelihoodFieldModelParams m;
      ParseFieldModel(*f, m);
      ValidateAt(*f, [&] { m.ValidateOrThrow(); });
      f->Finish();
      p.field = m;
    }
    noise->Finish();
  }
  p.filter.terrain.use_imu_attitude = section.Get<bool>("use_imu_attitude", true);
  p.filter.resample_ess_fraction = section.GetInRange("resample_ess_fraction", 0.0, 1.0, p.filter.resample_ess_fraction);
  if (auto u = section.OptionalChild("update")) {
    const bool sweep =
        u->GetEnum("trigger", {"motion", "sweep"}, c.algorithm == "coag" ? "sweep" : "motion") == "sweep";
    if (!sweep && c.algorithm == "coag") u->Fail("trigger", "kind coag updates once per half-sweep: use `sweep`");
    p.update_trigger = sweep ? MclParams::UpdateTrigger::kSweep : MclParams::UpdateTrigger::kMotion;
    p.update_min_trans_m = u->GetNonNegative("min_trans_m", p.update_min_trans_m);
    p.update_min_rot_rad = DegToRad(u->GetNonNegative("min_rot_deg", RadToDeg(p.update_min_rot_rad)));
    // A sweep's update takes all of its scans unless told otherwise (their beams share max_beams).
    p.max_scans_per_update = u->Get<int>("max_scans", sweep ? 1000 : p.max_scans_per_update);
    if (p.max_scans_per_update < 1 || p.max_scans_per_update > 1000)
      u->Fail("max_scans", "must be an integer in [1, 1000], got " + std::to_string(p.max_scans_per_update));
    if (sweep && p.max_scans_per_update < 2)
      u->Fail("max_scans", "must be >= 2 with `trigger: sweep`, or the sweep is cut to one scan");
    p.min_beams_per_update = u->Get<int>("min_beams", p.min_beams_per_update);
    const int max_beams = p.field ? p.field->max_beams : p.beam.max_beams;
    const int budget = max_beams > 0 ? max_beams : 100000;
    if (p.min_beams_per_update < 0 || p.min_beams_per_update > budget)
      u->Fail("min_beams", std::string("must be an integer in [0, noise.") + (p.field ? "field" : "beam") +
                               ".max_beams = " + std::to_string(budget) + "], got " +
                               std::to_string(p.min_beams_per_update));
    u->Finish();
  }
  if (auto k = section.OptionalChild("kld")) {
    KldParams& kld = p.filter.kld;
    kld.enabled = k->Get<bool>("enabled", true);
    kld.min_particles = k->Get<int>("min_particles", kld.min_particles);
    kld.epsilon = k->GetPositive("epsilon", kld.epsilon);
    kld.z = k->GetPositive("z", kld.z);
    kld.bin_xy_m = k->GetPositive("bin_xy_m", kld.bin_xy_m);
    kld.bin_yaw_rad = DegToRad(k->GetPositive("bin_yaw_deg", RadToDeg(kld.bin_yaw_rad)));
    ValidateAt(*k, [&] { kld.ValidateOrThrow(); });
    k->Finish();
  }
  if (auto a = section.OptionalChild("anneal")) {
    AnnealParams& anneal = p.filter.anneal;
    anneal.enabled = a->Get<bool>("enabled", true);
    anneal.min_gain = a->GetPositive("min_gain", anneal.min_gain);
    anneal.max_gain = a->GetPositive("max_gain", anneal.max_gain);
    anneal.ess_fraction = a->GetPositive("ess_fraction", anneal.ess_fraction);
    ValidateAt(*a, [&] { anneal.ValidateOrThrow(); });
    a->Finish();
  }
  if (auto cv = section.OptionalChild("converged")) {
    if (p.field) cv->FailHere("converged switches to a beam model; with `noise.field` the field model runs throughout");
    ConvergedSwitch sw;
    sw.max_spread_m = cv->GetPositive("max_spread_m", sw.max_spread_m);
    std::string preset;
    if (auto b = cv->OptionalChild("beam")) ParseBeam(*b, sw.beam, preset);
    ValidateAt(*cv, [&] { sw.ValidateOrThrow(); });
    cv->Finish();
    p.converged = sw;
  }
  if (auto rc = section.OptionalChild("recovery")) {
    if (p.field && rc->Has("beam")) rc->Fail("beam", "with `noise.field` the search uses the run's field model");
    ParseRecovery(*rc, p);
  }
  if (auto fs = section.OptionalChild("field_start")) {
    // The likelihood-field model for the first updates of a global start (MclParams::field_start).
    if (p.init != MclParams::InitMode::kGlobal) fs->FailHere("field_start needs `init: {global: ...}`");
    if (p.field) fs->FailHere("field_start is for a beam-model run; `noise.field` weighs every update already");
    FieldStart f;
    LikelihoodFieldModelParams& m = f.model;
    f.max_spread_m = fs->GetPositive("max_spread_m", f.max_spread_m);
    f.max_updates = fs->Get<int>("max_updates", f.max_updates);
    ParseFieldModel(*fs, m);
    ValidateAt(*fs, [&] { f.ValidateOrThrow(); });
    fs->Finish();
    p.field_start = f;
  }
  p.beam.threads = section.Get<int>("threads", 0);
  if (p.converged) p.converged->beam.threads = p.beam.threads;
  if (p.recovery && p.recovery->beam) p.recovery->beam->threads = p.beam.threads;
  if (p.field_start) p.field_start->model.threads = p.beam.threads;
  if (p.field) p.field->threads = p.beam.threads;
  section.Finish();

  p.filter.seed = DeriveSeed(scenario.seed, "localizer");
  p.filter.drivable = DrivableGroundFor(scenario.world, scenario.robot);
  if (c.map.file.empty() && c.map.kind == "elevation" && c.map.source == "aerial") {
    // An aerial DSM's cells carry independent vertical noise (docs/maps.md, 0.15 m): a plane fitted to the
    // few cells under the robot leaves residuals and tilts of that size, so the drivable test (made for the
    // exact MLS map) allows 3 sigma of it, or it rejects almost every cell (docs/coag.md, "Global").
    const double sigma = kAerialHeightNoiseSigmaM;
    p.filter.drivable->max_step_m = std::max(p.filter.drivable->max_step_m, 3.0 * sigma);
    const double support = p.filter.drivable->SupportRadiusM();
    p.filter.drivable->max_slope_rad += std::atan(3.0 * sigma / support);
  }
  p.T_world_base_init = scenario.T_world_base_start;
  ValidateAt(section, [&] { p.ValidateOrThrow(); });
  return c;
}

const std::vector<std::pair<std::string, bool>>& KnownExpectationMetrics() {
  static const std::vector<std::pair<std::string, bool>> metrics = {
      {"position_error_mean_m", false},        {"position_error_rms_m", false},
      {"position_error_max_m", false},         {"position_error_final_m", false},
      {"position_error_mean_converged_m", false}, {"yaw_error_mean_deg", false},
      {"yaw_error_rms_deg", false},            {"yaw_error_max_deg", false},
      {"yaw_error_final_deg", false},          {"yaw_error_mean_converged_deg", false},
      {"converged_within_updates", false},     {"convergence_rate_final", false},
      {"global_success", true},                {"updates", false},
      {"update_wall_time_mean_ms", false},
      // Health: the localizer's own status (localizer/evaluation/metrics.h, StatusMetrics).
      {"status_share_tracking", false},        {"status_share_uncertain", false},
      {"status_share_lost", false},            {"final_status_tracking", true},
      {"final_status_uncertain", true},        {"final_status_lost", true},
      {"lost_within_updates", false},          {"first_tracking_update", false},
      {"first_tracking_s", false},             {"lost_after_event_updates", false},
      {"lost_after_event_s", false},           {"tracking_longest_updates", false},
      {"tracking_from_update", false},
      // Run level (issue 14): did the route end before duration_s (sim/evaluation/expectation_checks.h), and
      // seconds from the end of the last event to the estimate staying within 1 m of the truth.
      {"route_completed", true},               {"recovered_within_s", false},
      // Graceful degradation: the wheel odometry's own mean position error, and the estimate's over it.
      {"odometry_position_error_mean_m", false}, {"position_error_mean_over_odometry", false},
      // Per event and soak (issue 14): the slowest event's recovery (metrics.json "events"), estimates with a
      // NaN or infinite pose, and the second half's RSS growth beyond the recording (timing.json "memory").
      {"event_recovered_within_s", false},     {"nonfinite_estimates", false},
      {"memory_growth_second_half_mb", false}};
  return metrics;
}

std::vector<Expectation> ParseExpectations(const YamlReader& section) {
  if (!section.IsMap()) section.FailHere("expected a mapping of metric: {max|min|equals: value}");
  std::vector<Expectation> out;
  for (const std::string& key : section.Keys()) {
    bool known = false, boolean = false;
    for (const auto& [name, is_bool] : KnownExpectationMetrics())
      if (name == key) known = true, boolean = is_bool;
    if (!known) {
      std::string list;
      for (const auto& [name, is_bool] : KnownExpectationMetrics()) list += (list.empty() ? "" : ", ") + name;
      section.Fail(key, "unknown metric (known: " + list + ")");
    }
    const YamlReader e = section.Child(key);
    if (!e.IsMap()) e.FailHere(boolean ? "expected {equals: true|false}" : "expected {max: X} or {min: X}");
    Expectation x;
    x.metric = key;
    x.file = e.file();
    x.line = e.line();
    if (boolean) {
      x.op = Expectation::Op::kEquals;
      x.equals_value = e.Get<bool>("equals");
    } else {
      const bool has_max = e.Has("max"), has_min = e.Has("min");
      if (has_max == has_min) e.FailHere("give exactly one of `max` or `min`");
      x.op = has_max ? Expectation::Op::kMax : Expectation::Op::kMin;
      x.value = e.Get<double>(has_max ? "max" : "min");
    }
    e.Finish();
    out.push_back(x);
  }
  section.Finish();
  return out;
}

}  // namespace simloc::sim
