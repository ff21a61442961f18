// Reference DEM: spheres between six frictionless servo walls, bonded by hydrate through thmc.
//
// The library is used exactly as a host uses it (<thmc/bond.hpp> only): every step each listed pair
// goes through ContactModel::step (old state in, forces and new state out); bonds are created once,
// at hydrate formation, with forms_bond + bond_properties + create_bond, lambda solved from S_MH
// with solve_radius_multiplier; the time step comes from ParticleTimeStepBound.
//
// Integration: leapfrog with PFC-style local non-viscous damping (force components reduced by
// alpha |F| sign(v)). Neighbours: a Verlet list (pairs closer than r_i + r_j + skin, sorted by
// (i, j)) rebuilt from a linked-cell grid when a particle has moved skin/2; intact bonds always stay
// listed. All per-particle and per-contact data are flat arrays of plain values: a checkpoint is
// their bytes, and a resumed run repeats the uninterrupted one bit for bit.
#pragma once

// The batched kernel (numerics.kernel = batch) needs <experimental/simd> as g++ compiles it; clang 14
// rejects libstdc++ 12's, so a clang build steps the contacts with the scalar loop.
#if defined(__clang__)
#define THMC_DEM_BATCH 0
#else
#define THMC_DEM_BATCH 1
#include <thmc/batch.hpp>
#endif
#include <thmc/bond.hpp>
#include <thmc/compositions.hpp>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "config.hpp"

// Beyond the paper, off by default (CMake option THMC_DEM_DISSOCIATION): a bond whose site leaves the
// stability field keeps the properties it last had inside it and dissociates at the Kim-Bishnoi rate
// (thmc/hydrate/dissociation.hpp), its radius, stiffness and strength shrinking over the path time.
#ifndef THMC_DEM_DISSOCIATION
#define THMC_DEM_DISSOCIATION 0
#endif

namespace dem {

/// A file that cannot be written (disk full, file-size limit, permissions); the message names the
/// file, the operation and the system's reason.
class io_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A checkpoint (or sample file) that is refused: truncated, damaged, of another format version or
/// data layout. The message names the file and what is wrong. A config_error, so every place that
/// reports configuration problems reports it too.
class checkpoint_error : public config_error {
 public:
  using config_error::config_error;
};

using Vec = thmc::Vec3<double>;
/// The composition the DEM runs, by its name in the library's list (thmc/compositions.hpp): "all",
/// the paper's law with environment updates (test = env moves T, P, w under the bonds); with
/// output.energy (the default) "all_energy", the same law with the energy budget, on the same states.
using Composition = thmc::compositions::All;
using Model = Composition::law<double>;
using EnergyModel = thmc::compositions::AllEnergy::law<double>;
using State = Model::State;
static_assert(std::is_same_v<EnergyModel::State, State>, "the energy budget keeps the contact state");
#if THMC_DEM_BATCH
template <class Law>
using BatcherOf = thmc::batch::LawPairBatcher<thmc::batch::LawBatch<Law>>;  // numerics.kernel = batch
using Batcher = BatcherOf<Model>;
#endif

/// One listed pair i < j and its contact state.
struct Contact {
  std::uint32_t i, j;
  std::int32_t bond;     ///< index into Simulation::bonds(), -1 if this pair never bonded
  std::uint32_t active;  ///< 1 if the law ran at the last step (touching or bonded)
  State state;
};

/// What became of a bond: intact (code 0); broken in a mode of the library's failure criterion,
/// code 1 + its side (eq. 5: 1 tension, 2 compression); or the DEM's own fate, stability (the
/// last code): broke with no strength left, its site outside the hydrate stability field (L = 0).
struct Fate {
  using Side = typename thmc::criterion_of<Model>::Side;
  static constexpr std::uint8_t sides = std::uint8_t(thmc::enum_count<Side>());
  static constexpr std::uint8_t count = 2 + sides;  ///< codes 0 .. count - 1
  std::uint8_t code = 0;

  static constexpr Fate intact() noexcept { return {0}; }
  static constexpr Fate broken_on(Side s) noexcept { return {std::uint8_t(1 + int(s))}; }
  static constexpr Fate stability() noexcept { return {std::uint8_t(1 + sides)}; }
  /// "intact", the side's name from the library's table ("tension"), "stability".
  static const char* name(std::uint8_t code) noexcept {
    if (code == 0) return "intact";
    if (code <= sides) return thmc::EnumTable<Side>::values[code - 1].name;
    return code == 1 + sides ? "stability" : "unknown";
  }
  friend constexpr bool operator==(Fate a, Fate b) noexcept { return a.code == b.code; }
  friend constexpr bool operator!=(Fate a, Fate b) noexcept { return a.code != b.code; }
  friend std::ostream& operator<<(std::ostream& o, Fate f) { return o << name(f.code); }
};

/// A bond created at hydrate formation, and what became of it.
struct Bond {
  std::uint32_t i, j;
  Fate fate;
  thmc::FailureTerm term;  ///< dominant term of eq. 5 when it broke
  std::int64_t step;       ///< step at which it broke (-1: intact)
  double normal_force;     ///< F_n,b (N, compression > 0) at the step before it broke
};

enum class WallMode : std::uint8_t { fixed, stress, strain_rate };

/// The two walls normal to one axis (0 = x, 1 = y, 2 = z, the axial direction).
struct Axis {
  double lo, hi;                     ///< wall positions (m)
  WallMode mode;
  double target;                     ///< stress (Pa) or strain rate (1/s), by mode
  double max_strain_rate;            ///< stress mode: speed limit (1/s)
  double speed;                      ///< inward speed of each wall at the last step (m/s)
  double force_lo, force_hi;         ///< compressive force on each wall (N)
  double stiffness_lo, stiffness_hi; ///< summed contact stiffness on each wall (N/m)
};

enum class Stage : std::uint8_t { compress_1d, consolidate, load, done };

/// One time-series row (all SI; stresses compression-positive).
struct Row {
  double step, time, stage;
  double e, p, q, sx, sy, sz;              ///< void ratio; wall stresses (Pa)
  double eps_a, eps_v;                     ///< axial and volumetric strain (-)
  double breakage, breakage_tension, breakage_compression;  ///< broken / initial bonds, by envelope side (-)
  double breakage_compressed;              ///< broken with F_n,b > 0 (compressed) / initial bonds (-)
  double zm, zm_bonded;                    ///< mechanical coordination numbers (-)
  double contacts, intact_bonds;
  double p_bond, q_bond, p_grain, q_grain; ///< eq. 25 split (Pa)
  double sb_xx, sb_yy, sb_zz, sg_xx, sg_yy, sg_zz;
  double unbalanced;                       ///< mean unbalanced / mean contact force (-)
  double dt;
  // environment (test = env; other tests: the formation environment)
  double env_time;                         ///< path time of the current increment (s)
  double temperature, pore_pressure, salinity;  ///< at the sample centre (K, Pa, wt%)
  double stable_fraction;                  ///< initial bonds whose site has L > 0 (-)
  double breakage_stability;               ///< broken with no strength left (L = 0) / initial bonds (-)
  double equilibrated;                     ///< 1: an environment increment reached equilibrium here, -1: gave up
  // energy budget since the first row (J; docs/physics.md section 16): boundary work = change of
  // kinetic + stored energy + dissipated - unworked, to energy_residual
  double boundary_work;                    ///< work of the walls on the spheres
  double kinetic_energy, stored_energy;    ///< changes since the first row
  double dissipated_sliding, dissipated_rolling, dissipated_twisting;  ///< the contacts' sliders
  double released_breakage;                ///< by bonds that broke
  double dissipated_local_damping;         ///< by the integrator's local damping
  double environment_energy;               ///< stored energy changed by environment updates (unworked)
  double energy_residual;                  ///< boundary work less all the terms
};

/// The energy budget's running sums, from the first row on; plain numbers, checkpointed as bytes.
struct EnergyBudget {
  std::uint64_t started;         ///< 1 once the origin is set (at the first row)
  double kinetic0, stored0;      ///< kinetic and stored energy at the origin (J)
  double boundary_work;          ///< work of the walls on the spheres since (J)
  double local_damping;          ///< dissipated by local damping since (J)
  thmc::EnergyTally tally;       ///< the contacts' increments and the environment term since
};

/// Where an environment path (test = env) stands; plain numbers, checkpointed as bytes.
struct EnvironmentState {
  double time;                              ///< path time of the current increment (s)
  double temperature, pore_pressure, salinity;  ///< at the sample centre (K, Pa, wt%)
  double target_axial, target_lateral;      ///< effective wall stresses held (Pa)
  std::int64_t increment;                   ///< index of the current increment
  std::int64_t increment_start_step;        ///< step at which it was applied
  std::int64_t unconverged;                 ///< increments that reached environment.max_increment_steps
  std::int64_t broken_stability;            ///< bonds broken with no strength left
  std::int64_t stable_bonds;                ///< initial bonds whose site has L > 0
};

/// Sums of one measured step.
struct Measure {
  thmc::StressSums<double> stress;         ///< eq. 25 sums of f (x) l, bond and grain parts (N m)
  double contact_force, unbalanced;        ///< sum |F| over contacts, sum |F_net| over particles (N)
  std::int64_t contacts, bonded;
};

class Simulation {
 public:
  /// A new run: generates the particle cloud (or loads config.sample_file). Throws config_error.
  explicit Simulation(const Config& config);
  /// Resumes from a checkpoint file; `overrides` may change only output.* keys and numerics.max_steps.
  static Simulation resume(const std::string& checkpoint, const std::vector<std::string>& overrides);
  /// Every contact's state as text (thmc::write_states: particle indices, the library's columns).
  std::string contacts_text() const;
  /// Replaces every contact's state by the text's (thmc::read_states): the file must hold exactly
  /// the listed contacts (a pair may be given either way round). An intact bond on a pair with no
  /// bond record here (states from another host) gets one. Throws config_error naming the line, and
  /// then changes nothing.
  void load_contacts(const std::string& text, const std::string& source);

  /// Runs to the end of the test with all outputs (progress, rows, checkpoints, VTK, summary).
  void run();
  /// Advances n steps (stage logic included, no files): for tests and the benchmark.
  void advance(std::int64_t n);
  /// The checkpoint as bytes (format in checkpoint_format below), and its inverse (replaces this
  /// simulation's state). `source` names the bytes' origin (the file) in restore's messages; a
  /// damaged, truncated or other-version checkpoint throws checkpoint_error and changes nothing.
  std::string checkpoint() const;
  void restore(const std::string& bytes, const std::string& source = "checkpoint");
  /// The physical state alone (particles, contacts, bonds, walls, stage, rows: the checkpoint's
  /// payload without the scene text and the timers): what a restarted run must reproduce to the bit.
  std::string state_bytes() const;

  // ---- state, read-only ----
  const Config& config() const { return cfg_; }
  Stage stage() const { return stage_; }
  std::int64_t step_index() const { return step_; }
  double time() const { return time_; }
  double time_step() const { return dt_; }
  std::size_t size() const { return r_.size(); }
  const std::vector<Vec>& positions() const { return x_; }
  const std::vector<Vec>& velocities() const { return v_; }
  const std::vector<Vec>& angular_velocities() const { return w_; }
  const std::vector<Vec>& forces() const { return f_; }
  const std::vector<Vec>& torques() const { return t_; }
  const std::vector<double>& radii() const { return r_; }
  const std::vector<Contact>& contacts() const { return contacts_; }
  const std::vector<Bond>& bonds() const { return bonds_; }
  const std::vector<Row>& rows() const { return rows_; }
  const Axis& axis(int a) const { return axes_[a]; }
  double radius_multiplier() const { return lambda_; }
  const EnvironmentState& environment() const { return env_; }
  double achieved_saturation() const { return saturation_; }
  const thmc::HydrateProperties<double>& hydrate() const { return hydrate_; }
  double void_ratio() const;
  double wall_stress(int a) const;
  double mean_stress() const;
  double deviator_stress() const;
  Row current_row() const;  ///< the row of the last measured step

  // ---- pieces a test drives directly ----
  /// Replaces the particles (positions, radii) and the wall box; zero velocities, no contacts.
  void set_particles(const std::vector<Vec>& x, const std::vector<double>& r, const Vec& box_lo, const Vec& box_hi);
  void set_velocity(std::size_t i, const Vec& v, const Vec& w) { v_[i] = v; w_[i] = w; }
  /// Moves particle i to x without integration (prescribed motion).
  void set_position(std::size_t i, const Vec& x) { x_[i] = x; }
  /// Forces and torques of the current configuration (no integration); measure adds up eq. 25 etc.
  void compute_forces(bool measure);
  /// Bonds every listed pair that satisfies the creation rule; returns the number of bonds.
  std::size_t form_hydrate();
  void set_time_step(double dt) { dt_ = dt; }
  /// n steps of the integrator alone at the current time step: neighbour lists, forces, leapfrog
  /// (with the configured damping); the walls stay where they are and no test protocol runs.
  void integrate_free(std::int64_t n);
  /// Critical-time-step estimate of the current contacts (s), before the safety factor.
  double critical_time_step() const;
  void rebuild_neighbours(double extra_cutoff);
  std::int64_t rebuilds() const { return rebuilds_; }
  /// Sets the environment of every bond to the path (environment.*) at path time t: each intact
  /// bond follows it through Model::update_environment (environment.cpp); the wall targets follow.
  void apply_environment(double t);
  /// The causes met so far for which the correlations are extrapolated (thmc::Caveat; summary.json
  /// "fitted_range_caveats"): each printed once, as a warning line, when first met.
  thmc::Caveats fitted_range_caveats() const { return caveats_.seen(); }

 private:
  /// Reports the caveats of an environment not met before, naming where it came from (`source`: the
  /// keys or the path, with its time path_time [s] unless NaN). Cheap when nothing is new: called
  /// for every bond of every environment increment.
  void note_environment(double temperature, double salinity, const char* source,
                        double path_time = std::numeric_limits<double>::quiet_NaN());
  struct NoSample {};
  Simulation(const Config& config, NoSample);
  template <bool Measured> void forces_impl();
  template <class Law, class Finish> void step_contacts(const Finish& finish);
  void integrate();
  void move_walls();
  void update_time_step();
  void single_step(bool measure);
  void advance_one();
  void set_parameters();
  void enter_stage(Stage s);
  void after_preparation();
  void update_targets();
  bool stage_finished();
  void next_stage();
  void set_ramp(double from, double to);
  void record_row();
  void fill_energy(Row& r);  // the energy columns; sets the origin at the first row
  double kinetic_energy() const;
  double stored_energy() const;
  double unbalanced_ratio() const;
  double box_volume() const;
  double progress() const;
  void generate();
  void load_sample(std::string file);
  void set_masses();
  void check_records(const std::string& source) const;
  template <class Archive> void serialise_state(Archive& a);
  template <class Archive> void serialise_timers(Archive& a);
  // test = env (environment.cpp)
  void env_enter_stage(Stage s);
  void env_update_targets();
  bool env_stage_finished();
  double env_progress() const;
  void env_fill_row(Row& r) const;
  const std::vector<double>& env_increments() const;
  std::vector<std::pair<std::string, double>> env_summary() const;  // summary.json keys

  // output (output.cpp)
  void write_outputs();     // the files of a finished run
  void write_checkpoint();  // checkpoint.bin and timeseries.csv.partial
  void write_vtk() const;
  void write_summary() const;
  void report_progress(bool force);

  Config cfg_;
  thmc::ContactParameters<double> params_{};
  // particles
  std::vector<Vec> x_, v_, w_, f_, t_, x_ref_, fw_;  // fw_: the walls' part of f_
  std::vector<double> r_, inv_m_, inv_i_, m_, i_, wall_k_;
  std::vector<double> stress_share_;  // per-particle mean stress of the last measured step (Pa)
  std::vector<std::uint32_t> contact_count_, bond_count_;
  // contacts, bonds, walls
  std::vector<Contact> contacts_;
  std::vector<Bond> bonds_;
  Axis axes_[3]{};
  // scalars
  Stage stage_ = Stage::compress_1d;
  std::int64_t step_ = 0, rebuilds_ = 0;
  thmc::BreakageCounts breakage_{};   ///< broken bonds by envelope side and term, and broken while compressed
  double time_ = 0, dt_ = 0, max_disp2_ = 0, solid_volume_ = 0;
  double lambda_ = 0, saturation_ = 0;
  thmc::HydrateProperties<double> hydrate_{};
  thmc::CaveatLog caveats_;
  double ramp_from_ = 0, ramp_to_ = 0, ramp_start_ = 0;  // stress ramp (Pa, Pa, s)
  double ref_height_ = 0, ref_volume_ = 0;               // strain references of the stage
  double stage_start_time_ = 0;
  std::int64_t stage_start_step_ = 0;
  Measure measure_{};
  std::vector<Row> rows_;
  EnvironmentState env_{};
  EnergyBudget energy_{};
  // bookkeeping outside the physics (the timers are checkpointed for the summary only)
  std::vector<std::uint32_t> cell_start_, cell_items_, buffer_;
  std::vector<Contact> scratch_;
  mutable std::vector<thmc::ParticleTimeStepBound<double>> bound_;
  double wall_seconds_ = 0, cpu_seconds_ = 0, load_wall_seconds_ = 0, load_cpu_seconds_ = 0;
  std::int64_t load_steps_timed_ = 0;
  double progress_clock_ = 0, progress_fraction_ = 0;
  std::int64_t progress_step_ = 0;
  std::int64_t checkpoint_step_ = -1;  // step of the last checkpoint this process wrote (-1: none)
  mutable std::vector<double> env_times_;  // path times of the increments (from the scene)
#if THMC_DEM_DISSOCIATION
  std::vector<thmc::HydrateProperties<double>> env_kept_;  // per bond: its last properties inside the field
#endif
};

/// Recomputes the metrics of a finished run (yield, strength) in `dir` from its timeseries.csv and
/// rewrites them in its summary.json (thmc_dem --analyse DIR).
void analyse_run(const std::string& dir);

/// Writes `data` to `path` through `path`.tmp in the same directory: every write, the fsync and the
/// close are checked, then the temporary file is renamed over `path` (and the directory synced).
/// On any failure the temporary file is removed, `path` is left as it was, and io_error names the
/// file, the operation and the reason. A reader never sees half a file, and a process killed at
/// any moment leaves either the old or the new `path`.
void write_atomically(const std::string& path, const std::string& data);
std::string read_file(const std::string& path);

/// The checkpoint file (format version checkpoint_format::version), all integers in the writing machine's byte order:
///
///   offset size  field
///        0    8  magic "THMCDEM7" (the last character is the format version)
///        8    4  header size (64)
///       12    4  byte-order mark 0x01020304
///       16    8  payload size (bytes after the header)
///       24    4  CRC-32 of the payload
///       28    4  sizeof(State), the contact state of this build
///       32    8  state layout: thmc::state_layout_fingerprint<State>() (FNV-1a 64 of its field descriptors)
///       40    8  record layout: FNV-1a 64 of the sizes of every other record stored as bytes
///       48    4  thmc version (major * 10000 + minor * 100 + patch)
///       52    8  reserved (0)
///       60    4  CRC-32 of header bytes 0..59
///       64       payload: scene text (u64 length + `key = value` lines), state (state_bytes()),
///                for summary.json: timers (wall and CPU seconds) and the fitted-range caveats met
///                (thmc::Caveats::bits)
namespace checkpoint_format {
inline constexpr int version = 7;  // 7: the caveats met; 6: one-byte codes in the contact state (thmc::Code)
inline constexpr char magic[8] = {'T', 'H', 'M', 'C', 'D', 'E', 'M', char('0' + version)};
inline constexpr std::size_t header_size = 64;
inline constexpr std::uint32_t byte_order_mark = 0x01020304u;
enum Offset : std::size_t {
  magic_at = 0,
  header_size_at = 8,
  byte_order_at = 12,
  payload_size_at = 16,
  payload_crc_at = 24,
  state_size_at = 28,
  state_layout_at = 32,
  record_layout_at = 40,
  library_version_at = 48,
  reserved_at = 52,
  header_crc_at = 60,
};

/// CRC-32 (IEEE 802.3, reflected, as zlib's crc32): continues from `crc` (0 for a new sum).
std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace checkpoint_format

}  // namespace dem
