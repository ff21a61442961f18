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

#include <thmc/bond.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "config.hpp"

namespace dem {

using Vec = thmc::Vec3<double>;
using Model = thmc::ContactModel<double, thmc::feature::full>;
using State = Model::State;

/// One listed pair i < j and its contact state.
struct Contact {
  std::uint32_t i, j;
  std::int32_t bond;     ///< index into Simulation::bonds(), -1 if this pair never bonded
  std::uint32_t active;  ///< 1 if the law ran at the last step (touching or bonded)
  State state;
};

enum class Fate : std::uint8_t { intact, tension, compression };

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

  /// Runs to the end of the test with all outputs (progress, rows, checkpoints, VTK, summary).
  void run();
  /// Advances n steps (stage logic included, no files): for tests and the benchmark.
  void advance(std::int64_t n);
  /// The checkpoint as bytes, and its inverse (replaces this simulation's state).
  std::string checkpoint() const;
  void restore(const std::string& bytes);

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
  /// Critical-time-step estimate of the current contacts (s), before the safety factor.
  double critical_time_step() const;
  void rebuild_neighbours(double extra_cutoff);
  std::int64_t rebuilds() const { return rebuilds_; }

 private:
  struct NoSample {};
  Simulation(const Config& config, NoSample);
  template <bool Measured> void forces_impl();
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
  double unbalanced_ratio() const;
  double box_volume() const;
  double progress() const;
  void generate();
  void load_sample(std::string file);
  void set_masses();
  template <class Archive> void serialise(Archive& a);

  // output (output.cpp)
  void write_outputs(bool final);
  void write_vtk() const;
  void write_summary() const;
  void report_progress(bool force);

  Config cfg_;
  thmc::ContactParameters<double> params_{};
  // particles
  std::vector<Vec> x_, v_, w_, f_, t_, x_ref_;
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
  double ramp_from_ = 0, ramp_to_ = 0, ramp_start_ = 0;  // stress ramp (Pa, Pa, s)
  double ref_height_ = 0, ref_volume_ = 0;               // strain references of the stage
  double stage_start_time_ = 0;
  std::int64_t stage_start_step_ = 0;
  Measure measure_{};
  std::vector<Row> rows_;
  // bookkeeping outside the physics (the timers are checkpointed for the summary only)
  std::vector<std::uint32_t> cell_start_, cell_items_, buffer_;
  std::vector<Contact> scratch_;
  mutable std::vector<thmc::ParticleTimeStepBound<double>> bound_;
  double wall_seconds_ = 0, cpu_seconds_ = 0, load_wall_seconds_ = 0, load_cpu_seconds_ = 0;
  std::int64_t load_steps_timed_ = 0;
  double progress_clock_ = 0, progress_fraction_ = 0;
  std::int64_t progress_step_ = 0;
};

/// Recomputes the metrics of a finished run (yield, strength) in `dir` from its timeseries.csv and
/// rewrites them in its summary.json (thmc_dem --analyse DIR).
void analyse_run(const std::string& dir);

/// Writes `data` to `path` through a temporary file and a rename: a reader never sees half a file.
void write_atomically(const std::string& path, const std::string& data);
std::string read_file(const std::string& path);

}  // namespace dem
