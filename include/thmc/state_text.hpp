// thmc: contact states as text, for moving a run between versions, hosts and rank counts. The
// format is versioned and describes itself: its columns are the state's fields as the descriptors
// name them (each component of a vector, "normal.x"), with their units; numbers are written as the
// shortest decimal that reads back to the same value, so a state read back is the state written,
// to the bit. A reader matches the columns by name and unit, so the order of the fields may change
// between versions; a field added or removed is refused naming it.
//
//   # thmc contact states
//   format 1
//   thmc 0.1.0
//   composition all
//   contacts 2
//   columns id_i id_j normal.x normal.y normal.z gap:m particle_shear_force.x:N ... (units after
//     ':', a space in a unit written '_': particle_rolling_moment.x:N_m)
//   17 342 0.6 0.8 0 -1.5e-07 0.0013 ...
//   ...
#pragma once

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <istream>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "thmc/config.hpp"
#include "thmc/describe.hpp"
#include "thmc/error.hpp"
#include "thmc/host.hpp"
#include "thmc/keys.hpp"

namespace thmc {

/// The version of the text format write_states writes; read_states reads it and every older one.
inline constexpr int state_text_format = 1;

/// One contact of a state file: the host's ids of its two spheres (LAMMPS atom tags, the reference
/// DEM's particle indices) and its state seen from sphere id_i.
template <class State>
struct ContactRecord {
  std::int64_t id_i;
  std::int64_t id_j;
  State state;
};

/// One column of a state file: a real, a component of a vector, an integer or a code of a State.
struct StateColumn {
  std::string name;  ///< "gap", "normal.x", "bond.normal_stiffness"
  std::string unit;  ///< SI, "" when dimensionless or a code
  std::size_t offset;
  enum Kind { real32, real64, integer64, code8 } kind;
};

/// The columns of State, in its field order.
template <class State>
const std::vector<StateColumn>& state_columns() {
  static const std::vector<StateColumn> columns = [] {
    std::vector<StateColumn> c;
    const State s{};
    const char* base = reinterpret_cast<const char*>(&s);
    for_each_field(s, [&](const FieldInfo& f, const auto& v) {
      using V = std::remove_cv_t<std::remove_reference_t<decltype(v)>>;
      const auto at = [base](const auto& x) { return std::size_t(reinterpret_cast<const char*>(&x) - base); };
      const auto real = [&](const std::string& name, const auto& x) {
        c.push_back({name, f.unit, at(x), sizeof x == sizeof(float) ? StateColumn::real32 : StateColumn::real64});
      };
      if constexpr (std::is_floating_point_v<V>) {
        real(f.name, v);
      } else if constexpr (std::is_enum_v<V>) {
        static_assert(sizeof(V) == 1, "thmc: a state's codes are one byte (thmc::Code)");
        c.push_back({f.name, "", at(v), StateColumn::code8});
      } else if constexpr (std::is_integral_v<V>) {
        static_assert(sizeof(V) == sizeof(std::int64_t), "thmc: a state's integers are 64-bit");
        c.push_back({f.name, "", at(v), StateColumn::integer64});
      } else {
        real(std::string(f.name) + ".x", v.x), real(std::string(f.name) + ".y", v.y), real(std::string(f.name) + ".z", v.z);
      }
    });
    return c;
  }();
  return columns;
}

namespace detail {
/// "name:unit", a space in the unit written '_' ("particle_rolling_moment.x:N_m"): one word.
inline std::string column_label(const StateColumn& c) {
  std::string unit = c.unit;
  std::replace(unit.begin(), unit.end(), ' ', '_');
  return unit.empty() ? c.name : c.name + ":" + unit;
}

template <class State>
std::string state_value_text(const State& s, const StateColumn& c) {
  const char* p = reinterpret_cast<const char*>(&s) + c.offset;
  switch (c.kind) {
    case StateColumn::real32: {
      float x;
      std::memcpy(&x, p, sizeof x);
      return shortest_decimal(double(x));
    }
    case StateColumn::real64: {
      double x;
      std::memcpy(&x, p, sizeof x);
      return shortest_decimal(x);
    }
    case StateColumn::integer64: {
      std::int64_t x;
      std::memcpy(&x, p, sizeof x);
      return std::to_string(x);
    }
    default:
      return std::to_string(int(static_cast<unsigned char>(*p)));
  }
}

/// Reads the text of one value into its column of s; false when it is not one.
template <class State>
bool read_state_value(State& s, const StateColumn& c, const std::string& text) {
  char* p = reinterpret_cast<char*>(&s) + c.offset;
  if (c.kind == StateColumn::real32 || c.kind == StateColumn::real64) {
    const std::optional<double> v = parse_number(text);
    if (!v) return false;
    if (c.kind == StateColumn::real32) {
      const float x = float(*v);
      std::memcpy(p, &x, sizeof x);
    } else {
      std::memcpy(p, &*v, sizeof(double));
    }
    return true;
  }
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE) return false;
  if (c.kind == StateColumn::integer64) {
    const std::int64_t x = v;
    std::memcpy(p, &x, sizeof x);
    return true;
  }
  if (v < 0 || v > 255) return false;
  *p = static_cast<char>(static_cast<unsigned char>(v));
  return true;
}

[[noreturn]] inline void refuse_state_text(const std::string& where, const std::string& why) {
  throw invalid_argument(where, 0, "thmc: contact states " + where + ": " + why);
}

inline std::vector<std::string> split_words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}
}  // namespace detail

/// Writes the records as text (the format above), composition naming the law they belong to
/// (thmc/compositions.hpp: "all", "full", ...).
template <class State>
void write_states(std::ostream& out, const std::vector<ContactRecord<State>>& records, const std::string& composition) {
  const auto& columns = state_columns<State>();
  out << "# thmc contact states\nformat " << state_text_format << "\nthmc " << THMC_VERSION_MAJOR << '.'
      << THMC_VERSION_MINOR << '.' << THMC_VERSION_PATCH << "\ncomposition " << composition << "\ncontacts "
      << records.size() << "\ncolumns id_i id_j";
  for (const StateColumn& c : columns) out << ' ' << detail::column_label(c);
  out << '\n';
  for (const ContactRecord<State>& r : records) {
    out << r.id_i << ' ' << r.id_j;
    for (const StateColumn& c : columns) out << ' ' << detail::state_value_text(r.state, c);
    out << '\n';
  }
}

/// Reads a text written by write_states (this format or an older one) into states of this build:
/// the columns are matched by name and unit, in any order. Throws thmc::invalid_argument naming
/// "<origin>:<line>" for anything else: a newer or unknown format, another composition, a column
/// this State lacks or lacks in the file, a value that does not read, a state validate_state
/// refuses, fewer or more contacts than the header says.
template <class State>
std::vector<ContactRecord<State>> read_states(std::istream& in, const std::string& origin, const std::string& composition) {
  const auto& columns = state_columns<State>();
  std::string line;
  std::size_t number = 0;
  const auto where = [&] { return origin + ":" + std::to_string(number); };
  const auto next = [&](const char* what) {
    if (!std::getline(in, line)) detail::refuse_state_text(origin + ":" + std::to_string(number + 1), std::string("ends before ") + what);
    ++number;
    return detail::split_words(line);
  };
  auto w = next("its first line");
  if (line != "# thmc contact states") detail::refuse_state_text(where(), "not a thmc contact-state file (its first line is '" + line + "')");
  w = next("its format");
  if (w.size() != 2 || w[0] != "format") detail::refuse_state_text(where(), "expected 'format N', got '" + line + "'");
  const std::optional<double> format = parse_number(w[1]);
  if (!format || *format != double(int(*format)) || *format < 1 || *format > state_text_format)
    detail::refuse_state_text(where(), "format " + w[1] + ": this build reads formats 1 to " + std::to_string(state_text_format));
  w = next("its thmc version");
  if (w.size() != 2 || w[0] != "thmc") detail::refuse_state_text(where(), "expected 'thmc VERSION', got '" + line + "'");
  w = next("its composition");
  if (w.size() != 2 || w[0] != "composition") detail::refuse_state_text(where(), "expected 'composition NAME', got '" + line + "'");
  if (w[1] != composition)
    detail::refuse_state_text(where(), "states of the composition '" + w[1] + "'; this law is '" + composition + "'");
  w = next("its contact count");
  char* end = nullptr;
  const long long count = w.size() == 2 && w[0] == "contacts" ? std::strtoll(w[1].c_str(), &end, 10) : -1;
  if (count < 0 || end == nullptr || *end != '\0') detail::refuse_state_text(where(), "expected 'contacts N', got '" + line + "'");
  w = next("its columns");
  if (w.size() < 3 || w[0] != "columns" || w[1] != "id_i" || w[2] != "id_j")
    detail::refuse_state_text(where(), "expected 'columns id_i id_j ...', got '" + line.substr(0, 60) + "'");
  // file column k -> this build's column, every one of which must appear once
  std::vector<const StateColumn*> map;
  std::vector<bool> seen(columns.size(), false);
  for (std::size_t k = 3; k < w.size(); ++k) {
    std::size_t c = 0;
    while (c < columns.size() && detail::column_label(columns[c]) != w[k]) ++c;
    if (c == columns.size() || seen[c])
      detail::refuse_state_text(where(), "column '" + w[k] + "' is " + (c == columns.size() ? "not a field of this build's state" : "given twice") +
                                             " (this build: " + std::to_string(columns.size()) + " columns)");
    seen[c] = true;
    map.push_back(&columns[c]);
  }
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (!seen[c]) detail::refuse_state_text(where(), "no column '" + detail::column_label(columns[c]) + "', a field of this build's state");
  std::vector<ContactRecord<State>> records;
  records.reserve(std::size_t(count));
  while (std::getline(in, line)) {
    ++number;
    w = detail::split_words(line);
    if (w.empty()) continue;
    if (records.size() == std::size_t(count)) detail::refuse_state_text(where(), "more contacts than the " + std::to_string(count) + " the header says");
    if (w.size() != map.size() + 2)
      detail::refuse_state_text(where(), std::to_string(w.size()) + " values, expected " + std::to_string(map.size() + 2));
    ContactRecord<State> r{0, 0, State{}};
    const auto id = [&](const std::string& text, const char* name) {
      char* e = nullptr;
      errno = 0;
      const long long v = std::strtoll(text.c_str(), &e, 10);
      if (text.empty() || *e != '\0' || errno == ERANGE) detail::refuse_state_text(where(), std::string(name) + " '" + text + "' is not an integer");
      return std::int64_t(v);
    };
    r.id_i = id(w[0], "id_i");
    r.id_j = id(w[1], "id_j");
    for (std::size_t k = 0; k < map.size(); ++k)
      if (!detail::read_state_value(r.state, *map[k], w[k + 2]))
        detail::refuse_state_text(where(), "column '" + map[k]->name + "' = '" + w[k + 2] + "' does not read as its type");
    try {
      validate_state(r.state);
    } catch (const invalid_argument& e) {
      detail::refuse_state_text(where(), e.what());
    }
    records.push_back(r);
  }
  if (records.size() != std::size_t(count))
    detail::refuse_state_text(origin + ":" + std::to_string(number), std::to_string(records.size()) + " contacts, the header says " + std::to_string(count));
  return records;
}

}  // namespace thmc
