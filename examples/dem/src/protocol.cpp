// Reference DEM: the test protocol (preparation, hydrate formation, IC / CTC / CSR) and the rows
// of the time series (the checkpoint format: checkpoint.cpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <type_traits>

#include <thmc/state_text.hpp>

#include "dem.hpp"
#include "size_effect.hpp"

namespace dem {
namespace {

// (2 N_c - N_p1) / (N_p - N_p1 - N_p0) from the per-particle contact counts.
double mechanical_coordination(const std::vector<std::uint32_t>& count, std::int64_t contacts) {
  std::int64_t p0 = 0, p1 = 0;
  for (std::uint32_t c : count) p0 += c == 0, p1 += c == 1;
  const double rattlers_out = double(std::int64_t(count.size()) - p1 - p0);
  return rattlers_out > 0 ? double(2 * contacts - p1) / rattlers_out : 0.0;
}

double von_mises(double xx, double yy, double zz, double xy, double xz, double yz) {
  return std::sqrt(0.5 * ((xx - yy) * (xx - yy) + (yy - zz) * (yy - zz) + (zz - xx) * (zz - xx)) +
                   3 * (xy * xy + xz * xz + yz * yz));
}

}  // namespace

// ---- construction ----

Simulation::Simulation(const Config& config) : cfg_(config) {
  validate(cfg_);
  set_parameters();
  if (!cfg_.sample_file.empty()) {
    load_sample(cfg_.sample_file);
    return;
  }
  generate();
  enter_stage(Stage::compress_1d);
}

Simulation::Simulation(const Config& config, NoSample) : cfg_(config) { set_parameters(); }

void Simulation::note_environment(double temperature, double salinity, const char* source, double path_time) {
  caveats_.first_seen(thmc::domain::caveats(temperature, salinity)).for_each([&](thmc::Caveat c) {
    std::cerr << "thmc_dem: warning: " << thmc::to_string(c) << ": " << thmc::domain::explain(c) << " (" << source
              << (std::isnan(path_time) ? "" : " at t = " + number(path_time) + " s") << ": T = " << number(temperature)
              << " K, w = " << number(salinity) << " wt%)" << std::endl;
  });
}

void Simulation::set_parameters() {
  if (cfg_.hydrate) note_environment(cfg_.temperature, cfg_.salinity, "keys hydrate.temperature, hydrate.salinity");
  params_ = cfg_.contact;
  if (stage_ == Stage::compress_1d) params_.particle.friction = cfg_.prepare_friction;
  try {
    thmc::validate(params_);
  } catch (const thmc::invalid_argument& e) {
    throw config_error(std::string("config: ") + e.what());
  }
}

// ---- stages ----

void Simulation::set_ramp(double from, double to) {
  ramp_from_ = from;
  ramp_to_ = to;
  ramp_start_ = time_;
}

void Simulation::enter_stage(Stage s) {
  stage_ = s;
  stage_start_time_ = time_;
  stage_start_step_ = step_;
  set_parameters();
  auto stress = [&](int a, double target, double rate) {
    axes_[a].mode = WallMode::stress;
    axes_[a].target = target;
    axes_[a].max_strain_rate = rate;
  };
  if (cfg_.test == "env" && s != Stage::compress_1d) {  // environment path (environment.cpp)
    env_enter_stage(s);
  } else if (s == Stage::compress_1d) {
    axes_[0].mode = axes_[1].mode = WallMode::fixed;
    stress(2, cfg_.prepare_stress, cfg_.prepare_strain_rate);
  } else if (s == Stage::consolidate) {  // CTC: isotropic ramp to the confining stress
    set_ramp(cfg_.prepare_stress, cfg_.confining_stress);
    for (int a = 0; a < 3; ++a) stress(a, ramp_from_, cfg_.servo_max_strain_rate);
  } else if (s == Stage::load) {
    if (cfg_.test == "ic") {
      set_ramp(cfg_.prepare_stress, cfg_.final_stress);
      for (int a = 0; a < 3; ++a) stress(a, ramp_from_, cfg_.servo_max_strain_rate);
    } else {  // ctc shear, csr: axial walls at a constant strain rate
      const double lateral = cfg_.test == "ctc" ? cfg_.confining_stress : cfg_.stress_ratio * wall_stress(2);
      for (int a = 0; a < 2; ++a) stress(a, lateral, cfg_.servo_max_strain_rate);
      axes_[2].mode = WallMode::strain_rate;
      axes_[2].target = cfg_.axial_strain_rate;
    }
  }
  ref_height_ = axes_[2].hi - axes_[2].lo;
  ref_volume_ = (axes_[0].hi - axes_[0].lo) * (axes_[1].hi - axes_[1].lo) * ref_height_;
}

void Simulation::after_preparation() {
  if (cfg_.test == "prepare") {
    stage_ = Stage::done;
    return;
  }
  if (cfg_.hydrate) form_hydrate();
  enter_stage(cfg_.test == "ctc" || cfg_.test == "env" ? Stage::consolidate : Stage::load);
}

void Simulation::update_targets() {
  if (cfg_.test == "env") return env_update_targets();
  for (int a = 0; a < 3; ++a)
    if (axes_[a].mode == WallMode::stress && ramp_to_ > 0 &&
        (stage_ == Stage::consolidate || (stage_ == Stage::load && cfg_.test == "ic")))
      axes_[a].target = std::min(ramp_to_, ramp_from_ * std::exp(cfg_.log_stress_rate * (time_ - ramp_start_)));
  if (stage_ == Stage::load && cfg_.test == "csr")
    axes_[0].target = axes_[1].target = cfg_.stress_ratio * wall_stress(2);
}

double Simulation::unbalanced_ratio() const {
  if (measure_.contacts == 0 || measure_.contact_force <= 0) return 1.0;
  return (measure_.unbalanced / double(size())) / (measure_.contact_force / double(measure_.contacts));
}

bool Simulation::stage_finished() {
  const Row& row = rows_.back();
  auto near = [](double value, double target) { return std::fabs(value / target - 1) < 0.01; };
  const bool quiet = unbalanced_ratio() < cfg_.prepare_tolerance;
  if (cfg_.test == "env" && stage_ != Stage::compress_1d) return env_stage_finished();
  switch (stage_) {
    case Stage::compress_1d:
      return near(wall_stress(2), cfg_.prepare_stress) && quiet && step_ - stage_start_step_ > 1000;
    case Stage::consolidate:
      return near(row.sx, ramp_to_) && near(row.sy, ramp_to_) && near(row.sz, ramp_to_) && quiet;
    case Stage::load:
      if (cfg_.test == "ic") return near(row.sx, ramp_to_) && near(row.sy, ramp_to_) && near(row.sz, ramp_to_);
      if (cfg_.test == "ctc") return row.eps_a >= cfg_.final_strain;
      return row.p >= cfg_.final_stress || row.eps_a >= cfg_.final_strain;
    case Stage::done: break;
  }
  return true;
}

void Simulation::next_stage() {
  if (stage_ == Stage::compress_1d) after_preparation();
  else if (stage_ == Stage::consolidate) enter_stage(Stage::load);
  else stage_ = Stage::done;
}

void Simulation::advance_one() {
  const bool measure =
      step_ % cfg_.sample_interval == 0 || (cfg_.vtk_interval > 0 && step_ % cfg_.vtk_interval == 0);
  single_step(measure);
  if (measure) {
    update_time_step();
    if (stage_finished()) next_stage();
  }
}

void Simulation::advance(std::int64_t n) {
  for (std::int64_t k = 0; k < n && stage_ != Stage::done; ++k) advance_one();
}

// ---- hydrate formation ----

std::size_t Simulation::form_hydrate() {
  const double rmax = *std::max_element(r_.begin(), r_.end());
  rebuild_neighbours(2 * cfg_.contact.bond.critical_slenderness * rmax);  // every candidate pair up to lambda = 1
  std::vector<thmc::ParticlePair<double>> pairs;
  pairs.reserve(contacts_.size());
  auto gap = [&](const Contact& c) { return thmc::surface_gap(x_[c.i], x_[c.j], r_[c.i], r_[c.j]); };
  for (const Contact& c : contacts_) pairs.push_back({r_[c.i], r_[c.j], gap(c)});
  const double void_volume = box_volume() - solid_volume_;
  thmc::RadiusMultiplierResult<double> lam{};
  try {
    lam = thmc::solve_radius_multiplier(pairs, void_volume, cfg_.saturation, cfg_.contact.bond.critical_slenderness, 1e-4, 200);
  } catch (const thmc::invalid_argument& e) {
    throw config_error("config: key 'hydrate.saturation' = " + value_of(cfg_, "hydrate.saturation") +
                       " is impossible for this sample: " + e.what());
  }
  lambda_ = lam.lambda;
  saturation_ = lam.achieved_saturation;
  thmc::HydrateOptions<double> options{};
  options.normalisation = normalisation_of(cfg_);
  // hydrate_ (summary.json, environment changes): a bond between two mean spheres at g = 0.
  const double rm = cfg_.mean_radius;
  hydrate_ = scene_hydrate_properties(cfg_, options, thmc::size_effect_volume(rm, rm, 0.0, lambda_));
  const bool per_bond = cfg_.size_effect == "weibull";  // alpha_s of each bond from its own volume
  thmc::BondParameters<double> bond = cfg_.contact.bond;
  bond.radius_multiplier = lambda_;
  for (Contact& c : contacts_) {
    const thmc::HydrateProperties<double> h =
        per_bond ? scene_hydrate_properties(cfg_, options, thmc::size_effect_volume(r_[c.i], r_[c.j], gap(c), lambda_)) : hydrate_;
    if (!thmc::form_bond<Model>(c.state, r_[c.i], r_[c.j], gap(c), bond, h)) continue;
    c.bond = std::int32_t(bonds_.size());
    c.active = 1;
    bonds_.push_back(Bond{c.i, c.j, Fate::intact(), thmc::FailureTerm::normal, -1, 0.0});
  }
  update_time_step();
  return bonds_.size();
}

// ---- measured quantities ----

double Simulation::box_volume() const {
  return (axes_[0].hi - axes_[0].lo) * (axes_[1].hi - axes_[1].lo) * (axes_[2].hi - axes_[2].lo);
}
double Simulation::void_ratio() const { return (box_volume() - solid_volume_) / solid_volume_; }
double Simulation::mean_stress() const { return (wall_stress(0) + wall_stress(1) + wall_stress(2)) / 3; }
double Simulation::deviator_stress() const {
  return von_mises(wall_stress(0), wall_stress(1), wall_stress(2), 0, 0, 0);
}

void Simulation::record_row() {
  Row r{};
  r.step = double(step_);
  r.time = time_;
  r.stage = double(int(stage_));
  r.e = void_ratio();
  r.sx = wall_stress(0);
  r.sy = wall_stress(1);
  r.sz = wall_stress(2);
  r.p = (r.sx + r.sy + r.sz) / 3;
  r.q = deviator_stress();
  const double h = axes_[2].hi - axes_[2].lo, vol = box_volume();
  r.eps_a = ref_height_ > 0 ? (ref_height_ - h) / ref_height_ : 0;
  r.eps_v = ref_volume_ > 0 ? (ref_volume_ - vol) / ref_volume_ : 0;
  const double nb = double(bonds_.size());
  r.breakage_tension = nb > 0 ? double(breakage_.on_side(thmc::FailureSide::tension)) / nb : 0;
  r.breakage_compression = nb > 0 ? double(breakage_.on_side(thmc::FailureSide::compression)) / nb : 0;
  env_fill_row(r);  // environment columns and breakage_stability
  r.breakage = r.breakage_tension + r.breakage_compression + r.breakage_stability;
  r.breakage_compressed = nb > 0 ? double(breakage_.compressed) / nb : 0;
  r.zm = mechanical_coordination(contact_count_, measure_.contacts);
  r.zm_bonded = mechanical_coordination(bond_count_, measure_.bonded);
  r.contacts = double(measure_.contacts);
  r.intact_bonds = double(measure_.bonded);
  const double* b = measure_.stress.bond;
  const double* g = measure_.stress.grain;
  r.sb_xx = b[0] / vol, r.sb_yy = b[1] / vol, r.sb_zz = b[2] / vol;
  r.sg_xx = g[0] / vol, r.sg_yy = g[1] / vol, r.sg_zz = g[2] / vol;
  r.p_bond = (b[0] + b[1] + b[2]) / (3 * vol);
  r.p_grain = (g[0] + g[1] + g[2]) / (3 * vol);
  r.q_bond = von_mises(b[0], b[1], b[2], b[3], b[4], b[5]) / vol;
  r.q_grain = von_mises(g[0], g[1], g[2], g[3], g[4], g[5]) / vol;
  r.unbalanced = unbalanced_ratio();
  r.dt = dt_;
  fill_energy(r);
  rows_.push_back(r);
}

double Simulation::kinetic_energy() const {  // of the half-step velocities the integrator holds
  double e = 0;
  for (std::size_t k = 0; k < r_.size(); ++k) e += m_[k] * thmc::dot(v_[k], v_[k]) + i_[k] * thmc::dot(w_[k], w_[k]);
  return 0.5 * e;
}

double Simulation::stored_energy() const {
  double e = 0;
  for (const Contact& c : contacts_) e += Model::stored_energy(params_, c.state, r_[c.i], r_[c.j]).total();
  return e;
}

// The energy columns (docs/physics.md section 16): sums since the first row, whose kinetic and
// stored energy are the origin (what came before, the sample's preparation, is not in them).
void Simulation::fill_energy(Row& r) {
  if (!cfg_.energy) {  // output.energy = false: not computed
    double* first = &r.boundary_work;
    for (double* v = first; v <= &r.energy_residual; ++v) *v = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  EnergyBudget& b = energy_;
  const double kinetic = kinetic_energy(), stored = stored_energy();
  if (!b.started) b = EnergyBudget{true, kinetic, stored, 0, 0, thmc::EnergyTally{}};
  const thmc::EnergyIncrements<double>& law = b.tally.law;
  r.boundary_work = b.boundary_work;
  r.kinetic_energy = kinetic - b.kinetic0;
  r.stored_energy = stored - b.stored0;
  r.dissipated_sliding = law.sliding;
  r.dissipated_rolling = law.rolling;
  r.dissipated_twisting = law.twisting;
  r.released_breakage = law.breakage;
  r.dissipated_local_damping = b.local_damping;
  r.environment_energy = b.tally.environment;
  r.energy_residual = b.tally.residual(b.boundary_work, r.kinetic_energy, r.stored_energy, b.local_damping);
}

Row Simulation::current_row() const { return rows_.empty() ? Row{} : rows_.back(); }

double Simulation::progress() const {
  if (cfg_.test == "env" && stage_ != Stage::compress_1d && stage_ != Stage::done) return env_progress();
  const Row r = current_row();
  switch (stage_) {
    case Stage::compress_1d: return 0;
    case Stage::consolidate: return 0.1 * std::clamp(std::log(r.p / cfg_.prepare_stress) /
                                                      std::log(cfg_.confining_stress / cfg_.prepare_stress), 0.0, 1.0);
    case Stage::load: {
      const double by_strain = std::clamp(r.eps_a / cfg_.final_strain, 0.0, 1.0);
      const double by_stress = std::clamp(std::log(std::max(r.p, cfg_.prepare_stress) / cfg_.prepare_stress) /
                                          std::log(cfg_.final_stress / cfg_.prepare_stress), 0.0, 1.0);
      if (cfg_.test == "ic") return by_stress;
      if (cfg_.test == "ctc") return 0.1 + 0.9 * by_strain;
      return std::max(by_strain, by_stress);
    }
    case Stage::done: return 1;
  }
  return 0;
}

}  // namespace dem
