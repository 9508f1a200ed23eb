// Scene files: every class of bad input is an error naming file, key, value and range; resolved
// scenes round-trip; runs are deterministic; a short silo discharges steadily.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "exitflow/bunker.hpp"
#include "exitflow/contacts.hpp"
#include "exitflow/distance_forces.hpp"
#include "exitflow/driving.hpp"
#include "exitflow/integrate.hpp"
#include "exitflow/run.hpp"
#include "helpers.hpp"

using namespace exitflow;

namespace {

// The error message of parsing `yaml` (with overrides), or "" when it parses.
std::string error_of(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  try {
    const Params p = parse_scene(yaml, "bad.yaml", sets);
    World w(p);  // some checks (fit of the population, dt limit) need the built scene
    return "";
  } catch (const SceneError& e) {
    return e.what();
  }
}

void expect_error(const std::string& yaml, const std::vector<std::string>& parts,
                  const std::vector<std::string>& sets = {}) {
  const std::string msg = error_of(yaml, sets);
  ASSERT_FALSE(msg.empty()) << yaml;
  for (const auto& part : parts) EXPECT_NE(msg.find(part), std::string::npos) << "'" << part << "' not in: " << msg;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const char* kSmallSilo = R"(
kind: bunker
particles: {count: 150, diameter: 0.36}
bunker: {width: 5.0, height: 9.0, exit_width: 1.8, settle_time: 1.0}
measure: {transient: 3.0, window: 8.0, blocks: 4}
)";

}  // namespace

TEST(SceneValidation, UnknownKeys) {
  expect_error("contact: {k_nn: 1}\n", {"bad.yaml", "contact.k_nn", "unknown key", "k_n"});
  expect_error("contakt: {k_n: 1}\n", {"bad.yaml", "contakt", "unknown key", "contact"});
  expect_error("kind: explicit\nbodies: [{x: 0, z: 1}]\n", {"bodies[0].z", "unknown key"});
}

TEST(SceneValidation, WrongTypes) {
  expect_error("contact: {k_n: stiff}\n", {"bad.yaml", "contact.k_n", "stiff", "must be a number"});
  expect_error("contact: {clamp_normal: 3}\n", {"contact.clamp_normal", "true or false"});
  expect_error("particles: {count: 10.5}\n", {"particles.count", "whole number"});
  expect_error("contact: 5\n", {"contact", "must be a map"});
  expect_error("measure: {force_times: 3}\n", {"measure.force_times", "list"});
}

TEST(SceneValidation, OutOfRangeValuesNameTheRange) {
  expect_error("contact: {k_n: -5}\n", {"bad.yaml", "contact.k_n = -5", "(0, inf) N/m"});
  expect_error("contact: {mu: 11}\n", {"contact.mu = 11", "[0, 10]"});
  expect_error("particles: {aspect_ratio: 0.5}\n", {"particles.aspect_ratio = 0.5", "[1, 20]"});
  expect_error("bunker: {hopper_angle: 80}\n", {"bunker.hopper_angle = 80", "[0, 80)"});
  expect_error("measure: {force_times: [1, -2]}\n", {"measure.force_times[1] = -2"});
  expect_error("model: walker\n", {"model = walker", "granular, pedestrian"});
}

// Every kind of name comes from one registry (registry.hpp): the scene reader refuses a name that is
// not in it and lists the registry's names, and every registered name is accepted and dispatched.
TEST(SceneValidation, NamesComeFromTheRegistries) {
  const auto joined = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  };
  expect_error("kind: room\n", {"kind = room", joined(scene_kinds().names())});
  expect_error("model: walker\n", {"model = walker", joined(models().names())});
  expect_error("contact: {law: hertz}\n", {"contact.law = hertz", joined(contact_laws().names())});
  expect_error("integration: {scheme: rk4}\n", {"integration.scheme = rk4", joined(schemes().names())});
  expect_error("forces: [social, magnetic]\n", {"forces[1] = magnetic", joined(distance_forces().names())});
  expect_error("forces: [social, social]\n", {"forces[1] = social", "named twice"});
  for (const auto& m : models().names())
    for (const auto& law : contact_laws().names())
      for (const auto& sc : schemes().names()) {
        const Params p = parse_scene(fmt::format("kind: explicit\nmodel: {}\ncontact: {{law: {}}}\n"
                                                 "integration: {{scheme: {}}}\nbodies: [{{x: 0, y: 1}}]\n",
                                                 m, law, sc),
                                     "ok.yaml");
        World w(p);
        w.step();
        EXPECT_EQ(std::string(w.contact_law().name()), law);
      }
  // The dispatch refuses unknown names too (a Params built in code, not read from a file).
  EXPECT_THROW(make_integrator("rk4", Bodies{}), std::invalid_argument);
  ContactParams cp;
  cp.law = "hertz";
  EXPECT_THROW(make_contact_law(cp), std::invalid_argument);
}

// exitflow show --json: every key once, with a meaning, a default and what is allowed.
TEST(SceneFiles, EveryKeyIsDescribed) {
  Params p;
  p.contact.coefficients["k_n"] = 2e6;
  const nlohmann::json d = describe_parameters(p);
  std::set<std::string> keys;
  for (const auto& e : d) {
    EXPECT_TRUE(keys.insert(e["key"].get<std::string>()).second) << e["key"];
    EXPECT_FALSE(e["doc"].get<std::string>().empty()) << e["key"];
    EXPECT_FALSE(e["allowed"].get<std::string>().empty()) << e["key"];
    if (e["key"] == "contact.k_n") {
      EXPECT_EQ(e["value"], 2e6);
      EXPECT_EQ(e["default"], 1e6);
      EXPECT_EQ(e["allowed"], "(0, inf) N/m");
    }
  }
  EXPECT_GT(keys.size(), 50u);
  EXPECT_TRUE(keys.count("contact.law") && keys.count("forces") && keys.count("social.range"));
}

// Holes a new user found: an empty file ran the whole default scene without a word, and a negative
// seed was reported as 1.8446744073709552e+19.
TEST(SceneValidation, EmptyFilesAndSeedsAreClearErrors) {
  expect_error("", {"bad.yaml", "sets no key", "kind: bunker"});
  expect_error("# only a comment\n", {"bad.yaml", "sets no key"});
  expect_error("{}\n", {"bad.yaml", "sets no key"});
  expect_error("seed: -1\n", {"seed = -1", "must be a whole number in [0, 18446744073709551615]"});
  expect_error("seed: 1.5\n", {"seed = 1.5", "whole number"});
  expect_error("seed: 18446744073709551616\n", {"seed = 18446744073709551616", "[0, 18446744073709551615]"});
  expect_error("kind: bunker\n", {"seed = -3", "whole number"}, {"seed=-3"});
  // Seeds are read exactly, also above 2^53.
  EXPECT_EQ(parse_scene("seed: 18446744073709551615\n", "ok.yaml").seed, 18446744073709551615ULL);
  EXPECT_EQ(parse_scene("seed: 9007199254740993\n", "ok.yaml").seed, 9007199254740993ULL);
}

TEST(SceneValidation, CrossFieldRules) {
  expect_error("bunker: {width: 3, exit_width: 4}\n", {"bunker.exit_width = 4", "(0, bunker.width = 3)"});
  expect_error("particles: {diameter_min: 0.4, diameter_max: 0.2}\n", {"particles.diameter_max = 0.2"});
  expect_error("particles: {count: 5000}\nbunker: {width: 4, height: 5, exit_width: 1}\n",
               {"bunker.height = 5", "too low", "5000"});
  expect_error("kind: explicit\n", {"bodies", "at least one body"});
}

// contact.restitution is given instead of contact.gamma_n (Key::instead_of): both in one place is an
// error naming the file and both keys; a --set of one replaces the other where the file gives it; a
// null unsets it; the resolved scene has the one in use and reads back the same. The targets outside
// [0, 1], and the combinations it has no meaning in, are errors with the allowed values.
TEST(SceneValidation, RestitutionIsGivenInsteadOfGammaN) {
  expect_error("contact: {gamma_n: 40, restitution: 0.3}\n", {"bad.yaml", "contact.restitution = 0.3", "contact.gamma_n"});
  expect_error("kind: bunker\n", {"bad.yaml (with --set)", "contact.restitution = 0.3", "contact.gamma_n"},
               {"contact.restitution=0.3", "contact.gamma_n=50"});
  for (const char* bad : {"-0.1", "1.5", ".nan", "-.inf"})
    expect_error(fmt::format("contact: {{restitution: {}}}\n", bad), {"contact.restitution", "must be in [0, 1]"});
  expect_error("contact: {restitution: 0.1, clamp_normal: true}\n",
               {"contact.restitution = 0.1", "must be in (0.135335, 1] with contact.clamp_normal: true"});
  expect_error("contact: {restitution: 0, clamp_normal: true}\n", {"contact.restitution = 0", "(0.135335, 1]"});
  expect_error("contact: {restitution: 0.3, law: hertz_mindlin}\n",
               {"contact.restitution = 0.3", "spring_dashpot only", "contact.hertz_gamma_n"});
  expect_error("contact: {restitution: 0.3, law: helbing}\n", {"contact.restitution = 0.3", "spring_dashpot only"});
  expect_error("contact: {restitution: 0.3, damping_mass: particle}\n",
               {"contact.restitution = 0.3", "contact.damping_mass: reduced"});
  expect_error("contact: {damping_mass: mean}\n", {"contact.damping_mass = mean", "reduced, particle"});
  expect_error("contact: {damping_mass: particle, law: helbing}\n", {"contact.damping_mass = particle", "helbing"});
  // The ends are allowed: 1 (no damping), 0 (critical damping); clamped, 0.14.
  for (const char* ok : {"{restitution: 1}", "{restitution: 0}", "{restitution: 0.14, clamp_normal: true}"})
    EXPECT_EQ(error_of(fmt::format("contact: {}\n", ok)), "") << ok;
  // A --set of one replaces the file's other, either way; a null unsets it (the file's gamma_n then).
  const std::string with_gamma = "contact: {gamma_n: 50}\n", with_e = "contact: {restitution: 0.3}\n";
  const auto e_of = [](const Params& p) { return p.contact.coefficients.at("restitution"); };
  EXPECT_EQ(e_of(parse_scene(with_gamma, "a.yaml", {"contact.restitution=0.5"})), 0.5);
  const Params back = parse_scene(with_e, "a.yaml", {"contact.gamma_n=20"});
  EXPECT_TRUE(std::isnan(e_of(back)));
  EXPECT_EQ(back.contact.coefficients.at("gamma_n"), 20.0);
  const Params unset = parse_scene(with_gamma, "a.yaml", {"contact.restitution=null"});
  EXPECT_TRUE(std::isnan(e_of(unset)));
  EXPECT_EQ(unset.contact.coefficients.at("gamma_n"), 50.0);
  // The resolved scene: the key in use, not the other; it reads back the same.
  for (const Params& p : {parse_scene(with_e, "a.yaml"), parse_scene(with_gamma, "a.yaml")}) {
    const std::string text = to_yaml(p);
    const bool by_e = !std::isnan(e_of(p));
    EXPECT_EQ(text.find("  restitution:") != std::string::npos, by_e) << text;
    EXPECT_EQ(text.find("  gamma_n:") != std::string::npos, !by_e) << text;
    EXPECT_EQ(to_yaml(parse_scene(text, "b.yaml")), text);
  }
}

TEST(SceneValidation, PolygonShapes) {
  expect_error("particles: {sides: 2}\n", {"particles.sides = 2", "[3, 64]"});
  expect_error("particles: {sides: 4, aspect_ratio: 2}\n", {"particles.aspect_ratio = 2", "must be 1 for a polygon"});
  expect_error("particles: {sides: 4, rounding: 0}\n", {"particles.rounding = 0", "(0, 1]"});
  expect_error("kind: explicit\nbodies: [{x: 0, sides: 1}]\n", {"bodies[0].sides = 1"});
}

TEST(SceneValidation, TimeStepAboveTheStabilityLimitIsRefusedWithTheLimit) {
  expect_error("integration: {dt: 0.05}\n", {"integration.dt = 0.05", "stability limit", "must be <="});
}

TEST(SceneValidation, OverridesAreCheckedAndNamed) {
  expect_error("", {"--set", "contact.mu = -1"}, {"contact.mu=-1"});
  expect_error("", {"--set", "must look like key.path=value"}, {"contact.mu"});
  const Params p = parse_scene("contact: {mu: 0.3}\n", "ok.yaml", {"contact.mu=0.5", "bunker.exit_width=3"});
  EXPECT_DOUBLE_EQ(p.contact.mu, 0.5);
  EXPECT_DOUBLE_EQ(p.bunker.exit_width, 3.0);
}

TEST(SceneFiles, ResolvedSceneRoundTrips) {
  const Params p = parse_scene(kSmallSilo, "a.yaml", {"contact.mu=0.25", "driving.v0=.inf"});
  const std::string text = to_yaml(p);
  const Params q = parse_scene(text, "b.yaml");
  EXPECT_EQ(to_yaml(q), text);
  EXPECT_TRUE(std::isinf(q.driving.v0));
  EXPECT_EQ(sha256_hex(text), sha256_hex(to_yaml(q)));
}

TEST(SceneFiles, ExampleScenesLoad) {
  for (const auto& entry : std::filesystem::directory_iterator("scenes")) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(World w(load_scene(entry.path().string()))) << entry.path();
  }
}

TEST(Run, DeterministicOutputsAndASteadyDischarge) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "exitflow_test_run";
  fs::remove_all(dir);
  Params p = parse_scene(kSmallSilo, "silo.yaml");
  p.measure.force_times = {5.0};
  for (const char* name : {"a", "b"}) run_scene(p, {(dir / name).string(), false});
  for (const char* f : {"exits.csv", "scene.yaml", "forces_0.csv", "particle_forces_0.csv"})
    EXPECT_EQ(slurp((dir / "a" / f).string()), slurp((dir / "b" / f).string())) << f;
  auto ja = nlohmann::json::parse(slurp((dir / "a" / "summary.json").string()));
  auto jb = nlohmann::json::parse(slurp((dir / "b" / "summary.json").string()));
  for (const char* wall : {"wall_seconds", "particle_steps_per_second", "stage_seconds"}) {
    ja.erase(wall);
    jb.erase(wall);
  }
  EXPECT_EQ(ja, jb);
  // The discharge is steady: every block of the window saw particles leave at a similar rate.
  EXPECT_EQ(ja["status"], "ok");
  EXPECT_FALSE(ja["clogged"].get<bool>());
  EXPECT_GT(ja["flow_rate"].get<double>(), 1.0);
  for (double q : ja["block_rates"]) EXPECT_GT(q, 0.4 * ja["flow_rate"].get<double>());
  EXPECT_LT(ja["flow_rate_stderr"].get<double>(), 0.3 * ja["flow_rate"].get<double>());
  EXPECT_EQ(ja["particles"], 150);
  EXPECT_FALSE(fs::exists(dir / "a" / "summary.json.tmp"));
  // A different seed gives a different run.
  p.seed = 2;
  run_scene(p, {(dir / "c").string(), false});
  EXPECT_NE(slurp((dir / "a" / "exits.csv").string()), slurp((dir / "c" / "exits.csv").string()));
  fs::remove_all(dir);
}

// Without re-injection a bunker run is an evacuation: it ends when the last particle has left, and
// summary.json gives the time that took (after the exit opened).
TEST(Run, EvacuationEndsWhenTheLastParticleHasLeft) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "exitflow_test_evacuation";
  fs::remove_all(dir);
  Params p = parse_scene(kSmallSilo, "evac.yaml", {"model=pedestrian", "particles.count=30", "bunker.reinject=false",
                                                   "bunker.exit_width=2.5", "particles.fixed_rotation=true",
                                                   "measure.window=200"});
  const RunResult r = run_scene(p, {dir.string(), false});
  EXPECT_EQ(r.status, RunStatus::ok);
  EXPECT_EQ(r.summary["exits"], 30);
  const double last = r.summary["sim_time"].get<double>();
  EXPECT_NEAR(r.summary["evacuation_time"].get<double>(), last - p.bunker.settle_time, 1e-9);
  EXPECT_LT(last, 1.0 + 3.0 + 200.0 - 1.0);  // it stopped early
  // With re-injection there is no evacuation time.
  const RunResult steady = run_scene(parse_scene(kSmallSilo, "steady.yaml", {"measure.window=2"}), {dir.string(), false});
  EXPECT_FALSE(steady.summary.contains("evacuation_time"));
  fs::remove_all(dir);
}

TEST(Run, NarrowExitClogsAndIsReported) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "exitflow_test_clog";
  fs::remove_all(dir);
  // D = 1.5 d with friction: an arch forms at once; the run stops early instead of running to t_end.
  Params p = parse_scene(kSmallSilo, "clog.yaml", {"bunker.exit_width=0.54", "measure.clog_time=2.0",
                                                   "measure.window=60"});
  const RunResult r = run_scene(p, {dir.string(), false});
  const auto j = nlohmann::json::parse(slurp((dir / "summary.json").string()));
  EXPECT_EQ(r.status, RunStatus::clogged);
  EXPECT_EQ(r.summary, j);  // the result is what was written
  EXPECT_TRUE(j["clogged"].get<bool>());
  EXPECT_EQ(j["status"], "clogged");
  EXPECT_LT(j["sim_time"].get<double>(), 1.0 + 3.0 + 60.0 - 1.0);
  fs::remove_all(dir);
}

// contact.threads > 1 (OpenMP): the same trajectory bit for bit as one thread, for disks with
// friction (granular silo) and for stadia with the orientation torque (pedestrian room), through the
// opening of the exit, discharge and re-injection.
TEST(Run, ThreadsGiveBitIdenticalTrajectories) {
  const std::vector<std::vector<std::string>> cases = {{"contact.mu=0.5"},
                                                       {"model=pedestrian", "particles.count=100", "particles.aspect_ratio=2.0"}};
  for (const auto& sets : cases) {
    const std::string extra = sets.back();
    Params p1 = parse_scene(kSmallSilo, "silo.yaml", sets);
    Params p2 = p1;
    p2.contact.threads = 2;
    World w1(p1), w2(p2);
    ASSERT_EQ(w2.bodies().size(), w1.bodies().size());
    long compared = 0;
    for (int block = 0; block < 40; ++block) {
      test::run_for(w1, 0.1);
      test::run_for(w2, 0.1);
      const Bodies& a = w1.bodies();
      const Bodies& b = w2.bodies();
      for (int i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a.x[i], b.x[i]) << extra << " body " << i << " at t = " << w1.time();
        ASSERT_EQ(a.y[i], b.y[i]);
        ASSERT_EQ(a.th[i], b.th[i]);
        ASSERT_EQ(a.vx[i], b.vx[i]);
        ASSERT_EQ(a.w[i], b.w[i]);
        ++compared;
      }
    }
    EXPECT_GT(w1.exits().size(), 10u) << extra;  // the exit opened and particles left
    EXPECT_EQ(w1.exits().size(), w2.exits().size());
    EXPECT_GT(compared, 0);
  }
}

// The exit scan runs by blocks, one per thread (World::check); the exits of one step are still counted
// in index order, as by one loop, and so are the bodies queued for re-injection, whose order decides
// where each one lands. Bodies of both threads' halves are put below the exit line in the same step,
// some of them below the removal depth; two threads must give one thread's exit events in the same
// order (ascending index: ids are indices here) and, after the re-injections, the same state.
TEST(Run, ExitsOfOneStepAreCountedInIndexOrderOnAnyThreads) {
  Params p1 = parse_scene(kSmallSilo, "silo.yaml");
  Params p2 = p1;
  p2.contact.threads = 2;
  World w1(p1), w2(p2);
  const int n = w1.bodies().size();
  const std::vector<int> below = {1, 4, n / 2 - 1, n / 2 + 2, n - 3, n - 1};
  for (World* w : {&w1, &w2}) {
    Bodies& b = w->bodies();
    for (size_t k = 0; k < below.size(); ++k) {
      b.x[below[k]] = -1.0 + 0.4 * static_cast<double>(k);
      b.y[below[k]] = k % 2 ? -0.5 : -5.0;  // below the exit line, or below remove_depth (1 m)
    }
    w->step();
  }
  ASSERT_EQ(w1.exits().size(), below.size());
  ASSERT_EQ(w2.exits().size(), below.size());
  for (size_t k = 0; k < below.size(); ++k) {
    EXPECT_EQ(w1.exits()[k].id, below[k]);
    EXPECT_EQ(w2.exits()[k].id, below[k]);
    EXPECT_EQ(w2.exits()[k].x, w1.exits()[k].x);
  }
  for (int s = 0; s < 50; ++s) {
    w1.step();
    w2.step();
  }
  for (int i = 0; i < n; ++i) {
    ASSERT_EQ(w1.bodies().x[i], w2.bodies().x[i]) << "body " << i;
    ASSERT_EQ(w1.bodies().y[i], w2.bodies().y[i]) << "body " << i;
  }
}
