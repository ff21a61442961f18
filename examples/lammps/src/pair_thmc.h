// pair_style thmc: the thmc bonded contact law (thmc::ContactModel) as a LAMMPS pair style.
//
// The adapter only moves data: positions, velocities, spins and radii in; forces and torques out;
// the library's per-contact State kept, byte for byte (or packed by the library: storage float),
// in fix neigh/history's per-pair slots (as pair gran/hooke/history keeps its shear history). All
// physics is in the thmc headers.
//
//   pair_style thmc [environment T P w | environment/atom] [update N] [kernel batch | scalar]
//                   [normalisation published | exact | geometric] [energy no | yes]
//                   [size_effect constant alpha_s | weibull m] [storage double | float]
//   pair_coeff I J [keyword value ...]     (named material parameters, library defaults otherwise)
//   fix ID group thmc/form [saturation S] [at N]   (bonds form: fix_thmc_form.h)
//   compute ID group thmc/stress/atom      (per-atom bond and grain virial: compute_thmc_stress_atom.h)
//   compute ID group thmc/energy/atom      (per-atom stored and dissipated energy: compute_thmc_energy_atom.h)
//
// See examples/lammps/doc/pair_thmc.md for every keyword, the outputs and the restrictions.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <type_traits>
#include <vector>

#include "pair.h"
#include "thmc_lammps_compat.h"
#include <thmc/batch.hpp>
#include <thmc/bond.hpp>
#include <thmc/compact.hpp>
#include <thmc/compositions.hpp>
#include <thmc/host.hpp>
#include <thmc/hydrate/caveats.hpp>

namespace LAMMPS_NS {

class PairThmc : public Pair {
 public:
  /// The composition pair thmc runs, by its name in the library's list (thmc/compositions.hpp).
  using Composition = thmc::compositions::All;
  using Model = Composition::law<double>;
  using State = Model::State;
  static_assert(sizeof(State) % sizeof(double) == 0, "pair thmc stores the State in double slots");
  static constexpr int state_doubles = static_cast<int>(sizeof(State) / sizeof(double));
  /// `storage float`: each contact's State packed (thmc/compact.hpp: reals as floats but the gap)
  /// into fewer doubles of history.
  using CompactState = thmc::CompactState<State>;
  /// `kernel batch` (the default): the contact loop's pairs W at a time through the batched law,
  /// over LAMMPS's interleaved x, v, omega arrays; same pairs, same order, same results.
  template <class M>
  using BatchOf = thmc::batch::LawBatch<M, thmc::batch::simd::native_abi<double>>;
  template <class M>
  using BatcherOf = thmc::batch::LawPairBatcher<BatchOf<M>, typename BatchOf<M>::InterleavedSpheres>;
  using Batch = BatchOf<Model>;
  using Batcher = BatcherOf<Model>;
  /// `energy yes`: the same law with the energy budget (the list's "all_energy"); the same State,
  /// so the switch may change between runs.
  using EnergyModel = thmc::compositions::AllEnergy::law<double>;
  static_assert(std::is_same_v<EnergyModel::State, State>, "pair thmc: energy yes keeps the contact state");

  /// The terms of the energy budget (thmc::EnergyIncrements: sliding, rolling, twisting, damping,
  /// breakage, stiffness_change).
  static constexpr int energy_terms = 6;
  /// pvector layout (summed over ranks by `compute pair thmc`).
  enum Extra {
    intact_bonds = 0,
    broken_bonds = 1,         ///< cumulative since the bonds formed
    broken_by_mode = 2,       ///< thmc::BreakageCounts::modes entries, in its order (BreakageCounts::mode_name)
    particle_contacts = broken_by_mode + int(thmc::BreakageCounts::modes),  ///< overlapping pairs
    bonded_coordination = particle_contacts + 1,  ///< 2 intact / N
    total_coordination = particle_contacts + 2,   ///< 2 (pairs overlapping or bonded) / N
    bond_virial = particle_contacts + 3,  ///< 6 entries xx yy zz xy xz yz (N m): thmc::StressSums (eq. 25), bond part
    grain_virial = bond_virial + 6,       ///< 6 entries: the particle (grain) part, the rest of the pair virial
    stored_energy = grain_virial + 6,     ///< energy yes: elastic energy in the contacts' springs now (J)
    dissipated_energy = stored_energy + 1,  ///< energy yes: cumulative, thmc::EnergyIncrements' terms in order (J)
    extra_count = dissipated_energy + energy_terms
  };
  static_assert(particle_contacts == 10 && extra_count == 32, "pair thmc: the pvector layout is documented (README)");
  /// svector layout (compute pair/local p1..p10), from the stored per-contact state.
  static constexpr int single_count = 10;

  explicit PairThmc(class LAMMPS *);
  ~PairThmc() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void reset_dt() override;
  double single(int, int, int, int, double, double, double, double &) override;
#if THMC_LAMMPS_TYPED_TRANSFER_HISTORY
  void transfer_history(double *source, double *target, int, int) override { transfer_history(source, target); }
#endif
  void transfer_history(double *, double *)
#if !THMC_LAMMPS_TYPED_TRANSFER_HISTORY
      override
#endif
      ;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double atom2cut(int) override;
  double radii2cut(double, double) override;
  double memory_usage() override;

  // ---- the interface fix thmc/form forms bonds through -------------------------------------------
  /// Forms a bond in every listed pair of `groupbit` atoms that has none and satisfies
  /// thmc::forms_bond with its type pair's coefficients; returns how many formed on all ranks (and
  /// logs it). Call where the neighbor list and its history are current (setup_pre_force, pre_force).
  long long form_bonds(int groupbit);
  /// The listed pairs of `groupbit` atoms (this rank's) that can bond at radius multiplier 1, as
  /// (r1, r2, gap): the candidates of an S_MH -> lambda solve (thmc::solve_radius_multiplier).
  std::vector<thmc::ParticlePair<double>> formation_candidates(int groupbit);
  /// m_cri of the set type pairs; an error unless every type pair has the same.
  double critical_slenderness();
  /// Sets the radius multiplier lambda of every type pair (pair_coeff radius_multiplier).
  void set_radius_multiplier(double lambda);
  /// While > 0, the neighbor cutoff covers the bonds that can form at this radius multiplier (so
  /// that a saturation solve sees every candidate); takes effect at the next init (run).
  void set_formation_reach(double lambda) { formation_reach = lambda; }

  // ---- per-atom bond / grain virial (compute thmc/stress/atom) ------------------------------------
  /// Rows 0 .. nlocal + nghost - 1, 12 columns: bond xx yy zz xy xz yz, grain xx .. yz (N m, the
  /// pair virial's convention: sum over the atom's contacts of half of (x_i - x_j)_a F_b), tallied on
  /// the steps a per-atom virial is requested (vflag_atom); ghost rows still to be reverse-communicated.
  double **atom_virial_split() const { return split_vatom; }
  static constexpr int split_columns = 12;

  // ---- per-atom energy (compute thmc/energy/atom; energy yes) -------------------------------------
  /// Rows 0 .. nlocal + nghost - 1, energy_columns columns: the stored energy of the atom's contacts
  /// now, then what they dissipated in the last step by term (thmc::EnergyIncrements' order), half
  /// of each contact to each of its atoms (J); ghost rows still to be reverse-communicated. Null
  /// unless `energy yes`.
  double **atom_energy() const { return energy_atom; }
  static constexpr int energy_columns = 1 + energy_terms;
  bool energy_budget() const { return energy_on; }

  /// The state of contact (i, j) seen from i (thmc convention), for tests and single().
  static State swapped(const State &s);

  // ---- a contact's history slot (fix neigh/history): its State, byte for byte or packed ---------
  /// Doubles of history per contact: state_doubles, or fewer with `storage float`.
  int slot_doubles() const { return compact_storage ? compact_doubles() : state_doubles; }
  static int compact_doubles() { return static_cast<int>(CompactState::bytes() / sizeof(double)); }
  State load_state(const double *slot) const;
  void store_state(double *slot, const State &s) const;
  bool compact() const { return compact_storage; }

  /// The file read_restart took this pair's settings from (empty otherwise), for messages.
  std::string restart_file;

  // ---- portable contact states (command thmc/states; thmc/state_text.hpp) ----------------------
  /// Collective: every listed pair's state (those with history) as text, ids = atom tags, each
  /// pair once and seen from its lower tag, sorted; written by rank 0.
  void write_states(const std::string &file);
  /// Collective: reads such a file (rank 0 reads, every rank parses); the next force evaluation (a
  /// run's setup) puts each state into its pair's history, and stops LAMMPS if any of the file's
  /// contacts is not a listed pair.
  void read_states(const std::string &file);

  // ---- the kernels alone on this rank's contacts (command thmc/replay; pair_thmc_replay.cpp) -----
  struct ReplayTimes {
    double contacts;  ///< contacts the loop would step now (touching or with a bond)
    double batch_s;   ///< median seconds of one pass of the batch kernel over them
    double scalar_s;  ///< the same for the scalar kernel
  };
  /// `passes` passes of each kernel over copies of the contacts' states, in the list's order,
  /// gathering from the atom arrays and summing forces and torques into arrays of its own. Stops
  /// LAMMPS unless they are the contacts the last evaluation stepped (so the atoms have not moved
  /// since: replay right after a run).
  ReplayTimes replay(int passes);

  struct TypePair {
    thmc::ContactParameters<double> contact{};  ///< particle and bond parts (contact.bond: formation, nu_b)
  };

 protected:
  double dt = 0.0;
  std::vector<TypePair> coeffs;            // (ntypes+1)^2
  std::vector<double> maxrad;              // per type, max radius
  class FixDummy *fix_dummy = nullptr;
  class FixNeighHistoryThmc *fix_history = nullptr;

  // environment: global (numbers or equal-style variables v_name) or per atom (custom properties)
  bool environment_per_atom = false;
  std::string environment_text[3] = {"278.0", "10.0e6", "3.0"};  // T (K), P (Pa), w (wt% NaCl)
  int custom_index[3] = {-1, -1, -1};     // atom->dvector indices of T, P, w (environment/atom)
  int update_every = 0;                    // steps between environment updates of intact bonds, 0 = never
  bool batch_kernel = true;                // kernel batch | scalar (pair_style keyword)
  // normalisation published | exact | geometric: the reading of L (eqs. 21/22) the hydrate
  // properties take; the library's default unless given; carried by the restart settings
  thmc::Normalisation normalisation = thmc::default_normalisation;
  // size_effect constant alpha_s | weibull m: alpha_s of eq. 23 (the library's SizeEffect; default the
  // paper's constant); weibull takes each bond's own volume at formation; carried by the restart settings
  thmc::SizeEffect<double> size_effect{};
  double formation_reach = 0.0;            // radius multiplier the cutoff covers for formation (0: coefficients')
  double **split_vatom = nullptr;          // per-atom bond / grain virial (atom_virial_split)
  int split_vatom_rows = 0;
  bool energy_on = false;                  // energy no | yes (pair_style keyword; restart settings)
  bool compact_storage = false;            // storage double | float (pair_style keyword; restart settings)
  double **energy_atom = nullptr;          // per-atom energy (atom_energy)
  int energy_atom_rows = 0;
  // cumulative dissipation (energy yes): base (identical on all ranks, restart) + delta (this rank)
  double base_energy[energy_terms] = {};
  double delta_energy[energy_terms] = {};

  // broken-bond counters: base (identical on all ranks, restart) + delta (this rank since last fold)
  double base_broken[thmc::BreakageCounts::modes] = {};
  double delta_broken[thmc::BreakageCounts::modes] = {};

  int coeff_stride = 0;                    // ntypes + 1 when allocated
  TypePair &pair_coeffs(int itype, int jtype) { return coeffs[static_cast<size_t>(itype * coeff_stride + jtype)]; }
  void allocate();
  void fold_counters();
  thmc::Environment<double> global_environment();
  thmc::Environment<double> pair_environment(int i, int j, const thmc::Environment<double> &global);
  /// The library's hydrate properties (checked) for a bond of volume bond_volume [m^3] (used by a
  /// Weibull size effect only).
  thmc::HydrateProperties<double> hydrate(const thmc::Environment<double> &env, double bond_volume = 0.0);
  /// Caveats (thmc/hydrate/caveats.hpp) of the environments hydrate() saw since the last report.
  thmc::Caveats caveats_met;
  thmc::CaveatLog caveat_log;
  /// Collective: one warning from rank 0 per cause first met on any rank.
  void report_caveats();
  void update_bonds();
  int find_history(int i, int j, State &state);
  /// States read by read_states, by (lower tag, higher tag), for the next force evaluation.
  std::map<std::pair<tagint, tagint>, State> pending_states;
  std::string pending_states_file;
  void apply_pending_states();

  // ---- compute(): each listed pair is gathered, stepped by the library, then scattered -----------
  /// What one force evaluation adds up over its contacts.
  struct StepSums {
    double extra[extra_count] = {};
    thmc::BreakageCounts broken{};
    thmc::StressSums<double> stress{};
    bool tally_virial = true;  // whether `stress` is summed in this evaluation
    long long stepped = 0;     // contacts handed to the kernel
  };
  long long last_stepped = 0;  // StepSums::stepped of the last evaluation (thmc/replay checks it)
  /// A listed pair the kernel steps: its atoms and its slots in fix neigh/history.
  struct ListedContact {
    int i, j;
    double *slot;  // the pair's State
    int *touch;    // its flag
  };
  /// Whether pair (i, j) needs the kernel: touching, or with a bond (intact or broken). An idle
  /// pair's slot is cleared when `commit`.
  template <bool Compact>
  bool needs_kernel(int i, int j, double *slot, int *touch, bool commit);
  /// Stores the new state (when `commit`; the slot holds the old one until then), adds forces,
  /// torques, the virial and the outputs. `energy`: the step's increments (energy yes; nullptr otherwise).
  template <bool Compact>
  void scatter_contact(const ListedContact &c, const State &next, const thmc::ContactForces<double> &forces,
                       bool commit, StepSums &sums, const thmc::EnergyIncrements<double> *energy = nullptr);
  /// The contact loop with law M (Model, or EnergyModel for energy yes).
  template <class M, bool Compact>
  void step_contacts(bool commit, double step_dt, std::int64_t step, StepSums &sums);
};

}  // namespace LAMMPS_NS
