// Reference DEM tests of environment paths (test = env, src/environment.cpp): the path and its
// increments, a bonded pair under a constant load whose environment changes (survival and failure
// predicted from the library's strength functions alone), and a 300-sphere sample held at a constant
// stress: still when its environment does not change, the same on both kernels, restart-exact,
// and following sigma' = sigma - P under a constant total stress.
#include <thmc/hydrate/dissociation.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "config.hpp"
#include "dem.hpp"
#include "environment.hpp"
#include "temp_dir.hpp"

namespace {

using dem::Config;
using dem::Simulation;
using dem::Vec;

constexpr double pi = 3.14159265358979323846;

std::string error_of(const Config& c) {
  try {
    Simulation s(c);
  } catch (const dem::config_error& e) {
    return e.what();
  }
  return "";
}

Config env_config(const std::string& path) {
  Config c;
  c.test = "env";
  c.env_path = path;
  return c;
}

// ---------------------------------------------------------------- the path

TEST(EnvironmentPath, BadPathsNameTheKey) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"0 278 10e6 0", "key 'environment.path' = '0 278 10e6 0': a path needs at least two points"},
      {"0 278 10e6 0; 1 278 9e6", "key 'environment.path' = '1 278 9e6': a point is four numbers"},
      {"0 278 10e6 0; 1 278 abc 0", "'abc' is not a number"},
      {"0 278 10e6 0; 0 278 9e6 0", "key 'environment.path' = '0 278 9e6 0': times must increase"},
      {"0 278 10e6 0; 1 278 -1 0", "P = -1 Pa must be >= 1000 Pa"},
      // input no user can mean: the library's domain, naming the likely unit
      {"0 278 10e6 0; 1 5 9e6 0", "key 'environment.path' = '1 5 9e6 0': T = 5 K must be >= 100 K: far colder than "
                                  "any condition of the model; a temperature in degrees C or F?"},
      {"0 278 10e6 0; 1 278 9 0", "P = 9 Pa must be >= 1000 Pa: below any hydrate's stability (2.2 MPa at 273 K); a "
                                  "pressure in MPa or bar?"},
      {"0 278 10e6 0; 1 278 9e6 30", "w must be in [0, 26.4] wt%"},
      {"0 290 10e6 0; 1 278 9e6 0", "the path must start where the bonds form: T = 278 K"},
  };
  for (const auto& [path, message] : cases) {
    const std::string e = error_of(env_config(path));
    EXPECT_NE(e.find(message), std::string::npos) << path << ": " << e;
  }
  Config c = env_config("0 278 10e6 0; 1 278 3e6 0");
  c.env_stress_control = "total";
  c.env_stress = 8e6;
  EXPECT_NE(error_of(c).find("key 'environment.stress' = '8e+06': a total stress must exceed the path's largest "
                             "pore pressure, 1e+07 Pa"),
            std::string::npos)
      << error_of(c);
  Config d;
  EXPECT_NE(error_of(env_config("")).find("key 'environment.path' = '': a path needs at least two points"),
            std::string::npos);
  EXPECT_THROW(dem::apply_assignment(d, "environment.stress_control=both", "cli"), dem::config_error);
  EXPECT_THROW(dem::apply_assignment(d, "environment.step_pressure=0", "cli"), dem::config_error);
}

TEST(EnvironmentPath, IncrementsCutEverySegmentWithinTheSteps) {
  Config c = env_config("0 278 10e6 0; 100 278 9e6 0; 300 280 9e6 1");
  c.env_step_pressure = 0.25e6;   // segment 1: 4 increments
  c.env_step_temperature = 0.5;   // segment 2: 4 by T
  c.env_step_salinity = 0.1;      //            10 by w
  const auto path = dem::environment_path(c);
  const std::vector<double> t = dem::environment_increments(c, path);
  ASSERT_EQ(t.size(), 1u + 4u + 10u);
  EXPECT_EQ(t.front(), 0.0);
  EXPECT_EQ(t[4], 100.0);
  EXPECT_EQ(t.back(), 300.0);
  EXPECT_DOUBLE_EQ(t[1], 25.0);
  EXPECT_DOUBLE_EQ(t[5], 120.0);
  const dem::EnvironmentPoint p = dem::environment_at(path, 200);
  EXPECT_DOUBLE_EQ(p.temperature, 279.0);
  EXPECT_DOUBLE_EQ(p.pressure, 9e6);
  EXPECT_DOUBLE_EQ(p.salinity, 0.5);
  EXPECT_EQ(dem::environment_at(path, 1e9).salinity, 1.0);  // constant beyond the end
  // A front: uniform steps at the finest segment's (20 s) until t_end + delay.
  c.env_delay = 60;
  const std::vector<double> f = dem::environment_increments(c, path);
  ASSERT_EQ(f.size(), 1u + 18u);
  EXPECT_EQ(f.back(), 360.0);
}

TEST(EnvironmentPath, FileGivesTheSamePathAsTheKey) {
  const std::string dir = dem_test::temp_dir("path_file");
  const std::string file = dir + "/path.txt";
  std::FILE* f = std::fopen(file.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs("# t T P w\n0 278 10e6 0   # formation\n\n100 278 9e6 0\n300 280 9e6 1\n", f);
  std::fclose(f);
  Config inline_path = env_config("0 278 10e6 0; 100 278 9e6 0; 300 280 9e6 1");
  Config from_file = env_config("");
  from_file.env_path_file = file;
  const auto a = dem::environment_path(inline_path), b = dem::environment_path(from_file);
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].time, b[k].time);
    EXPECT_EQ(a[k].temperature, b[k].temperature);
    EXPECT_EQ(a[k].pressure, b[k].pressure);
    EXPECT_EQ(a[k].salinity, b[k].salinity);
  }
  EXPECT_EQ(dem::environment_increments(inline_path, a), dem::environment_increments(from_file, b));
  from_file.env_path = inline_path.env_path;  // both: refused
  EXPECT_NE(error_of(from_file).find("key 'environment.path_file'"), std::string::npos) << error_of(from_file);
  from_file.env_path.clear();
  from_file.env_path_file = dir + "/missing.txt";
  EXPECT_NE(error_of(from_file).find("key 'environment.path_file' = '" + dir + "/missing.txt': cannot read"),
            std::string::npos)
      << error_of(from_file);
  std::filesystem::remove_all(dir);
}

// ---------------------------------------------------------------- a bonded pair under a constant load

// Two touching spheres of radius r along x in a box they do not touch; lambda = 0.9 (S_MH from the
// library's saturation function), bonds formed at 278 K, 10 MPa, 0 wt%, geometric L, and the given path.
Simulation bonded_pair(double r, const std::string& path) {
  const Vec lo{-1.1, -1.1, -1.1}, hi{3.1, 1.1, 1.1};
  const Vec size = hi - lo;
  const double void_volume = size.x * size.y * size.z * r * r * r - 2 * 4.0 / 3.0 * pi * r * r * r;
  const std::vector<thmc::ParticlePair<double>> pair = {{r, r, 0.0}};
  Config c = env_config(path);
  c.particles = 2;
  c.initial_solid_fraction = 0.01;  // the generated pair is replaced below
  c.normalisation = "geometric";
  c.saturation = thmc::hydrate_saturation(pair, void_volume, 0.9, 0.05).saturation;
  c.env_step_temperature = c.env_step_pressure = c.env_step_salinity = 1e9;  // one increment a segment
  Simulation sim(c);
  sim.set_particles({Vec{0, 0, 0}, Vec{2 * r, 0, 0}}, {r, r}, lo * r, hi * r);
  EXPECT_EQ(sim.form_hydrate(), 1u);
  return sim;
}

// The path "k T P_k w; ..." with one point a second, and the library's properties at each point.
struct Path {
  std::string text;
  std::vector<thmc::HydrateProperties<double>> hydrate;
};
Path make_path(const std::vector<std::array<double, 3>>& points) {
  Path p;
  thmc::HydrateOptions<double> options{};
  options.normalisation = thmc::Normalisation::geometric;
  for (std::size_t k = 0; k < points.size(); ++k) {
    char b[96];
    std::snprintf(b, sizeof b, "%zu %.10g %.10g %.10g; ", k, points[k][0], points[k][1], points[k][2]);
    p.text += b;
    p.hydrate.push_back(thmc::hydrate_properties(thmc::Environment<double>{points[k][0], points[k][1], points[k][2]}, options));
  }
  return p;
}

// Holds the pair stretched so that the bond carries `tension` (N); then walks the path's points,
// one compute_forces at the same positions after each (the load stays: nothing moves). Returns the
// index of the point after which the bond was found broken (-1: it survived).
int walk(Simulation& sim, double r, double tension, std::size_t points, double* held = nullptr) {
  const double dt = 1e-8;
  sim.set_time_step(dt);
  sim.compute_forces(false);  // at the formation gap
  const double kn = sim.contacts()[0].state.bond.normal_stiffness;
  const double stretch = tension / kn;
  sim.set_position(1, Vec{2 * r + stretch, 0, 0});
  sim.set_velocity(1, Vec{stretch / dt, 0, 0}, Vec{});
  sim.compute_forces(false);
  sim.set_velocity(1, Vec{}, Vec{});
  if (held) *held = -sim.contacts()[0].state.bond_normal_force;
  for (std::size_t k = 0; k < points; ++k) {
    sim.apply_environment(double(k));
    sim.compute_forces(false);
    if (!dem::Model::bonded(sim.contacts()[0].state)) return int(k);
    // The load is held: nothing moved.
    if (tension > 0) {
      EXPECT_NEAR(-sim.contacts()[0].state.bond_normal_force / tension, 1.0, 1e-6) << "point " << k;
    }
  }
  return -1;
}

TEST(EnvironmentPair, BondUnderLoadFailsOnTheStepItsStrengthDropsBelowTheLoad) {
  const double r = 1e-4;
  // Depressurisation at 278 K, 0 wt%: 10 MPa down to 2 MPa in steps of 0.1 MPa (P_eq = 3.87 MPa).
  std::vector<std::array<double, 3>> points;
  for (int k = 0; k <= 80; ++k) points.push_back({278.0, 10e6 - k * 0.1e6, 0.0});
  const Path path = make_path(points);
  Simulation probe = bonded_pair(r, path.text);
  const double rb = probe.radius_multiplier() * r;  // equal spheres at g = 0: R_b = lambda r
  EXPECT_NEAR(probe.contacts()[0].state.bond.bond_radius / rb, 1.0, 1e-12);
  const double area = pi * rb * rb;
  const double r0 = path.hydrate[0].tensile_strength * area;  // R_nt at formation (eq. 6a)
  ASSERT_GT(r0, 0);
  // The increments are the points themselves.
  const auto t = dem::environment_increments(probe.config(), dem::environment_path(probe.config()));
  ASSERT_EQ(t.size(), points.size());

  for (const double share : {0.3, 0.6, 0.9}) {
    const double load = share * r0;
    // Predicted: the first point whose R_nt = sigma_t A_b is at or below the load (pure tension:
    // eq. 5 fails when F_n <= -R_nt).
    int predicted = -1;
    for (std::size_t k = 0; k < points.size() && predicted < 0; ++k)
      if (path.hydrate[k].tensile_strength * area <= load) predicted = int(k);
    ASSERT_GT(predicted, 0) << share;
    ASSERT_GT(path.hydrate[std::size_t(predicted)].compressive_strength, 0) << "still inside the field";
    Simulation sim = bonded_pair(r, path.text);
    double held = 0;
    const int broke = walk(sim, r, load, points.size(), &held);
    EXPECT_NEAR(held / load, 1.0, 1e-6);
    EXPECT_EQ(broke, predicted) << "load " << share << " R_nt(10 MPa); predicted at P = "
                                << points[std::size_t(predicted)][1] << " Pa";
    EXPECT_EQ(sim.bonds()[0].fate, dem::Fate::broken_on(thmc::FailureSide::tension));  // strength left: a side of the envelope
    EXPECT_EQ(sim.forces()[0].x, 0.0);
    // The same load on a path that stops one point short of the prediction: it survives.
    Simulation inside = bonded_pair(r, make_path({points.begin(), points.begin() + predicted}).text);
    EXPECT_EQ(walk(inside, r, load, std::size_t(predicted)), -1) << share;
    EXPECT_TRUE(dem::Model::bonded(inside.contacts()[0].state));
    // Its stiffness followed E_b: K_nb scales with E_b (eq. 17), the geometry unchanged.
    EXPECT_NEAR(inside.contacts()[0].state.bond.normal_stiffness / probe.contacts()[0].state.bond.normal_stiffness,
                path.hydrate[std::size_t(predicted) - 1].youngs_modulus / path.hydrate[0].youngs_modulus, 1e-12);
  }
}

#if !THMC_DEM_DISSOCIATION
TEST(EnvironmentPair, UnloadedBondFailsAtOnceOutsideTheStabilityField) {
  const double r = 1e-4;
  // Heating at 10 MPa, 0 wt%: 278 K to 290 K in steps of 0.25 K; T_eq = 285.3 K.
  std::vector<std::array<double, 3>> points;
  for (int k = 0; k <= 48; ++k) points.push_back({278.0 + 0.25 * k, 10e6, 0.0});
  const Path path = make_path(points);
  int outside = -1;  // first point with L = 0 (no strength)
  for (std::size_t k = 0; k < points.size() && outside < 0; ++k)
    if (!(path.hydrate[k].compressive_strength > 0)) outside = int(k);
  ASSERT_GT(outside, 0);
  EXPECT_EQ(thmc::stability_zone(points[std::size_t(outside)][0], 10e6, 0.0), thmc::Zone::III);
  EXPECT_NE(thmc::stability_zone(points[std::size_t(outside) - 1][0], 10e6, 0.0), thmc::Zone::III);
  Simulation sim = bonded_pair(r, path.text);
  EXPECT_EQ(walk(sim, r, 0.0, points.size()), outside);  // zero load: only L = 0 breaks it
  EXPECT_EQ(sim.bonds()[0].fate, dem::Fate::stability());
  EXPECT_EQ(sim.environment().broken_stability, 1);
  EXPECT_EQ(sim.environment().stable_bonds, 0);
}
#else
// Built with THMC_DEM_DISSOCIATION (beyond the paper): outside the field the bond keeps its last
// properties and its radius recedes at the Kim-Bishnoi rate; at a constant environment it falls
// linearly, R_b(t) = R_b0 - |dR/dt| t, and the bond breaks (no strength left) on the first
// increment with R_b = 0.
TEST(EnvironmentPair, BondOutsideTheFieldDissociatesAtTheKimBishnoiRate) {
  const double r = 1e-4;
  const double v = -thmc::bond_radius_rate(290.0, 10e6, 0.0);  // outside: T_eq(10 MPa, 0 wt%) = 285.3 K
  ASSERT_GT(v, 0);
  Simulation probe = bonded_pair(r, "0 278 10e6 0; 1 290 10e6 0");
  const double r0 = probe.contacts()[0].state.bond.bond_radius;
  const double gone = r0 / v;  // s
  // 278 K to 290 K in the first second, then held: increments every gone / 10 up to 2 gone.
  std::string path = "0 278 10e6 0; 1 290 10e6 0";
  for (int k = 1; k <= 20; ++k) path += "; " + std::to_string(1 + k * gone / 10) + " 290 10e6 0";
  Simulation sim = bonded_pair(r, path);
  const auto times = dem::environment_increments(sim.config(), dem::environment_path(sim.config()));
  ASSERT_EQ(times.size(), 22u);
  const auto formed = sim.contacts()[0].state.bond;
  thmc::HydrateOptions<double> options{};
  options.normalisation = thmc::Normalisation::geometric;
  const double sigma_t = thmc::hydrate_properties(thmc::Environment<double>{278.0, 10e6, 0.0}, options).tensile_strength;
  sim.set_time_step(1e-8);
  sim.compute_forces(false);
  int broke = -1;
  for (std::size_t k = 0; k < times.size() && broke < 0; ++k) {
    sim.apply_environment(times[k]);
    const double expected = std::max(0.0, r0 - v * times[k]);  // closed form
    const auto& bond = sim.contacts()[0].state.bond;
    EXPECT_NEAR(bond.bond_radius / r0, expected / r0, 1e-12) << "t = " << times[k];
    if (expected > 0) {
      EXPECT_NEAR(bond.normal_stiffness / formed.normal_stiffness, std::pow(expected / r0, 2), 1e-9);
      EXPECT_NEAR(bond.tensile_resistance / (sigma_t * pi * expected * expected), 1.0, 1e-9);  // strength kept
    }
    sim.compute_forces(false);
    if (!dem::Model::bonded(sim.contacts()[0].state)) broke = int(k);
  }
  int predicted = -1;
  for (std::size_t k = 0; k < times.size() && predicted < 0; ++k)
    if (r0 - v * times[k] <= 0) predicted = int(k);
  EXPECT_EQ(broke, predicted);
  EXPECT_EQ(sim.bonds()[0].fate, dem::Fate::stability());
}
#endif

// ---------------------------------------------------------------- a 300-sphere sample

class EnvironmentSample : public ::testing::Test {
 protected:
  static Config base() {
    Config c;
    c.particles = 300;
    c.prepare_strain_rate = 200;
    c.log_stress_rate = 3000;
    c.normalisation = "geometric";
    c.progress_interval = 0;
    c.test = "env";
    c.salinity = 3;
    c.env_stress = 2e6;
    c.env_min_steps = 300;
    c.sample_file = sample_path(c);
    return c;
  }
  static std::string sample_path(const Config& c) { return sample_.path(c); }
  static void TearDownTestSuite() { sample_.remove(); }
  // Depressurisation 10 -> 3 MPa at 278 K, 3 wt% in steps of 0.5 MPa under 12 MPa total stress
  // (sigma' = 2 MPa rising to 9 MPa): bonds break by both sides and by L = 0.
  static Config depressurisation() {
    Config c = base();
    c.env_path = "0 278 10e6 3; 1 278 3e6 3";
    c.env_step_pressure = 0.5e6;
    c.env_stress_control = "total";
    c.env_stress = 12e6;
    return c;
  }
  static dem_test::PreparedSample sample_;
};
dem_test::PreparedSample EnvironmentSample::sample_{"environment"};

TEST_F(EnvironmentSample, StaysStillWhileItsEnvironmentDoesNotChange) {
  THMC_DEM_PHYSICS_ONLY();
  Config c = base();
  c.env_path = "0 278 10e6 3; 1 278 10e6 3";
  c.env_time_increment = 0.05;  // 20 increments of an unchanged environment
  Simulation s(c);
  while (s.stage() != dem::Stage::load) s.advance(1);
  const std::vector<Vec> start = s.positions();
  const double e0 = s.void_ratio();
  const std::size_t bonds0 = std::size_t(std::count_if(s.contacts().begin(), s.contacts().end(),
                                                       [](const dem::Contact& k) { return dem::Model::bonded(k.state); }));
  s.advance(c.max_steps);
  ASSERT_EQ(s.stage(), dem::Stage::done);
  EXPECT_EQ(s.environment().increment, 20);
  EXPECT_EQ(s.environment().unconverged, 0);
  // Displacements of the particles held by a bond (rattlers, free spheres in the voids, may drift).
  std::vector<bool> held(start.size(), false);
  for (const dem::Contact& k : s.contacts())
    if (dem::Model::bonded(k.state)) held[k.i] = held[k.j] = true;
  double moved = 0, mean = 0, rattler = 0;
  for (std::size_t k = 0; k < start.size(); ++k) {
    const double d = thmc::norm(s.positions()[k] - start[k]);
    mean += d / double(start.size());
    (held[k] ? moved : rattler) = std::max(held[k] ? moved : rattler, d);
  }
  const double strain = std::fabs(s.void_ratio() - e0) / (1 + e0);
  std::printf("unchanged environment, 20 increments, %lld steps: volumetric strain %.3g, displacement of bonded "
              "spheres up to %.3g r_mean (mean of all %.3g, free spheres up to %.3g)\n",
              static_cast<long long>(s.step_index()), strain, moved / c.mean_radius, mean / c.mean_radius,
              rattler / c.mean_radius);
  // Tolerances: 2e-4 in volumetric strain, 0.1 r_mean for any bonded sphere. The sample is still
  // settling when loading starts, and how far it settles is chaotic: runs that differ by 1e-9 to
  // 1e-7 of one term of the contact law (the mid-step spin term, docs/physics.md section 11) gave
  // volumetric strains of 4.8e-7 to 1.4e-4 and bonded displacements of 3.5e-5 to 0.071 r_mean,
  // with the law of today and the one before it alike. What must not happen at all is checked
  // exactly below: no bond breaks, none loses its stability, every increment converges.
  EXPECT_LT(strain, 2e-4);
  EXPECT_LT(moved, 0.1 * c.mean_radius);
  const std::size_t bonds1 = std::size_t(std::count_if(s.contacts().begin(), s.contacts().end(),
                                                       [](const dem::Contact& k) { return dem::Model::bonded(k.state); }));
  EXPECT_EQ(bonds1, bonds0);
  EXPECT_EQ(s.rows().back().stable_fraction, 1.0);
  EXPECT_EQ(s.rows().back().breakage_stability, 0.0);
}

// A pore-pressure gradient along z: depressurised to 4.8 MPa at the centre with dP/dz = 1 GPa/m
// (about +-0.6 MPa over the sample), the sites below P_eq = 4.668 MPa (278 K, 3 wt%), the lower part,
// leave the stability field; the upper part stays inside.
TEST_F(EnvironmentSample, PressureGradientTakesOnlyTheLowSitesOutOfTheField) {
  THMC_DEM_PHYSICS_ONLY();
  Config c = base();
  c.env_path = "0 278 10e6 3; 1 278 4.8e6 3";
  c.env_step_pressure = 0.4e6;
  c.env_pressure_gradient = 1e9;
  c.env_axis = "z";
  Simulation s(c);
  s.advance(c.max_steps);
  ASSERT_EQ(s.stage(), dem::Stage::done);
  const double p_eq = thmc::equilibrium_pressure(278.0, 3.0);
  const double centre = 0.5 * (s.axis(2).lo + s.axis(2).hi);
  const double z_eq = centre + (p_eq - 4.8e6) / 1e9;  // where the site pressure is P_eq
  std::size_t below = 0, stability_above = 0, stability = 0;
  for (const dem::Bond& b : s.bonds()) {
    const double z = 0.5 * (s.positions()[b.i].z + s.positions()[b.j].z);
    below += z < z_eq;
    if (b.fate == dem::Fate::stability()) {
      ++stability;
      stability_above += z > z_eq + 0.1 * c.mean_radius;  // sites move a little after they broke
    }
  }
  const double inside = s.rows().back().stable_fraction;
  std::printf("gradient: %zu of %zu bonds below P_eq's level, stable fraction %.3f, %zu broken at L = 0\n", below,
              s.bonds().size(), inside, stability);
  EXPECT_GT(inside, 0.2);
  EXPECT_LT(inside, 0.8);
  EXPECT_NEAR(inside, 1 - double(below) / double(s.bonds().size()), 0.02);
  EXPECT_EQ(stability_above, 0u);
  EXPECT_EQ(s.environment().pore_pressure, 4.8e6);  // the centre's
}

// A front (environment.delay along z): depressurised 10 -> 4 MPa over 1 s with a delay of 1 s, the
// bottom sees the path first; the fraction of bonds inside the field falls through intermediate values
// and never rises.
TEST_F(EnvironmentSample, FrontTakesTheSampleOutOfTheFieldStepByStep) {
  THMC_DEM_PHYSICS_ONLY();
  Config c = base();
  c.env_path = "0 278 10e6 3; 1 278 4e6 3";
  c.env_step_pressure = 0.5e6;
  c.env_delay = 1;
  c.env_axis = "z";
  Simulation s(c);
  s.advance(c.max_steps);
  ASSERT_EQ(s.stage(), dem::Stage::done);
  EXPECT_EQ(s.environment().time, 2.0);  // until the front has crossed: t_end + delay
  double previous = 1;
  int between = 0;
  for (const dem::Row& r : s.rows()) {
    if (r.equilibrated == 0) continue;
    EXPECT_LE(r.stable_fraction, previous);
    previous = r.stable_fraction;
    between += r.stable_fraction > 0.05 && r.stable_fraction < 0.95;
  }
  std::printf("front: %d settled increments with 5-95 %% of the bonds inside the field\n", between);
  EXPECT_GE(between, 2);
  EXPECT_EQ(s.rows().back().stable_fraction, 0.0);
}

void expect_same(const Simulation& a, const Simulation& b) {
  ASSERT_EQ(a.step_index(), b.step_index());
  ASSERT_EQ(a.rows().size(), b.rows().size());
  EXPECT_EQ(0, std::memcmp(a.rows().data(), b.rows().data(), a.rows().size() * sizeof(dem::Row)));
  EXPECT_TRUE(a.state_bytes() == b.state_bytes());
}

TEST_F(EnvironmentSample, DepressurisationUnderTotalStressOnBothKernelsAndThroughARestart) {
  THMC_DEM_PHYSICS_ONLY();
  const Config c = depressurisation();
  Simulation batch(c);
  ASSERT_EQ(batch.config().kernel, "batch");
  batch.advance(c.max_steps);
  ASSERT_EQ(batch.stage(), dem::Stage::done);
  const dem::Row& end = batch.rows().back();
  // Terzaghi: the walls end at sigma' = 12 - 3 = 9 MPa.
  EXPECT_EQ(batch.environment().target_axial, 9e6);
  EXPECT_NEAR(end.sz / 9e6, 1.0, c.env_stress_tolerance);
  EXPECT_NEAR(end.sx / 9e6, 1.0, c.env_stress_tolerance);
  EXPECT_EQ(end.pore_pressure, 3e6);
  EXPECT_GT(end.breakage_tension + end.breakage_compression, 0.2);
  // The energy budget closes with the environment's own term, the stored energy the updates of E_b
  // changed at constant force (docs/physics.md section 16).
  std::printf("depressurisation: boundary work %.4e J, environment %.4e J, breakage %.4e J, residual %.3e J\n",
              end.boundary_work, end.environment_energy, end.released_breakage, end.energy_residual);
  EXPECT_NE(end.environment_energy, 0.0);
  EXPECT_LT(std::fabs(end.energy_residual), 0.005 * std::fabs(end.boundary_work));
#if !THMC_DEM_DISSOCIATION
  // Every bond broken by the end: by the envelope, or by L = 0 (P_eq = 4.67 MPa) if it outlived
  // the loading. How many do is chaotic: 0 to 0.5 % of them in runs that differ by 1e-9 to 1e-7 of
  // one term of the contact law (the single-bond tests above check the L = 0 mode itself).
  EXPECT_NEAR(end.breakage, 1.0, 1e-12);
  EXPECT_GE(end.breakage_stability, 0.0);
  EXPECT_LT(end.breakage_stability, 0.05);
#else
  // Dissociating bonds outlive the 1 s path (a bond takes about 25 minutes to go).
  EXPECT_LT(end.breakage, 1.0);
  EXPECT_EQ(end.breakage_stability, 0.0);
#endif
  EXPECT_EQ(end.stable_fraction, 0.0);
  EXPECT_GT(end.eps_v, 0.005);  // compacted as sigma' rose and the bonds went
  std::printf("depressurisation under 12 MPa total stress: eps_v %.4f, breakage tension %.3f compression %.3f "
              "L = 0 %.3f\n", end.eps_v, end.breakage_tension, end.breakage_compression, end.breakage_stability);

  // numerics.kernel = scalar: the same run to the bit.
  Config s = c;
  s.kernel = "scalar";
  Simulation scalar(s);
  scalar.advance(s.max_steps);
  expect_same(batch, scalar);

  // Stopped inside the path, checkpointed, restored and continued: the same run to the bit.
  Simulation first(c);
  while (first.stage() != dem::Stage::load || first.environment().increment < 6) first.advance(1);
  const std::string bytes = first.checkpoint();
  Simulation resumed(c);
  resumed.restore(bytes, "memory");
  resumed.advance(c.max_steps);
  expect_same(batch, resumed);
}

}  // namespace
