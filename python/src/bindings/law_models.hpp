// thmc Python bindings: the contact law's compositions as Python sees them (shared by law.cpp, the
// module's functions, and law_testing.cpp, its testing hooks): the kinematics dtype and its
// conversion from objects, Model<C> (a composition's state dtype and batched operations), and the
// dispatch on a model's name or a state's dtype over the bound compositions of the library's list.
#pragma once

#include <array>
#include <cstring>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "common.hpp"
#include "descriptors.hpp"
#include "enums.hpp"
#include "thmc/bond/law.hpp"
#include "thmc/compositions.hpp"
#include "thmc/contact/particle.hpp"
#include "thmc/contact/timestep.hpp"
#include "thmc/host.hpp"

namespace thmc_py {
namespace law {

using Vec = thmc::Vec3<double>;
using Params = thmc::ContactParameters<double>;
using Particle = thmc::ParticleParameters<double>;
using Kinematics = thmc::PairKinematics<double>;
static_assert(std::is_trivially_copyable_v<Kinematics>, "PairKinematics must be a plain value");

inline PyObject* kinematics_dtype_ptr = nullptr;

inline py::dtype kinematics_dtype() { return py::reinterpret_borrow<py::dtype>(kinematics_dtype_ptr); }

// The kinematics dtype: PairKinematics' fields (for_each_field) at their offsets.
inline void build_kinematics_dtype() {
  kinematics_dtype_ptr = fields_dtype_of<Kinematics>().release().ptr();
}

inline Vec vector_attr(py::handle obj, const char* attr, const char* name, bool optional) {
  if (!py::hasattr(obj, attr) || obj.attr(attr).is_none()) {
    if (optional) return Vec{0, 0, 0};
    throw py::type_error(std::string("thmc: kinematics has no ") + attr);
  }
  const py::array a = real_array(obj.attr(attr), name);
  if (a.size() != 3) throw py::type_error(std::string("thmc: ") + name + " must have 3 components");
  const py::array c = py::array::ensure(a, py::array::c_style);
  const char* p = static_cast<const char*>(c.data());
  return Vec{load(p), load(p + 8), load(p + 16)};
}

/// kinematics: a structured array / scalar of thmc.kinematics_dtype, or an object with the attributes
/// position_i, position_j, radius_i, radius_j (and optionally velocity_i, ..., angular_velocity_j).
inline py::array kinematics_array(py::handle obj) {
  if (py::isinstance<py::array>(obj) || py::hasattr(obj, "dtype")) {
    py::array a = py::array::ensure(obj);
    if (!a || !a.dtype().equal(kinematics_dtype()))
      throw py::type_error("thmc: kinematics must have dtype thmc.kinematics_dtype (see thmc.make_kinematics)");
    return a;
  }
  Kinematics k{};
  k.position_i = vector_attr(obj, "position_i", "kinematics.position_i", false);
  k.position_j = vector_attr(obj, "position_j", "kinematics.position_j", false);
  k.velocity_i = vector_attr(obj, "velocity_i", "kinematics.velocity_i", true);
  k.velocity_j = vector_attr(obj, "velocity_j", "kinematics.velocity_j", true);
  k.angular_velocity_i = vector_attr(obj, "angular_velocity_i", "kinematics.angular_velocity_i", true);
  k.angular_velocity_j = vector_attr(obj, "angular_velocity_j", "kinematics.angular_velocity_j", true);
  if (!py::hasattr(obj, "radius_i") || !py::hasattr(obj, "radius_j"))
    throw py::type_error("thmc: kinematics needs radius_i and radius_j");
  k.radius_i = real_scalar(obj.attr("radius_i"), "kinematics.radius_i");
  k.radius_j = real_scalar(obj.attr("radius_j"), "kinematics.radius_j");
  py::array out(kinematics_dtype(), std::vector<ssize>{});
  std::memcpy(out.mutable_data(), &k, sizeof k);
  return out;
}

// ---- models ----------------------------------------------------------------------------------

/// One named composition (thmc/compositions.hpp) as seen from Python: its state dtype and the
/// batched operations.
template <class Composition>
struct Model {
  using M = typename Composition::template law<double>;
  using State = typename M::State;
  static constexpr const char* name = Composition::name;
  static inline PyObject* dtype_ptr = nullptr;

  static py::dtype dtype() { return py::reinterpret_borrow<py::dtype>(dtype_ptr); }

  /// The dtype from the state's field descriptors (thmc::for_each_field) at measured offsets; the
  /// bond.* fields form the nested dtype "bond".
  static void build() {
    py::dtype dt = fields_dtype_of<State>();
    if constexpr (M::has_bond) {
      const py::tuple bond = dt.attr("fields")["bond"];
      if (py::reinterpret_borrow<py::dtype>(bond[0]).itemsize() != ssize(sizeof(thmc::BondProperties<double>)))
        throw std::logic_error("thmc_py: the state's bond.* fields do not span BondProperties");
    }
    dtype_ptr = dt.release().ptr();
  }

  static State read(const char* p) noexcept {
    State s;
    std::memcpy(static_cast<void*>(&s), p, sizeof s);
    return s;
  }

  static py::array new_states(const std::vector<ssize>& shape) { return py::array(dtype(), shape); }

  static py::array checked_out(py::handle obj, const std::vector<ssize>& shape) {
    if (!py::isinstance<py::array>(obj)) throw py::type_error("thmc: out must be a numpy array of the state dtype");
    py::array a = py::reinterpret_borrow<py::array>(obj);
    if (!a.dtype().equal(dtype()))
      throw py::type_error(std::string("thmc: out must have dtype thmc.state_dtype('") + name + "')");
    if (std::vector<ssize>(a.shape(), a.shape() + a.ndim()) != shape)
      throw py::value_error("thmc: out must have the broadcast shape of states and kinematics");
    if (!(a.flags() & py::array::c_style) || !a.writeable())
      throw py::value_error("thmc: out must be C-contiguous and writeable");
    return a;
  }

  /// Value-initialised states (a new, unbonded contact).
  static py::array fresh(const std::vector<ssize>& shape) {
    py::array out = new_states(shape);
    const State s{};
    char* o = static_cast<char*>(out.mutable_data());
    for (ssize i = 0; i < out.size(); ++i) std::memcpy(o + i * ssize(sizeof(State)), static_cast<const void*>(&s), sizeof s);
    return out;
  }

  /// out: None (new states) or a C-contiguous, writeable array of the state dtype and the
  /// broadcast shape, written in place; it may be `states` itself (each element is read before it
  /// is written).
  static py::tuple step(const Params& params, py::array states, py::array kin, double dt, std::int64_t step_index,
                        py::handle out_states = py::none()) {
    thmc::validate(params);
    thmc::validate_time_step(dt);
    const Broadcast<2> b({std::move(states), std::move(kin)}, {"state", "kinematics"});
    py::array out = out_states.is_none() ? new_states(b.shape()) : checked_out(out_states, b.shape());
    char* o = static_cast<char*>(out.mutable_data());
    std::array<py::array_t<double>, 4> forces;
    std::array<double*, 4> f{};
    for (std::size_t k = 0; k < 4; ++k) {
      forces[k] = output<double>(with_trailing(b.shape(), {3}));
      f[k] = forces[k].mutable_data();
    }
    b.run([&](ssize i, const std::array<const char*, 2>& p) {
      const State s = read(p[0]);
      Kinematics k;
      std::memcpy(&k, p[1], sizeof k);
      thmc::validate_state(s);
      thmc::validate(k);
      const typename M::StepResult r = M::step(params, s, k, dt, step_index);
      std::memcpy(o + i * ssize(sizeof(State)), static_cast<const void*>(&r.state), sizeof(State));
      const Vec v[4] = {r.forces.force_i, r.forces.bond_force_i, r.forces.torque_i, r.forces.torque_j};
      for (std::size_t c = 0; c < 4; ++c) {
        f[c][3 * i] = v[c].x;
        f[c][3 * i + 1] = v[c].y;
        f[c][3 * i + 2] = v[c].z;
      }
    });
    return py::make_tuple(make_result("ContactForces", forces[0], forces[1], forces[2], forces[3]), out);
  }

  static py::array create_bond(py::array states, py::handle properties, py::handle youngs_modulus) {
    if constexpr (!M::has_bond) {
      throw py::type_error(std::string("thmc: create_bond needs a model with the bond feature, not '") + name + "'");
    } else {
      // The state's bond group field by field (bond_property_fields: from the descriptors).
      constexpr std::size_t K = kBondPropertyCount;
      const std::vector<BondPropertyField>& fields = bond_property_fields();
      for (const BondPropertyField& f : fields)
        if (!py::hasattr(properties, f.name.c_str()))
          throw py::type_error("thmc: properties must be a thmc.BondProperties (has no " + f.name + ")");
      std::array<py::array, K + 2> operands;
      std::array<const char*, K + 2> names{};
      operands[0] = std::move(states);
      names[0] = "state";
      for (std::size_t k = 0; k < K; ++k) {
        names[k + 1] = fields[k].argument.c_str();
        operands[k + 1] = real_array(properties.attr(fields[k].name.c_str()), names[k + 1]);
      }
      operands[K + 1] = real_array(youngs_modulus, "youngs_modulus");
      names[K + 1] = "youngs_modulus";
      const Broadcast<K + 2> b(std::move(operands), names);
      py::array out = new_states(b.shape());
      char* o = static_cast<char*>(out.mutable_data());
      b.run([&](ssize i, const std::array<const char*, K + 2>& p) {
        const State s = read(p[0]);
        thmc::BondProperties<double> bp{};
        for (std::size_t k = 0; k < K; ++k) {
          const double x = load(p[k + 1]);
          std::memcpy(reinterpret_cast<char*>(&bp) + fields[k].offset, &x, sizeof x);
        }
        const State r = thmc::checked_create_bond<M>(s, bp, load(p[K + 1]));
        std::memcpy(o + i * ssize(sizeof(State)), static_cast<const void*>(&r), sizeof(State));
      });
      return out;
    }
  }

  static py::array update_environment(py::array states, py::handle hydrate) {
    if constexpr (!M::has_environment_updates) {
      throw py::type_error(std::string("thmc: update_environment needs model 'all' (environment_updates), not '") +
                           name + "'");
    } else {
      for (const char* field : {"youngs_modulus", "compressive_strength", "tensile_strength"})
        if (!py::hasattr(hydrate, field))
          throw py::type_error(std::string("thmc: hydrate must be a thmc.HydrateProperties (has no ") + field + ")");
      const Broadcast<4> b({std::move(states), real_array(hydrate.attr("youngs_modulus"), "hydrate.youngs_modulus"),
                            real_array(hydrate.attr("compressive_strength"), "hydrate.compressive_strength"),
                            real_array(hydrate.attr("tensile_strength"), "hydrate.tensile_strength")},
                           {"state", "hydrate.youngs_modulus", "hydrate.compressive_strength",
                            "hydrate.tensile_strength"});
      py::array out = new_states(b.shape());
      char* o = static_cast<char*>(out.mutable_data());
      b.run([&](ssize i, const std::array<const char*, 4>& p) {
        thmc::HydrateProperties<double> h{};
        h.youngs_modulus = load(p[1]);
        h.compressive_strength = load(p[2]);
        h.tensile_strength = load(p[3]);
        const State r = thmc::checked_update_environment<M>(read(p[0]), h);
        std::memcpy(o + i * ssize(sizeof(State)), static_cast<const void*>(&r), sizeof(State));
      });
      return out;
    }
  }

  static py::object bonded(py::array states) {
    const Broadcast<1> b({std::move(states)}, {"state"});
    py::array_t<bool> out = output<bool>(b.shape());
    bool* o = out.mutable_data();
    b.run([&](ssize i, const std::array<const char*, 1>& p) {
      const State s = read(p[0]);
      thmc::validate_state(s);
      o[i] = M::bonded(s);
    });
    return finish(out, b.scalar());
  }

  static py::object stiffness(const Params& params, py::array states, py::handle ri, py::handle rj, py::handle gap) {
    thmc::validate(params);
    const Broadcast<4> b({std::move(states), real_array(ri, "radius_i"), real_array(rj, "radius_j"),
                          real_array(gap, "gap")},
                         {"state", "radius_i", "radius_j", "gap"});
    const Outputs<4> outputs(b.shape());
    const auto& out = outputs.arrays;
    const auto& o = outputs.data;
    b.run([&](ssize i, const std::array<const char*, 4>& p) {
      const thmc::ContactStiffness<double> k =
          thmc::checked_stiffness<M>(params, read(p[0]), load(p[1]), load(p[2]), load(p[3]));
      o[0][i] = k.normal;
      o[1][i] = k.shear;
      o[2][i] = k.rolling;
      o[3][i] = k.twisting;
    });
    const bool sc = b.scalar();
    return make_result("ContactStiffness", finish(out[0], sc), finish(out[1], sc), finish(out[2], sc),
                       finish(out[3], sc));
  }
};

/// The compositions Python binds: those of the library's list whose parameters are
/// thmc.ContactParameters (linear grains), that need no masses (no damping part) and return no
/// energy increments (the step's results here are the forces and the state).
template <class C>
constexpr bool bound = std::is_convertible_v<Params, typename C::template law<double>::Parameters> &&
                       !C::template law<double>::has_damping && !C::template law<double>::has_energy_budget;
using Compositions = thmc::compositions::List;
constexpr std::size_t kCompositions = std::tuple_size_v<Compositions>;

/// Calls fn(Model<C>{}) for every bound composition.
template <class Fn>
void for_each_model(Fn&& fn) {
  thmc::for_each_composition([&](auto c) {
    if constexpr (bound<decltype(c)>) fn(Model<decltype(c)>{});
  });
}

/// "'particle_only', 'full' or 'all'": from the list.
inline std::string models_text() {
  std::vector<std::string> items;
  for_each_model([&](auto mo) { items.push_back("'" + std::string(decltype(mo)::name) + "'"); });
  std::string t;
  for (std::size_t k = 0; k < items.size(); ++k) t += (k == 0 ? "" : k + 1 == items.size() ? " or " : ", ") + items[k];
  return t;
}
inline const std::string kModels = models_text();

/// Calls fn(Model<C>{}) for the bound composition named by a string (I: position in the list).
template <std::size_t I = 0, class Fn>
auto with_model_name_at(const std::string& name, py::handle model, Fn&& fn)
    -> decltype(fn(Model<thmc::compositions::Full>{})) {
  if constexpr (I == kCompositions) {
    throw_invalid_option("model", "= '" + std::string(py::str(model)) + "' (must be " + kModels + ")");
  } else {
    using C = std::tuple_element_t<I, Compositions>;
    if constexpr (bound<C>)
      if (name == C::name) return fn(Model<C>{});
    return with_model_name_at<I + 1>(name, model, fn);
  }
}
template <class Fn>
auto with_model_name(py::handle model, Fn&& fn) {
  const std::string name = py::isinstance<py::str>(model) ? model.cast<std::string>() : std::string();
  return with_model_name_at(name, model, fn);
}

inline py::array structured(py::handle obj, const char* name) {
  py::array a = py::array::ensure(obj);
  if (!a) throw py::type_error(std::string("thmc: ") + name + " must be a numpy structured array");
  return a;
}

/// Calls fn(Model<C>{}, array) for the model whose state dtype the array has.
template <std::size_t I = 0, class Fn>
auto with_state_model_at(const py::array& a, Fn&& fn) -> decltype(fn(Model<thmc::compositions::Full>{}, a)) {
  if constexpr (I == kCompositions) {
    throw py::type_error("thmc: state must have dtype thmc.state_dtype(model), model " + kModels + "; got " +
                         std::string(py::str(py::object(a.dtype()))) + " (create states with thmc.contact_state)");
  } else {
    using C = std::tuple_element_t<I, Compositions>;
    if constexpr (bound<C>)
      if (a.dtype().equal(Model<C>::dtype())) return fn(Model<C>{}, a);
    return with_state_model_at<I + 1>(a, fn);
  }
}
template <class Fn>
auto with_state_model(py::handle states, Fn&& fn) {
  return with_state_model_at(structured(states, "state"), fn);
}

}  // namespace law
}  // namespace thmc_py
