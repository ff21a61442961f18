// pair thmc: restart files (settings, coefficients, counters).
#include "pair_thmc.h"
#include "pair_thmc_internal.h"
#include "thmc_lammps_compat.h"

#include <cmath>
#include <cstddef>
#include <cstring>
#include <exception>
#include <functional>
#include <string>
#include <vector>
#include <thmc/keys.hpp>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_dummy.h"
#include "fix_neigh_history_thmc.h"
#include "force.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"
#include "variable.h"


using namespace LAMMPS_NS;
using namespace LAMMPS_NS::pair_thmc_detail;

// ---- restart: settings, coefficients and the broken-bond counters ---------------------------------
// (every bond's State travels with fix neigh/history's per-atom restart data)
//
// The settings record opens with a layout record, so that a restart file written by a build with
// another contact state is refused instead of misread:
//   char[8] "THMCPAIR", int record format, int thmc version (major * 10000 + minor * 100 + patch),
//   int feature bits (thmc::feature), int doubles of State per contact, uint64 State layout
//   (thmc::state_layout_fingerprint, the library's, as the reference DEM's checkpoints), int
//   pair_coeff parameters per type pair, uint64 FNV-1a 64 of their names.
// The settings follow (record format 6): int environment/atom, the three environment texts (int
// length, chars), int update N, int normalisation (0 published, 1 exact, 2 geometric), double[8]
// broken-bond counters, int energy (0 no, 1 yes), double[6] cumulative dissipation (the
// EnergyIncrements terms), the size effect field by field as thmc::SizeEffect describes it (an
// enum as an int, a real as a double: int kind, double alpha, m, v_ref), int storage (0 double, 1
// float: then the doubles per contact and the layout are thmc::CompactState's). Format 5 (before
// the storage keyword) is read with storage double; format 4 (before the size_effect keyword) is read with the paper's constant alpha_s;
// format 3 (before the energy budget) also with energy no and zero dissipation; formats 1 and 2 (before the library's fingerprint and the bond part's own
// parameters) are refused with their format and thmc version named.

namespace {

constexpr char layout_tag[8] = {'T', 'H', 'M', 'C', 'P', 'A', 'I', 'R'};
constexpr int layout_format = 6;
constexpr int oldest_readable_format = 3;  // read without the energy fields
constexpr int library_version = THMC_VERSION_MAJOR * 10000 + THMC_VERSION_MINOR * 100 + THMC_VERSION_PATCH;
constexpr int broken_counters = 8;  // double[8] in the settings record
static_assert(thmc::BreakageCounts::modes == broken_counters, "pair thmc: the restart settings hold 8 counters");

std::uint64_t state_layout() { return thmc::state_layout_fingerprint<PairThmc::State>(); }
// The layout of the records of `storage float` (thmc::CompactState).
std::uint64_t compact_layout() { return PairThmc::CompactState::fingerprint(); }

int feature_bits() {
  using M = PairThmc::Model;
  return (M::has_rolling ? int(thmc::feature::rolling) : 0) | (M::has_twisting ? int(thmc::feature::twisting) : 0) |
         (M::has_bond ? int(thmc::feature::bond) : 0) |
         (M::has_environment_updates ? int(thmc::feature::environment_updates) : 0);
}

std::string feature_text(int bits) {
  std::string t;
  const char *names[4] = {"rolling", "twisting", "bond", "environment_updates"};
  for (int k = 0; k < 4; ++k)
    if (bits & (1 << k)) t += (t.empty() ? "" : "|") + std::string(names[k]);
  if (bits >> 4) t += (t.empty() ? "" : "|") + fmt::format("unknown bits {:#x}", bits >> 4);
  return t.empty() ? "none" : t;
}

std::string version_text(int v) { return fmt::format("{}.{}.{}", v / 10000, v / 100 % 100, v % 100); }

std::uint64_t coeff_names() {
  thmc::Fnv1a64 h;
  for (const Coeff &c : coeffs_table()) h.add(c.name.c_str());
  return h.value;
}

struct LayoutRecord {
  char tag[8];
  int format, version, features, state_doubles;
  std::uint64_t state_layout;
  int coeffs;
  std::uint64_t coeff_names;
};

// The storage a record's contact-state size and layout describe: 0 double, 1 float, -1 neither.
int record_storage(const LayoutRecord &r) {
  if (r.state_doubles == PairThmc::state_doubles && r.state_layout == state_layout()) return 0;
  if (r.state_doubles == PairThmc::compact_doubles() && r.state_layout == compact_layout()) return 1;
  return -1;
}

}  // namespace

void PairThmc::write_restart_settings(FILE *fp) {
  fwrite(layout_tag, 1, sizeof layout_tag, fp);
  const int head[4] = {layout_format, library_version, feature_bits(), slot_doubles()};
  fwrite(head, sizeof(int), 4, fp);
  const std::uint64_t layout = compact_storage ? compact_layout() : state_layout();
  fwrite(&layout, sizeof layout, 1, fp);
  const int coeffs = static_cast<int>(coeffs_table().size());
  fwrite(&coeffs, sizeof(int), 1, fp);
  const std::uint64_t names = coeff_names();
  fwrite(&names, sizeof names, 1, fp);

  const int per_atom = environment_per_atom ? 1 : 0;
  fwrite(&per_atom, sizeof(int), 1, fp);
  for (const std::string &s : environment_text) {
    const int n = static_cast<int>(s.size());
    fwrite(&n, sizeof(int), 1, fp);
    fwrite(s.data(), 1, static_cast<size_t>(n), fp);
  }
  fwrite(&update_every, sizeof(int), 1, fp);
  const int reading = normalisation_index(normalisation);
  fwrite(&reading, sizeof(int), 1, fp);
  fwrite(base_broken, sizeof(double), broken_counters, fp);
  const int energy = energy_on ? 1 : 0;
  fwrite(&energy, sizeof(int), 1, fp);
  fwrite(base_energy, sizeof(double), energy_terms, fp);
  thmc::for_each_field(size_effect, [fp](const thmc::FieldInfo &, const auto &v) {
    if constexpr (std::is_enum_v<std::decay_t<decltype(v)>>) {
      const int code = static_cast<int>(v);
      fwrite(&code, sizeof(int), 1, fp);
    } else {
      const double x = v;
      fwrite(&x, sizeof(double), 1, fp);
    }
  });
  const int storage = compact_storage ? 1 : 0;
  fwrite(&storage, sizeof(int), 1, fp);
}

// Refuses (on every rank) a layout record that this build cannot continue, naming what differs.
static void check_layout(Error *error, const LayoutRecord &r, const std::string &file) {
  const std::string where = "pair thmc: restart file '" + file + "': ";
  if (std::memcmp(r.tag, layout_tag, sizeof layout_tag) != 0)
    error->all(FLERR, where + "no pair thmc layout record (written by an older pair thmc, or damaged): it cannot "
                              "be continued by this build");
  if (r.format < oldest_readable_format)
    error->all(FLERR, where + fmt::format("settings of format {}, written by thmc {} before the contact-state "
                                          "fingerprint of the library and the bond part's own parameters (format "
                                          "{}): this build cannot continue it; finish that run with the build "
                                          "that wrote it, or start again from a data file",
                                          r.format, version_text(r.version), oldest_readable_format));
  if (r.format > layout_format)
    error->all(FLERR, where + fmt::format("layout record of format {}, this build reads {}", r.format, layout_format));
  const std::string writer = fmt::format("thmc {}, features {}, {} doubles of contact state", version_text(r.version),
                                         feature_text(r.features), r.state_doubles);
  const std::string reader = fmt::format("thmc {}, features {}, {} doubles (storage double) or {} (storage float)",
                                         version_text(library_version), feature_text(feature_bits()),
                                         static_cast<int>(PairThmc::state_doubles), PairThmc::compact_doubles());
  const bool compact = r.state_doubles == PairThmc::compact_doubles();
  if (r.features != feature_bits() || (r.state_doubles != PairThmc::state_doubles && !compact))
    error->all(FLERR, where + fmt::format("written with {}; this build has {}: its per-contact states cannot be read",
                                          writer, reader));
  if (record_storage(r) < 0) {
    const std::uint64_t mine = compact ? compact_layout() : state_layout();
    error->all(FLERR, where + fmt::format("contact-state layout {:#x} ({}) differs from this build's {:#x} ({}): "
                                          "fields added, renamed or moved",
                                          r.state_layout, writer, mine, reader));
  }
  if (r.coeffs != static_cast<int>(coeffs_table().size()) || r.coeff_names != coeff_names())
    error->all(FLERR, where + fmt::format("{} pair_coeff parameters per type pair (names {:#x}, thmc {}), this "
                                          "build {} (names {:#x}, thmc {})",
                                          r.coeffs, r.coeff_names, version_text(r.version), coeffs_table().size(),
                                  coeff_names(), version_text(library_version)));
}

void PairThmc::read_restart_settings(FILE *fp) {
  LayoutRecord record{};
  int per_atom = 0;
  int length[3] = {};
  char text[3][256] = {};
  int bad_length = 0;
  int reading = 0;
  int energy = 0;
  int storage = 0;  // double: what files before format 6 had
  thmc::SizeEffect<double> effect{};  // the paper's constant: what files before format 5 had
  int effect_code[2] = {0, 0};  // {a code out of range was read, that code}
  if (comm->me == 0) {
    utils::sfread(FLERR, record.tag, 1, sizeof record.tag, fp, nullptr, error);
    if (std::memcmp(record.tag, layout_tag, sizeof layout_tag) == 0) {
      int head[4];
      utils::sfread(FLERR, head, sizeof(int), 4, fp, nullptr, error);
      record.format = head[0], record.version = head[1], record.features = head[2], record.state_doubles = head[3];
      utils::sfread(FLERR, &record.state_layout, sizeof record.state_layout, 1, fp, nullptr, error);
      utils::sfread(FLERR, &record.coeffs, sizeof(int), 1, fp, nullptr, error);
      utils::sfread(FLERR, &record.coeff_names, sizeof record.coeff_names, 1, fp, nullptr, error);
    }
  }
  MPI_Bcast(&record, static_cast<int>(sizeof record), MPI_BYTE, 0, world);
  // Called by the read_restart command only, whose first argument is the file.
  restart_file = input->narg > 0 ? input->arg[0] : "(unnamed)";
  check_layout(error, record, restart_file);
  if (comm->me == 0) {
    utils::sfread(FLERR, &per_atom, sizeof(int), 1, fp, nullptr, error);
    for (int k = 0; k < 3 && !bad_length; ++k) {
      utils::sfread(FLERR, &length[k], sizeof(int), 1, fp, nullptr, error);
      if (length[k] < 0 || length[k] > 255) {
        bad_length = length[k] < 0 ? -1 : length[k];
        break;
      }
      utils::sfread(FLERR, text[k], 1, static_cast<size_t>(length[k]), fp, nullptr, error);
    }
    if (!bad_length) {
      utils::sfread(FLERR, &update_every, sizeof(int), 1, fp, nullptr, error);
      utils::sfread(FLERR, &reading, sizeof(int), 1, fp, nullptr, error);
      utils::sfread(FLERR, base_broken, sizeof(double), broken_counters, fp, nullptr, error);
      if (record.format >= 4) {
        utils::sfread(FLERR, &energy, sizeof(int), 1, fp, nullptr, error);
        utils::sfread(FLERR, base_energy, sizeof(double), energy_terms, fp, nullptr, error);
      } else {
        energy = 0;
        for (double &d : base_energy) d = 0.0;
      }
      if (record.format >= 5) {
        thmc::for_each_field(effect, [&](const thmc::FieldInfo &f, auto &v) {
          using V = std::decay_t<decltype(v)>;
          if constexpr (std::is_enum_v<V>) {
            int code = 0;
            utils::sfread(FLERR, &code, sizeof(int), 1, fp, nullptr, error);
            if (code < 0 || code >= f.codes) effect_code[0] = 1, effect_code[1] = code;
            else v = static_cast<V>(code);
          } else {
            utils::sfread(FLERR, &v, sizeof(double), 1, fp, nullptr, error);
          }
        });
      }
      if (record.format >= 6) utils::sfread(FLERR, &storage, sizeof(int), 1, fp, nullptr, error);
    }
  }
  MPI_Bcast(&bad_length, 1, MPI_INT, 0, world);
  if (bad_length)
    error->all(FLERR, fmt::format("pair thmc: restart file '{}': corrupt: an environment text of length {} (0 to 255)",
                                  restart_file, bad_length));
  MPI_Bcast(&per_atom, 1, MPI_INT, 0, world);
  MPI_Bcast(length, 3, MPI_INT, 0, world);
  MPI_Bcast(&text[0][0], 3 * 256, MPI_CHAR, 0, world);
  MPI_Bcast(&update_every, 1, MPI_INT, 0, world);
  MPI_Bcast(&reading, 1, MPI_INT, 0, world);
  MPI_Bcast(base_broken, broken_counters, MPI_DOUBLE, 0, world);
  MPI_Bcast(&energy, 1, MPI_INT, 0, world);
  MPI_Bcast(base_energy, energy_terms, MPI_DOUBLE, 0, world);
  MPI_Bcast(&effect, static_cast<int>(sizeof effect), MPI_BYTE, 0, world);  // plain data, one layout
  MPI_Bcast(effect_code, 2, MPI_INT, 0, world);
  MPI_Bcast(&storage, 1, MPI_INT, 0, world);
  if (storage != record_storage(record))
    error->all(FLERR, fmt::format("pair thmc: restart file '{}': corrupt: storage {} (0 double, 1 float) with {} "
                                  "doubles of contact state",
                                  restart_file, storage, record.state_doubles));
  compact_storage = storage == 1;
  if (effect_code[0])
    error->all(FLERR, fmt::format("pair thmc: restart file '{}': corrupt: size effect kind {} (must be {})",
                                  restart_file, effect_code[1], thmc::enum_names<thmc::SizeEffectKind>()));
  size_effect = effect;
  try {
    thmc::validate(size_effect);
  } catch (const std::exception &e) {
    error->all(FLERR, fmt::format("pair thmc: restart file '{}': corrupt: {}", restart_file, e.what()));
  }
  if (energy != 0 && energy != 1)
    error->all(FLERR, fmt::format("pair thmc: restart file '{}': corrupt: energy {} (0 no, 1 yes)", restart_file, energy));
  energy_on = energy != 0;
  if (reading < 0 || reading > 2)
    error->all(FLERR, fmt::format("pair thmc: restart file '{}': corrupt: normalisation {} (0 published, 1 exact, "
                                  "2 geometric)",
                                  restart_file, reading));
  normalisation = Normalisations::values[reading].value;
  environment_per_atom = per_atom != 0;
  for (int k = 0; k < 3; ++k) environment_text[k].assign(text[k], static_cast<size_t>(length[k]));
  for (double &d : delta_broken) d = 0.0;
  for (double &d : delta_energy) d = 0.0;
}

void PairThmc::write_restart(FILE *fp) {
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j])
        for (const Coeff &k : coeffs_table()) fwrite(&k.field(pair_coeffs(i, j).contact), sizeof(double), 1, fp);
    }
}

void PairThmc::read_restart(FILE *fp) {
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j]) {
        const std::vector<Coeff> &table = coeffs_table();
        std::vector<double> value(table.size());
        if (me == 0) utils::sfread(FLERR, value.data(), sizeof(double), value.size(), fp, nullptr, error);
        MPI_Bcast(value.data(), static_cast<int>(value.size()), MPI_DOUBLE, 0, world);
        for (std::size_t k = 0; k < table.size(); ++k) {
          table[k].field(pair_coeffs(i, j).contact) = value[k];
          table[k].field(pair_coeffs(j, i).contact) = value[k];
        }
      }
    }
}
