// A bonded pair under prescribed motion: the forces and torques LAMMPS gets from pair thmc equal
// the library's (thmc::ContactModel::step driven directly with the same kinematics) to 1e-12.
//
// The pair straddles a periodic boundary, rotates about it, spins, and is pulled and pushed with a
// growing amplitude: its bond is loaded in tension, shear, rolling and twisting until it breaks,
// then the grains collide. LAMMPS reneighbors every step, so the history goes through fix
// neigh/history's save / restore every step, and the half neighbor list flips between listing
// (1, image of 2) and (2, image of 1): the adapter's state transfer between the two sides is
// exercised, as are the wrap of positions and the ghost exchange.
//
// The reading of L (pair_style thmc normalisation): the library is driven with the reading the pair
// is given (published, exact; none given: geometric, which must be the pair's default), and also with
// a second reading, whose forces must differ from the pair's (so that the comparison sees the
// reading: at 278 K, 10 MPa, 3 wt% published and exact give about 9 times geometric's L, and
// published and exact differ by their rounding).
//
// Built with THMC_TEST_PLUGIN (the path of thmc.so), the styles come from `plugin load` into the
// LAMMPS library, as an input script would load them; otherwise from thmc_register().
#include <gtest/gtest.h>
#include <mpi.h>

#include <array>
#include <cstdint>
#include <sstream>
#include <type_traits>
#include <cmath>
#include <string>
#include <vector>

#include "atom.h"
#include "compute.h"
#include "domain.h"
#include "fix.h"
#include "force.h"
#include "neigh_list.h"
#include "input.h"
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <thmc/state_text.hpp>
#include "lammps.h"
#include "modify.h"
#include "pair_thmc.h"
#ifndef THMC_TEST_PLUGIN
#include "thmc_lammps.h"
#endif
#if THMC_TEST_DEM
#include "dem.hpp"  // the reference DEM (examples/dem), the other host of LammpsDemRoundTrip
#endif
#include "update.h"

using namespace LAMMPS_NS;
using Model = PairThmc::Model;
using V = thmc::Vec3<double>;

namespace {

constexpr double box = 0.0078125;   // m, periodic cube (2^-7: images of grid positions are exact)
constexpr double r1 = 1.0e-3, r2 = 0.8e-3;
constexpr double gap0 = 2.0e-5;     // m, below m_cri w_MH = 0.05 * 1.44e-3: the bond forms
constexpr double dt = 1.0e-6;       // s
constexpr int steps = 800;
constexpr double spin_rate = 2.0e3;  // rad/s, rigid rotation of the pair about z
constexpr double tilt = 0.3;         // rad, largest elevation of the pair axis

struct Kinematics {
  V x1, x2, v1, v2, w1, w2;
};

// Positions on a grid of 2^-50 m, so that a periodic image (x +- box) is exact: LAMMPS's wrap and
// ghost shift then change no bit, and the comparison sees the adapter alone.
V on_grid(const V &x) {
  const double q = std::ldexp(1.0, 50);
  return {std::nearbyint(x.x * q) / q, std::nearbyint(x.y * q) / q, std::nearbyint(x.z * q) / q};
}

// Prescribed motion at time t: centre on the x = 0 (= box) face, the axis turning about z, the
// separation oscillating with an amplitude that grows in time, spins = rigid rotation + offsets.
Kinematics motion(double t) {
  const double T = steps * dt;
  const double period = 60 * dt, om = 2 * M_PI / period;
  const double amp = 6.0e-5 * std::pow(t / T, 3), damp = 18.0e-5 * t * t / (T * T * T);
  const double d = r1 + r2 + gap0 + amp * std::sin(om * t);
  const double dd = damp * std::sin(om * t) + amp * om * std::cos(om * t);
  // axis: azimuth th turning about z, elevation ph changing sign (so the pair's "upper" sphere,
  // which decides where the half neighbor list holds it, changes)
  const double th = spin_rate * t, rate_ph = 3 * M_PI / T, ph = tilt * std::cos(rate_ph * t);
  const double dph = -tilt * rate_ph * std::sin(rate_ph * t);
  const V n{std::cos(ph) * std::cos(th), std::cos(ph) * std::sin(th), std::sin(ph)};
  const V dn = V{-std::cos(ph) * std::sin(th), std::cos(ph) * std::cos(th), 0.0} * spin_rate +
               V{-std::sin(ph) * std::cos(th), -std::sin(ph) * std::sin(th), std::cos(ph)} * dph;
  const V c{0.0, 0.5 * box + 2.0e-3 * t / T, 0.5 * box};
  const V vc{0.0, 2.0e-3 / T, 0.0};
  Kinematics k;
  k.x1 = on_grid(c - n * (0.5 * d));
  k.x2 = on_grid(c + n * (0.5 * d));
  k.v1 = vc - (n * dd + dn * d) * 0.5;
  k.v2 = vc + (n * dd + dn * d) * 0.5;
  // spins: the pair's rigid rotation n x dn/dt, plus offsets that load the bond in shear,
  // rolling and twisting
  const V rigid = thmc::cross(n, dn);
  k.w1 = rigid + V{4.0, -2.5, 3.0};
  k.w2 = rigid + V{-1.5, 3.5, -2.0};
  return k;
}

struct Sample {
  int step;
  int listed_from;  // the atom (tag) whose neighbor list holds the pair
  std::array<double, 3> f1, f2, t1, t2;
  // energy yes: the pair's stored and cumulative dissipated energy (pvector), compute
  // thmc/energy/atom's rows of atoms 1 and 2
  double stored = 0;
  std::array<double, PairThmc::energy_terms> dissipated{};
  std::array<double, PairThmc::energy_columns> atom1{}, atom2{};
};
std::vector<Sample> recorded;

// Per-atom environment of the second test: atom 1's salinity rises during the run.
bool per_atom_environment = false;
// The energy test: the run defines compute thmc/energy/atom (ID "energy").
bool energy_compute = false;
double salinity_1(double t) { return 2.0 + 6.0 * t / (steps * dt); }
void set_environment(LAMMPS *lmp, double t) {
  Atom *atom = lmp->atom;
  int flag = 0, cols = 0;
  const char *names[3] = {"thmc_temperature", "thmc_pore_pressure", "thmc_salinity"};
  const double value1[3] = {277.0, 9.0e6, salinity_1(t)}, value2[3] = {279.0, 11.0e6, 4.0};
  for (int k = 0; k < 3; ++k) {
    double *d = atom->dvector[atom->find_custom(names[k], flag, cols)];
    d[atom->map(1)] = value1[k];
    d[atom->map(2)] = value2[k];
  }
}
thmc::Environment<double> mean_environment(double t) {
  return {0.5 * (277.0 + 279.0), 0.5 * (9.0e6 + 11.0e6), 0.5 * (salinity_1(t) + 4.0)};
}

void set_atom(LAMMPS *lmp, int tag, const V &x, const V &v, const V &w) {
  Atom *atom = lmp->atom;
  const int i = atom->map(tag);
  ASSERT_GE(i, 0);
  ASSERT_LT(i, atom->nlocal);
  atom->x[i][0] = x.x; atom->x[i][1] = x.y; atom->x[i][2] = x.z;
  lmp->domain->remap(atom->x[i], atom->image[i]);
  atom->v[i][0] = v.x; atom->v[i][1] = v.y; atom->v[i][2] = v.z;
  atom->omega[i][0] = w.x; atom->omega[i][1] = w.y; atom->omega[i][2] = w.z;
}

// fix prescribe: sets both atoms' kinematics at the start of every step and records forces and
// torques at its end (after the reverse communication of ghost forces).
class FixPrescribe : public Fix {
 public:
  FixPrescribe(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg) {}
  int setmask() override { return FixConst::INITIAL_INTEGRATE | FixConst::END_OF_STEP; }
  void initial_integrate(int) override {
    const Kinematics k = motion(static_cast<double>(update->ntimestep) * dt);
    set_atom(lmp, 1, k.x1, k.v1, k.w1);
    set_atom(lmp, 2, k.x2, k.v2, k.w2);
    if (per_atom_environment) set_environment(lmp, static_cast<double>(update->ntimestep) * dt);
  }
  void end_of_step() override {
    const int i = atom->map(1), j = atom->map(2);
    const NeighList *list = force->pair->list;
    Sample s{static_cast<int>(update->ntimestep), list->numneigh[i] > 0 ? 1 : 2, {}, {}, {}, {}};
    for (int c = 0; c < 3; ++c) {
      s.f1[c] = atom->f[i][c];
      s.f2[c] = atom->f[j][c];
      s.t1[c] = atom->torque[i][c];
      s.t2[c] = atom->torque[j][c];
    }
    const int e = modify->find_compute("energy");
    if (e >= 0) {
      const double *extra = force->pair->pvector;
      s.stored = extra[PairThmc::stored_energy];
      for (int k = 0; k < PairThmc::energy_terms; ++k) s.dissipated[k] = extra[PairThmc::dissipated_energy + k];
      Compute *c = modify->compute[e];
      c->compute_peratom();
      for (int k = 0; k < PairThmc::energy_columns; ++k) {
        s.atom1[k] = c->array_atom[i][k];
        s.atom2[k] = c->array_atom[j][k];
      }
    }
    recorded.push_back(s);
  }
};
Fix *prescribe_creator(LAMMPS *lmp, int narg, char **arg) { return new FixPrescribe(lmp, narg, arg); }

double relative_error(const std::array<double, 3> &a, const V &b) {
  const double d = std::sqrt((a[0] - b.x) * (a[0] - b.x) + (a[1] - b.y) * (a[1] - b.y) + (a[2] - b.z) * (a[2] - b.z));
  const double s = thmc::norm(b);
  return s > 0 ? d / s : d;  // exact zero expected where the library gives zero
}

std::string name(const thmc::HydrateOptions<double> &o) {
  const thmc::SizeEffect<double> &e = o.size_effect;
  return std::string("normalisation ") + thmc::to_string(o.normalisation) + ", size_effect " + thmc::to_string(e.kind) +
         " " + thmc::shortest_decimal(e.kind == thmc::SizeEffectKind::constant ? e.alpha : e.weibull_modulus);
}

thmc::HydrateOptions<double> options_with(thmc::Normalisation reading,
                                          thmc::SizeEffect<double> size_effect = thmc::SizeEffect<double>{}) {
  thmc::HydrateOptions<double> o{};
  o.normalisation = reading;
  o.size_effect = size_effect;
  return o;
}

// The library alone with the kinematics of `recorded` and the reading `reading` (library defaults
// otherwise): the state after each recorded step, its forces, and the number of environment updates.
struct LibraryRun {
  std::vector<Model::State> states;
  std::vector<thmc::ContactForces<double>> forces;
  std::vector<thmc::EnergyIncrements<double>> energy;  // each step's (the law with the energy budget)
  std::vector<double> stored;                          // stored energy after each step
  int updates = 0;
  thmc::HydrateProperties<double> formation{};
};
LibraryRun run_library(int update_every, const thmc::HydrateOptions<double> &options) {
  LibraryRun out;
  const thmc::ContactParameters<double> params{};
  const thmc::BondParameters<double> bond{};
  const Kinematics k0 = motion(0.0);
  const thmc::Environment<double> env0 =
      per_atom_environment ? mean_environment(0.0) : thmc::Environment<double>{278.0, 10.0e6, 3.0};
  const thmc::ContactFrame<double> f0 =
      thmc::contact_frame(thmc::PairKinematics<double>{k0.x1, k0.x2, k0.v1, k0.v2, k0.w1, k0.w2, r1, r2});
  out.formation = thmc::hydrate_properties(env0, options,
                                           thmc::size_effect_volume(r1, r2, f0.gap, bond.radius_multiplier));
  EXPECT_TRUE(thmc::forms_bond(r1, r2, f0.gap, bond.radius_multiplier, bond.critical_slenderness));
  Model::State state = Model::create_bond(Model::State{}, thmc::bond_properties(r1, r2, f0.gap, bond, out.formation),
                                          out.formation.youngs_modulus);
  for (const Sample &s : recorded) {
    const Kinematics k = motion(s.step * dt);
    if (update_every > 0 && s.step % update_every == 0 && Model::bonded(state)) {
      state = Model::update_environment(state, thmc::hydrate_properties(mean_environment(s.step * dt), options));
      ++out.updates;
    }
    const thmc::PairKinematics<double> kin{k.x1, k.x2, k.v1, k.v2, k.w1, k.w2, r1, r2};
    // (the law with the energy budget: the same state and forces, and the step's energy)
    const PairThmc::EnergyModel::StepResult r = PairThmc::EnergyModel::step(params, state, kin, dt, s.step);
    state = r.state;
    out.states.push_back(state);
    out.forces.push_back(r.forces);
    out.energy.push_back(r.forces.energy);
    out.stored.push_back(Model::stored_energy(params, state, r1, r2).total());
  }
  return out;
}

// A LAMMPS with the two atoms at their kinematics of time t and pair_style thmc `style` (no
// bonds yet, no fixes that move them).
LAMMPS *bonded_pair_lammps(const std::string &style, double t = 0.0) {
  const char *args[] = {"thmc_bonded_pair", "-log", "none", "-screen", "none", "-nocite"};
  auto *lmp = new LAMMPS(6, const_cast<char **>(args), MPI_COMM_WORLD);
#ifdef THMC_TEST_PLUGIN
  lmp->input->one(std::string("plugin load ") + THMC_TEST_PLUGIN);
#else
  thmc_register(lmp);
#endif
  (*lmp->modify->fix_map)["prescribe"] = &prescribe_creator;
  const Kinematics k0 = motion(t);
  for (const std::string line :
       {"units si", "atom_style sphere", "boundary p p p", "newton on", "comm_modify vel yes",
        "atom_modify map array", "region box block 0 0.0078125 0 0.0078125 0 0.0078125", "create_box 1 box",
        "create_atoms 1 single 0.002 0.004 0.004", "create_atoms 1 single 0.005 0.004 0.004",
        "set atom 1 diameter 0.002", "set atom 2 diameter 0.0016", "set group all density 2650",
        "fix env all property/atom d_thmc_temperature d_thmc_pore_pressure d_thmc_salinity ghost yes",
        "neighbor 0.0002 bin", "neigh_modify every 1 delay 0 check no"})
    lmp->input->one(line);
  lmp->input->one("pair_style thmc " + style);
  for (const std::string line : {"pair_coeff * *", "timestep 1.0e-6"}) lmp->input->one(line);
  set_atom(lmp, 1, k0.x1, k0.v1, k0.w1);
  set_atom(lmp, 2, k0.x2, k0.v2, k0.w2);
  if (per_atom_environment) set_environment(lmp, t);
  return lmp;
}

// Runs the pair in LAMMPS (pair_style arguments `style`), then drives the library alone with the
// same kinematics and the reading `reading` and checks every step; update_every > 0: the bond
// follows the environment. The library with the reading `other` must differ from the pair.
void run_and_compare(const std::string &style, int update_every, const thmc::HydrateOptions<double> &reading,
                     const thmc::HydrateOptions<double> &other) {
  recorded.clear();
  LAMMPS *lmp = bonded_pair_lammps(style);
  lmp->input->one("fix form all thmc/form");
  lmp->input->one("fix move all prescribe");
  if (energy_compute) lmp->input->one("compute energy all thmc/energy/atom");
  lmp->input->one("run " + std::to_string(steps));
  delete lmp;

  // The library alone, same kinematics, same parameters (library defaults), the pair's reading.
  ASSERT_EQ(recorded.size(), static_cast<size_t>(steps));
  const LibraryRun lib = run_library(update_every, reading);
  const LibraryRun alt = run_library(update_every, other);
  double worst = 0.0, worst_other = 0.0;
  int intact_steps = 0, broken_steps = 0, overlap_steps = 0, listed_from_2 = 0, intact_from_2 = 0;
  const int updates = lib.updates;
  Model::State state{};
  for (std::size_t n = 0; n < recorded.size(); ++n) {
    const Sample &s = recorded[n];
    const Kinematics k = motion(s.step * dt);
    const thmc::PairKinematics<double> kin{k.x1, k.x2, k.v1, k.v2, k.w1, k.w2, r1, r2};
    const thmc::ContactForces<double> &forces = lib.forces[n];
    state = lib.states[n];
    worst_other = std::fmax(worst_other, relative_error(s.f1, alt.forces[n].force_i));
    intact_steps += Model::bonded(state) ? 1 : 0;
    broken_steps += state.bond_status == thmc::BondStatus::broken ? 1 : 0;
    overlap_steps += thmc::contact_frame(kin).gap < 0 ? 1 : 0;
    listed_from_2 += s.listed_from == 2 ? 1 : 0;
    intact_from_2 += s.listed_from == 2 && Model::bonded(state) ? 1 : 0;
    const double e[4] = {relative_error(s.f1, forces.force_i), relative_error(s.f2, -forces.force_i),
                         relative_error(s.t1, forces.torque_i), relative_error(s.t2, forces.torque_j)};
    for (double x : e) {
      worst = std::fmax(worst, x);
      EXPECT_LE(x, 1e-12) << "step " << s.step << " intact " << Model::bonded(state);
    }
  }
  // The run covered what it is meant to: an intact, loaded bond carried across the flips of the
  // list, its failure, and collisions after.
  EXPECT_GE(intact_steps, 50);
  EXPECT_GE(broken_steps, 50);
  EXPECT_GE(overlap_steps, 20);
  EXPECT_GE(intact_from_2, 20);
  EXPECT_GE(intact_steps - intact_from_2, 20);
  EXPECT_GE(steps - listed_from_2, 50);
  if (update_every > 0) {
    EXPECT_GE(updates, 3);
  }
  // The library with the other reading is told apart from the pair (far beyond the 1e-12 above).
  EXPECT_GT(worst_other, 1e-6) << "the pair's forces do not tell " << name(reading) << " from " << name(other);
  EXPECT_GT(std::fabs(lib.formation.compressive_strength / alt.formation.compressive_strength - 1.0), 1e-6);
  std::printf("bonded pair (%s): library with %s: at formation E_b %.6g Pa, sigma_c %.6g Pa, "
              "sigma_t %.6g Pa, L %.6g; with %s (must differ): sigma_c %.6g Pa, largest relative force "
              "difference %.3g\n",
              style.c_str(), name(reading).c_str(), lib.formation.youngs_modulus, lib.formation.compressive_strength,
              lib.formation.tensile_strength, lib.formation.stability_distance, name(other).c_str(),
              alt.formation.compressive_strength, worst_other);
  std::printf("bonded pair (%s): %d intact steps (%d listed from atom 2, %d environment updates), %d after "
              "breakage (failure side %d, term %d; %d overlapping), %d of %d steps listed from atom 2; worst "
              "relative difference %.3g\n",
              style.c_str(), intact_steps, intact_from_2, updates, broken_steps,
              static_cast<int>(state.failure_side), static_cast<int>(state.failure_term), overlap_steps,
              listed_from_2, steps, worst);
}

void run_and_compare(const std::string &style, int update_every, thmc::Normalisation reading,
                     thmc::Normalisation other) {
  run_and_compare(style, update_every, options_with(reading), options_with(other));
}

TEST(LammpsBondedPair, ForcesAndTorquesEqualTheLibrary) {
  per_atom_environment = false;
  run_and_compare("environment 278.0 10.0e6 3.0 normalisation published", 0, thmc::Normalisation::published,
                  thmc::Normalisation::exact);
}

// energy yes: the pair's stored energy and cumulative dissipation (compute pair thmc 26-32) and
// compute thmc/energy/atom's rows equal the library's energy budget driven with the same motion,
// through the bond's breakage and the collisions after it.
TEST(LammpsBondedPair, EnergiesEqualTheLibrary) {
  per_atom_environment = false;
  energy_compute = true;
  run_and_compare("environment 278.0 10.0e6 3.0 normalisation published energy yes", 0, thmc::Normalisation::published,
                  thmc::Normalisation::exact);
  energy_compute = false;
  const LibraryRun lib = run_library(0, options_with(thmc::Normalisation::published));
  thmc::EnergyIncrements<double> total{};
  double worst = 0, largest_stored = 0;
  const auto close = [&](double a, double b, double scale) {
    const double e = std::fabs(a - b) / scale;
    worst = std::fmax(worst, e);
    return e;
  };
  for (std::size_t n = 0; n < recorded.size(); ++n) {
    const Sample &s = recorded[n];
    total += lib.energy[n];
    largest_stored = std::fmax(largest_stored, lib.stored[n]);
    const thmc::EnergyIncrements<double> &d = lib.energy[n];
    const double terms[PairThmc::energy_terms] = {total.sliding, total.rolling, total.twisting,
                                                  total.damping, total.breakage, total.stiffness_change};
    const double step_terms[PairThmc::energy_terms] = {d.sliding, d.rolling, d.twisting, d.damping, d.breakage,
                                                       d.stiffness_change};
    const double scale = std::fmax(lib.stored[n], 1e-300);
    EXPECT_LE(close(s.stored, lib.stored[n], scale), 1e-12) << "step " << s.step;
    EXPECT_LE(close(s.atom1[0] + s.atom2[0], lib.stored[n], scale), 1e-12) << "step " << s.step;
    for (int k = 0; k < PairThmc::energy_terms; ++k) {
      const double cumulative = std::fmax(std::fabs(terms[k]), 1e-300);
      EXPECT_LE(close(s.dissipated[k], terms[k], cumulative), 1e-12) << "step " << s.step << " term " << k;
      EXPECT_LE(close(s.atom1[1 + k] + s.atom2[1 + k], step_terms[k], std::fmax(std::fabs(step_terms[k]), 1e-300)), 1e-12)
          << "step " << s.step << " term " << k;
    }
  }
  EXPECT_GT(total.breakage, 0.0);
  EXPECT_GT(total.sliding + total.rolling + total.twisting, 0.0);
  std::printf("bonded pair, energy yes: largest stored %.4g J, released at breakage %.4g J, slip after it %.4g J "
              "(sliding %.3g rolling %.3g twisting %.3g); worst relative difference %.3g\n",
              largest_stored, total.breakage, total.sliding + total.rolling + total.twisting, total.sliding,
              total.rolling, total.twisting, worst);
}

// Per-atom T, P, w (the bond sees the mean of its grains), salinity rising in time, the bond's
// properties following it every 25 steps (thmc::ContactModel::update_environment).
TEST(LammpsBondedPair, PerAtomEnvironmentFollowedByTheBond) {
  per_atom_environment = true;
  run_and_compare("environment/atom update 25 normalisation published", 25, thmc::Normalisation::published,
                  thmc::Normalisation::geometric);
}

// `normalisation exact`: the library with exact (eq. 21), told apart from published.
TEST(LammpsBondedPairNormalisation, ExactEqualsTheLibraryWithExact) {
  per_atom_environment = false;
  run_and_compare("environment 278.0 10.0e6 3.0 normalisation exact", 0, thmc::Normalisation::exact,
                  thmc::Normalisation::published);
}

// No normalisation keyword: the pair takes geometric (stated here, not taken from the library's
// default), told apart from published, the reading of the pair before the keyword.
TEST(LammpsBondedPairNormalisation, DefaultIsGeometric) {
  per_atom_environment = false;
  run_and_compare("environment 278.0 10.0e6 3.0", 0, thmc::Normalisation::geometric, thmc::Normalisation::published);
}

// size_effect constant alpha_s: the library with that alpha_s, told apart from the paper's 30.
TEST(LammpsBondedPairSizeEffect, ConstantEqualsTheLibrary) {
  per_atom_environment = false;
  run_and_compare("environment 278.0 10.0e6 3.0 normalisation published size_effect constant 3", 0,
                  options_with(thmc::Normalisation::published, thmc::constant_size_effect(3.0)),
                  options_with(thmc::Normalisation::published));
}

// size_effect weibull m: alpha_s from the bond's own volume at formation (thmc::size_effect_volume),
// told apart from the paper's constant 30.
TEST(LammpsBondedPairSizeEffect, WeibullEqualsTheLibrary) {
  per_atom_environment = false;
  run_and_compare("environment 278.0 10.0e6 3.0 normalisation published size_effect weibull 5.4647173", 0,
                  options_with(thmc::Normalisation::published, thmc::weibull_size_effect(5.4647173)),
                  options_with(thmc::Normalisation::published));
}

// The whole run with the pair's states written as text to `file` after `split` steps: the samples
// of steps split + 1 .. steps.
std::vector<Sample> run_writing_states(int split, const std::string &file) {
  recorded.clear();
  LAMMPS *a = bonded_pair_lammps("");
  a->input->one("fix form all thmc/form");
  a->input->one("fix move all prescribe");
  a->input->one("run " + std::to_string(split));
  a->input->one("thmc/states write " + file);
  recorded.clear();
  a->input->one("run " + std::to_string(steps - split));
  delete a;
  return recorded;
}

// A fresh LAMMPS (no bond formation, the atoms at their kinematics of step `from`) that reads the
// states of `file` and runs to the end: the samples of steps from + 1 .. steps.
std::vector<Sample> run_reading_states(int from, const std::string &file) {
  recorded.clear();
  LAMMPS *b = bonded_pair_lammps("", from * dt);
  b->input->one("reset_timestep " + std::to_string(from));
  b->input->one("fix move all prescribe");
  b->input->one("thmc/states read " + file);
  b->input->one("run " + std::to_string(steps - from));
  delete b;
  return recorded;
}

}  // namespace

// thmc/states (thmc/state_text.hpp): the pair's states written as text after `split` steps and
// read into a fresh LAMMPS (no bond formation, the atoms where they were) continue the run with the
// same forces and torques at every step; the file read by the library gives the pair's next step.
TEST(LammpsBondedPairStates, TextStatesContinueTheRun) {
  constexpr int split = 300;
  const std::string file =
      (std::filesystem::temp_directory_path() / ("thmc_states_" + std::to_string(::getpid()) + ".txt")).string();
  const std::vector<Sample> whole = run_writing_states(split, file);

  std::ifstream in(file);
  const auto records = thmc::read_states<Model::State>(in, file, "all");
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0].id_i, 1);
  EXPECT_EQ(records[0].id_j, 2);
  ASSERT_TRUE(Model::bonded(records[0].state)) << "the bond broke before the split: move it";

  const std::vector<Sample> continued = run_reading_states(split, file);
  ASSERT_EQ(continued.size(), whole.size());
  for (std::size_t n = 0; n < whole.size(); ++n) {
    ASSERT_EQ(continued[n].step, whole[n].step);
    EXPECT_EQ(continued[n].f1, whole[n].f1) << "step " << whole[n].step;
    EXPECT_EQ(continued[n].f2, whole[n].f2) << "step " << whole[n].step;
    EXPECT_EQ(continued[n].t1, whole[n].t1) << "step " << whole[n].step;
    EXPECT_EQ(continued[n].t2, whole[n].t2) << "step " << whole[n].step;
  }
  // The library as the other host: the file's state, stepped with the next step's kinematics.
  const Kinematics k = motion((split + 1) * dt);
  const thmc::PairKinematics<double> kin{k.x1, k.x2, k.v1, k.v2, k.w1, k.w2, r1, r2};
  const auto r = Model::step(thmc::ContactParameters<double>{}, records[0].state, kin, dt, split + 1);
  EXPECT_LE(relative_error(whole[0].f1, r.forces.force_i), 1e-12);
  EXPECT_LE(relative_error(whole[0].t1, r.forces.torque_i), 1e-12);
  EXPECT_LE(relative_error(whole[0].t2, r.forces.torque_j), 1e-12);
  std::remove(file.c_str());
}

#if THMC_TEST_DEM
namespace {
// The hosts number the spheres differently (LAMMPS: atom tags 1, 2; the DEM: particle indices 0,
// 1): the file's ids shifted by `by`, as a converter between the two hosts would do.
std::string renumbered(const std::string &text, const std::string &origin, std::int64_t by) {
  std::istringstream in(text);
  std::vector<thmc::ContactRecord<Model::State>> records = thmc::read_states<Model::State>(in, origin, "all");
  for (auto &r : records) {
    r.id_i += by;
    r.id_j += by;
  }
  std::ostringstream out;
  thmc::write_states(out, records, "all");
  return out.str();
}
}  // namespace

// The reference DEM as the other host of the portable states: the pair's states written by LAMMPS
// after `split` steps are read by the DEM, whose two particles follow the same prescribed motion;
// the DEM steps the pair through the breakage of its bond, writes the states after `handover`
// steps, and a fresh LAMMPS reads them and runs on. Every step's forces and torques, on either
// host, equal those of the uninterrupted LAMMPS run to 1e-12 (the DEM is compiled apart from the
// plugin, so not to the bit).
TEST(LammpsDemRoundTrip, ABondedPairMovesToTheDemAndBack) {
  static_assert(std::is_same_v<dem::State, Model::State>, "the DEM runs the pair's composition");
  ASSERT_EQ(std::string(dem::Composition::name), "all");
  constexpr int split = 300, handover = 700;
  const std::string stem = (std::filesystem::temp_directory_path() / ("thmc_dem_trip_" + std::to_string(::getpid()))).string();
  const std::string from_lammps = stem + "_lammps.txt", from_dem = stem + "_dem.txt";
  const std::vector<Sample> whole = run_writing_states(split, from_lammps);  // steps split + 1 .. steps

  // The DEM: the two particles where LAMMPS had them, its own neighbour list with LAMMPS's skin.
  dem::Config c;
  c.particles = 2;
  c.initial_solid_fraction = 0.01;                      // the generated pair is replaced below
  c.prepare_friction = c.contact.particle.friction;     // the library's default, as pair_coeff * *
  dem::Simulation sim(c);
  const Kinematics k0 = motion((split + 1) * dt);
  sim.set_particles({k0.x1, k0.x2}, {r1, r2}, V{-box, 0.0, 0.0}, V{box, box, box});
  sim.rebuild_neighbours(2.0e-4);
  sim.set_time_step(dt);
  ASSERT_EQ(sim.contacts().size(), 1u);
  sim.load_contacts(renumbered(dem::read_file(from_lammps), from_lammps, -1), from_lammps);
  ASSERT_TRUE(Model::bonded(sim.contacts()[0].state));
  double worst_dem = 0;
  int intact = 0, touching = 0;
  for (int n = split + 1; n <= handover; ++n) {
    const Kinematics k = motion(n * dt);
    sim.set_position(0, k.x1);
    sim.set_position(1, k.x2);
    sim.set_velocity(0, k.v1, k.w1);
    sim.set_velocity(1, k.v2, k.w2);
    sim.compute_forces(false);
    const Sample &s = whole[std::size_t(n - split - 1)];
    ASSERT_EQ(s.step, n);
    intact += Model::bonded(sim.contacts()[0].state) ? 1 : 0;
    touching += thmc::norm(k.x2 - k.x1) < r1 + r2 ? 1 : 0;
    for (double e : {relative_error(s.f1, sim.forces()[0]), relative_error(s.f2, sim.forces()[1]),
                     relative_error(s.t1, sim.torques()[0]), relative_error(s.t2, sim.torques()[1])}) {
      worst_dem = std::fmax(worst_dem, e);
      EXPECT_LE(e, 1e-12) << "DEM, step " << n;
    }
  }
  // The bond broke in the DEM, which kept its fate like that of a bond it had made itself, and the
  // grains then collided there.
  EXPECT_GE(intact, 20);
  EXPECT_LE(intact, handover - split - 40);
  EXPECT_GE(touching, 10);
  ASSERT_EQ(sim.bonds().size(), 1u);
  EXPECT_NE(sim.bonds()[0].fate, dem::Fate::intact());
  dem::write_atomically(from_dem, renumbered(sim.contacts_text(), "the DEM's contacts", +1));

  const std::vector<Sample> back = run_reading_states(handover, from_dem);
  ASSERT_EQ(back.size(), std::size_t(steps - handover));
  double worst_back = 0;
  for (std::size_t n = 0; n < back.size(); ++n) {
    const Sample &s = whole[n + (handover - split)];
    ASSERT_EQ(back[n].step, s.step);
    for (double e : {relative_error(back[n].f1, V{s.f1[0], s.f1[1], s.f1[2]}),
                     relative_error(back[n].t1, V{s.t1[0], s.t1[1], s.t1[2]}),
                     relative_error(back[n].t2, V{s.t2[0], s.t2[1], s.t2[2]})}) {
      worst_back = std::fmax(worst_back, e);
      EXPECT_LE(e, 1e-12) << "LAMMPS after the DEM, step " << s.step;
    }
  }
  std::printf("LAMMPS -> DEM -> LAMMPS: DEM steps %d-%d (bond intact for %d, then %s; %d touching), worst relative difference "
              "%.3g; LAMMPS after the DEM, steps %d-%d, worst %.3g\n",
              split + 1, handover, intact, dem::Fate::name(sim.bonds()[0].fate.code), touching, worst_dem, handover + 1, steps,
              worst_back);
  std::remove(from_lammps.c_str());
  std::remove(from_dem.c_str());
}
#endif

int main(int argc, char **argv) {
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  const int rc = RUN_ALL_TESTS();
  MPI_Finalize();
  return rc;
}
