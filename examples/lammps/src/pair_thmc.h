// pair_style thmc: the thmc bonded contact law (thmc::ContactModel) as a LAMMPS pair style.
//
// The adapter only moves data: positions, velocities, spins and radii in; forces and torques out;
// the library's per-contact State kept, byte for byte, in fix neigh/history's per-pair slots (as
// pair gran/hooke/history keeps its shear history). All physics is in the thmc headers.
//
//   pair_style thmc [environment T P w | environment/atom] [update N]
//   pair_coeff I J [keyword value ...]     (named material parameters, library defaults otherwise)
//   fix ID group thmc/form                 (bonds form at the next force evaluation)
//
// See examples/lammps/README.md for every keyword, the outputs and the restrictions.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "pair.h"
#include <thmc/bond.hpp>

namespace LAMMPS_NS {

class PairThmc : public Pair {
 public:
  using Model = thmc::ContactModel<double, thmc::feature::all>;
  using State = Model::State;
  static_assert(sizeof(State) % sizeof(double) == 0, "pair thmc stores the State in double slots");
  static constexpr int state_doubles = static_cast<int>(sizeof(State) / sizeof(double));

  /// pvector layout (summed over ranks by `compute pair thmc`).
  enum Extra {
    intact_bonds = 0,
    broken_bonds = 1,         ///< cumulative since the bonds formed
    broken_by_mode = 2,       ///< 8 entries: tension side normal, shear, rolling, twisting; then compression side
    particle_contacts = 10,   ///< overlapping pairs
    bonded_coordination = 11, ///< 2 intact / N
    total_coordination = 12,  ///< 2 (pairs overlapping or bonded) / N
    bond_virial = 13,         ///< 6 entries xx yy zz xy xz yz (N m): thmc::StressSums (eq. 25), bond part, symmetric
    grain_virial = 19,        ///< 6 entries: the particle (grain) part, the rest of the pair virial
    extra_count = 25
  };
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
  void transfer_history(double *, double *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double atom2cut(int) override;
  double radii2cut(double, double) override;
  double memory_usage() override;

  /// Bonds form among the pairs of `groupbit` atoms at the next force evaluation (fix thmc/form).
  void request_formation(int groupbit);

  /// The state of contact (i, j) seen from i (thmc convention), for tests and single().
  static State swapped(const State &s);

  /// The file read_restart took this pair's settings from (empty otherwise), for messages.
  std::string restart_file;

  struct TypePair {
    thmc::ContactParameters<double> contact{};
    thmc::BondParameters<double> bond{};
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
  int formation_groupbit = 0;              // pending formation request (0 = none)

  // broken-bond counters: base (identical on all ranks, restart) + delta (this rank since last fold)
  double base_broken[8] = {};
  double delta_broken[8] = {};

  int coeff_stride = 0;                    // ntypes + 1 when allocated
  TypePair &pair_coeffs(int itype, int jtype) { return coeffs[static_cast<size_t>(itype * coeff_stride + jtype)]; }
  void allocate();
  void fold_counters();
  thmc::Environment<double> global_environment();
  thmc::Environment<double> pair_environment(int i, int j, const thmc::Environment<double> &global);
  thmc::HydrateProperties<double> hydrate(const thmc::Environment<double> &env);
  void form_bonds();
  void update_bonds();
  int find_history(int i, int j, State &state);
};

}  // namespace LAMMPS_NS
