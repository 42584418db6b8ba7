// LocalizerConfig: the `localizer:` and `expect:` sections parse into typed parameters, and every kind of bad
// input is an InputError naming file, line and key.
#include "sim/scenario/localizer_config.h"

#include <gtest/gtest.h>

#include <array>

#include <string>

#include "localizer/common/pose.h"
#include "sim/mapping/map_builder.h"

namespace simloc::sim {
namespace {

Scenario TinyScenario() {
  Scenario s;
  s.seed = 42;
  s.T_world_base_start = MakePose(1, 2, 0, 0, 0, 0.5);
  return s;
}

LocalizerConfig Parse(const std::string& yaml) {
  const YamlReader r = YamlReader::LoadString(yaml, "loc.yaml");
  return ParseLocalizerConfig(r, TinyScenario());
}

InputError ParseError(const std::string& yaml) {
  try {
    Parse(yaml);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << yaml;
  return InputError("", 0, "", "");
}

TEST(LocalizerConfigTest, FullTrackingSection) {
  const LocalizerConfig c = Parse(R"(
map: {build: {kind: mls, source: geometry, cell_m: 0.2}, cache_dir: /tmp/simloc_cache_test}
algorithm: {kind: passive, sweep: {from_deg: 0, to_deg: -45, rate_deg_s: 30}}
particles: 1234
init: {tracking: {sigma_xy_m: 0.4, sigma_yaw_deg: 10}}
noise:
  motion: {alpha1: 0.1, alpha2: 0.02, alpha3: 0.03, alpha4: 0.04, jitter_xy_m: 0.0, jitter_yaw_deg: 0.5}
  beam: {sigma_m: 0.3, max_beams: 90, max_range_m: 30, alpha_rand: 0.02}
use_imu_attitude: false
resample_ess_fraction: 0.7
update: {min_trans_m: 0.3, min_rot_deg: 10, max_scans: 8}
)");
  EXPECT_EQ(c.map.kind, "mls");
  EXPECT_DOUBLE_EQ(c.map.cell_m, 0.2);
  EXPECT_EQ(c.map.cache_dir, "/tmp/simloc_cache_test");
  ASSERT_TRUE(c.mcl.sensing.sweep.has_value());
  EXPECT_FALSE(c.mcl.sensing.tilt_rad.has_value());
  EXPECT_NEAR(c.mcl.sensing.sweep->to_rad, DegToRad(-45), 1e-12);
  EXPECT_EQ(c.mcl.update_trigger, MclParams::UpdateTrigger::kMotion);
  EXPECT_EQ(c.mcl.filter.num_particles, 1234);
  EXPECT_EQ(c.mcl.init, MclParams::InitMode::kTracking);
  EXPECT_DOUBLE_EQ(c.mcl.init_sigma_xy_m, 0.4);
  EXPECT_NEAR(c.mcl.init_sigma_yaw_rad, DegToRad(10), 1e-12);
  EXPECT_DOUBLE_EQ(c.mcl.filter.motion.alpha4, 0.04);
  EXPECT_DOUBLE_EQ(c.mcl.beam.sigma_m, 0.3);
  EXPECT_EQ(c.mcl.beam.max_beams, 90);
  EXPECT_DOUBLE_EQ(c.mcl.beam.alpha_rand, 0.02);
  EXPECT_FALSE(c.mcl.filter.terrain.use_imu_attitude);
  EXPECT_DOUBLE_EQ(c.mcl.filter.resample_ess_fraction, 0.7);
  EXPECT_DOUBLE_EQ(c.mcl.update_min_trans_m, 0.3);
  EXPECT_EQ(c.mcl.max_scans_per_update, 8);
  // The start pose and a seed derived from the scenario's.
  EXPECT_NEAR(c.mcl.T_world_base_init.translation().y(), 2.0, 1e-12);
  EXPECT_NE(c.mcl.filter.seed, 42u);
}

TEST(LocalizerConfigTest, GlobalWithCoagPresetAndFixedTilt) {
  const LocalizerConfig c = Parse(R"(
map: {build: {kind: elevation}}
algorithm: {tilt_deg: -3}
init: {global: {region: [0, 0, 50, 40]}}
noise: {beam: {preset: coag}}
)");
  EXPECT_EQ(c.map.kind, "elevation");
  EXPECT_EQ(c.map.source, "aerial");
  EXPECT_DOUBLE_EQ(c.map.cell_m, 0.25);
  ASSERT_TRUE(c.mcl.sensing.tilt_rad.has_value());
  EXPECT_FALSE(c.mcl.sensing.sweep.has_value());
  EXPECT_NEAR(*c.mcl.sensing.tilt_rad, DegToRad(-3), 1e-12);
  EXPECT_EQ(c.mcl.init, MclParams::InitMode::kGlobal);
  ASSERT_TRUE(c.mcl.global_region.has_value());
  EXPECT_DOUBLE_EQ(c.mcl.global_region->max_x_m, 50);
  EXPECT_DOUBLE_EQ(c.mcl.beam.alpha_rand, 0.001);
  EXPECT_DOUBLE_EQ(c.mcl.beam.sigma_m, 1.0);
}

TEST(LocalizerConfigTest, ActiveAlgorithmTakesItsActionsAndTheRobotsLaser) {
  const LocalizerConfig c = Parse(R"(
map: {build: {kind: mls}}
algorithm: {kind: active, tilts_deg: [-20, 0, 10], initial_tilt_deg: -5, gain: exact, beams_per_action: 12}
init: {tracking: {}}
)");
  EXPECT_EQ(c.algorithm, "active_mcl");
  ASSERT_EQ(c.active.tilts_rad.size(), 3u);
  EXPECT_NEAR(c.active.tilts_rad[0], DegToRad(-20), 1e-12);
  EXPECT_NEAR(c.active.tilts_rad[2], DegToRad(10), 1e-12);
  EXPECT_NEAR(c.active.initial_tilt_rad, DegToRad(-5), 1e-12);
  EXPECT_EQ(c.active.gain.mode, InformationGainParams::Mode::kExact);
  EXPECT_EQ(c.active.gain.beams_per_action, 12);
  EXPECT_EQ(c.active.laser.beams, TinyScenario().robot.laser.beams);
  const LocalizerConfig passive = Parse("map: {build: {kind: mls}}\ninit: {tracking: {}}\n");
  EXPECT_EQ(passive.algorithm, "mcl");
  EXPECT_EQ(Parse("map: {build: {kind: mls}}\nalgorithm: {kind: active}\ninit: {tracking: {}}\n").active.tilts_rad.size(),
            11u);
  EXPECT_TRUE(c.active.shared_attitude);  // the default
  EXPECT_FALSE(Parse("map: {build: {kind: mls}}\nalgorithm: {kind: active, attitude: particles}\ninit: {tracking: {}}\n")
                   .active.shared_attitude);
  EXPECT_THROW(Parse("map: {build: {kind: mls}}\nalgorithm: {kind: active, attitude: mean}\ninit: {tracking: {}}\n"),
               InputError);
}

// `update.trigger: sweep` updates once per half-sweep and then takes all of its scans unless max_scans says less.
TEST(LocalizerConfigTest, SweepTriggerTakesTheWholeSweepByDefault) {
  const LocalizerConfig sweep = Parse("map: {build: {kind: mls}}\ninit: {tracking: {}}\nupdate: {trigger: sweep}\n");
  EXPECT_EQ(sweep.mcl.update_trigger, MclParams::UpdateTrigger::kSweep);
  EXPECT_EQ(sweep.mcl.max_scans_per_update, 1000);
  const LocalizerConfig capped =
      Parse("map: {build: {kind: mls}}\ninit: {tracking: {}}\nupdate: {trigger: sweep, max_scans: 12}\n");
  EXPECT_EQ(capped.mcl.max_scans_per_update, 12);
  const LocalizerConfig motion = Parse("map: {build: {kind: mls}}\ninit: {tracking: {}}\nupdate: {trigger: motion}\n");
  EXPECT_EQ(motion.mcl.update_trigger, MclParams::UpdateTrigger::kMotion);
  EXPECT_EQ(motion.mcl.max_scans_per_update, 1);
}

TEST(LocalizerConfigTest, CoagAlgorithmUpdatesPerHalfSweepWithItsClasses) {
  const LocalizerConfig c = Parse(
      "map: {build: {kind: elevation}}\ninit: {tracking: {}}\n"
      "algorithm: {kind: coag, sweep: {from_deg: 10, to_deg: -45}, coag: {partition_deg: 3, epsilon_m: 0.2, "
      "classes: [CO, NCO]}}\n");
  EXPECT_EQ(c.algorithm, "coag");
  EXPECT_EQ(c.mcl.update_trigger, MclParams::UpdateTrigger::kSweep);
  EXPECT_EQ(c.mcl.max_scans_per_update, 1000);
  EXPECT_NEAR(c.coag.partition_rad, DegToRad(3.0), 1e-12);
  EXPECT_DOUBLE_EQ(c.coag.epsilon_m, 0.2);
  EXPECT_EQ(c.coag.use_class, (std::array<bool, 4>{true, false, true, false}));
  EXPECT_EQ(Parse("map: {build: {kind: mls}}\ninit: {tracking: {}}\n").algorithm, "mcl");
  EXPECT_EQ(c.coag.beam_point, CoagParams::BeamPoint::kRunLowest);
  EXPECT_EQ(Parse("map: {build: {kind: elevation}}\ninit: {tracking: {}}\n"
                  "algorithm: {kind: coag, sweep: {}, coag: {beam_point: nearest}}\n")
                .coag.beam_point,
            CoagParams::BeamPoint::kNearest);
  EXPECT_EQ(ParseError("map: {build: {kind: elevation}}\ninit: {tracking: {}}\n"
                       "algorithm: {kind: coag, sweep: {}, coag: {beam_point: top}}\n")
                .key(),
            "algorithm.coag.beam_point");  const LocalizerConfig strict = Parse("map: {build: {kind: elevation}}\ninit: {tracking: {}}\n"
                                       "algorithm: {kind: coag, sweep: {}, coag: {overhang_run_is_nco: true, "
                                       "min_co_run_points: 2}}\n");
  EXPECT_TRUE(strict.coag.overhang_run_is_nco);
  EXPECT_EQ(strict.coag.min_co_run_points, 2);
  EXPECT_FALSE(c.coag.overhang_run_is_nco);
  EXPECT_EQ(c.coag.min_co_run_points, 1);
  EXPECT_EQ(ParseError("map: {build: {kind: elevation}}\ninit: {tracking: {}}\n"
                       "algorithm: {kind: coag, sweep: {}, coag: {min_co_run_points: 0}}\n")
                .key(),
            "algorithm.coag.min_co_run_points");
  EXPECT_EQ(ParseError("map: {build: {kind: elevation}}\ninit: {tracking: {}}\n"
                       "algorithm: {kind: coag, sweep: {}, coag: {overhang_run_is_nco: maybe}}\n")
                .key(),
            "algorithm.coag.overhang_run_is_nco");
  // The beam-path and PCO-rise tests (session 10): off by default, keys parsed, bad values and unknown keys refused.
  EXPECT_FALSE(c.coag.under_surface_is_nco);
  EXPECT_DOUBLE_EQ(c.coag.min_pco_rise_deg, 0.0);
  const LocalizerConfig path = Parse("map: {build: {kind: elevation}}\ninit: {tracking: {}}\n"
                                     "algorithm: {kind: coag, sweep: {}, coag: {under_surface_is_nco: true, "
                                     "under_surface_cell_m: 0.25, under_surface_clearance_m: 0.3, "
                                     "under_surface_end_margin_m: 1.0, under_surface_radius_m: 12, under_surface_spread_m: 1, "
                                     "min_pco_rise_deg: 0.5}}\n");
  EXPECT_TRUE(path.coag.under_surface_is_nco);
  EXPECT_DOUBLE_EQ(path.coag.under_surface_cell_m, 0.25);
  EXPECT_DOUBLE_EQ(path.coag.under_surface_clearance_m, 0.3);
  EXPECT_DOUBLE_EQ(path.coag.under_surface_end_margin_m, 1.0);
  EXPECT_DOUBLE_EQ(path.coag.under_surface_radius_m, 12.0);
  EXPECT_DOUBLE_EQ(path.coag.under_surface_spread_m, 1.0);
  EXPECT_DOUBLE_EQ(path.coag.min_pco_rise_deg, 0.5);
  for (const char* bad : {"under_surface_cell_m: 0", "under_surface_clearance_m: -1", "under_surface_end_margin_m: -0.5",
                          "under_surface_radius_m: 500", "under_surface_spread_m: 11", "min_pco_rise_deg: -1",
                          "under_surface_is_nco: perhaps"}) {
    const std::string key = std::string(bad).substr(0, std::string(bad).find(':'));
    EXPECT_EQ(ParseError(std::string("map: {build: {kind: elevation}}\ninit: {tracking: {}}\n"
                                     "algorithm: {kind: coag, sweep: {}, coag: {") +
                         bad + "}}\n")
                  .key(),
              "algorithm.coag." + key)
        << bad;
  }
  EXPECT_EQ(ParseError("map: {build: {kind: elevation}}\ninit: {tracking: {}}\n"
                       "algorithm: {kind: coag, sweep: {}, coag: {under_surface_nco: true}}\n")
                .key(),
            "algorithm.coag.under_surface_nco");
}

TEST(LocalizerConfigTest, AerialMapWidensTheDrivableTestByItsNoise) {
  const LocalizerConfig exact = Parse("map: {build: {kind: mls}}\ninit: {global: {}}\n");
  const LocalizerConfig aerial = Parse("map: {build: {kind: elevation, source: aerial}}\ninit: {global: {}}\n");
  ASSERT_TRUE(exact.mcl.filter.drivable && aerial.mcl.filter.drivable);
  EXPECT_DOUBLE_EQ(aerial.mcl.filter.drivable->max_step_m, 3.0 * AerialSurveyParams{}.height_noise_sigma_m);
  EXPECT_GT(aerial.mcl.filter.drivable->max_slope_rad, exact.mcl.filter.drivable->max_slope_rad);
  EXPECT_DOUBLE_EQ(kAerialHeightNoiseSigmaM, AerialSurveyParams{}.height_noise_sigma_m);
}

TEST(LocalizerConfigTest, ConvergedSection) {
  const LocalizerConfig c = Parse(R"(
map: {build: {kind: mls}}
init: {global: {}}
noise: {beam: {sigma_m: 0.5, log_likelihood_scale: 0.1}}
converged: {max_spread_m: 0.4, beam: {sigma_m: 0.25, max_beams: 50}}
threads: 1
)");
  ASSERT_TRUE(c.mcl.converged.has_value());
  EXPECT_DOUBLE_EQ(c.mcl.converged->max_spread_m, 0.4);
  EXPECT_DOUBLE_EQ(c.mcl.converged->beam.sigma_m, 0.25);
  EXPECT_EQ(c.mcl.converged->beam.max_beams, 50);
  // Not inherited from the global model: the converged one starts from the tracking defaults.
  EXPECT_DOUBLE_EQ(c.mcl.converged->beam.log_likelihood_scale, 1.0);
  EXPECT_EQ(c.mcl.converged->beam.threads, 1);
  EXPECT_FALSE(Parse("map: {build: {kind: mls}}\ninit: {global: {}}\n").mcl.converged.has_value());
}

TEST(LocalizerConfigTest, FieldStartSection) {
  const LocalizerConfig c = Parse(R"(
map: {build: {kind: mls}}
init: {global: {}}
field_start: {max_spread_m: 3, max_updates: 4, sigma_m: 0.4, max_beams: 30, log_likelihood_scale: 0.2,
              resolution_m: 0.25, truncation_m: 1.5}
threads: 1
)");
  ASSERT_TRUE(c.mcl.field_start.has_value());
  EXPECT_DOUBLE_EQ(c.mcl.field_start->max_spread_m, 3.0);
  EXPECT_EQ(c.mcl.field_start->max_updates, 4);
  EXPECT_DOUBLE_EQ(c.mcl.field_start->model.sigma_m, 0.4);
  EXPECT_EQ(c.mcl.field_start->model.max_beams, 30);
  EXPECT_DOUBLE_EQ(c.mcl.field_start->model.log_likelihood_scale, 0.2);
  EXPECT_DOUBLE_EQ(c.mcl.field_start->model.field.resolution_m, 0.25);
  EXPECT_DOUBLE_EQ(c.mcl.field_start->model.field.truncation_m, 1.5);
  EXPECT_EQ(c.mcl.field_start->model.threads, 1);
  EXPECT_FALSE(Parse("map: {build: {kind: mls}}\ninit: {global: {}}\n").mcl.field_start.has_value());
  struct Case {
    std::string yaml, key_part;
    int line;
  };
  const Case cases[] = {
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nfield_start: {}\n", "field_start", 3},
      {"map: {build: {kind: mls}}\ninit: {global: {}}\nfield_start: {max_updates: 0}\n", "max_updates", 3},
      {"map: {build: {kind: mls}}\ninit: {global: {}}\nfield_start: {sigma_m: 0}\n", "sigma_m", 3},
      {"map: {build: {kind: mls}}\ninit: {global: {}}\nfield_start: {alpha_rand: 0}\n", "alpha_rand", 3},
      {"map: {build: {kind: mls}}\ninit: {global: {}}\nfield_start: {resolution_m: 0.2, truncation_m: 0.1}\n",
       "truncation_m", 3},
      {"map: {build: {kind: mls}}\ninit: {global: {}}\nfield_start: {spread: 1}\n", "spread", 3},
  };
  for (const Case& k : cases) {
    const InputError e = ParseError(k.yaml);
    EXPECT_EQ(e.line(), k.line) << k.yaml << e.what();
    EXPECT_NE(e.key().find(k.key_part), std::string::npos) << k.yaml << " -> " << e.what();
  }
}

TEST(LocalizerConfigTest, FieldModelForTheWholeRun) {
  const LocalizerConfig c = Parse(R"(
map: {build: {kind: mls}}
init: {tracking: {}}
noise: {field: {sigma_m: 0.25, alpha_hit: 0.8, alpha_rand: 0.2, max_beams: 90, log_likelihood_scale: 0.5,
                resolution_m: 0.25, truncation_m: 1.5}}
update: {min_beams: 80}
threads: 1
)");
  ASSERT_TRUE(c.mcl.field.has_value());
  EXPECT_DOUBLE_EQ(c.mcl.field->sigma_m, 0.25);
  EXPECT_DOUBLE_EQ(c.mcl.field->alpha_hit, 0.8);
  EXPECT_DOUBLE_EQ(c.mcl.field->alpha_rand, 0.2);
  EXPECT_EQ(c.mcl.field->max_beams, 90);
  EXPECT_DOUBLE_EQ(c.mcl.field->log_likelihood_scale, 0.5);
  EXPECT_DOUBLE_EQ(c.mcl.field->field.resolution_m, 0.25);
  EXPECT_DOUBLE_EQ(c.mcl.field->field.truncation_m, 1.5);
  EXPECT_EQ(c.mcl.field->threads, 1);
  EXPECT_EQ(c.mcl.min_beams_per_update, 80);  // within the field model's budget, above the beam model's 60
  EXPECT_FALSE(Parse("map: {build: {kind: mls}}\ninit: {tracking: {}}\n").mcl.field.has_value());
  EXPECT_TRUE(Parse("map: {build: {kind: mls}}\ninit: {global: {}}\nnoise: {field: {}}\nrecovery: {}\n").mcl.field);
  struct Case {
    std::string yaml, key_part;
    int line;
  };
  const std::string head = "map: {build: {kind: mls}}\ninit: {tracking: {}}\n";
  const std::string global = "map: {build: {kind: mls}}\ninit: {global: {}}\n";
  const Case cases[] = {
      {head + "noise: {field: {sigma_m: 0}}\n", "sigma_m", 3},
      {head + "noise: {field: {alpha_rand: 0}}\n", "alpha_rand", 3},
      {head + "noise: {field: {max_beams: -1}}\n", "max_beams", 3},
      {head + "noise: {field: {min_range_m: 50, max_range_m: 40}}\n", "min_range_m", 3},
      {head + "noise: {field: {resolution_m: 0.2, truncation_m: 0.1}}\n", "truncation_m", 3},
      {head + "noise: {field: {sigma: 0.2}}\n", "sigma", 3},
      {head + "noise: {beam: {}, field: {}}\n", "field", 3},
      {"map: {build: {kind: mls}}\nalgorithm: {kind: active}\ninit: {tracking: {}}\nnoise: {field: {}}\n", "field", 4},
      {head + "noise: {field: {max_beams: 20}}\nupdate: {min_beams: 30}\n", "min_beams", 4},
      {global + "noise: {field: {}}\nfield_start: {}\n", "field_start", 4},
      {global + "noise: {field: {}}\nconverged: {}\n", "converged", 4},
      {global + "noise: {field: {}}\nrecovery: {beam: {}}\n", "beam", 4},
  };
  for (const Case& k : cases) {
    const InputError e = ParseError(k.yaml);
    EXPECT_EQ(e.line(), k.line) << k.yaml << e.what();
    EXPECT_NE(e.key().find(k.key_part), std::string::npos) << k.yaml << " -> " << e.what();
  }
}

TEST(LocalizerConfigTest, AnnealSection) {
  EXPECT_FALSE(Parse("map: {build: {kind: mls}}\ninit: {global: {}}\n").mcl.filter.anneal.enabled);
  const LocalizerConfig c = Parse(R"(
map: {build: {kind: mls}}
init: {global: {}}
anneal: {min_gain: 0.1, max_gain: 10, ess_fraction: 0.25}
)");
  EXPECT_TRUE(c.mcl.filter.anneal.enabled);
  EXPECT_DOUBLE_EQ(c.mcl.filter.anneal.min_gain, 0.1);
  EXPECT_DOUBLE_EQ(c.mcl.filter.anneal.max_gain, 10.0);
  EXPECT_DOUBLE_EQ(c.mcl.filter.anneal.ess_fraction, 0.25);
  EXPECT_THROW(Parse("map: {build: {kind: mls}}\ninit: {global: {}}\nanneal: {min_gain: 2, max_gain: 1}\n"),
               InputError);
  EXPECT_THROW(Parse("map: {build: {kind: mls}}\ninit: {global: {}}\nanneal: {gain: 2}\n"), InputError);
}

TEST(LocalizerConfigTest, RecoverySection) {
  EXPECT_FALSE(Parse("map: {build: {kind: mls}}\ninit: {tracking: {}}\n").mcl.recovery.has_value());
  EXPECT_FALSE(Parse("map: {build: {kind: mls}}\ninit: {tracking: {}}\nrecovery: {enabled: false}\n").mcl.recovery);
  const LocalizerConfig c = Parse(R"(
map: {build: {kind: mls}}
init: {tracking: {}}
noise: {beam: {max_beams: 40}}
recovery:
  particles: 7000
  radius_m: 20
  beam: {sigma_m: 0.5, log_likelihood_scale: 0.1}
  anneal: {min_gain: 0.2, max_gain: 5, ess_fraction: 0.4}
  max_spread_m: 0.6
  max_updates: 30
  retry_after_updates: 4
)");
  ASSERT_TRUE(c.mcl.recovery.has_value());
  const KidnapRecovery& k = *c.mcl.recovery;
  EXPECT_EQ(k.particles, 7000);
  EXPECT_FALSE(k.region.has_value());
  EXPECT_DOUBLE_EQ(k.radius_m.value_or(0), 20.0);
  ASSERT_TRUE(k.beam.has_value());
  EXPECT_DOUBLE_EQ(k.beam->sigma_m, 0.5);
  EXPECT_EQ(k.beam->max_beams, 40);  // starts from noise.beam
  EXPECT_TRUE(k.anneal.enabled);
  EXPECT_DOUBLE_EQ(k.anneal.min_gain, 0.2);
  EXPECT_DOUBLE_EQ(k.max_spread_m, 0.6);
  EXPECT_EQ(k.max_updates, 30);
  EXPECT_EQ(k.retry_after_updates, 4);
  const char* head = "map: {build: {kind: mls}}\ninit: {tracking: {}}\n";
  for (const char* bad : {"recovery: {particles: 0}\n", "recovery: {particles: 1.5}\n", "recovery: {radius_m: -3}\n",
                          "recovery: {region: [0, 0, 1, 1], radius_m: 3}\n", "recovery: {region: [5, 0, 1, 1]}\n",
                          "recovery: {max_updates: 0}\n", "recovery: {retry_after_updates: -1}\n",
                          "recovery: {max_spread_m: 0}\n", "recovery: {anneal: {min_gain: 2, max_gain: 1}}\n",
                          "recovery: {particle: 10}\n", "recovery: {beam: {sigma_m: -1}}\n"}) {
    const InputError e = ParseError(std::string(head) + bad);
    EXPECT_EQ(e.line(), 3) << bad << ": " << e.what();
  }
}

TEST(LocalizerConfigTest, MapOfAnotherWorld) {
  // A world name resolves in <data>/worlds/; without `world:` the map is the scenario's own world's.
  const LocalizerConfig c = Parse("map: {build: {kind: mls, world: sym_hall}}\ninit: {tracking: {}}\n");
  EXPECT_EQ(c.map.world_file, std::filesystem::path(SIMLOC_DATA_DIR) / "worlds" / "sym_hall.yaml");
  EXPECT_TRUE(Parse("map: {build: {kind: mls}}\ninit: {tracking: {}}\n").map.world_file.empty());
  const InputError e = ParseError("map:\n  build: {kind: mls, world: atlantis}\ninit: {tracking: {}}\n");
  EXPECT_EQ(e.key(), "map.build.world");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(e.reason().find("atlantis"), std::string::npos) << e.what();
}

TEST(LocalizerConfigTest, MapFromAMappingRunsScans) {
  // The mapping scenario resolves in <data>/scenarios/; the map is of its world, built from its run's scans.
  const LocalizerConfig c =
      Parse("map: {build: {kind: mls, source: scans, scenario: campus_loop}}\ninit: {tracking: {}}\n");
  EXPECT_EQ(c.map.source, "scans");
  EXPECT_EQ(c.map.mapping_scenario_file, std::filesystem::path(SIMLOC_DATA_DIR) / "scenarios" / "campus_loop.yaml");
  EXPECT_TRUE(Parse("map: {build: {kind: mls}}\ninit: {tracking: {}}\n").map.mapping_scenario_file.empty());
  struct Case {
    std::string build, key_part, reason_part;
  };
  const Case cases[] = {
      {"{kind: mls, source: scans}", "source", "scenario"},                                      // no mapping run
      {"{kind: mls, source: scans, scenario: atlantis}", "scenario", "atlantis"},                // unknown
      {"{kind: mls, source: geometry, scenario: campus_loop}", "scenario", "source: scans"},     // wrong source
      {"{kind: elevation, source: scans, scenario: campus_loop}", "source", "kind: mls"},        // not MLS
      {"{kind: mls, source: scans, scenario: campus_loop, world: sym_hall}", "world", "world"},  // two worlds
  };
  for (const Case& k : cases) {
    const std::string yaml = "map:\n  build: " + k.build + "\ninit: {tracking: {}}\n";
    const InputError e = ParseError(yaml);
    EXPECT_EQ(e.line(), 2) << yaml << e.what();
    EXPECT_NE(e.key().find(k.key_part), std::string::npos) << yaml << " -> " << e.what();
    EXPECT_NE(e.reason().find(k.reason_part), std::string::npos) << yaml << " -> " << e.what();
  }
}

TEST(LocalizerConfigTest, BadInputNamesFileLineAndKey) {
  struct Case {
    std::string yaml, key_part;
    int line;
  };
  const Case cases[] = {
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nparticle: 10\n", "particle", 3},
      {"map: {build: {kind: mls}}\ninit: {tracking: {sigma_xy_m: -1}}\n", "sigma_xy_m", 2},
      {"map: {build: {kind: octree}}\ninit: {tracking: {}}\n", "kind", 1},
      {"map: {build: {kind: mls}}\ninit: {tracking: {}, global: {}}\n", "init", 2},
      {"map: {build: {kind: mls}, file: x.slmap}\ninit: {tracking: {}}\n", "map", 1},
      {"map: {file: /nonexistent/map.slmap}\ninit: {tracking: {}}\n", "file", 1},
      {"map: {build: {kind: mls}}\ninit: {global: {region: [5, 0, 1, 1]}}\n", "region", 2},
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nparticles: 0\n", "particles", 3},
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nparticles: many\n", "particles", 3},
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nnoise: {beam: {alpha_rand: 0, alpha_max: 0}}\n", "alpha_rand", 3},
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nalgorithm: {kind: activ}\n", "kind", 3},
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nalgorithm: {kind: active, gain: slow}\n", "gain", 3},
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nalgorithm: {kind: active, tilts_deg: []}\n", "tilts_deg", 3},
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nalgorithm: {kind: active, tilts_deg: [0, -60]}\n", "tilts_deg", 3},
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nalgorithm: {kind: active, beams_per_action: 0}\n",
       "beams_per_action", 3},
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nalgorithm: {kind: active, tilt_deg: 3}\n", "tilt_deg", 3},
      {"map: {build: {kind: mls, cell_m: 0}}\ninit: {tracking: {}}\n", "cell_m", 1},
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nupdate: {max_scans: 0}\n", "max_scans", 3},
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nconverged: {max_spread_m: 0}\n", "max_spread_m", 3},
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nconverged: {beam: {sigma_m: -1}}\n", "sigma_m", 3},
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nconverged: {spread: 1}\n", "spread", 3},
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nupdate: {max_scans: 2.5}\n", "max_scans", 3},
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nupdate: {trigger: sometimes}\n", "trigger", 3},
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nupdate: {trigger: sweep, max_scans: 1}\n", "max_scans", 3},
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nnoise: {beam: {truncate_sigmas: -1}}\n", "truncate_sigmas", 3},
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nalgorithm: {kind: coag, tilt_deg: 0}\n", "algorithm", 3},
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nalgorithm: {kind: coag, sweep: {}, coag: {classes: [XX]}}\n",
       "classes", 3},
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nalgorithm: {kind: coag, sweep: {}, coag: {classes: []}}\n",
       "classes", 3},
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nalgorithm: {kind: coag, sweep: {}, coag: {epsilon_m: 0}}\n",
       "epsilon_m", 3},
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nalgorithm: {kind: coag, sweep: {}, coag: {alpha: 2}}\n",
       "alpha", 3},
      {"map: {build: {kind: mls}}\ninit: {tracking: {}}\nalgorithm: {kind: coag, sweep: {}}\nupdate: {trigger: motion}\n",
       "trigger", 4},
  };
  for (const Case& c : cases) {
    const InputError e = ParseError(c.yaml);
    EXPECT_EQ(e.file(), "loc.yaml") << c.yaml;
    EXPECT_EQ(e.line(), c.line) << c.yaml << e.what();
    EXPECT_NE(e.key().find(c.key_part), std::string::npos) << c.yaml << " -> " << e.what();
  }
}

TEST(LocalizerConfigTest, Expectations) {
  const YamlReader r = YamlReader::LoadString(
      "position_error_mean_m: {max: 0.3}\nconverged_within_updates: {max: 20}\nglobal_success: {equals: true}\n"
      "convergence_rate_final: {min: 0.9}\n",
      "e.yaml");
  const auto e = ParseExpectations(r);
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[0].metric, "position_error_mean_m");
  EXPECT_EQ(e[0].op, Expectation::Op::kMax);
  EXPECT_DOUBLE_EQ(e[0].value, 0.3);
  EXPECT_EQ(e[0].line, 1);
  EXPECT_EQ(e[2].op, Expectation::Op::kEquals);
  EXPECT_TRUE(e[2].equals_value);
  EXPECT_EQ(e[3].op, Expectation::Op::kMin);
  for (const char* bad : {"position_error_mean: {max: 1}\n", "position_error_mean_m: {max: 1, min: 0}\n",
                          "global_success: {max: 1}\n", "yaw_error_mean_deg: 2\n",
                          "position_error_mean_m: {max: 0.3, maxx: 1}\n"}) {
    EXPECT_THROW(ParseExpectations(YamlReader::LoadString(bad, "e.yaml")), InputError) << bad;
  }
}

}  // namespace
}  // namespace simloc::sim
