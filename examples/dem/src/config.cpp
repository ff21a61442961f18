#include "config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <sstream>
#include <optional>
#include <variant>

#include <thmc/keys.hpp>

namespace dem {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// A library parameter inside Config (thmc::ContactParameters: its particle and bond parts), by
// the library's key (name, unit, checks: thmc/keys.hpp).
struct LibraryField {
  thmc::ParameterKey<thmc::ContactParameters<double>> key;
};

// One configuration key: where it lives in Config, its unit, its allowed range or values.
struct Key {
  std::string name;
  std::variant<double Config::*, std::int64_t Config::*, bool Config::*, std::string Config::*, LibraryField> field;
  const char* unit;
  double lo, hi;           // numbers: lo <= v <= hi (lo_open: lo < v)
  bool lo_open;
  const char* choices;     // strings: "a|b|c", or nullptr for any text
  const char* meaning;
  std::string (*domain)(double) = nullptr;  // the library's domain check (thmc/hydrate/domain.hpp), if any
};

// The keys of the library's parameters whose names start with `prefix` ("particle.", "bond."):
// the library's names, units, checks and meanings.
std::vector<Key> library_keys(const std::string& prefix, const std::string& skip = "") {
  std::vector<Key> k;
  for (const auto& e : thmc::parameter_keys<double>(static_cast<const thmc::ContactParameters<double>*>(nullptr))) {
    if (e.name.rfind(prefix, 0) != 0 || e.name == skip) continue;
    k.push_back({e.name, LibraryField{e}, e.unit, 0, 0, false, nullptr, e.meaning});
  }
  return k;
}

std::vector<Key> make_keys() {
  std::vector<Key> k = {
      {"test", &Config::test, "", 0, 0, false, "ic|ctc|csr|env|prepare", "stress path (env: environment path; prepare: stop after the sample)"},
      {"sample.particles", &Config::particles, "", 2, 5e6, false, nullptr, "number of spheres"},
      {"sample.mean_radius", &Config::mean_radius, "m", 0, inf, true, nullptr, "mean sphere radius"},
      {"sample.radius_spread", &Config::radius_spread, "", 0, 0.9, false, nullptr, "radii uniform in mean (1 +- spread)"},
      {"sample.aspect", &Config::aspect, "", 0.2, 5, false, nullptr, "height / width (CTC: 2)"},
      {"sample.target_void_ratio", &Config::target_void_ratio, "", 0.3, 3, false, nullptr, "sets the sample width"},
      {"sample.initial_solid_fraction", &Config::initial_solid_fraction, "", 0.01, 0.4, false, nullptr, "solid fraction of the generated cloud"},
      {"sample.density", &Config::density, "kg/m^3", 0, inf, true, nullptr, "grain density"},
      {"sample.seed", &Config::seed, "", 0, 9e18, false, nullptr, "random seed of the generator"},
      {"sample.prepare_stress", &Config::prepare_stress, "Pa", 0, inf, true, nullptr, "vertical stress of the 1-D compression"},
      {"sample.prepare_friction", &Config::prepare_friction, "", 0, inf, false, nullptr, "friction while the sample is prepared"},
      {"sample.prepare_strain_rate", &Config::prepare_strain_rate, "1/s", 0, inf, true, nullptr, "wall strain rate while the cloud compacts"},
      {"sample.prepare_tolerance", &Config::prepare_tolerance, "", 0, 1, true, nullptr, "equilibrium: mean unbalanced / mean contact force"},
      {"sample.file", &Config::sample_file, "", 0, 0, false, nullptr, "start from this prepared sample (test=prepare writes one)"},
      {"hydrate.enabled", &Config::hydrate, "", 0, 0, false, nullptr, "false: pure sand, no bonds"},
      {"hydrate.temperature", &Config::temperature, "K", 0, inf, true, nullptr, "T", &thmc::domain::temperature_problem},
      {"hydrate.pore_pressure", &Config::pore_pressure, "Pa", 0, inf, true, nullptr, "P",
       &thmc::domain::pressure_problem},
      {"hydrate.salinity", &Config::salinity, "wt%", 0, 26.4, false, nullptr, "w, NaCl"},
      {"hydrate.normalisation", &Config::normalisation, "", 0, 0, false, "published|exact|geometric", "reading of eqs. 21/22"},
      {"hydrate.saturation", &Config::saturation, "", 0, 1, true, nullptr, "target S_MH; lambda is solved from it"},
      {"hydrate.size_effect", &Config::size_effect, "", 0, 0, false, "constant|weibull", "alpha_s: constant, or per bond (v_ref/v)^(1/m_w) (eq. 24)"},
      {"hydrate.alpha_s", &Config::alpha_s, "", 0, inf, true, nullptr, "size-effect factor of eq. 23 (size_effect = constant)"},
      {"hydrate.weibull_modulus", &Config::weibull_modulus, "", 0, inf, true, nullptr, "Weibull modulus m_w (size_effect = weibull)"},
      {"hydrate.distance_factor", &Config::distance_factor, "", 0, inf, true, nullptr, "multiplies the stability distance L of the reading"},
      {"load.final_stress", &Config::final_stress, "Pa", 0, inf, true, nullptr, "IC and CSR end at this p'"},
      {"load.log_stress_rate", &Config::log_stress_rate, "1/s", 0, inf, true, nullptr, "IC / CTC consolidation: d ln(target)/dt"},
      {"load.confining_stress", &Config::confining_stress, "Pa", 0, inf, true, nullptr, "CTC confining stress"},
      {"load.final_strain", &Config::final_strain, "", 0, 0.9, true, nullptr, "CTC and CSR end at this axial strain"},
      {"load.axial_strain_rate", &Config::axial_strain_rate, "1/s", 0, inf, true, nullptr, "CTC shear and CSR"},
      {"load.stress_ratio", &Config::stress_ratio, "", 0, 1, true, nullptr, "CSR sigma3 / sigma1"},
      {"environment.path", &Config::env_path, "", 0, 0, false, nullptr, "env: points 't T P w; ...' (s K Pa wt%), linear between"},
      {"environment.path_file", &Config::env_path_file, "", 0, 0, false, nullptr, "env: or a file of such points, one a line"},
      {"environment.step_temperature", &Config::env_step_temperature, "K", 0, inf, true, nullptr, "largest change of T in one increment"},
      {"environment.step_pressure", &Config::env_step_pressure, "Pa", 0, inf, true, nullptr, "largest change of P in one increment"},
      {"environment.step_salinity", &Config::env_step_salinity, "wt%", 0, inf, true, nullptr, "largest change of w in one increment"},
      {"environment.time_increment", &Config::env_time_increment, "s", 0, inf, false, nullptr, "largest increment of path time (0: none)"},
      {"environment.stress_control", &Config::env_stress_control, "", 0, 0, false, "effective|total", "hold the effective stress, or the total (sigma' = sigma - P)"},
      {"environment.stress", &Config::env_stress, "Pa", 0, inf, true, nullptr, "axial stress held (effective or total)"},
      {"environment.stress_ratio", &Config::env_stress_ratio, "", 0, 10, true, nullptr, "lateral / axial effective stress (1: isotropic)"},
      {"environment.tolerance", &Config::env_tolerance, "", 0, 1, true, nullptr, "equilibrium: mean unbalanced / mean contact force"},
      {"environment.stress_tolerance", &Config::env_stress_tolerance, "", 0, 1, true, nullptr, "equilibrium: |wall stress / target - 1|"},
      {"environment.min_steps", &Config::env_min_steps, "steps", 1, 1e9, false, nullptr, "steps after an increment before equilibrium counts"},
      {"environment.max_increment_steps", &Config::env_max_increment_steps, "steps", 1, 9e18, false, nullptr, "an increment not in equilibrium by then is taken as it is"},
      {"environment.axis", &Config::env_axis, "", 0, 0, false, "x|y|z", "axis of the front and of the pressure gradient"},
      {"environment.delay", &Config::env_delay, "s", 0, inf, false, nullptr, "front: the site at fraction s of the axis sees the path at t - s delay"},
      {"environment.pressure_gradient", &Config::env_pressure_gradient, "Pa/m", -inf, inf, false, nullptr, "dP/dx along the axis about the centre (no seepage force)"},
      {"numerics.damping", &Config::damping, "", 0, 1, false, nullptr, "local non-viscous damping"},
      {"numerics.density_scaling", &Config::density_scaling, "", 0, inf, true, nullptr, "mass multiplier (quasi-static runs)"},
      {"numerics.time_step_safety", &Config::time_step_safety, "", 0, 1, true, nullptr, "dt = safety * critical step"},
      {"numerics.skin", &Config::skin, "", 0, 2, true, nullptr, "neighbour-list skin / mean radius"},
      {"numerics.servo_gain", &Config::servo_gain, "", 0, 1, true, nullptr, "share of the stress error a wall corrects per step"},
      {"numerics.servo_max_strain_rate", &Config::servo_max_strain_rate, "1/s", 0, inf, true, nullptr, "stress-controlled walls never move faster"},
      {"numerics.max_steps", &Config::max_steps, "", 1, 9e18, false, nullptr, "hard stop"},
      {"numerics.kernel", &Config::kernel, "", 0, 0, false, "batch|scalar", "contact law in vector blocks or one contact at a time (same results)"},
      {"output.dir", &Config::out, "", 0, 0, false, nullptr, "output directory"},
      {"output.sample_interval", &Config::sample_interval, "steps", 1, 1e9, false, nullptr, "steps between time-series rows"},
      {"output.checkpoint_interval", &Config::checkpoint_interval, "steps", 0, 9e18, false, nullptr, "steps between checkpoints (0: none)"},
      {"output.vtk_interval", &Config::vtk_interval, "steps", 0, 9e18, false, nullptr, "steps between VTK frames (0: none)"},
      {"output.energy", &Config::energy, "", 0, 0, false, nullptr,
       "the energy budget in the time series (false: not computed, about 9 % faster)"},
      {"output.contacts", &Config::contacts, "", 0, 0, false, nullptr,
       "contacts.txt beside each checkpoint: every contact's state as text (thmc/state_text.hpp)"},
      {"output.progress_interval", &Config::progress_interval, "s", 0, inf, false, nullptr, "seconds between progress lines (0: none)"},
  };
  // Library parameters (particle.*, bond.*: the library's names) after the sample keys and after the
  // hydrate keys.
  const auto at = [&](const char* name) {
    for (std::size_t n = 0; n < k.size(); ++n)
      if (k[n].name == name) return k.begin() + std::ptrdiff_t(n);
    return k.end();
  };
  const std::vector<Key> grain = library_keys("particle.");
  k.insert(at("hydrate.enabled"), grain.begin(), grain.end());
  const std::vector<Key> bond = library_keys("bond.", "bond.radius_multiplier");
  k.insert(at("load.final_stress"), bond.begin(), bond.end());
  return k;
}

const std::vector<Key>& keys() {
  static const std::vector<Key> k = make_keys();
  return k;
}

const Key& find(const std::string& name, const std::string& origin) {
  for (const Key& k : keys())
    if (name == k.name) return k;
  // The closest key, when it is close (a typo, or the name in another group): "did you mean".
  const std::string hint = thmc::did_you_mean(name, thmc::key_names(keys()));
  throw config_error(origin + ": unknown key '" + name + "'" + (hint.empty() ? " (thmc_dem --help lists the keys)" : hint));
}

[[noreturn]] void bad(const Key& k, const std::string& value, const std::string& origin, const std::string& why) {
  std::string unit = k.unit[0] ? std::string(" ") + k.unit : "";
  throw config_error(origin + ": key '" + k.name + "' = '" + value + "'" + unit + ": " + why);
}

/// A value that is not a number: the text as given, without a unit after it, and why.
[[noreturn]] void not_a_number(const Key& k, const std::string& value, const std::string& origin) {
  throw config_error(origin + ": key '" + k.name + "' = '" + value + "': " + thmc::number_problem(value, k.unit));
}

void check_range(const Key& k, double v, const std::string& text, const std::string& origin) {
  if (!std::isfinite(v)) bad(k, text, origin, "must be finite");
  const bool low = k.lo_open ? !(v > k.lo) : !(v >= k.lo);
  if (low || v > k.hi) {
    std::ostringstream os;
    os << "must be " << (k.lo_open ? "> " : ">= ") << k.lo;
    if (k.hi != inf) os << " and <= " << k.hi;
    bad(k, text, origin, os.str());
  }
}

void set(Config& c, const Key& k, const std::string& value, const std::string& origin) {
  if (auto d = std::get_if<double Config::*>(&k.field)) {
    const std::optional<double> number = thmc::parse_number(value);
    if (!number) not_a_number(k, value, origin);
    const double v = *number;
    check_range(k, v, value, origin);
    if (k.domain) {
      const std::string why = k.domain(v);
      if (!why.empty()) bad(k, value, origin, why);
    }
    c.**d = v;
  } else if (auto i = std::get_if<std::int64_t Config::*>(&k.field)) {
    char* end = nullptr;
    const long long v = std::strtoll(value.c_str(), &end, 10);
    if (value.empty() || *end != '\0') bad(k, value, origin, "not an integer");
    check_range(k, double(v), value, origin);
    c.**i = v;
  } else if (auto b = std::get_if<bool Config::*>(&k.field)) {
    if (value == "true" || value == "1") c.**b = true;
    else if (value == "false" || value == "0") c.**b = false;
    else bad(k, value, origin, "must be true or false");
  } else if (auto l = std::get_if<LibraryField>(&k.field)) {
    const std::optional<double> v = thmc::parse_number(value);
    if (!v) not_a_number(k, value, origin);
    const std::string why = l->key.problem(*v);  // the library's checks of the parameter
    if (!why.empty()) bad(k, value, origin, why);
    l->key.field(c.contact) = *v;
  } else {
    const auto s = std::get<std::string Config::*>(k.field);
    if (k.choices) {
      const std::string allowed = std::string("|") + k.choices + "|";
      if (value.empty() || value.find('|') != std::string::npos ||
          allowed.find("|" + value + "|") == std::string::npos)
        bad(k, value, origin, std::string("must be one of ") + k.choices);
    }
    c.*s = value;
  }
}


std::string format(const Config& c, const Key& k) {
  std::ostringstream os;
  if (auto d = std::get_if<double Config::*>(&k.field)) os << number(c.**d);
  else if (auto i = std::get_if<std::int64_t Config::*>(&k.field)) os << c.**i;
  else if (auto b = std::get_if<bool Config::*>(&k.field)) os << (c.**b ? "true" : "false");
  else if (auto l = std::get_if<LibraryField>(&k.field)) os << number(l->key.field(const_cast<Config&>(c).contact));
  else os << c.*std::get<std::string Config::*>(k.field);
  return os.str();
}

}  // namespace

// The text is parsed by the library (thmc/keys.hpp: "key = value", '#' comments), as every host's.
namespace {
void apply(Config& c, const thmc::Assignment& a) { set(c, find(a.key, a.origin), a.value, a.origin); }

// The library's parse errors are configuration errors.
template <class F>
void parsed(F&& parse) {
  try {
    parse();
  } catch (const thmc::invalid_argument& e) {
    throw config_error(e.what());
  }
}
}  // namespace

void apply_assignment(Config& c, const std::string& assignment, const std::string& origin) {
  thmc::Assignment a;
  parsed([&] { a = thmc::parse_assignment(assignment, origin); });
  apply(c, a);
}

void apply_text(Config& c, const std::string& text, const std::string& origin) {
  parsed([&] { thmc::for_each_assignment(text, origin, [&c](const thmc::Assignment& a) { apply(c, a); }); });
}

namespace {
std::string megapascals(double pa) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g MPa", pa / 1e6);
  return text;
}
}  // namespace

void validate(const Config& c) {
  validate_environment(c);
  // Bonds form at the initial environment: outside the stability field they would have no strength.
  if (c.hydrate && thmc::stability_distance(c.temperature, c.pore_pressure, c.salinity, normalisation_of(c)) *
                           c.distance_factor == 0)
    throw config_error("config: no hydrate bond can form at keys 'hydrate.temperature' = " + value_of(c, "hydrate.temperature") +
                       " K, 'hydrate.pore_pressure' = " + value_of(c, "hydrate.pore_pressure") +
                       " Pa, 'hydrate.salinity' = " + value_of(c, "hydrate.salinity") + " wt%" +
                       (c.distance_factor == 0 ? ", 'hydrate.distance_factor' = 0" : "") +
                       ": the stability distance L is 0 (outside the hydrate stability field, P <= P_eq(T, w) = " +
                       megapascals(thmc::equilibrium_pressure(c.temperature, c.salinity)) +
                       "); raise the pore pressure, lower the temperature, or set hydrate.enabled = false");
  if (c.test == "ctc" && !(c.confining_stress > c.prepare_stress))
    bad(find("load.confining_stress", ""), format(c, find("load.confining_stress", "")), "config",
        "must exceed sample.prepare_stress");
  if (c.test != "ctc" && c.test != "prepare" && !(c.final_stress > c.prepare_stress))
    bad(find("load.final_stress", ""), format(c, find("load.final_stress", "")), "config",
        "must exceed sample.prepare_stress");
}

std::string to_text(const Config& c) {
  std::string s;
  for (const Key& k : keys()) s += std::string(k.name) + " = " + format(c, k) + "\n";
  return s;
}

std::vector<std::string> sample_keys() {
  std::vector<std::string> v;
  for (const Key& k : keys()) {
    const std::string n = k.name;
    if ((n.rfind("sample.", 0) == 0 && n != "sample.file") || n.rfind(thmc::ParameterTable<thmc::ParticleParameters<double>>::prefix, 0) == 0 ||
        n == "numerics.density_scaling")
      v.push_back(n);
  }
  return v;
}

std::string value_of(const Config& c, const std::string& key) { return format(c, find(key, "config")); }

thmc::Normalisation normalisation_of(const Config& c) {
  return thmc::parse_enum<thmc::Normalisation>("hydrate.normalisation", c.normalisation);  // the library's names
}

std::string describe_keys() {
  Config defaults;
  std::ostringstream os;
  for (const Key& k : keys()) {
    os << "  " << k.name << " = " << format(defaults, k);
    if (k.unit[0]) os << " [" << k.unit << "]";
    if (k.choices) os << " (" << k.choices << ")";
    os << "  " << k.meaning << "\n";
  }
  return os.str();
}

}  // namespace dem
