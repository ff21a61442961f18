// thmc Python bindings: what every binding file shares.
//
// - Inputs: any real-valued array-like (Python scalars, lists, numpy arrays of any real dtype) is
//   converted to a float64 ndarray; complex, string, object and date dtypes are a TypeError.
// - Broadcasting: numpy rules over all operands; the loop runs in C++ over byte pointers, with a
//   flat fast path when every operand is C-contiguous at the full shape or a single element.
// - Errors: thmc::invalid_argument from a checked function becomes thmc.InvalidArgument (a
//   ValueError) carrying parameter, value and, for array input, the index of the first bad element.
// - Enums are Python IntEnum classes (thmc.Zone, ...); arrays of them are uint8 codes; arguments
//   accept the member or its name as a string.
// - Multi-valued results are named tuples (thmc.BondStiffness, ...), of arrays or of scalars.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "thmc/error.hpp"
#include "thmc/hydrate/caveats.hpp"

namespace thmc_py {

namespace py = pybind11;

/// Argument types as help() and the signatures name them; both take any Python object (the
/// conversion and its checks are the helpers' below: real_array, parse_enum).
inline int accepts_any_object(PyObject*) { return 1; }
/// A number or an array of numbers: a Python scalar or anything numpy.asarray converts.
class ArrayLike : public py::object {
 public:
  PYBIND11_OBJECT_DEFAULT(ArrayLike, object, accepts_any_object)
};
/// Contact states or kinematics: a structured numpy array of their dtype.
class StructuredArg : public py::object {
 public:
  PYBIND11_OBJECT_DEFAULT(StructuredArg, object, accepts_any_object)
};
/// An option: its name (str) or the member of its IntEnum.
class OptionArg : public py::object {
 public:
  PYBIND11_OBJECT_DEFAULT(OptionArg, object, accepts_any_object)
};
using ssize = py::ssize_t;

// ---- errors ---------------------------------------------------------------------------------

/// An invalid input, raised in Python as thmc.InvalidArgument (a ValueError).
struct InvalidInput : std::exception {
  std::string message;
  std::string parameter;
  double value = std::numeric_limits<double>::quiet_NaN();
  bool has_value = false;
  bool has_index = false;
  std::vector<ssize> index;
  const char* what() const noexcept override { return message.c_str(); }
};

/// A number as Python's repr writes it (shortest round-trip form), for __repr__.
inline std::string number(double x) { return std::string(py::repr(py::float_(x))); }

/// Raises thmc.InvalidArgument for an argument that is not a number (e.g. an unknown option name).
[[noreturn]] inline void throw_invalid_option(const std::string& parameter, const std::string& message) {
  InvalidInput e;
  e.parameter = parameter;
  e.message = "thmc: invalid " + parameter + " " + message;
  throw e;
}

/// Rethrows a thmc::invalid_argument raised at element `index` of a broadcast loop.
[[noreturn]] inline void throw_at_index(const thmc::invalid_argument& error, const std::vector<ssize>& index) {
  InvalidInput e;
  e.parameter = error.parameter();
  e.value = static_cast<double>(error.value());
  e.has_value = true;
  e.has_index = true;
  e.index = index;
  std::ostringstream os;
  os << error.what() << " at index (";
  for (std::size_t i = 0; i < index.size(); ++i) os << (i ? ", " : "") << index[i];
  os << (index.size() == 1 ? ",)" : ")");
  e.message = os.str();
  throw e;
}

/// Registers thmc.InvalidArgument and the translators (module init only).
void register_errors(py::module_& m);
/// One thmc.FittedRangeWarning per caveat (its name and thmc::domain::explain); raises if a warnings
/// filter turned it into an error.
void warn_fitted_range(thmc::Caveats caveats);

// ---- enums ------------------------------------------------------------------------------------

/// A C++ enum exposed as a Python IntEnum; specialised in module.cpp for each enum.
template <class E>
struct EnumInfo;

/// The Python IntEnum class of E (created at module init).
template <class E>
py::handle enum_type() {
  return py::handle(EnumInfo<E>::type);
}

/// The IntEnum member for a C++ value.
template <class E>
py::object enum_member(E value) {
  return enum_type<E>()(static_cast<int>(value));
}

/// Parses an enum argument: a member of the IntEnum or its name (case-insensitive string).
template <class E>
E parse_enum(py::handle obj, const char* parameter) {
  const py::handle type = enum_type<E>();
  if (py::isinstance(obj, type)) return static_cast<E>(obj.cast<int>());
  if (py::isinstance<py::str>(obj)) {
    std::string name = obj.cast<std::string>();
    std::string lower = name;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    std::string choices;
    for (const auto& member : EnumInfo<E>::members()) {
      std::string candidate = member.first;
      for (char& c : candidate) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (candidate == lower) return member.second;
      choices += (choices.empty() ? "'" : ", '") + std::string(member.first) + "'";
    }
    throw_invalid_option(parameter, "= '" + name + "' (must be one of " + choices + ")");
  }
  throw py::type_error(std::string("thmc: ") + parameter + " must be a string or a thmc." + EnumInfo<E>::name +
                       " member, not " + std::string(py::str(py::type::of(obj).attr("__name__"))));
}

// ---- named-tuple result types -------------------------------------------------------------------

/// Creates a named tuple class thmc.<name> with a docstring and per-field docstrings (init only).
py::object make_result_type(py::module_& m, const char* name, const char* doc,
                            const std::vector<std::pair<const char*, const char*>>& fields);

/// The named tuple class registered under `name`.
py::handle result_type(const char* name);

template <class... Args>
py::object make_result(const char* name, Args&&... fields) {
  return result_type(name)(std::forward<Args>(fields)...);
}

// ---- array inputs -------------------------------------------------------------------------------

/// Converts an array-like of real numbers to a float64 ndarray (any shape). TypeError otherwise.
py::array real_array(py::handle obj, const char* name);

/// A scalar real argument (not broadcast): finite check is left to the caller.
double real_scalar(py::handle obj, const char* name);

/// Element reads from raw (possibly unaligned) operand memory.
inline double load(const char* p) noexcept {
  double x;
  std::memcpy(&x, p, sizeof x);
  return x;
}

/// Broadcast of N operands (numpy rules) and the loop over the result's elements.
template <std::size_t N>
class Broadcast {
public:
  /// Operands must already be ndarrays (real_array, or structured arrays of the right dtype).
  Broadcast(std::array<py::array, N> arrays, std::array<const char*, N> names)
      : arrays_(std::move(arrays)), names_(names) {
    ssize ndim = 0;
    for (const auto& a : arrays_) ndim = std::max<ssize>(ndim, a.ndim());
    shape_.assign(static_cast<std::size_t>(ndim), 1);
    for (std::size_t k = 0; k < N; ++k) {
      const py::array& a = arrays_[k];
      scalar_ = scalar_ && a.ndim() == 0;
      for (ssize d = 0; d < a.ndim(); ++d) {
        const ssize extent = a.shape(d);
        ssize& out = shape_[static_cast<std::size_t>(ndim - a.ndim() + d)];
        if (out == 1) {
          out = extent;
        } else if (extent != 1 && extent != out) {
          throw py::value_error(shape_error());
        }
      }
    }
    size_ = 1;
    for (ssize e : shape_) size_ *= e;
    for (std::size_t k = 0; k < N; ++k) {
      const py::array& a = arrays_[k];
      data_[k] = static_cast<const char*>(a.data());
      strides_[k].assign(static_cast<std::size_t>(ndim), 0);
      for (ssize d = 0; d < a.ndim(); ++d)
        if (a.shape(d) != 1) strides_[k][static_cast<std::size_t>(ndim - a.ndim() + d)] = a.strides(d);
      if (a.size() == 1) {
        flat_stride_[k] = 0;
      } else if (a.size() == size_ && (a.flags() & py::array::c_style)) {
        flat_stride_[k] = a.itemsize();
      } else {
        flat_ = false;
      }
    }
  }

  const std::vector<ssize>& shape() const noexcept { return shape_; }
  ssize size() const noexcept { return size_; }
  /// Every operand was 0-d (Python scalars): results are returned as Python scalars.
  bool scalar() const noexcept { return scalar_; }
  const py::array& array(std::size_t k) const noexcept { return arrays_[k]; }

  /// Calls body(i, ptrs) for each element i (C order) with ptrs[k] the element of operand k.
  /// A thmc::invalid_argument from body is rethrown as thmc.InvalidArgument with the index.
  /// The GIL is released for large loops: body must not touch Python objects.
  template <class Body>
  void run(Body&& body) const {
    ssize at = 0;
    std::exception_ptr error;
    auto loop = [&] {
      try {
        each([&](ssize i, const std::array<const char*, N>& p) {
          at = i;
          body(i, p);
        });
      } catch (const thmc::invalid_argument&) {
        error = std::current_exception();
      }
    };
    if (size_ >= 4096) {
      py::gil_scoped_release nogil;
      loop();
    } else {
      loop();
    }
    if (error) {
      try {
        std::rethrow_exception(error);
      } catch (const thmc::invalid_argument& e) {
        if (scalar_) throw;
        throw_at_index(e, unravel(at));
      }
    }
  }

  /// Multi-index of flat (C-order) element i.
  std::vector<ssize> unravel(ssize i) const {
    std::vector<ssize> index(shape_.size());
    for (std::size_t d = shape_.size(); d-- > 0;) {
      index[d] = shape_[d] > 0 ? i % shape_[d] : 0;
      i = shape_[d] > 0 ? i / shape_[d] : 0;
    }
    return index;
  }

private:
  template <class Body>
  void each(Body&& body) const {
    if (size_ == 0) return;
    std::array<const char*, N> p = data_;
    if (flat_) {
      for (ssize i = 0; i < size_; ++i) {
        body(i, p);
        for (std::size_t k = 0; k < N; ++k) p[k] += flat_stride_[k];
      }
      return;
    }
    // Odometer over the outer dimensions, inner loop over the last one.
    const std::size_t nd = shape_.size();
    const ssize inner = shape_[nd - 1];
    std::vector<ssize> idx(nd, 0);
    ssize i = 0;
    while (true) {
      std::array<const char*, N> q = p;
      for (ssize j = 0; j < inner; ++j, ++i) {
        body(i, q);
        for (std::size_t k = 0; k < N; ++k) q[k] += strides_[k][nd - 1];
      }
      std::size_t d = nd - 1;
      while (d-- > 0) {
        ++idx[d];
        for (std::size_t k = 0; k < N; ++k) p[k] += strides_[k][d];
        if (idx[d] < shape_[d]) break;
        for (std::size_t k = 0; k < N; ++k) p[k] -= strides_[k][d] * shape_[d];
        idx[d] = 0;
      }
      if (d == static_cast<std::size_t>(-1)) return;
    }
  }

  std::string shape_error() const {
    std::ostringstream os;
    os << "thmc: operands could not be broadcast together:";
    for (std::size_t k = 0; k < N; ++k) {
      os << (k ? ", " : " ") << names_[k] << " with shape (";
      for (ssize d = 0; d < arrays_[k].ndim(); ++d) os << (d ? ", " : "") << arrays_[k].shape(d);
      os << (arrays_[k].ndim() == 1 ? ",)" : ")");
    }
    return os.str();
  }

  std::array<py::array, N> arrays_;
  std::array<const char*, N> names_;
  std::vector<ssize> shape_;
  ssize size_ = 1;
  bool scalar_ = true;
  bool flat_ = true;
  std::array<const char*, N> data_{};
  std::array<ssize, N> flat_stride_{};
  std::array<std::vector<ssize>, N> strides_;
};

/// Broadcast of real-valued array-likes.
template <std::size_t N>
Broadcast<N> broadcast_reals(const std::array<py::handle, N>& objects, const std::array<const char*, N>& names) {
  std::array<py::array, N> arrays;
  for (std::size_t k = 0; k < N; ++k) arrays[k] = real_array(objects[k], names[k]);
  return Broadcast<N>(std::move(arrays), names);
}

/// Shape of a result: the broadcast shape followed by `trailing` extra dimensions.
inline std::vector<ssize> with_trailing(std::vector<ssize> shape, std::initializer_list<ssize> trailing) {
  shape.insert(shape.end(), trailing.begin(), trailing.end());
  return shape;
}

/// An output array of T over the broadcast shape (C-contiguous).
template <class T>
py::array_t<T> output(const std::vector<ssize>& shape) {
  return py::array_t<T>(shape);
}

/// N double output arrays over one broadcast shape, with their data pointers (what a result of N
/// fields fills, element i of each in Broadcast::run's body).
template <std::size_t N>
struct Outputs {
  std::array<py::array_t<double>, N> arrays;
  std::array<double*, N> data{};
  explicit Outputs(const std::vector<ssize>& shape) {
    for (std::size_t k = 0; k < N; ++k) {
      arrays[k] = output<double>(shape);
      data[k] = arrays[k].mutable_data();
    }
  }
};

/// The result object: the array itself, or its single element as a Python scalar for scalar input.
template <class T>
py::object finish(const py::array_t<T>& out, bool scalar) {
  if (!scalar) return out;
  return py::cast(*out.data());
}

/// Enum result: uint8 codes, or the IntEnum member for scalar input.
template <class E>
py::object finish_enum(const py::array_t<thmc::Code>& out, bool scalar) {
  if (!scalar) return out;
  return enum_member(static_cast<E>(*out.data()));
}

/// f(x0, ..., x{N-1}) -> double over broadcast real operands; scalar in, scalar out.
template <std::size_t N, class F>
py::object map_reals(const std::array<py::handle, N>& objects, const std::array<const char*, N>& names, F&& f) {
  const Broadcast<N> b = broadcast_reals(objects, names);
  py::array_t<double> out = output<double>(b.shape());
  double* o = out.mutable_data();
  b.run([&](ssize i, const std::array<const char*, N>& p) {
    std::array<double, N> x;
    for (std::size_t k = 0; k < N; ++k) x[k] = load(p[k]);
    o[i] = f(x);
  });
  return finish(out, b.scalar());
}

/// map_reals over operands that include an environment: x[t] the temperature T [K] (t = N: none)
/// and x[w] the salinity w [wt%]; after the map, one thmc.FittedRangeWarning per cause found.
template <std::size_t N, class F>
py::object map_environment(const std::array<py::handle, N>& objects, const std::array<const char*, N>& names,
                           std::size_t t, std::size_t w, F&& f) {
  thmc::Caveats found;
  py::object out = map_reals<N>(objects, names, [&](const std::array<double, N>& x) {
    const double r = f(x);
    found |= thmc::domain::caveats(t < N ? x[t] : std::numeric_limits<double>::infinity(), x[w]);
    return r;
  });
  warn_fitted_range(found);
  return out;
}

// ---- module parts (one translation unit each) ----------------------------------------------------
void init_enums(py::module_& m);
void init_results(py::module_& m);
void init_hydrate(py::module_& m);
void init_bond(py::module_& m);
void init_law(py::module_& m);
void init_internal(py::module_& m);
void init_law_testing(py::module_& t);

}  // namespace thmc_py

namespace pybind11::detail {
template <>
struct handle_type_name<thmc_py::ArrayLike> {
  static constexpr auto name = const_name("numpy.typing.ArrayLike");
};
template <>
struct handle_type_name<thmc_py::StructuredArg> {
  static constexpr auto name = const_name("numpy.ndarray");
};
template <>
struct handle_type_name<thmc_py::OptionArg> {
  static constexpr auto name = const_name("str | enum.IntEnum");
};
}  // namespace pybind11::detail
