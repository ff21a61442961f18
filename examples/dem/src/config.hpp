// Reference DEM: scene configuration. A scene is a text file of `key = value` lines (# comments);
// command-line `key=value` arguments override it. Every key has a default, a unit and a range;
// an unknown key or a bad value fails at once with a message naming the key.
#pragma once

#include <thmc/bond.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace dem {

/// A configuration error; the message names the key.
class config_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Config {
  // test
  std::string test = "ic";                 ///< ic | ctc | csr | env | prepare (stop after sample preparation)
  // sample (generation and 1-D compression; a sample file must match these)
  std::int64_t particles = 1500;           ///< number of spheres
  double mean_radius = 1e-4;               ///< m
  double radius_spread = 0.25;             ///< radii uniform in mean (1 +- spread) (-)
  double aspect = 1.0;                     ///< height / width of the sample (CTC: 2) (-)
  double target_void_ratio = 1.0;          ///< sets the width: width^2 height = V_s (1 + e) (-)
  double initial_solid_fraction = 0.3;     ///< of the generated cloud (-)
  double density = 2650.0;                 ///< grain density (kg/m^3)
  std::int64_t seed = 1;
  double prepare_stress = 2e5;             ///< vertical stress of the 1-D compression (Pa)
  double prepare_friction = 0.5;           ///< friction during preparation (-)
  double prepare_strain_rate = 50.0;       ///< wall strain rate while the cloud is compacted (1/s)
  double prepare_tolerance = 2e-3;         ///< equilibrium: mean unbalanced / mean contact force (-)
  std::string sample_file;                 ///< start from a prepared sample (thmc_dem test=prepare)
  // grains and bonds: the library's parameters (paper Table 3 defaults), keys named as the library
  // names them: particle.* (particle part) and bond.critical_slenderness, bond.slenderness_floor,
  // bond.poisson_ratio (bond part)
  // come from the library's parameter tables (names, units, ranges); bond.radius_multiplier is
  // solved from hydrate.saturation
  thmc::ContactParameters<double> contact{};
  // hydrate
  bool hydrate = true;                     ///< false: pure sand (no bonds)
  double temperature = 278.0;              ///< K
  double pore_pressure = 10e6;             ///< Pa
  double salinity = 0.0;                   ///< wt% NaCl
  std::string normalisation = "geometric"; ///< geometric | published | exact (reading of eqs. 21/22)
  double saturation = 0.40;                ///< target S_MH (-), lambda is solved from it
  std::string size_effect = "constant";    ///< constant | weibull (alpha_s of each bond from its volume, eq. 24)
  double alpha_s = thmc::paper_alpha_s;    ///< size-effect factor of eq. 23 when size_effect = constant (-)
  double weibull_modulus = 5.4647173;      ///< m_w when size_effect = weibull (-); 5.46: alpha_s = 30 at 1.25e-12 m^3
  double distance_factor = 1.0;            ///< multiplies L of the chosen reading (1: as the library gives it) (-)
  // loading
  double final_stress = 40e6;              ///< IC and CSR end at p' = final_stress (Pa)
  double log_stress_rate = 1000.0;         ///< IC and CTC consolidation: d ln(sigma_target)/dt (1/s)
  double confining_stress = 3e6;           ///< CTC (Pa)
  double final_strain = 0.3;               ///< CTC and CSR end at this axial strain (-)
  double axial_strain_rate = 30.0;         ///< CTC shear and CSR (1/s)
  double stress_ratio = 0.3;               ///< CSR: sigma3 / sigma1 (-)
  // environment path (test = env, environment.cpp): T(t), P(t), w(t) under a held stress
  std::string env_path;                    ///< "t T P w; t T P w; ..." (s K Pa wt%), piecewise linear
  std::string env_path_file;               ///< or a file of such points, one a line (# comments)
  double env_step_temperature = 0.25;      ///< largest change of T in one increment (K)
  double env_step_pressure = 0.1e6;        ///< of P (Pa)
  double env_step_salinity = 0.25;         ///< of w (wt%)
  double env_time_increment = 0;           ///< largest increment of path time (s; 0: no limit)
  std::string env_stress_control = "effective";  ///< effective | total (sigma' = sigma - P, Terzaghi)
  double env_stress = 3e6;                 ///< axial stress held: effective, or total (Pa)
  double env_stress_ratio = 1.0;           ///< lateral / axial effective stress (1: isotropic) (-)
  double env_tolerance = 1e-3;             ///< equilibrium: mean unbalanced / mean contact force (-)
  double env_stress_tolerance = 0.01;      ///< equilibrium: |wall stress / target - 1| (-)
  std::int64_t env_min_steps = 500;        ///< steps after each increment before equilibrium counts
  std::int64_t env_max_increment_steps = 400000;  ///< then the increment is taken as it is
  std::string env_axis = "z";              ///< x | y | z: axis of the front and of the gradient
  double env_delay = 0;                    ///< front: the site at fraction s of the axis sees the path at t - s delay (s)
  double env_pressure_gradient = 0;        ///< dP/dx along the axis, about the sample centre (Pa/m)
  // numerics
  double damping = 0.7;                    ///< local non-viscous damping coefficient (-)
  double density_scaling = 1.0;            ///< mass multiplier for quasi-static runs (-)
  double time_step_safety = 0.8;           ///< dt = safety * critical time step (-)
  double skin = 0.15;                      ///< neighbour-list skin / mean radius (-)
  double servo_gain = 0.5;                 ///< fraction of the stress error a wall corrects per step (-)
  double servo_max_strain_rate = 60.0;     ///< stress-controlled walls never move faster (1/s)
  std::int64_t max_steps = 50000000;       ///< hard stop
  std::string kernel = "batch";            ///< batch | scalar: the contact law in blocks of W, or one by one (same results)
  // output
  std::string out = "dem_out";             ///< output directory
  std::int64_t sample_interval = 100;      ///< steps between time-series rows
  std::int64_t checkpoint_interval = 0;    ///< steps between checkpoints (0: none)
  std::int64_t vtk_interval = 0;           ///< steps between VTK frames, also first and last (0: none)
  bool energy = true;                      ///< the energy budget in the time series (false: not computed)
  bool contacts = false;                   ///< contacts.txt (every contact's state as text) beside each checkpoint
  double progress_interval = 5.0;          ///< seconds between progress lines on stderr (0: none)
};

/// Applies `key = value` lines (a scene file's text) to c. `origin` names the source in messages.
void apply_text(Config& c, const std::string& text, const std::string& origin);
/// Applies one `key=value` override.
void apply_assignment(Config& c, const std::string& assignment, const std::string& origin);
/// Cross-key checks; throws config_error naming the key.
void validate(const Config& c);
/// The checks of test = env (the environment path and the stress it holds; environment.cpp).
void validate_environment(const Config& c);
/// Every key with its current value, one `key = value` line each (what a checkpoint stores).
std::string to_text(const Config& c);
/// Keys that define the prepared sample (a sample file must agree on them).
std::vector<std::string> sample_keys();
/// The value of one key as text (for comparisons and messages).
std::string value_of(const Config& c, const std::string& key);
/// A number in a message: the shortest decimal that reads back to it (30, 0.6, 1e-08).
inline std::string number(double v) { return thmc::shortest_decimal(v); }
/// One line per key: name, default, unit, meaning (for --help).
std::string describe_keys();
/// The reading of L that hydrate.normalisation names (its value is checked when it is set).
thmc::Normalisation normalisation_of(const Config& c);

}  // namespace dem
