// Reference DEM: the environment path test (test = env). After the sample is prepared and the bonds
// form (at the path's first point, which must be the hydrate.* environment), the walls bring the
// sample to the stress it is held at (environment.stress, isotropic or at environment.stress_ratio),
// then the path is walked in increments: at each one every intact bond follows the environment of its
// site (Model::update_environment: E_b, sigma_c, sigma_t from the library, forces carried over) and
// the sample is brought back to equilibrium (mean unbalanced / mean contact force below
// environment.tolerance and every wall within environment.stress_tolerance of its target, at least
// environment.min_steps steps after the increment). With environment.stress_control = total the
// walls hold sigma' = sigma - P (Terzaghi, Biot coefficient 1) at the pore pressure of the sample
// centre, so sigma' rises as P falls. A bond whose site leaves the stability field (L = 0) has no
// strength left: the library breaks it at its next step, whatever its load, and the DEM counts it
// as a mode of its own (Fate::stability, breakage_stability), apart from the envelope's two sides.
// Beyond the paper, built with THMC_DEM_DISSOCIATION only: such a bond keeps the properties it last had
// inside the field and dissociates (thmc/hydrate/dissociation.hpp): over each increment its radius
// recedes by the Kim-Bishnoi rate at the increment's environment times the path time elapsed, its
// normal and shear stiffness with R_b^2, rolling and twisting with R_b^4, its resistances sigma pi R_b^2;
// at R_b = 0 it has no strength and breaks as above.
#include "environment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "dem.hpp"
#include "size_effect.hpp"

#if THMC_DEM_DISSOCIATION
#include <thmc/hydrate/dissociation.hpp>
#endif

namespace dem {
namespace {


[[noreturn]] void refuse(const std::string& key, const std::string& value, const std::string& why) {
  throw config_error("config: key '" + key + "' = '" + value + "': " + why);
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

// The text of a path file as one line of points ("t T P w; ..."), comments dropped.
std::string path_file_text(const std::string& file) {
  std::string text;
  try {
    text = read_file(file);
  } catch (const config_error& e) {
    refuse("environment.path_file", file, e.what());
  }
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line)) {
    const std::string t = trim(line.substr(0, line.find('#')));
    if (t.empty()) continue;
    out += (out.empty() ? "" : "; ") + t;
  }
  return out;
}

int axis_index(const std::string& a) { return a == "x" ? 0 : a == "y" ? 1 : 2; }

bool close(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(std::fabs(a), std::fabs(b)); }

}  // namespace

std::vector<EnvironmentPoint> parse_environment_path(const std::string& text, const std::string& key) {
  std::vector<EnvironmentPoint> path;
  std::string points = text;
  std::replace(points.begin(), points.end(), '\n', ';');
  std::istringstream in(points);
  std::string item;
  while (std::getline(in, item, ';')) {
    const std::string t = trim(item.substr(0, item.find('#')));
    if (t.empty()) continue;
    std::istringstream fields(t);
    std::string f;
    double v[4];
    int n = 0;
    while (fields >> f) {
      char* end = nullptr;
      const double x = std::strtod(f.c_str(), &end);
      if (*end != '\0' || !std::isfinite(x)) refuse(key, t, "'" + f + "' is not a number");
      if (n < 4) v[n] = x;
      ++n;
    }
    if (n != 4) refuse(key, t, "a point is four numbers: t [s] T [K] P [Pa] w [wt%]");
    const EnvironmentPoint p{v[0], v[1], v[2], v[3]};
    if (const std::string why = thmc::domain::temperature_problem(p.temperature); !why.empty())
      refuse(key, t, "T = " + number(p.temperature) + " K " + why);
    if (const std::string why = thmc::domain::pressure_problem(p.pressure); !why.empty())
      refuse(key, t, "P = " + number(p.pressure) + " Pa " + why);
    if (!(p.salinity >= 0 && p.salinity <= thmc::nacl_saturation_salinity))
      refuse(key, t, "w must be in [0, 26.4] wt%");
    if (!path.empty() && !(p.time > path.back().time)) refuse(key, t, "times must increase from point to point");
    path.push_back(p);
  }
  if (path.size() < 2) refuse(key, text, "a path needs at least two points 't T P w; t T P w' (s K Pa wt%)");
  return path;
}

std::vector<EnvironmentPoint> environment_path(const Config& c) {
  if (!c.env_path_file.empty()) {
    if (!c.env_path.empty()) refuse("environment.path_file", c.env_path_file, "give environment.path or a file, not both");
    return parse_environment_path(path_file_text(c.env_path_file), "environment.path_file");
  }
  return parse_environment_path(c.env_path, "environment.path");
}

EnvironmentPoint environment_at(const std::vector<EnvironmentPoint>& path, double t) {
  if (t <= path.front().time) return EnvironmentPoint{t, path.front().temperature, path.front().pressure, path.front().salinity};
  if (t >= path.back().time) return EnvironmentPoint{t, path.back().temperature, path.back().pressure, path.back().salinity};
  std::size_t k = 1;
  while (path[k].time < t) ++k;
  const EnvironmentPoint &a = path[k - 1], &b = path[k];
  if (t == b.time) return b;
  const double s = (t - a.time) / (b.time - a.time);
  return EnvironmentPoint{t, a.temperature + s * (b.temperature - a.temperature), a.pressure + s * (b.pressure - a.pressure),
                          a.salinity + s * (b.salinity - a.salinity)};
}

std::vector<double> environment_increments(const Config& c, const std::vector<EnvironmentPoint>& path) {
  constexpr double most = 1e6;
  std::vector<double> n(path.size() - 1);
  double finest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const EnvironmentPoint &a = path[k], &b = path[k + 1];
    double m = std::max({1.0, std::ceil(std::fabs(b.temperature - a.temperature) / c.env_step_temperature),
                         std::ceil(std::fabs(b.pressure - a.pressure) / c.env_step_pressure),
                         std::ceil(std::fabs(b.salinity - a.salinity) / c.env_step_salinity)});
    if (c.env_time_increment > 0) m = std::max(m, std::ceil((b.time - a.time) / c.env_time_increment));
    if (!(m <= most)) refuse("environment.step_pressure", number(c.env_step_pressure),
                             "the path would take more than 1e6 increments (environment.step_* too small)");
    n[k] = m;
    finest = std::min(finest, (b.time - a.time) / m);
  }
  std::vector<double> t{path.front().time};
  if (c.env_delay > 0) {  // a front: uniform increments until it has crossed the sample
    const double span = path.back().time + c.env_delay - path.front().time;
    const double m = std::ceil(span / finest * (1 - 1e-12));
    if (!(m <= most)) refuse("environment.delay", number(c.env_delay), "the path would take more than 1e6 increments");
    for (double k = 1; k <= m; ++k) t.push_back(k == m ? path.front().time + span : path.front().time + span * k / m);
    return t;
  }
  for (std::size_t k = 0; k + 1 < path.size(); ++k)
    for (double j = 1; j <= n[k]; ++j)
      t.push_back(j == n[k] ? path[k + 1].time : path[k].time + (path[k + 1].time - path[k].time) * j / n[k]);
  return t;
}

void validate_environment(const Config& c) {
  if (c.test != "env") return;
  const std::vector<EnvironmentPoint> path = environment_path(c);
  const std::string key = c.env_path_file.empty() ? "environment.path" : "environment.path_file";
  const EnvironmentPoint& p = path.front();
  if (!close(p.temperature, c.temperature) || !close(p.pressure, c.pore_pressure) || !close(p.salinity, c.salinity))
    refuse(key, c.env_path_file.empty() ? c.env_path : c.env_path_file,
           "the path must start where the bonds form: T = " + number(c.temperature) + " K, P = " +
               number(c.pore_pressure) + " Pa, w = " + number(c.salinity) +
               " wt% (hydrate.temperature, hydrate.pore_pressure, hydrate.salinity); it starts at " +
               number(p.temperature) + " K, " + number(p.pressure) + " Pa, " + number(p.salinity) + " wt%");
  if (c.size_effect != "constant")
    refuse("hydrate.size_effect", c.size_effect,
           "environment paths need hydrate.size_effect = constant (a bond's own volume is not kept after formation)");
  if (c.env_stress_control == "total") {
    double most = 0;
    for (const EnvironmentPoint& q : path) most = std::max(most, q.pressure);
    if (!(c.env_stress - most > 0))
      refuse("environment.stress", number(c.env_stress),
             "a total stress must exceed the path's largest pore pressure, " + number(most) +
                 " Pa, to leave an effective stress");
  }
  environment_increments(c, path);  // refuses paths of too many increments
}

// ---- the stages of test = env ----

const std::vector<double>& Simulation::env_increments() const {
  if (env_times_.empty()) env_times_ = environment_increments(cfg_, environment_path(cfg_));
  return env_times_;
}

void Simulation::env_enter_stage(Stage s) {
  const auto stress = [&](int a, double target) {
    axes_[a].mode = WallMode::stress;
    axes_[a].target = target;
    axes_[a].max_strain_rate = cfg_.servo_max_strain_rate;
  };
  if (s == Stage::consolidate) {
    if (!cfg_.env_path_file.empty()) {  // the scene keeps the points themselves (checkpoints, summary)
      cfg_.env_path = path_file_text(cfg_.env_path_file);
      cfg_.env_path_file.clear();
    }
    env_times_.clear();
    const EnvironmentPoint p = environment_path(cfg_).front();
    env_ = EnvironmentState{};
    env_.time = p.time;
    env_.temperature = p.temperature, env_.pore_pressure = p.pressure, env_.salinity = p.salinity;
    env_.target_axial = cfg_.env_stress_control == "total" ? cfg_.env_stress - p.pressure : cfg_.env_stress;
    env_.target_lateral = cfg_.env_stress_ratio * env_.target_axial;
    env_.stable_bonds = hydrate_.compressive_strength > 0 ? std::int64_t(bonds_.size()) : 0;
    env_.increment = -1;
    set_ramp(cfg_.prepare_stress, env_.target_axial);
    stress(2, std::min(ramp_from_, ramp_to_));
    for (int a = 0; a < 2; ++a) stress(a, cfg_.env_stress_ratio * axes_[2].target);
  } else if (s == Stage::load) {
    for (int a = 0; a < 3; ++a) stress(a, a == 2 ? env_.target_axial : env_.target_lateral);
    env_.increment = 0;
    apply_environment(env_increments().front());
  }
}

void Simulation::env_update_targets() {
  if (stage_ == Stage::consolidate) {  // the IC ramp: e-folds at load.log_stress_rate
    const double z = std::min(ramp_to_, ramp_from_ * std::exp(cfg_.log_stress_rate * (time_ - ramp_start_)));
    axes_[2].target = z;
    axes_[0].target = axes_[1].target = cfg_.env_stress_ratio * z;
  }
}

bool Simulation::env_stage_finished() {
  const double targets[3] = {env_.target_lateral, env_.target_lateral, env_.target_axial};
  bool held = true;
  for (int a = 0; a < 3; ++a) held = held && std::fabs(wall_stress(a) / targets[a] - 1) < cfg_.env_stress_tolerance;
  const bool quiet = unbalanced_ratio() < cfg_.env_tolerance;
  if (stage_ == Stage::consolidate) return held && quiet && step_ - stage_start_step_ >= cfg_.env_min_steps;
  if (stage_ != Stage::load) return true;
  const std::int64_t spent = step_ - env_.increment_start_step;
  const bool settled = held && quiet && spent >= cfg_.env_min_steps;
  if (!settled && spent < cfg_.env_max_increment_steps) return false;
  if (!settled) ++env_.unconverged;
  rows_.back().equilibrated = settled ? 1 : -1;
  const std::vector<double>& times = env_increments();
  if (std::size_t(env_.increment) + 1 >= times.size()) return true;
  ++env_.increment;
  apply_environment(times[std::size_t(env_.increment)]);
  return false;
}

void Simulation::apply_environment(double t) {
  const std::vector<EnvironmentPoint> path = environment_path(cfg_);
  const int ax = axis_index(cfg_.env_axis);
  const double lo = axes_[ax].lo, hi = axes_[ax].hi, centre = 0.5 * (lo + hi);
  thmc::HydrateOptions<double> options{};
  options.normalisation = normalisation_of(cfg_);
  Config site_cfg = cfg_;
  const auto properties = [&](const EnvironmentPoint& p) {
    site_cfg.temperature = p.temperature, site_cfg.pore_pressure = p.pressure, site_cfg.salinity = p.salinity;
    note_environment(p.temperature, p.salinity, "environment.path", p.time);
    return scene_hydrate_properties(site_cfg, options, 0.0);
  };
  const EnvironmentPoint mid = environment_at(path, t - 0.5 * cfg_.env_delay);
#if THMC_DEM_DISSOCIATION
  const thmc::HydrateProperties<double> hydrate_before = hydrate_;
  const double time_before = env_.time;
#endif
  const thmc::HydrateProperties<double> at_centre = properties(mid);
  hydrate_ = at_centre;  // summary.json: the sample centre's bond properties
  env_.time = t;
  env_.temperature = mid.temperature, env_.pore_pressure = mid.pressure, env_.salinity = mid.salinity;
  if (cfg_.env_stress_control == "total") {
    env_.target_axial = cfg_.env_stress - mid.pressure;
    env_.target_lateral = cfg_.env_stress_ratio * env_.target_axial;
  }
  if (stage_ == Stage::load)
    for (int a = 0; a < 3; ++a) axes_[a].target = a == 2 ? env_.target_axial : env_.target_lateral;
  // Every bond: its site's environment; intact ones follow it.
  std::vector<std::int64_t> contact_of(bonds_.size(), -1);
  for (std::size_t n = 0; n < contacts_.size(); ++n)
    if (contacts_[n].bond >= 0) contact_of[std::size_t(contacts_[n].bond)] = std::int64_t(n);
  const bool uniform = cfg_.env_delay == 0 && cfg_.env_pressure_gradient == 0;
#if THMC_DEM_DISSOCIATION
  if (env_kept_.size() != bonds_.size()) env_kept_.assign(bonds_.size(), hydrate_before);
  const double elapsed = t - time_before;  // path time since the last increment (s)
  const thmc::DissociationParameters<double> kinetics{};
#endif
  std::int64_t stable = 0;
  for (std::size_t b = 0; b < bonds_.size(); ++b) {
    thmc::HydrateProperties<double> h = at_centre;
    EnvironmentPoint p = mid;
    if (!uniform) {
      const Vec m = (x_[bonds_[b].i] + x_[bonds_[b].j]) * 0.5;
      const double at = ax == 0 ? m.x : ax == 1 ? m.y : m.z;
      const double s = std::clamp((at - lo) / (hi - lo), 0.0, 1.0);
      p = environment_at(path, t - s * cfg_.env_delay);
      p.pressure += cfg_.env_pressure_gradient * (at - centre);
      if (!(p.pressure > 0))
        refuse("environment.pressure_gradient", number(cfg_.env_pressure_gradient),
               "gives a pore pressure of " + number(p.pressure) + " Pa at a bond " + number(at - centre) +
                   " m from the centre: it must stay > 0");
      h = properties(p);
    }
    stable += h.compressive_strength > 0;
    const std::int64_t k = contact_of[b];
    if (k < 0 || !Model::bonded(contacts_[std::size_t(k)].state)) continue;
    State& state = contacts_[std::size_t(k)].state;
    const Contact& c = contacts_[std::size_t(k)];  // the change of its stored energy is unworked (section 16)
    const double before = cfg_.energy ? Model::stored_energy(params_, state, r_[c.i], r_[c.j]).total() : 0.0;
#if THMC_DEM_DISSOCIATION
    if (h.compressive_strength > 0) {
      env_kept_[b] = h;
    } else {  // beyond the paper: still hydrate, with its last properties, dissociating from its surface
      const double r = state.bond.bond_radius;
      const double r1 = thmc::unchecked::dissociated_radius(r, elapsed, p.temperature, p.pressure, p.salinity, kinetics);
      const double q = r > 0 ? r1 / r : 0.0;  // stiffness with the section: K_n ~ R^2, K_r ~ R^4
      state.bond.bond_radius = r1;
      state.bond.normal_stiffness *= q * q;
      state.bond.rolling_stiffness *= q * q * q * q;
      h = env_kept_[b];  // strengths kept; the resistances follow the radius (sigma pi R^2)
    }
#else
    (void)p;
#endif
    state = Model::update_environment(state, h);
    if (cfg_.energy) energy_.tally.environment += Model::stored_energy(params_, state, r_[c.i], r_[c.j]).total() - before;
  }
  env_.stable_bonds = stable;
  env_.increment_start_step = step_;
  update_time_step();  // E_b, and with it the bond stiffness, has changed
}

double Simulation::env_progress() const {
  if (stage_ == Stage::consolidate) {
    const double p = std::max(current_row().sz, cfg_.prepare_stress);
    return env_.target_axial > cfg_.prepare_stress
               ? 0.1 * std::clamp(std::log(p / cfg_.prepare_stress) / std::log(env_.target_axial / cfg_.prepare_stress), 0.0, 1.0)
               : 0.1;
  }
  const double n = double(env_increments().size());
  return 0.1 + 0.9 * std::clamp(double(env_.increment) / std::max(1.0, n - 1), 0.0, 1.0);
}

void Simulation::env_fill_row(Row& r) const {
  const double nb = double(bonds_.size());
  r.breakage_stability = nb > 0 ? double(env_.broken_stability) / nb : 0;
  r.equilibrated = 0;
  if (cfg_.test == "env" && stage_ != Stage::compress_1d) {
    r.env_time = env_.time;
    r.temperature = env_.temperature, r.pore_pressure = env_.pore_pressure, r.salinity = env_.salinity;
    r.stable_fraction = nb > 0 ? double(env_.stable_bonds) / nb : 0;
  } else {  // the formation environment
    r.env_time = 0;
    r.temperature = cfg_.temperature, r.pore_pressure = cfg_.pore_pressure, r.salinity = cfg_.salinity;
    r.stable_fraction = nb > 0 && hydrate_.compressive_strength > 0 ? 1 : 0;
  }
}

std::vector<std::pair<std::string, double>> Simulation::env_summary() const {
  std::vector<std::pair<std::string, double>> s;
  const double nb = double(bonds_.size());
  s.push_back({"breakage_stability_end", nb > 0 ? double(env_.broken_stability) / nb : 0});
  if (cfg_.test != "env") return s;
  s.push_back({"environment_increments", double(env_increments().size())});
  s.push_back({"environment_unconverged_increments", double(env_.unconverged)});
  s.push_back({"environment_time_end_s", env_.time});
  s.push_back({"temperature_end_K", env_.temperature});
  s.push_back({"pore_pressure_end_Pa", env_.pore_pressure});
  s.push_back({"salinity_end_wt_percent", env_.salinity});
  s.push_back({"stable_fraction_end", nb > 0 ? double(env_.stable_bonds) / nb : 0});
  s.push_back({"effective_stress_axial_end_Pa", env_.target_axial});
  s.push_back({"effective_stress_lateral_end_Pa", env_.target_lateral});
  s.push_back({"environment_tolerance", cfg_.env_tolerance});
  s.push_back({"dissociation_model", THMC_DEM_DISSOCIATION});  // 1: built with THMC_DEM_DISSOCIATION
  return s;
}

}  // namespace dem
