// Reference DEM tests: host wiring on a bonded pair, the metrics on synthetic curves, and a
// few-hundred-particle sample (bonded vs unbonded, breakage, salinity, determinism, restart).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include "analysis.hpp"
#include "config.hpp"
#include "dem.hpp"
#include "temp_dir.hpp"
#include "vtk.hpp"

namespace {

using dem::Config;
using dem::Simulation;
using dem::Vec;

using dem_test::temp_dir;

std::string config_error_of(const Config& c) {
  try {
    Simulation s(c);
  } catch (const dem::config_error& e) {
    return e.what();
  }
  return "";
}

// ---------------------------------------------------------------- configuration

TEST(Config, UnknownKeyIsNamed) {
  Config c;
  try {
    dem::apply_text(c, "sample.particles = 10\nhydrate.salinty = 3\n", "scene.cfg");
    FAIL() << "no error";
  } catch (const dem::config_error& e) {
    EXPECT_NE(std::string(e.what()).find("scene.cfg:2: unknown key 'hydrate.salinty'"), std::string::npos) << e.what();
  }
}

TEST(Config, LibraryParametersHaveTheLibrarysNames) {
  // One name per parameter everywhere: the library's (thmc::qualified_name); a name of another
  // group or without its group points to it.
  Config c;
  dem::apply_text(c, "particle.friction = 0.3\nbond.poisson_ratio = 0.25\n", "scene.cfg");
  EXPECT_EQ(c.contact.particle.friction, 0.3);
  EXPECT_EQ(c.contact.bond.poisson_ratio, 0.25);
  const std::map<std::string, std::string> renamed = {{"grain.friction", "particle.friction"},
                                                      {"hydrate.poisson_ratio", "bond.poisson_ratio"},
                                                      {"critical_slenderness", "bond.critical_slenderness"}};
  for (const auto& [old_name, name] : renamed) {
    try {
      dem::apply_assignment(c, old_name + " = 0.1", "cli");
      ADD_FAILURE() << old_name << ": no error";
    } catch (const dem::config_error& e) {
      EXPECT_NE(std::string(e.what()).find("unknown key '" + old_name + "' (did you mean '" + name + "'?)"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(Config, BadValuesAreNamed) {
  const std::map<std::string, std::string> cases = {
      {"sample.mean_radius=-1e-4", "key 'sample.mean_radius' = '-1e-4' m: must be > 0"},
      {"sample.particles=1", "key 'sample.particles' = '1': must be >= 2"},
      {"hydrate.saturation=1.5", "key 'hydrate.saturation' = '1.5': must be > 0 and <= 1"},
      {"hydrate.normalisation=round", "key 'hydrate.normalisation' = 'round': must be one of published|exact|geometric"},
      {"load.final_stress=abc", "key 'load.final_stress' = 'abc': not a number (a number in Pa)"},
      {"hydrate.salinity=3 wt%", "key 'hydrate.salinity' = '3 wt%': not a number: 'wt%' after 3 (give the number "
                                 "alone, in wt%)"},
      {"hydrate.pore_pressure=10MPa", "key 'hydrate.pore_pressure' = '10MPa': not a number: 'MPa' after 10 (give "
                                      "the number alone, in Pa)"},
      {"particle.youngs_modulus=", "key 'particle.youngs_modulus' = '': empty (a number in Pa is needed)"},
      {"hydrate.enabled=maybe", "key 'hydrate.enabled' = 'maybe': must be true or false"},
      // input no user can mean, refused with the likely unit mistake (the library's domain)
      {"hydrate.temperature=5", "key 'hydrate.temperature' = '5' K: must be >= 100 K: far colder than any "
                                "condition of the model; a temperature in degrees C or F? 5 C = 41 F = 278.15 K"},
      {"hydrate.pore_pressure=10", "key 'hydrate.pore_pressure' = '10' Pa: must be >= 1000 Pa: below any hydrate's "
                                   "stability (2.2 MPa at 273 K); a pressure in MPa or bar? 10 MPa = 100 bar = 1e7 Pa"},
      {"hydrate.pore_pressure=3e9", "key 'hydrate.pore_pressure' = '3e9' Pa: must be <= 1e+09 Pa (1 GPa)"},
      // the library's parameters: the library's checks (thmc/keys.hpp), its physical ranges included
      {"particle.friction=-1", "key 'particle.friction' = '-1': must be >= 0"},
      {"particle.youngs_modulus=7e14", "key 'particle.youngs_modulus' = '7e14' Pa: must be at most 1e+13 Pa in magnitude"},
      {"particle.stiffness_ratio=1e-9", "key 'particle.stiffness_ratio' = '1e-9': must be at most 1e+06 in magnitude, "
                                        "and 0 or at least 1e-06"},
      {"bond.poisson_ratio=0.7 ", "key 'bond.poisson_ratio' = '0.7': must be in (-1, 0.5]"},
      {"particle.friction=0.3 # comment", "key 'particle.friction' = '0.3 # comment': not a number: '# comment' "
                                           "after 0.3 (give the number alone)"},
  };
  for (const auto& [assignment, message] : cases) {
    Config c;
    try {
      dem::apply_assignment(c, assignment, "cli");
      ADD_FAILURE() << assignment << ": no error";
    } catch (const dem::config_error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

TEST(Config, RoundTripsThroughText) {
  Config c;
  dem::apply_assignment(c, "hydrate.salinity = 6", "cli");
  dem::apply_assignment(c, "test=csr", "cli");
  Config d;
  dem::apply_text(d, dem::to_text(c), "text");
  EXPECT_EQ(dem::to_text(c), dem::to_text(d));
  EXPECT_EQ(d.salinity, 6.0);
  EXPECT_EQ(d.test, "csr");
}

TEST(Config, CrossKeyChecksNameTheKey) {
  Config c;
  c.test = "ctc";
  c.confining_stress = 1e5;  // below the preparation stress
  EXPECT_NE(config_error_of(c).find("key 'load.confining_stress'"), std::string::npos);
}

TEST(Config, NoBondFormsOutsideTheStabilityField) {
  Config c;
  c.pore_pressure = 1e6;  // below P_eq(278 K, 0 wt%) = 4.18 MPa: L = 0
  const std::string message = config_error_of(c);
  EXPECT_NE(message.find("config: no hydrate bond can form at keys 'hydrate.temperature' = 278 K, "
                         "'hydrate.pore_pressure' = 1e+06 Pa, 'hydrate.salinity' = 0 wt%: the stability distance L is 0 "
                         "(outside the hydrate stability field, P <= P_eq(T, w) = 4.18 MPa)"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("set hydrate.enabled = false"), std::string::npos) << message;
  c.hydrate = false;  // pure sand: no bond, nothing to refuse
  EXPECT_NO_THROW(dem::validate(c));
  Config d;
  d.distance_factor = 0;
  EXPECT_NE(config_error_of(d).find("'hydrate.distance_factor' = 0"), std::string::npos) << config_error_of(d);
}

TEST(Config, OutsideTheFittedRangeIsOneWarningLine) {
  Config c;
  c.particles = 300;
  c.salinity = 25;  // above the most saline series (24 wt%)
  c.temperature = 265;  // above T0(25 wt%) = 257 K: the salinity cause only
  testing::internal::CaptureStderr();
  Simulation s(c);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(err,
            "thmc_dem: warning: salinity_above_data: salinity w above 24 wt%, the most saline series eqs. 18-20 were "
            "fitted on: the shift of the equilibrium line is extrapolated (keys hydrate.temperature, hydrate.salinity: "
            "T = 265 K, w = 25 wt%)\n");
  EXPECT_TRUE(s.fitted_range_caveats().has(thmc::Caveat::salinity_above_data));
  EXPECT_FALSE(s.fitted_range_caveats().has(thmc::Caveat::saline_ice_branch));
  Config quiet;
  quiet.particles = 300;
  testing::internal::CaptureStderr();
  Simulation t(quiet);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_TRUE(t.fitted_range_caveats().empty());
}

// ---------------------------------------------------------------- metrics on synthetic curves

TEST(Analysis, StructuralYieldFindsTheSteepestPoint) {
  // e(p) = 1 - 0.002 p - 0.15 / (1 + exp(-(p - 5)/0.4)) (p in MPa): the gradient -de/dp is largest at
  // p = 5 MPa exactly (the logistic's steepest point; the linear part adds a constant).
  // On ln p' the steepest point moves to the root of d/dp [p (0.002 + 0.15 s(1-s)/0.4)] = 0, found by
  // bisection below (independent of the binning code).
  std::vector<double> p, e, b;
  for (double x = 0.2; x <= 40; x *= 1.002) {
    const double s = 1 / (1 + std::exp(-(x - 5) / 0.4));
    p.push_back(x * 1e6);
    e.push_back(1 - 0.002 * x - 0.15 * s);
    b.push_back(s);
  }
  const dem::YieldPoint macro = dem::structural_yield(p, e, -1, 2e5);
  const dem::YieldPoint micro = dem::structural_yield(p, b, +1, 2e5);
  ASSERT_TRUE(macro.found && micro.found);
  // Resolution of the method: bins of 2.5 % in p', smoothing over +-10 %: 2 %.
  EXPECT_NEAR(macro.stress / 1e6, 5.0, 0.1);
  EXPECT_NEAR(micro.stress / 1e6, 5.0, 0.1);
  auto log_gradient_slope = [](double x) {  // d/dx of x * (-de/dx)
    const double h = 1e-6;
    auto g = [](double y) {
      const double s = 1 / (1 + std::exp(-(y - 5) / 0.4));
      return y * (0.002 + 0.15 * s * (1 - s) / 0.4);
    };
    return (g(x + h) - g(x - h)) / (2 * h);
  };
  double lo = 5.0, hi = 7.0;  // slope > 0 at 5, < 0 at 7
  for (int k = 0; k < 60; ++k) (log_gradient_slope(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  const dem::YieldPoint macro_log = dem::structural_yield(p, e, -1, 2e5, dem::StressAxis::log);
  EXPECT_NEAR(macro_log.stress / 1e6, lo, 0.02 * lo);
}

TEST(Analysis, StructuralYieldIgnoresNoise) {
  std::vector<double> p, e;
  unsigned seed = 12345;
  for (double x = 0.2; x <= 40; x *= 1.001) {
    seed = seed * 1103515245u + 12345u;
    const double noise = 2e-4 * (double(seed >> 16 & 0x7fff) / 32767.0 - 0.5);
    p.push_back(x * 1e6);
    e.push_back(1 - 0.002 * x - 0.15 / (1 + std::exp(-(x - 3) / 0.3)) + noise);
  }
  const dem::YieldPoint y = dem::structural_yield(p, e, -1, 2e5);
  ASSERT_TRUE(y.found);
  EXPECT_NEAR(y.stress / 1e6, 3.0, 0.1);
}

TEST(Analysis, StructuralYieldNeedsAKnee) {
  // A curve that steepens all the way (e = 1 - 2e-4 p^2, p in MPa) or that is steepest at its start has
  // no structural yield inside the range.
  std::vector<double> p, steepening, flattening;
  for (double x = 0.2; x <= 40; x *= 1.002) {
    p.push_back(x * 1e6);
    steepening.push_back(1 - 2e-4 * x * x);
    flattening.push_back(1 - 0.1 * std::sqrt(x));
  }
  EXPECT_FALSE(dem::structural_yield(p, steepening, -1, 4e5).found);
  EXPECT_FALSE(dem::structural_yield(p, flattening, -1, 4e5).found);
}

TEST(Analysis, ShearStrengthOfAKnownCurve) {
  // q = 2 MPa * (1 - exp(-eps / 0.01)) up to eps = 0.05, then linear softening to 1 MPa at 0.3.
  // Half the peak is reached at eps = 0.01 ln 2 (to within the 1e-5 sampling): E50 = 1 MPa / that.
  std::vector<double> eps, q;
  const double qp = 2e6 * (1 - std::exp(-5.0));
  for (double x = 0; x <= 0.3 + 1e-12; x += 1e-5) {
    eps.push_back(x);
    q.push_back(x <= 0.05 ? 2e6 * (1 - std::exp(-x / 0.01)) : qp + (1e6 - qp) * (x - 0.05) / 0.25);
  }
  const dem::Strength s = dem::shear_strength(eps, q);
  EXPECT_NEAR(s.peak, qp, 1.0);
  EXPECT_NEAR(s.peak_strain, 0.05, 1e-5);
  const double e50 = 0.5 * qp / (-0.01 * std::log(1 - 0.5 * qp / 2e6));
  EXPECT_NEAR(s.secant_modulus / e50, 1.0, 1e-3);
  // Residual: mean of the line over eps in [0.27, 0.3] = its value at 0.285.
  EXPECT_NEAR(s.residual, qp + (1e6 - qp) * (0.285 - 0.05) / 0.25, 2e2);
}

// ---------------------------------------------------------------- a bonded pair, prescribed motion

constexpr double pi = 3.14159265358979323846;

// Two equal spheres of radius r touching (gap 0) along x, in a box they do not touch, with the
// target S_MH that a single bond of lambda = 0.9 gives in that box (library saturation function).
// Two touching spheres of radius r along x in a box of lo..hi (in units of r), with the hydrate
// saturation that gives lambda = 0.9.
Simulation touching_pair(double r, double damping = Config{}.damping, Vec lo = Vec{-1.1, -1.1, -1.1},
                         Vec hi = Vec{3.1, 1.1, 1.1}) {
  const Vec size = hi - lo;
  const double void_volume = size.x * size.y * size.z * r * r * r - 2 * 4.0 / 3.0 * pi * r * r * r;
  const std::vector<thmc::ParticlePair<double>> pair = {{r, r, 0.0}};
  Config c;
  c.particles = 2;
  c.damping = damping;
  c.initial_solid_fraction = 0.01;  // the generated pair is replaced below
  c.saturation = thmc::hydrate_saturation(pair, void_volume, 0.9, 0.05).saturation;
  Simulation sim(c);
  sim.set_particles({Vec{0, 0, 0}, Vec{2 * r, 0, 0}}, {r, r}, lo * r, hi * r);
  return sim;
}

TEST(Pair, BondedPairGivesTheKernelsForces) {
  const double r = 1e-4;
  Simulation sim = touching_pair(r);
  ASSERT_EQ(sim.contacts().size(), 1u);
  ASSERT_EQ(sim.form_hydrate(), 1u);
  EXPECT_NEAR(sim.radius_multiplier(), 0.9, 1e-3);
  // The bond the host made equals the library's bond_properties for the same pair and environment.
  const auto hydrate = thmc::hydrate_properties(thmc::Environment<double>{278.0, 10e6, 0.0});
  const thmc::BondParameters<double> bp{sim.radius_multiplier(), 0.05, 0.05};
  const auto expected = thmc::bond_properties(r, r, 0.0, bp, hydrate);
  const auto& made = sim.contacts()[0].state.bond;
  EXPECT_EQ(made.normal_stiffness, expected.normal_stiffness);
  EXPECT_EQ(made.rolling_stiffness, expected.rolling_stiffness);
  EXPECT_EQ(made.tensile_resistance, expected.tensile_resistance);
  EXPECT_EQ(made.compressive_resistance, expected.compressive_resistance);

  // Prescribed motion: j moves at v (slight stretch plus shear) and spins; i rests.
  const double dt = 1e-8;
  sim.set_time_step(dt);
  const Vec v{2e-4, 3e-4, -1e-4}, wj{0, 50, 20}, wi{10, 0, 0};
  dem::Model::State ref = dem::Model::create_bond(dem::Model::State{}, expected, hydrate.youngs_modulus);
  for (int k = 1; k <= 200; ++k) {
    const Vec xj = Vec{2 * r, 0, 0} + v * (k * dt);
    sim.set_position(1, xj);
    sim.set_velocity(0, Vec{}, wi);
    sim.set_velocity(1, v, wj);
    sim.compute_forces(false);
    const thmc::PairKinematics<double> kin{Vec{0, 0, 0}, xj, Vec{}, v, wi, wj, r, r};
    const auto out = dem::Model::step(thmc::ContactParameters<double>{}, ref, kin, dt, 0);  // Table 3
    ref = out.state;
    // Host forces: the kernel's, with Newton's third law on j.
    for (int a = 0; a < 3; ++a) {
      const auto get = [a](const Vec& u) { return a == 0 ? u.x : (a == 1 ? u.y : u.z); };
      ASSERT_EQ(get(sim.forces()[0]), get(out.forces.force_i)) << "step " << k;
      ASSERT_EQ(get(sim.forces()[1]), -get(out.forces.force_i)) << "step " << k;
      ASSERT_EQ(get(sim.torques()[0]), get(out.forces.torque_i)) << "step " << k;
      ASSERT_EQ(get(sim.torques()[1]), get(out.forces.torque_j)) << "step " << k;
    }
  }
  EXPECT_TRUE(dem::Model::bonded(sim.contacts()[0].state));
}

// A bonded doublet spinning freely about an axis normal to its bond, integrated by the DEM's own
// leapfrog (no damping, walls far away): the bond keeps its length to the centripetal stretch and
// holds for 1000 rad (docs/physics.md section 11).
TEST(Pair, SpinningBondedDoubletKeepsItsLengthAndBond) {
  THMC_DEM_PHYSICS_ONLY();
  const double r = 1e-4;
  for (const double omega : {1e4, 1e5}) {
    // No damping: a free doublet; the walls well outside the circle it sweeps.
    Simulation sim = touching_pair(r, 0.0, Vec{-4, -4, -4}, Vec{6, 4, 4});
    ASSERT_EQ(sim.form_hydrate(), 1u);
    const std::vector<Vec> x = {Vec{0, 0, 0}, Vec{2 * r, 0, 0}};
    const double kn = sim.contacts()[0].state.bond.normal_stiffness;
    const double mass = 4.0 / 3.0 * pi * r * r * r * sim.config().density * sim.config().density_scaling;
    // Steady rotation needs K_nb s = m Omega^2 (2 r + s) / 2; starting unstretched, the length
    // breathes between 2 r and 2 r + 2 s about it.
    const double sc = mass * omega * omega * r / (kn - mass * omega * omega / 2);
    const double dt = 0.3 * sim.critical_time_step();
    sim.set_time_step(dt);
    // Spin about z through the centre of mass (r, 0, 0); leapfrog velocities of half a step earlier.
    const Vec axis{0, 0, 1}, centre{r, 0, 0};
    for (std::size_t k = 0; k < 2; ++k) {
      const Vec arm = thmc::rotate_about(x[k] - centre, axis, -omega * dt / 2);
      sim.set_velocity(k, thmc::cross(axis * omega, arm), axis * omega);
    }
    const auto steps = static_cast<std::int64_t>(1000 / (omega * dt));
    double lo = 0, hi = 0;
    const std::int64_t chunk = std::max<std::int64_t>(1, steps / 2000);
    for (std::int64_t done = 0; done < steps; done += chunk) {
      sim.integrate_free(chunk);
      const double stretch = thmc::norm(sim.positions()[1] - sim.positions()[0]) - 2 * r;
      lo = std::min(lo, stretch);
      hi = std::max(hi, stretch);
      ASSERT_TRUE(dem::Model::bonded(sim.contacts()[0].state)) << "Omega " << omega << ", step " << done;
    }
    std::printf("doublet at %.0e rad/s, %.2g rad/step, 1000 rad: (d - 2r) / s_c in [%.4f, %.4f], s_c = %.3g m\n",
                omega, omega * dt, lo / sc, hi / sc, sc);
    // To 5 % of s_c (measured: -2 % and +2 %); read along the current normal instead, the gap
    // closed and the bond broke within 134 rad at 1e4 rad/s.
    EXPECT_GE(lo, -0.05 * sc) << "Omega " << omega;
    EXPECT_LE(hi, 2.05 * sc) << "Omega " << omega;
  }
}

TEST(Pair, StretchedBondPullsWithItsStiffnessAndBreaksInTension) {
  const double r = 1e-4;
  Simulation sim = touching_pair(r);
  ASSERT_EQ(sim.form_hydrate(), 1u);
  // Independent expectations from the library's stiffness and strength functions.
  const double lambda = sim.radius_multiplier();
  const auto hydrate = thmc::hydrate_properties(thmc::Environment<double>{278.0, 10e6, 0.0});
  const double kn = thmc::bond_stiffness(hydrate.youngs_modulus, 0.32, r, r, 0.0, lambda, 0.05).normal;
  const double rb = lambda * r;
  const double tensile_resistance = hydrate.tensile_strength * pi * rb * rb;  // eq. 6a
  const double dt = 1e-8, speed = 1e-3;  // pure stretch along the bond axis
  sim.set_time_step(dt);
  const int predicted = int(std::ceil(tensile_resistance / (kn * speed * dt)));
  sim.compute_forces(false);  // at the formation gap: the bond's normal spring starts from it
  int broke_at = -1;
  for (int k = 1; k <= predicted + 5 && broke_at < 0; ++k) {
    sim.set_position(1, Vec{2 * r + speed * dt * k, 0, 0});
    sim.set_velocity(1, Vec{speed, 0, 0}, Vec{});
    sim.compute_forces(false);
    if (!dem::Model::bonded(sim.contacts()[0].state)) {
      broke_at = k;
      break;
    }
    // Tension pulls i towards j: F = K_nb * stretch, the stretch read from positions rounded to
    // 2.7e-20 m at 2e-4 m (relative 3e-9 of the first step's 1e-11 m).
    EXPECT_NEAR(sim.forces()[0].x / (kn * speed * dt * k), 1.0, 1e-8) << "step " << k;
    EXPECT_EQ(sim.forces()[0].y, 0.0);
  }
  EXPECT_NEAR(broke_at, predicted, 1);
  ASSERT_EQ(sim.bonds().size(), 1u);
  EXPECT_EQ(sim.bonds()[0].fate, dem::Fate::broken_on(thmc::FailureSide::tension));
  EXPECT_LT(sim.bonds()[0].normal_force, 0.0);
  EXPECT_EQ(sim.forces()[0].x, 0.0);  // no debris: the separated pair carries nothing
}

// ---------------------------------------------------------------- VTK output

TEST(Vtk, TimeSeriesKeepsTheFramesBeforeAResumedStepAndRewritesTheRest) {
  const std::string dir = temp_dir("pvd");
  const std::string pvd = dir + "/particles.pvd";
  for (std::int64_t step : {1, 100, 200, 300}) dem::vtk::update_time_series(pvd, "vtk/f" + std::to_string(step), step, 1e-3 * double(step));
  // Resumed from a checkpoint at step 150: the frames from 200 on are written again.
  dem::vtk::update_time_series(pvd, "vtk/f200b", 200, 0.25);
  const std::string text = dem::read_file(pvd);
  EXPECT_NE(text.find("step=\"100\" part=\"0\" file=\"vtk/f100\""), std::string::npos) << text;
  EXPECT_NE(text.find("timestep=\"0.25\" step=\"200\" part=\"0\" file=\"vtk/f200b\""), std::string::npos) << text;
  EXPECT_EQ(text.find("vtk/f300"), std::string::npos) << text;
  EXPECT_EQ(text.find("vtk/f200\""), std::string::npos) << text;
  std::filesystem::remove_all(dir);
}

TEST(Vtk, PolyDataAppendsEachArrayAfterItsByteCount) {
  dem::vtk::PolyData p;
  p.points = {0, 0, 0, 1, 2, 3};
  p.lines = {0, 1};
  p.cell_data = {dem::vtk::Array{"state", 1, {}, {7}}};
  const std::string f = dem::vtk::polydata_file(p);
  EXPECT_NE(f.find("NumberOfPoints=\"2\" NumberOfVerts=\"0\" NumberOfLines=\"1\""), std::string::npos);
  // The points' block: its offset in the header, then a UInt64 byte count of 48 and the 6 doubles.
  const std::size_t tag = f.find("<Points>");
  const std::size_t at = f.find("offset=\"", tag) + 8;
  const std::size_t offset = std::stoull(f.substr(at));
  const std::size_t data = f.find("_", f.find("<AppendedData")) + 1 + offset;
  std::uint64_t count = 0;
  double y = 0;
  std::memcpy(&count, f.data() + data, sizeof count);
  std::memcpy(&y, f.data() + data + 8 + 4 * sizeof(double), sizeof y);
  EXPECT_EQ(count, 48u);
  EXPECT_EQ(y, 2.0);
}

// ---------------------------------------------------------------- a few-hundred-particle sample

class Sample : public ::testing::Test {
 protected:
  // Fast settings: 300 spheres, quicker compaction and loading than the scenes (same physics).
  static Config base() {
    Config c = settings();
    c.sample_file = sample_path();
    return c;
  }
  static Config settings() {
    Config c;
    c.particles = 300;
    c.prepare_strain_rate = 200;
    c.log_stress_rate = 3000;
    c.normalisation = "geometric";
    c.progress_interval = 0;
    return c;
  }
  static std::string sample_path() { return sample_.path(settings()); }
  static void TearDownTestSuite() { sample_.remove(); }
  // A triaxial compression at 1 MPa to `final_strain`.
  static Config triaxial(double final_strain) {
    Config c = base();
    c.test = "ctc";
    c.confining_stress = 1e6;
    c.final_strain = final_strain;
    c.axial_strain_rate = 300;
    return c;
  }
  static const Simulation& ic(double salinity, bool hydrate, double final_stress) {
    static std::map<std::string, Simulation> cache;
    const std::string key = std::to_string(salinity) + (hydrate ? "b" : "u") + std::to_string(final_stress);
    auto it = cache.find(key);
    if (it == cache.end()) {
      Config c = base();
      c.salinity = salinity;
      c.hydrate = hydrate;
      c.final_stress = final_stress;
      Simulation s(c);
      s.advance(c.max_steps);
      it = cache.emplace(key, std::move(s)).first;
    }
    return it->second;
  }
  // Row value interpolated at p' (load stage).
  static double at_stress(const Simulation& s, double p, double dem::Row::*field) {
    const dem::Row* prev = nullptr;
    for (const dem::Row& r : s.rows()) {
      if (r.stage != double(int(dem::Stage::load))) continue;
      if (prev && prev->p < p && r.p >= p) return prev->*field + (r.*field - prev->*field) * (p - prev->p) / (r.p - prev->p);
      prev = &r;
    }
    ADD_FAILURE() << "p' = " << p << " not reached";
    return NAN;
  }
  static dem_test::PreparedSample sample_;
};
dem_test::PreparedSample Sample::sample_{"sample"};

TEST_F(Sample, IsLooseAndBondedAsThePaperSays) {
  THMC_DEM_PHYSICS_ONLY();
  const Simulation& s = ic(0, true, 2e6);
  ASSERT_EQ(s.stage(), dem::Stage::done);
  EXPECT_GT(s.bonds().size(), s.size());                   // a few bonds per particle
  EXPECT_NEAR(s.achieved_saturation(), 0.40, 1e-3);         // S_MH = 40 %
  EXPECT_GT(s.radius_multiplier(), 0.75);                   // the paper's "about 0.9"
  EXPECT_LT(s.radius_multiplier(), 1.0);
  EXPECT_GT(at_stress(s, 2.5e5, &dem::Row::e), 0.85);       // loose, e0 about 1
}

TEST_F(Sample, BondedSampleIsStifferThanUnbonded) {
  THMC_DEM_PHYSICS_ONLY();
  const Simulation& bonded = ic(0, true, 2e6);
  const Simulation& sand = ic(0, false, 2e6);
  // Volumetric strain from p' = 0.3 to 1.8 MPa (below the bonds' yield).
  auto strain = [&](const Simulation& s) {
    return at_stress(s, 1.8e6, &dem::Row::eps_v) - at_stress(s, 3e5, &dem::Row::eps_v);
  };
  EXPECT_LT(strain(bonded), 0.8 * strain(sand));
  EXPECT_EQ(sand.bonds().size(), 0u);
}

TEST_F(Sample, BreakageGrowsWithMeanStress) {
  THMC_DEM_PHYSICS_ONLY();
  const Simulation& s = ic(10, true, 8e6);
  const double b1 = at_stress(s, 1e6, &dem::Row::breakage), b3 = at_stress(s, 3e6, &dem::Row::breakage),
               b8 = s.rows().back().breakage;
  EXPECT_LT(b1, 0.02);
  EXPECT_GT(b3, b1 + 0.05);
  EXPECT_GT(b8, b3 + 0.2);
  // Bonds fail while compressed: the bond normal force was compressive for most of them.
  EXPECT_GT(s.rows().back().breakage_compressed, 0.5 * b8);
}

TEST_F(Sample, MoreSaltBreaksMoreBondsAtTheSameStress) {
  THMC_DEM_PHYSICS_ONLY();
  const Simulation& fresh = ic(0, true, 8e6);
  const Simulation& salty = ic(10, true, 8e6);
  for (double p : {3e6, 5e6, 7.5e6})
    EXPECT_GT(at_stress(salty, p, &dem::Row::breakage), at_stress(fresh, p, &dem::Row::breakage) + 0.05)
        << "p' = " << p;
}

// The energy budget of a whole test (docs/physics.md section 16): the walls' work on the spheres
// is the change of kinetic and stored energy plus what the contacts' sliders, breaking bonds and
// the local damping dissipated, to a residual below 0.5 % of it (measured: 6.8e-5 over the IC at
// 10 wt%, 2.7e-4 over the CTC).
void expect_energy_closes(const Simulation& s, double bound) {
  const dem::Row& r = s.rows().back();
  const double dissipated = r.dissipated_sliding + r.dissipated_rolling + r.dissipated_twisting +
                            r.released_breakage + r.dissipated_local_damping;
  std::printf("boundary work %.6e J: kinetic %.3e stored %.3e sliding %.3e rolling %.3e twisting %.3e breakage %.3e "
              "local damping %.3e environment %.3e; residual %.3e (%.2e)\n",
              r.boundary_work, r.kinetic_energy, r.stored_energy, r.dissipated_sliding, r.dissipated_rolling,
              r.dissipated_twisting, r.released_breakage, r.dissipated_local_damping, r.environment_energy,
              r.energy_residual, r.energy_residual / r.boundary_work);
  EXPECT_GT(r.boundary_work, 0.0);
  EXPECT_GT(dissipated, 0.0);
  EXPECT_LT(std::fabs(r.energy_residual), bound * r.boundary_work);
}

TEST_F(Sample, EnergyBalanceClosesOverAnIsotropicCompression) {
  THMC_DEM_PHYSICS_ONLY();
  const Simulation& s = ic(10, true, 8e6);
  ASSERT_EQ(s.stage(), dem::Stage::done);
  expect_energy_closes(s, 0.005);
  EXPECT_GT(s.rows().back().released_breakage, 0.0);
}

TEST_F(Sample, EnergyBalanceClosesOverATriaxialCompression) {
  const Config c = triaxial(0.05);
  Simulation s(c);
  s.advance(c.max_steps);
  ASSERT_EQ(s.stage(), dem::Stage::done);
  expect_energy_closes(s, 0.005);
}

void expect_same(const Simulation& a, const Simulation& b) {
  ASSERT_EQ(a.step_index(), b.step_index());
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.positions().data(), b.positions().data(), a.size() * sizeof(Vec)));
  EXPECT_EQ(0, std::memcmp(a.velocities().data(), b.velocities().data(), a.size() * sizeof(Vec)));
  EXPECT_EQ(0, std::memcmp(a.angular_velocities().data(), b.angular_velocities().data(), a.size() * sizeof(Vec)));
  ASSERT_EQ(a.rows().size(), b.rows().size());
  EXPECT_EQ(0, std::memcmp(a.rows().data(), b.rows().data(), a.rows().size() * sizeof(dem::Row)));
  ASSERT_EQ(a.contacts().size(), b.contacts().size());
  for (std::size_t k = 0; k < a.contacts().size(); ++k) {
    const auto &x = a.contacts()[k], &y = b.contacts()[k];
    ASSERT_TRUE(x.i == y.i && x.j == y.j && x.bond == y.bond && x.active == y.active) << k;
    ASSERT_EQ(x.state.bond_status, y.state.bond_status) << k;
    ASSERT_EQ(x.state.bond_normal_force, y.state.bond_normal_force) << k;
    ASSERT_EQ(x.state.particle_shear_force.x, y.state.particle_shear_force.x) << k;
    ASSERT_EQ(x.state.bond_rolling_moment.y, y.state.bond_rolling_moment.y) << k;
  }
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.time_step(), b.time_step());
  // And the whole physical state, byte for byte (what a checkpoint stores, timers aside).
  EXPECT_TRUE(a.state_bytes() == b.state_bytes());
}

// output.energy = false: the law without the energy budget, the same run to the bit (the budget
// only adds outputs), its energy columns NaN.
TEST_F(Sample, EnergyBudgetOffRunsTheSamePhysics) {
  THMC_DEM_PHYSICS_ONLY();
  Config on = base();
  on.salinity = 10;
  Config off = on;
  off.energy = false;
  Simulation a(on), b(off);
  a.advance(3000);
  b.advance(3000);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.positions().data(), b.positions().data(), a.size() * sizeof(Vec)));
  EXPECT_EQ(0, std::memcmp(a.angular_velocities().data(), b.angular_velocities().data(), a.size() * sizeof(Vec)));
  ASSERT_EQ(a.contacts().size(), b.contacts().size());
  for (std::size_t k = 0; k < a.contacts().size(); ++k)
    ASSERT_EQ(0, std::memcmp(&a.contacts()[k].state, &b.contacts()[k].state, sizeof(dem::State))) << k;
  ASSERT_FALSE(b.rows().empty());
  EXPECT_TRUE(std::isnan(b.rows().back().energy_residual));
  EXPECT_TRUE(std::isfinite(a.rows().back().energy_residual));
}

TEST_F(Sample, RunIsDeterministic) {
  THMC_DEM_PHYSICS_ONLY();
  Config c = base();
  c.salinity = 10;
  Simulation a(c), b(c);
  a.advance(3000);
  b.advance(3000);
  expect_same(a, b);
}

// numerics.kernel: the batched contact law gives the scalar law's run to the bit (the DEM compiles
// without floating-point contraction), through the whole IC test at 10 wt% with its bond breakage.
TEST_F(Sample, BatchAndScalarKernelsGiveTheSameRun) {
  THMC_DEM_PHYSICS_ONLY();
  const Simulation& batch = ic(10, true, 8e6);
  ASSERT_EQ(batch.config().kernel, "batch");
  Config c = base();
  c.salinity = 10;
  c.final_stress = 8e6;
  c.kernel = "scalar";
  Simulation scalar(c);
  scalar.advance(c.max_steps);
  ASSERT_EQ(scalar.stage(), dem::Stage::done);
  EXPECT_GT(scalar.rows().back().breakage, 0.2);
  expect_same(batch, scalar);
}

TEST_F(Sample, RestartIsBitIdentical) {
  THMC_DEM_PHYSICS_ONLY();
  // Through the files, as on the command line: a run stopped at a checkpoint and resumed ends
  // exactly where the uninterrupted run ends.
  Config c = base();
  c.salinity = 10;
  c.final_stress = 4e6;  // bonds break from about 2 MPa: the restart carries broken and intact bonds
  const std::string dir = temp_dir("restart");
  c.out = dir + "/whole";
  Simulation whole(c);
  whole.run();
  ASSERT_EQ(whole.stage(), dem::Stage::done);
  ASSERT_GT(whole.rows().back().breakage, 0.05);

  c.out = dir + "/split";
  c.checkpoint_interval = 3000;
  const std::int64_t start = Simulation(c).step_index();  // steps count from the sample's preparation
  c.max_steps = (start + whole.step_index()) / 2 / 3000 * 3000;  // stops at a checkpoint, mid-loading
  Simulation first(c);
  first.run();
  ASSERT_EQ(first.stage(), dem::Stage::load);
  // Stopped, not finished: a checkpoint and a partial time series, no summary.
  EXPECT_TRUE(std::filesystem::exists(dir + "/split/checkpoint.bin"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/split/timeseries.csv.partial"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/split/timeseries.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/split/summary.json"));
  Simulation resumed = Simulation::resume(dir + "/split/checkpoint.bin", {"numerics.max_steps=50000000"});
  resumed.run();
  expect_same(whole, resumed);
  EXPECT_TRUE(std::filesystem::exists(dir + "/split/summary.json"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/split/timeseries.csv.partial"));
  // A resumed run may change outputs only.
  try {
    Simulation::resume(dir + "/split/checkpoint.bin", {"hydrate.salinity=3"});
    ADD_FAILURE() << "no error";
  } catch (const dem::config_error& e) {
    EXPECT_NE(std::string(e.what()).find("'hydrate.salinity'"), std::string::npos) << e.what();
  }
  // --analyse recomputes the metrics from the files: the same keys in the same order, the same values
  // to the precision of timeseries.csv.
  const auto written = nlohmann::ordered_json::parse(dem::read_file(dir + "/whole/summary.json"));
  dem::analyse_run(dir + "/whole");
  const auto analysed = nlohmann::ordered_json::parse(dem::read_file(dir + "/whole/summary.json"));
  ASSERT_EQ(written.size(), analysed.size());
  for (auto a = written.begin(), b = analysed.begin(); a != written.end(); ++a, ++b) {
    ASSERT_EQ(a.key(), b.key());
    if (a->is_number() && b->is_number())
      EXPECT_NEAR(a->get<double>(), b->get<double>(), 1e-6 * std::fabs(a->get<double>())) << a.key();
    else if (a->is_object() && b->is_object())
      EXPECT_NEAR((*a)["stress_Pa"].get<double>(), (*b)["stress_Pa"].get<double>(),
                  1e-6 * (*a)["stress_Pa"].get<double>()) << a.key();
    else
      EXPECT_EQ(*a, *b) << a.key();
  }
  EXPECT_EQ(analysed["status"], "complete");
  // Only the keys of an isotropic compression: its yield, no shear strength, no CSR or CTC load.
  EXPECT_TRUE(written.contains("yield_macro") && written.contains("yield_micro_log"));
  for (const char* key : {"peak_q_Pa", "peak_axial_strain", "residual_q_Pa", "e50_Pa", "stress_ratio",
                          "confining_stress_Pa"})
    EXPECT_FALSE(written.contains(key)) << key;
  std::filesystem::remove_all(dir);
}

TEST_F(Sample, ContactStatesAsTextResumeBitIdentically) {
  THMC_DEM_PHYSICS_ONLY();
  // output.contacts writes every contact's state as text beside each checkpoint (the library's
  // portable format, thmc/state_text.hpp); a run resumed with those states in place of the
  // checkpoint's (--contacts) ends exactly where the plain resume ends, broken bonds included.
  Config c = base();
  c.salinity = 10;
  c.final_stress = 4e6;
  const std::string dir = temp_dir("contacts_text");
  c.out = dir + "/first";
  c.checkpoint_interval = 3000;
  c.contacts = true;
  const std::int64_t start = Simulation(c).step_index();
  c.max_steps = start + 9000;
  Simulation first(c);
  first.run();
  ASSERT_EQ(first.stage(), dem::Stage::load);
  const std::string text = dem::read_file(dir + "/first/contacts.txt");
  ASSERT_EQ(text.rfind("# thmc contact states\nformat 1\n", 0), 0u);
  Simulation plain = Simulation::resume(dir + "/first/checkpoint.bin", {"output.dir=" + dir + "/plain"});
  Simulation from_text = Simulation::resume(dir + "/first/checkpoint.bin", {"output.dir=" + dir + "/text"});
  from_text.load_contacts(text, "contacts.txt");
  std::size_t broken = 0;
  const std::size_t listed = from_text.contacts().size();
  for (const dem::Contact& k : from_text.contacts()) broken += k.state.bond_status == thmc::BondStatus::broken;
  EXPECT_GT(broken, 0u) << "no broken bond in the file: the test would not carry one";
  // The text's states are the ones used: with one bond's normal force changed in the text, the
  // run moves differently.
  std::vector<std::string> lines;
  for (std::size_t at = 0; at < text.size(); at = text.find('\n', at) + 1) lines.push_back(text.substr(at, text.find('\n', at) - at));
  const auto words = [](const std::string& l) {
    std::vector<std::string> w;
    std::istringstream in(l);
    for (std::string x; in >> x;) w.push_back(x);
    return w;
  };
  const std::vector<std::string> columns = words(lines[5]);
  const std::size_t status = std::size_t(std::find(columns.begin(), columns.end(), "bond_status") - columns.begin()) - 1;
  const std::size_t force = std::size_t(std::find(columns.begin(), columns.end(), "bond_normal_force:N") - columns.begin()) - 1;
  ASSERT_LT(status, columns.size());
  ASSERT_LT(force, columns.size());
  std::string altered;
  bool done = false;
  for (std::size_t n = 0; n < lines.size(); ++n) {
    std::vector<std::string> w = words(lines[n]);
    if (n > 5 && !done && w.size() + 1 == columns.size() && w[status] == "1") {
      w[force] = "0.001";  // N
      done = true;
      std::string l;
      for (const auto& x : w) l += (l.empty() ? "" : " ") + x;
      altered += l + "\n";
    } else {
      altered += lines[n] + "\n";
    }
  }
  ASSERT_TRUE(done);
  Simulation from_altered = Simulation::resume(dir + "/first/checkpoint.bin", {"output.dir=" + dir + "/altered"});
  from_altered.load_contacts(altered, "altered.txt");
  plain.advance(4000);
  from_text.advance(4000);
  from_altered.advance(4000);
  expect_same(plain, from_text);
  EXPECT_NE(0, std::memcmp(plain.positions().data(), from_altered.positions().data(), plain.size() * sizeof(Vec)));
  // A file that does not hold this run's contacts is refused, naming what is wrong.
  std::string without_last = text.substr(0, text.rfind('\n', text.size() - 2) + 1);
  without_last.replace(without_last.find("contacts "), without_last.find('\n', without_last.find("contacts ")) -
                                                            without_last.find("contacts "),
                       "contacts " + std::to_string(listed - 1));
  for (const auto& [bad, message] : std::vector<std::pair<std::string, std::string>>{
           {without_last, "no state for the listed contact of particles"},
           {text.substr(0, text.size() - 2) + "x\n", "does not read as its type"},
           {"# thmc contact states\nformat 9\n", "contacts.txt:2: format 9"}}) {
    Simulation s = Simulation::resume(dir + "/first/checkpoint.bin", {"output.dir=" + dir + "/bad"});
    try {
      s.load_contacts(bad, "contacts.txt");
      ADD_FAILURE() << "no error for: " << message;
    } catch (const dem::config_error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove_all(dir);
}

TEST_F(Sample, SummaryHasOnlyTheKeysOfItsTest) {
  // A triaxial compression, run to its end through the files: its shear strength and confining
  // stress, no yield of a compression, no stress ratio; --analyse of a summary that carries keys of
  // another test removes them.
  Config c = triaxial(0.02);
  c.energy = false;
  c.kernel = "scalar";  // (the sample run under the sanitizers that walks the scalar kernel)
  const std::string dir = temp_dir("summary_keys");
  c.out = dir;
  Simulation s(c);
  s.run();
  ASSERT_EQ(s.stage(), dem::Stage::done);
  auto j = nlohmann::ordered_json::parse(dem::read_file(dir + "/summary.json"));
  for (const char* key : {"peak_q_Pa", "peak_axial_strain", "residual_q_Pa", "e50_Pa", "confining_stress_Pa"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["fitted_range_caveats"], nlohmann::ordered_json::array());  // 278 K, 3 wt%: inside the data
  for (const char* key : {"yield_macro", "yield_micro", "yield_macro_log", "yield_micro_log", "stress_ratio",
                          "energy_residual_J", "environment_increments"})
    EXPECT_FALSE(j.contains(key)) << key;
  j["yield_macro"] = nullptr;  // as an older summary had it
  dem::write_atomically(dir + "/summary.json", j.dump(2));
  dem::analyse_run(dir);
  j = nlohmann::ordered_json::parse(dem::read_file(dir + "/summary.json"));
  EXPECT_FALSE(j.contains("yield_macro"));
  EXPECT_TRUE(j.contains("peak_q_Pa"));
  std::filesystem::remove_all(dir);
}

TEST_F(Sample, ImpossibleSaturationIsNamed) {
  Config c = base();
  c.saturation = 0.99;  // more hydrate than the bonds of this packing can hold at lambda = 1
  const std::string message = config_error_of(c);
  EXPECT_NE(message.find("key 'hydrate.saturation' = 0.99"), std::string::npos) << message;
}

TEST_F(Sample, SampleFileMustMatchTheSampleKeys) {
  Config c = base();
  c.particles = 400;
  const std::string message = config_error_of(c);
  EXPECT_NE(message.find("key 'sample.particles' = 400"), std::string::npos) << message;
}

}  // namespace
