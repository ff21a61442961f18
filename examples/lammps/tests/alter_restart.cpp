// thmc_lammps_alter_restart IN OUT CHANGE: a copy of a LAMMPS restart file written with pair thmc,
// with one thing changed as another build, an older pair thmc or damage would have it, so that the
// tests can check that LAMMPS stops with a message naming it. CHANGE is one of
//   state_doubles  the contact state one double longer (a thmc with one more state field)
//   features       environment_updates cleared (a build with another feature composition)
//   layout         the state-layout fingerprint changed (fields renamed or moved, same size)
//   coefficients   one pair_coeff parameter fewer per type pair (another parameter table)
//   legacy         the layout record removed (a file of an older pair thmc)
//   history        fix neigh/history's record: one more value of history per contact
//   format2        the record format 2 (a file of a pair thmc from before the library's
//                  fingerprint and the bond part's own parameters)
//   format3        the record format 3, without the energy and size-effect fields (a file of a
//                  pair thmc from before the energy budget, which this build reads)
//   format4        the record format 4, without the size-effect and storage fields (a file of a
//                  pair thmc from before the size_effect keyword, which this build reads)
//   format5        the record format 5, without the storage field (a file of a pair thmc from
//                  before the storage keyword, which this build reads)
// Exits 1, saying why, when the file does not hold exactly one record to change.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

namespace {

// Offsets in pair thmc's layout record (pair_thmc.cpp, write_restart_settings).
constexpr std::size_t pair_format = 8, pair_features = 16, pair_state_doubles = 20, pair_layout = 24, pair_coeffs = 32,
                      pair_record = 44;
// Offset of dnum in fix neigh/history's record (fix_neigh_history_thmc.h).
constexpr std::size_t history_dnum = 8;

std::size_t find_once(const std::string& bytes, const char* tag, const std::string& file) {
  const std::size_t at = bytes.find(std::string(tag, 8));
  if (at == std::string::npos || bytes.find(std::string(tag, 8), at + 1) != std::string::npos) {
    std::cerr << "alter_restart: " << file << " does not hold exactly one " << std::string(tag, 8) << " record\n";
    std::exit(1);
  }
  return at;
}

template <class T> T get(const std::string& b, std::size_t at) {
  if (at + sizeof(T) > b.size()) {
    std::cerr << "alter_restart: the file ends inside pair thmc's settings\n";
    std::exit(1);
  }
  T v;
  std::memcpy(&v, b.data() + at, sizeof v);
  return v;
}

template <class T> void add(std::string& b, std::size_t at, T delta) {
  T v;
  std::memcpy(&v, b.data() + at, sizeof v);
  v = static_cast<T>(v + delta);
  std::memcpy(&b[at], &v, sizeof v);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: thmc_lammps_alter_restart IN OUT state_doubles|features|layout|coefficients|legacy|history|format2|format3|format4|format5\n";
    return 2;
  }
  const std::string in = argv[1], out = argv[2], change = argv[3];
  std::ifstream f(in, std::ios::binary);
  std::string b((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (!f.good() && !f.eof()) {
    std::cerr << "alter_restart: cannot read " << in << "\n";
    return 1;
  }
  if (change == "history") {
    add<std::int32_t>(b, find_once(b, "THMCHIST", in) + history_dnum, 1);
  } else {
    const std::size_t at = find_once(b, "THMCPAIR", in);
    if (change == "state_doubles") add<std::int32_t>(b, at + pair_state_doubles, 1);
    else if (change == "features") add<std::int32_t>(b, at + pair_features, -8);  // environment_updates = 8
    else if (change == "layout") add<std::uint64_t>(b, at + pair_layout, 1);
    else if (change == "coefficients") add<std::int32_t>(b, at + pair_coeffs, -1);
    else if (change == "legacy") b.erase(at, pair_record);
    else if (change == "format2") add<std::int32_t>(b, at + pair_format, 2 - get<std::int32_t>(b, at + pair_format));
    else if (change == "format3" || change == "format4" || change == "format5") {
      // After the layout record: int environment/atom, three texts (int length, chars), int update,
      // int normalisation, double[8] counters; then the energy fields, int and double[6]; then the
      // size effect, int and double[3]; then int storage.
      std::size_t p = at + pair_record + 4;
      for (int k = 0; k < 3; ++k) p += 4 + static_cast<std::size_t>(get<std::int32_t>(b, p));
      p += 4 + 4 + 8 * 8;
      const std::size_t energy = 4 + 6 * 8, effect = 4 + 3 * 8, storage = 4;
      get<std::int32_t>(b, p + energy + effect + storage - 4);  // (exits unless the file holds them)
      if (change == "format3") b.erase(p, energy + effect + storage);
      else if (change == "format4") b.erase(p + energy, effect + storage);
      else b.erase(p + energy + effect, storage);
      const int format = change == "format3" ? 3 : change == "format4" ? 4 : 5;
      add<std::int32_t>(b, at + pair_format, format - get<std::int32_t>(b, at + pair_format));
    }
    else {
      std::cerr << "alter_restart: unknown change '" << change << "'\n";
      return 2;
    }
  }
  std::ofstream o(out, std::ios::binary | std::ios::trunc);
  o.write(b.data(), static_cast<std::streamsize>(b.size()));
  if (!o) {
    std::cerr << "alter_restart: cannot write " << out << "\n";
    return 1;
  }
  return 0;
}
