// pair thmc: contact states as portable text (command thmc/states, thmc/state_text.hpp).
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <thmc/state_text.hpp>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_neigh_history_thmc.h"
#include "neigh_list.h"
#include "pair_thmc.h"
#include "pair_thmc_internal.h"
#include "thmc_lammps_compat.h"

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::pair_thmc_detail;

namespace {
using Record = thmc::ContactRecord<PairThmc::State>;
static_assert(std::is_trivially_copyable_v<Record>, "records travel between ranks as bytes");

// The pair's composition in the library's list: the name its state files carry.
const char *const composition = thmc::compositions::All::name;
}  // namespace

void PairThmc::write_states(const std::string &file) {
  if (!list || !fix_history) error->all(FLERR, "thmc/states write: no neighbor list yet (run first)");
  std::vector<Record> mine;
  tagint *tag = atom->tag;
  for_each_listed_slot(list, fix_history, slot_doubles(), [&](int i, int j, double *slot, int *touch) {
    if (*touch == 0) return;  // no history: nothing to carry
    Record r{tag[i], tag[j], {}};
    r.state = load_state(slot);
    if (r.id_i > r.id_j) r = {tag[j], tag[i], swapped(r.state)};  // seen from the lower tag
    mine.push_back(r);
  });
  // Gather to rank 0 as bytes, sorted there: the same file on any number of ranks.
  const int bytes = static_cast<int>(mine.size() * sizeof(Record));
  std::vector<int> counts(comm->nprocs), offsets(comm->nprocs);
  MPI_Gather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  int total = 0;
  for (int p = 0; p < comm->nprocs; ++p) offsets[p] = total, total += counts[p];
  std::vector<Record> all(comm->me == 0 ? std::size_t(total) / sizeof(Record) : 0);
  MPI_Gatherv(mine.data(), bytes, MPI_BYTE, all.data(), counts.data(), offsets.data(), MPI_BYTE, 0, world);
  if (comm->me == 0) {
    std::sort(all.begin(), all.end(),
              [](const Record &a, const Record &b) { return a.id_i != b.id_i ? a.id_i < b.id_i : a.id_j < b.id_j; });
    std::ofstream out(file);
    if (!out) error->one(FLERR, "thmc/states write: cannot open '" + file + "': " + std::strerror(errno));
    thmc::write_states(out, all, composition);
    out.close();
    if (!out) error->one(FLERR, "thmc/states write: cannot write '" + file + "': " + std::strerror(errno));
    utils::logmesg(lmp, fmt::format("thmc/states: {} contact states written to {}\n", all.size(), file));
  }
}

void PairThmc::read_states(const std::string &file) {
  std::string text;
  int failed = 0;
  if (comm->me == 0) {
    std::ifstream in(file, std::ios::binary);
    if (in) {
      std::ostringstream s;
      s << in.rdbuf();
      text = s.str();
    } else {
      failed = errno ? errno : ENOENT;
    }
  }
  MPI_Bcast(&failed, 1, MPI_INT, 0, world);
  if (failed) error->all(FLERR, "thmc/states read: cannot read '" + file + "': " + std::strerror(failed));
  long long size = static_cast<long long>(text.size());
  MPI_Bcast(&size, 1, MPI_LONG_LONG, 0, world);
  text.resize(std::size_t(size));
  MPI_Bcast(text.data(), static_cast<int>(size), MPI_CHAR, 0, world);
  std::istringstream in(text);
  std::vector<Record> records;
  try {
    records = thmc::read_states<State>(in, file, composition);
  } catch (const std::exception &e) {
    error->all(FLERR, std::string("thmc/states read: ") + e.what());
  }
  pending_states.clear();
  for (const Record &r : records) {
    const bool swap = r.id_i > r.id_j;
    const auto key = swap ? std::make_pair(tagint(r.id_j), tagint(r.id_i)) : std::make_pair(tagint(r.id_i), tagint(r.id_j));
    if (!pending_states.emplace(key, swap ? swapped(r.state) : r.state).second)
      error->all(FLERR, fmt::format("thmc/states read: '{}' gives the contact of atoms {} and {} twice", file, key.first,
                                    key.second));
  }
  pending_states_file = file;
  if (comm->me == 0)
    utils::logmesg(lmp, fmt::format("thmc/states: {} contact states read from {}; they take effect at the next "
                                    "force evaluation\n",
                                    records.size(), file));
}

void PairThmc::apply_pending_states() {
  tagint *tag = atom->tag;
  long long applied = 0;
  for_each_listed_slot(list, fix_history, slot_doubles(), [&](int i, int j, double *slot, int *touch) {
    const bool swap = tag[i] > tag[j];
    const auto found = pending_states.find(swap ? std::make_pair(tag[j], tag[i]) : std::make_pair(tag[i], tag[j]));
    if (found == pending_states.end()) return;
    const State s = swap ? swapped(found->second) : found->second;  // seen from i
    store_state(slot, s);
    *touch = 1;
    ++applied;
  });
  long long total = 0;
  MPI_Allreduce(&applied, &total, 1, MPI_LONG_LONG, MPI_SUM, world);
  const long long wanted = static_cast<long long>(pending_states.size());
  pending_states.clear();
  if (total != wanted)
    error->all(FLERR, fmt::format("thmc/states read: {} of the {} contacts of '{}' are not listed pairs of this run "
                                  "(atoms missing, or farther apart than the neighbor cutoff)",
                                  wanted - total, wanted, pending_states_file));
}
