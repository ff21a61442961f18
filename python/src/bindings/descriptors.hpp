// thmc Python bindings: the library's descriptors (thmc/describe.hpp) turned into what Python sees.
//
// - State fields (thmc::for_each_field): the numpy structured dtype at the measured member offsets,
//   dotted names ("bond.normal_stiffness") as nested struct dtypes, state <-> dict, docstrings.
// - Parameter tables (thmc::parameter_table): keyword lists with defaults, attributes with units and
//   ranges in their docstrings, repr, pickling and equality of the parameter structs.
// Nothing here names a field or a parameter: adding one to the library changes the Python side too.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "common.hpp"
#include "thmc/bond/properties.hpp"
#include "thmc/describe.hpp"
#include "thmc/host.hpp"
#include "thmc/law.hpp"
#include "thmc/math/vec3.hpp"

namespace thmc_py {

static_assert(sizeof(thmc::Vec3<double>) == 3 * sizeof(double), "Vec3<double> must be three packed doubles");

/// numpy format of a (3,) float64 vector.
inline py::dtype vec3_dtype() { return py::dtype::from_args(py::make_tuple(py::str("f8"), py::make_tuple(3))); }

/// Byte offset of `member` inside `object` (the state types are not standard layout: no offsetof).
template <class S, class M>
ssize offset_in(const S& object, const M& member) {
  return reinterpret_cast<const char*>(&member) - reinterpret_cast<const char*>(&object);
}

// ---- state fields ---------------------------------------------------------------------------------

/// The stored type of a visited field (the visitor's `auto&`).
template <class V>
using field_t = std::remove_cv_t<std::remove_reference_t<V>>;

/// numpy format of a stored field: f8, (f8, 3), i8, or an enum's underlying integer.
template <class V>
py::dtype field_format() {
  if constexpr (std::is_same_v<V, thmc::Vec3<double>>) {
    return vec3_dtype();
  } else if constexpr (std::is_enum_v<V>) {
    return py::dtype::of<std::underlying_type_t<V>>();
  } else {
    static_assert(std::is_arithmetic_v<V>, "thmc_py: a state field is a real, Vec3<double>, integer or enum");
    return py::dtype::of<V>();
  }
}

/// Field value -> Python: float, (x, y, z) tuple, int (enums as their code).
template <class V>
py::object field_to_python(const V& v) {
  if constexpr (std::is_same_v<V, thmc::Vec3<double>>) {
    return py::make_tuple(v.x, v.y, v.z);
  } else if constexpr (std::is_enum_v<V>) {
    return py::int_(static_cast<long long>(v));
  } else {
    return py::cast(v);
  }
}

/// Python -> field value (the inverse of field_to_python).
template <class V>
void field_from_python(py::handle h, V& v) {
  if constexpr (std::is_same_v<V, thmc::Vec3<double>>) {
    const py::tuple t = py::reinterpret_borrow<py::object>(h).cast<py::tuple>();
    if (t.size() != 3) throw py::value_error("thmc: a vector field needs 3 components");
    v = V{t[0].cast<double>(), t[1].cast<double>(), t[2].cast<double>()};
  } else if constexpr (std::is_enum_v<V>) {
    v = static_cast<V>(h.cast<long long>());
  } else {
    v = h.cast<V>();
  }
}

/// "bond.normal_stiffness" -> {"bond", "normal_stiffness"}.
inline std::vector<std::string> field_path(const char* name) {
  std::vector<std::string> parts(1);
  for (const char* c = name; *c != '\0'; ++c) {
    if (*c == '.')
      parts.emplace_back();
    else
      parts.back() += *c;
  }
  return parts;
}

/// Named fields at byte offsets -> a structured dtype in offset order. A dotted name goes into a
/// nested struct dtype (its group) placed at the group's lowest field offset, its item size the
/// fields' extent rounded up to their alignment.
class DtypeBuilder {
public:
  void add(const std::string& name, py::object format, ssize offset, ssize size, ssize align) {
    add_path(field_path(name.c_str()), 0, std::move(format), offset, size, align);
  }

  py::dtype build(ssize itemsize) const { return build_at(0, itemsize); }

  /// The nested group's item size (see above).
  ssize group_itemsize() const { return (end_ - begin_ + align_ - 1) / align_ * align_; }

private:
  struct Entry {
    std::string name;
    py::object format;  // leaves
    ssize offset;
    std::unique_ptr<DtypeBuilder> group;  // groups
  };

  void add_path(const std::vector<std::string>& path, std::size_t at, py::object format, ssize offset, ssize size,
                ssize align) {
    begin_ = entries_.empty() ? offset : std::min(begin_, offset);
    end_ = entries_.empty() ? offset + size : std::max(end_, offset + size);
    align_ = std::max(align_, align);
    const std::string& head = path[at];
    if (at + 1 == path.size()) {
      entries_.push_back({head, std::move(format), offset, nullptr});
      return;
    }
    Entry* group = nullptr;
    for (Entry& e : entries_)
      if (e.group && e.name == head) group = &e;
    if (group == nullptr) {
      entries_.push_back({head, py::object(), offset, std::make_unique<DtypeBuilder>()});
      group = &entries_.back();
    }
    group->offset = std::min(group->offset, offset);
    group->group->add_path(path, at + 1, std::move(format), offset, size, align);
  }

  py::dtype build_at(ssize base, ssize itemsize) const {
    std::vector<const Entry*> sorted;
    for (const Entry& e : entries_) sorted.push_back(&e);
    std::stable_sort(sorted.begin(), sorted.end(), [](const Entry* a, const Entry* b) { return a->offset < b->offset; });
    py::list names, formats, offsets;
    for (const Entry* e : sorted) {
      names.append(e->name);
      formats.append(e->group ? e->group->build_at(e->offset, e->group->group_itemsize()) : e->format);
      offsets.append(e->offset - base);
    }
    return py::dtype(names, formats, offsets, itemsize);
  }

  std::vector<Entry> entries_;
  ssize begin_ = 0, end_ = 0, align_ = 1;
};

/// The structured dtype of a described struct (a state, the kinematics): every field of
/// for_each_field at its measured offset.
template <class State>
py::dtype fields_dtype_of() {
  const State s{};
  DtypeBuilder b;
  thmc::for_each_field(s, [&](const thmc::FieldInfo& f, const auto& v) {
    using V = field_t<decltype(v)>;
    b.add(f.name, field_format<V>(), offset_in(s, v), ssize(sizeof(V)), ssize(alignof(V)));
  });
  return b.build(ssize(sizeof(State)));
}

/// The dict holding the last part of a dotted name (created on the way when `create`).
inline py::dict parent_dict(py::dict d, const std::vector<std::string>& path, bool create) {
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const py::str key(path[k]);
    if (create && !d.contains(key)) d[key] = py::dict();
    d = py::reinterpret_borrow<py::object>(d[key]).cast<py::dict>();
  }
  return d;
}

/// The fields of a state by name: {"normal": (x, y, z), ..., "bond": {"normal_stiffness": ...}}.
template <class State>
py::dict state_to_dict(const State& s) {
  py::dict d;
  thmc::for_each_field(s, [&](const thmc::FieldInfo& f, const auto& v) {
    const std::vector<std::string> path = field_path(f.name);
    parent_dict(d, path, true)[py::str(path.back())] = field_to_python(v);
  });
  return d;
}

/// A value-initialised state with every field taken from a dict like state_to_dict's.
template <class State>
State state_from_dict(const py::dict& d) {
  State s{};
  thmc::for_each_field(s, [&](const thmc::FieldInfo& f, auto& v) {
    const std::vector<std::string> path = field_path(f.name);
    const py::dict parent = parent_dict(d, path, false);
    const py::str key(path.back());
    if (!parent.contains(key)) throw py::key_error(std::string("thmc: no state field ") + f.name);
    field_from_python(parent[key], v);
  });
  return s;
}

/// A field in a docstring: "normal [-]", "breakage_step (step at which ...)", "bond_status (0 none, ...)".
template <class V>
std::string field_doc(const thmc::FieldInfo& f, const std::string& name) {
  if constexpr (std::is_floating_point_v<V> || std::is_same_v<V, thmc::Vec3<double>>)
    return name + " [" + (f.unit[0] != '\0' ? f.unit : "-") + "]";
  else
    return name + " (" + f.meaning + ")";
}

/// The fields of State in visit order as (dotted name, docstring text of its last part).
template <class State>
std::vector<std::pair<std::string, std::string>> state_field_docs() {
  const State s{};
  std::vector<std::pair<std::string, std::string>> out;
  thmc::for_each_field(s, [&](const thmc::FieldInfo& f, const auto& v) {
    out.emplace_back(f.name, field_doc<field_t<decltype(v)>>(f, field_path(f.name).back()));
  });
  return out;
}

/// "a [u], bond (x [u], y [u]), c [u]": consecutive fields of one dotted group under its name.
inline std::string fields_text(const std::vector<std::pair<std::string, std::string>>& fields) {
  std::string s, open;
  for (const auto& field : fields) {
    const std::vector<std::string> path = field_path(field.first.c_str());
    const std::string group = path.size() > 1 ? path[0] : std::string();
    if (group != open) {
      if (!open.empty()) s += ")";
      if (!s.empty()) s += ", ";
      if (!group.empty()) s += group + " (";
      open = group;
    } else if (!s.empty()) {
      s += ", ";
    }
    s += field.second;
  }
  if (!open.empty()) s += ")";
  return s;
}

// ---- the state's bond group: BondProperties ---------------------------------------------------------

/// A field of thmc::BondProperties<double>, from the state's "bond." fields.
struct BondPropertyField {
  std::string name;      ///< "normal_stiffness"
  std::string argument;  ///< "properties.normal_stiffness", as messages name it
  std::string unit;
  std::string meaning;
  ssize offset;          ///< within BondProperties
};

/// Number of fields of BondProperties<double> (every one a double).
inline constexpr std::size_t kBondPropertyCount = sizeof(thmc::BondProperties<double>) / sizeof(double);
static_assert(sizeof(thmc::BondProperties<double>) % sizeof(double) == 0, "BondProperties: doubles only");

/// The fields of BondProperties in the state's visit order (the state's "bond." group).
inline const std::vector<BondPropertyField>& bond_property_fields() {
  static const std::vector<BondPropertyField> fields = [] {
    using State = thmc::ContactModel<double, thmc::feature::full>::State;
    const State s{};
    std::vector<BondPropertyField> out;
    thmc::for_each_field(s, [&](const thmc::FieldInfo& f, const auto& v) {
      const std::vector<std::string> path = field_path(f.name);
      if (path.size() != 2 || path[0] != "bond") return;
      if (!std::is_same_v<field_t<decltype(v)>, double>)
        throw std::logic_error(std::string("thmc_py: BondProperties field ") + f.name + " is not a double");
      out.push_back({path[1], "properties." + path[1], f.unit, f.meaning, offset_in(s.bond, v)});
    });
    if (out.size() != kBondPropertyCount)
      throw std::logic_error("thmc_py: the state's bond.* fields do not cover BondProperties");
    return out;
  }();
  return fields;
}

// ---- parameter tables ------------------------------------------------------------------------------

template <class P>
inline constexpr auto kParameterTable = thmc::parameter_table<P>();

template <class P>
inline constexpr std::size_t kParameterCount = kParameterTable<P>.size();

/// One table entry in a docstring: "[Pa] must be > 0 (default 700000000.0): E_p, ...".
template <class Entry>
std::string parameter_doc(const Entry& e, double default_value) {
  return std::string("[") + (e.unit[0] != '\0' ? e.unit : "-") + "] " + e.range.requirement() + " (default " +
         number(default_value) + "): " + e.meaning;
}

/// The parameters of P, one a line, for the class docstring.
template <class P>
std::string parameter_list_doc() {
  std::string s;
  const P defaults{};
  for (const auto& e : kParameterTable<P>)
    s += std::string("\n  ") + e.name + " " + parameter_doc(e, defaults.*(e.member));
  return s;
}

/// Read-write attributes for every table entry, docstrings from the table.
template <class P, class... Options>
void def_parameter_attributes(py::class_<P, Options...>& c) {
  const P defaults{};
  for (const auto& e : kParameterTable<P>) c.def_readwrite(e.name, e.member, parameter_doc(e, defaults.*(e.member)).c_str());
}

/// "youngs_modulus=700000000.0, stiffness_ratio=5.0, ..." in table order.
template <class P>
std::string parameter_values_repr(const P& p) {
  std::string s;
  for (const auto& e : kParameterTable<P>) s += std::string(s.empty() ? "" : ", ") + e.name + "=" + number(p.*(e.member));
  return s;
}

/// The table's values in table order (pickling).
template <class P>
py::list parameter_values(const P& p) {
  py::list l;
  for (const auto& e : kParameterTable<P>) l.append(p.*(e.member));
  return l;
}

/// Sets the table's values from t[first], t[first + 1], ... (unpickling).
template <class P>
void set_parameter_values(P& p, const py::tuple& t, std::size_t first) {
  if (t.size() != first + kParameterCount<P>) throw py::value_error("thmc: pickled parameters of the wrong size");
  std::size_t k = first;
  for (const auto& e : kParameterTable<P>) p.*(e.member) = t[k++].cast<double>();
}

template <class P>
bool parameters_equal(const P& a, const P& b) {
  for (const auto& e : kParameterTable<P>)
    if (!(a.*(e.member) == b.*(e.member))) return false;
  return true;
}

template <std::size_t>
using real_argument = double;

/// p's table entries set from the arguments, in table order.
template <class P, std::size_t... I>
void assign_parameters(P& p, std::index_sequence<I...>, real_argument<I>... v) {
  ((p.*(kParameterTable<P>[I].member) = v), ...);
}

/// The keyword arguments of the table with P's defaults, in table order (for py::init).
template <class P, std::size_t I>
py::arg_v parameter_argument() {
  return py::arg(kParameterTable<P>[I].name) = P{}.*(kParameterTable<P>[I].member);
}

/// __init__(self, <every table entry as a keyword with its default>): validated.
template <class P, class... Options, std::size_t... I>
void def_parameter_init(py::class_<P, Options...>& c, std::index_sequence<I...> seq) {
  c.def(py::init([seq](real_argument<I>... v) {
          P p;
          assign_parameters(p, seq, v...);
          thmc::validate(p);
          return p;
        }),
        parameter_argument<P, I>()...);
}

/// __repr__, __getstate__ / __setstate__ (a tuple of the table's values) and validate() for a
/// parameter struct with a table; `validate_on_load` checks unpickled values.
template <class P, class... Options>
void def_parameter_methods(py::class_<P, Options...>& c, const char* name, const char* validate_doc,
                           bool validate_on_load) {
  const std::string type_name = name;
  c.def("validate", [](const P& p) { thmc::validate(p); }, validate_doc)
      .def("__repr__", [type_name](const P& p) { return type_name + "(" + parameter_values_repr(p) + ")"; })
      .def(py::pickle([](const P& p) { return py::tuple(parameter_values(p)); },
                      [validate_on_load](const py::tuple& t) {
                        P p;
                        set_parameter_values(p, t, 0);
                        if (validate_on_load) thmc::validate(p);
                        return p;
                      }));
}

}  // namespace thmc_py
