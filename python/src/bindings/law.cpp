// thmc Python bindings: the contact law (paper eqs. 1-9, Table 2): parameters, the per-contact state
// as a numpy structured array (dtype from measured member offsets: ContactState is not standard
// layout), kinematics, the pure single step and the batched step, bond creation, environment
// updates, stiffness and the critical time step.
#include <algorithm>
#include <string>
#include <type_traits>
#include <vector>

#include "common.hpp"
#include "enums.hpp"
#include "thmc/bond/law.hpp"
#include "thmc/contact/particle.hpp"
#include "thmc/contact/timestep.hpp"

namespace thmc_py {

namespace {

using Vec = thmc::Vec3<double>;
using Params = thmc::ContactParameters<double>;
using Particle = thmc::ParticleParameters<double>;
using Kinematics = thmc::PairKinematics<double>;
static_assert(sizeof(Vec) == 3 * sizeof(double), "Vec3<double> must be three packed doubles");
static_assert(std::is_trivially_copyable_v<Kinematics>, "PairKinematics must be a plain value");

py::dtype vec3_dtype() {
  return py::dtype::from_args(py::make_tuple(py::str("f8"), py::make_tuple(3)));
}

/// Named fields at byte offsets: builds a structured dtype in offset order.
struct FieldList {
  struct Field {
    std::string name;
    py::object format;
    ssize offset;
  };
  std::vector<Field> fields;
  void add(const std::string& name, py::object format, ssize offset) { fields.push_back({name, std::move(format), offset}); }
  py::dtype build(ssize itemsize) {
    std::sort(fields.begin(), fields.end(), [](const Field& a, const Field& b) { return a.offset < b.offset; });
    py::list names, formats, offsets;
    for (const Field& f : fields) {
      names.append(f.name);
      formats.append(f.format);
      offsets.append(f.offset);
    }
    return py::dtype(names, formats, offsets, itemsize);
  }
};

template <class S, class M>
ssize offset_in(const S& object, const M& member) {
  return reinterpret_cast<const char*>(&member) - reinterpret_cast<const char*>(&object);
}

template <class E>
py::dtype enum_dtype() {
  return py::dtype::of<std::underlying_type_t<E>>();
}

PyObject* kinematics_dtype_ptr = nullptr;

py::dtype kinematics_dtype() { return py::reinterpret_borrow<py::dtype>(kinematics_dtype_ptr); }

void build_kinematics_dtype() {
  Kinematics k{};
  FieldList f;
  f.add("position_i", vec3_dtype(), offset_in(k, k.position_i));
  f.add("position_j", vec3_dtype(), offset_in(k, k.position_j));
  f.add("velocity_i", vec3_dtype(), offset_in(k, k.velocity_i));
  f.add("velocity_j", vec3_dtype(), offset_in(k, k.velocity_j));
  f.add("angular_velocity_i", vec3_dtype(), offset_in(k, k.angular_velocity_i));
  f.add("angular_velocity_j", vec3_dtype(), offset_in(k, k.angular_velocity_j));
  f.add("radius_i", py::dtype::of<double>(), offset_in(k, k.radius_i));
  f.add("radius_j", py::dtype::of<double>(), offset_in(k, k.radius_j));
  kinematics_dtype_ptr = f.build(sizeof(Kinematics)).release().ptr();
}

/// Valid kinematics: finite vectors, radii > 0, distinct centres.
void require_kinematics(const Kinematics& k) {
  const auto finite = [](const char* name, const Vec& v) {
    thmc::detail::require_finite(name, v.x, "");
    thmc::detail::require_finite(name, v.y, "");
    thmc::detail::require_finite(name, v.z, "");
  };
  finite("kinematics.position_i", k.position_i);
  finite("kinematics.position_j", k.position_j);
  finite("kinematics.velocity_i", k.velocity_i);
  finite("kinematics.velocity_j", k.velocity_j);
  finite("kinematics.angular_velocity_i", k.angular_velocity_i);
  finite("kinematics.angular_velocity_j", k.angular_velocity_j);
  thmc::detail::require_positive("kinematics.radius_i", k.radius_i, "m");
  thmc::detail::require_positive("kinematics.radius_j", k.radius_j, "m");
  const Vec d = k.position_j - k.position_i;
  const double distance = thmc::norm(d);
  if (!(distance > 0))
    thmc::detail::throw_invalid("centre distance |position_j - position_i|", distance, "m", "must be > 0");
}

Vec vector_attr(py::handle obj, const char* attr, const char* name, bool optional) {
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
py::array kinematics_array(py::handle obj) {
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

struct RealField {
  ssize offset;
  int count;
  std::string name;
};

template <unsigned F>
struct ModelName;
template <>
struct ModelName<thmc::feature::full> {
  static constexpr const char* value = "full";
};
template <>
struct ModelName<thmc::feature::particle_only> {
  static constexpr const char* value = "particle_only";
};
template <>
struct ModelName<thmc::feature::all> {
  static constexpr const char* value = "all";
};

/// One ContactModel<double, F> as seen from Python: its state dtype and the batched operations.
template <unsigned F>
struct Model {
  using M = thmc::ContactModel<double, F>;
  using State = typename M::State;
  static constexpr const char* name = ModelName<F>::value;
  static inline PyObject* dtype_ptr = nullptr;
  static inline std::vector<RealField>* reals = nullptr;

  static py::dtype dtype() { return py::reinterpret_borrow<py::dtype>(dtype_ptr); }

  static void build() {
    State s{};
    FieldList f;
    reals = new std::vector<RealField>();  // never destroyed: outlives the interpreter
    const auto vec = [&](const char* n, const Vec& v) {
      f.add(n, vec3_dtype(), offset_in(s, v));
      reals->push_back({offset_in(s, v), 3, std::string("state.") + n});
    };
    const auto real = [&](const char* n, const double& v) {
      f.add(n, py::dtype::of<double>(), offset_in(s, v));
      reals->push_back({offset_in(s, v), 1, std::string("state.") + n});
    };
    vec("normal", s.normal);
    vec("particle_shear_force", s.particle_shear_force);
    if constexpr (M::has_rolling) vec("particle_rolling_moment", s.particle_rolling_moment);
    if constexpr (M::has_twisting) real("particle_twisting_moment", s.particle_twisting_moment);
    if constexpr (M::has_bond) {
      const thmc::BondProperties<double>& b = s.bond;
      FieldList bf;
      const auto bond_real = [&](const char* n, const double& v) {
        bf.add(n, py::dtype::of<double>(), offset_in(b, v));
        reals->push_back({offset_in(s, v), 1, std::string("state.bond.") + n});
      };
      bond_real("normal_stiffness", b.normal_stiffness);
      bond_real("rolling_stiffness", b.rolling_stiffness);
      bond_real("tensile_resistance", b.tensile_resistance);
      bond_real("compressive_resistance", b.compressive_resistance);
      bond_real("bond_radius", b.bond_radius);
      f.add("bond", bf.build(sizeof(thmc::BondProperties<double>)), offset_in(s, b));
      real("bond_normal_force", s.bond_normal_force);
      vec("bond_shear_force", s.bond_shear_force);
      f.add("breakage_step", py::dtype::of<std::int64_t>(), offset_in(s, s.breakage_step));
      f.add("bond_status", enum_dtype<thmc::BondStatus>(), offset_in(s, s.bond_status));
      f.add("failure_side", enum_dtype<thmc::FailureSide>(), offset_in(s, s.failure_side));
      f.add("failure_term", enum_dtype<thmc::FailureTerm>(), offset_in(s, s.failure_term));
      if constexpr (M::has_rolling) vec("bond_rolling_moment", s.bond_rolling_moment);
      if constexpr (M::has_twisting) real("bond_twisting_moment", s.bond_twisting_moment);
    }
    if constexpr (M::has_environment_updates) real("bond_youngs_modulus", s.bond_youngs_modulus);
    dtype_ptr = f.build(sizeof(State)).release().ptr();
  }

  static State read(const char* p) noexcept {
    State s;
    std::memcpy(static_cast<void*>(&s), p, sizeof s);
    return s;
  }

  /// Every real field finite, the enums in range.
  static void require_state(const State& s) {
    const char* base = reinterpret_cast<const char*>(&s);
    for (const RealField& f : *reals)
      for (int c = 0; c < f.count; ++c) thmc::detail::require_finite(f.name.c_str(), load(base + f.offset + 8 * c), "");
    if constexpr (M::has_bond) {
      const int status = static_cast<int>(s.bond_status);
      if (status < 0 || status > 2) thmc::detail::throw_invalid("state.bond_status", status, "", "must be 0, 1 or 2");
      const int side = static_cast<int>(s.failure_side), term = static_cast<int>(s.failure_term);
      if (side < 0 || side > 1) thmc::detail::throw_invalid("state.failure_side", side, "", "must be 0 or 1");
      if (term < 0 || term > 3) thmc::detail::throw_invalid("state.failure_term", term, "", "must be 0 to 3");
    }
  }

  static py::array new_states(const std::vector<ssize>& shape) { return py::array(dtype(), shape); }

  /// Value-initialised states (a new, unbonded contact).
  static py::array fresh(const std::vector<ssize>& shape) {
    py::array out = new_states(shape);
    const State s{};
    char* o = static_cast<char*>(out.mutable_data());
    for (ssize i = 0; i < out.size(); ++i) std::memcpy(o + i * ssize(sizeof(State)), static_cast<const void*>(&s), sizeof s);
    return out;
  }

  static py::tuple step(const Params& params, py::array states, py::array kin, double dt, std::int64_t step_index) {
    thmc::validate(params);
    thmc::detail::require_positive("dt", dt, "s");
    const Broadcast<2> b({std::move(states), std::move(kin)}, {"state", "kinematics"});
    py::array out = new_states(b.shape());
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
      require_state(s);
      require_kinematics(k);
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
      const char* const fields[5] = {"normal_stiffness", "rolling_stiffness", "tensile_resistance",
                                     "compressive_resistance", "bond_radius"};
      for (const char* field : fields)
        if (!py::hasattr(properties, field))
          throw py::type_error(std::string("thmc: properties must be a thmc.BondProperties (has no ") + field + ")");
      const Broadcast<7> b(
          {std::move(states), real_array(properties.attr(fields[0]), "properties.normal_stiffness"),
           real_array(properties.attr(fields[1]), "properties.rolling_stiffness"),
           real_array(properties.attr(fields[2]), "properties.tensile_resistance"),
           real_array(properties.attr(fields[3]), "properties.compressive_resistance"),
           real_array(properties.attr(fields[4]), "properties.bond_radius"),
           real_array(youngs_modulus, "youngs_modulus")},
          {"state", "properties.normal_stiffness", "properties.rolling_stiffness", "properties.tensile_resistance",
           "properties.compressive_resistance", "properties.bond_radius", "youngs_modulus"});
      py::array out = new_states(b.shape());
      char* o = static_cast<char*>(out.mutable_data());
      b.run([&](ssize i, const std::array<const char*, 7>& p) {
        const State s = read(p[0]);
        require_state(s);
        thmc::BondProperties<double> bp{load(p[1]), load(p[2]), load(p[3]), load(p[4]), load(p[5])};
        thmc::detail::require_non_negative("properties.normal_stiffness", bp.normal_stiffness, "N/m");
        thmc::detail::require_non_negative("properties.rolling_stiffness", bp.rolling_stiffness, "N m/rad");
        thmc::detail::require_non_negative("properties.tensile_resistance", bp.tensile_resistance, "N");
        thmc::detail::require_non_negative("properties.compressive_resistance", bp.compressive_resistance, "N");
        thmc::detail::require_non_negative("properties.bond_radius", bp.bond_radius, "m");
        const double E = load(p[6]);
        if constexpr (M::has_environment_updates)
          thmc::detail::require_positive("youngs_modulus", E, "Pa");
        else
          thmc::detail::require_non_negative("youngs_modulus", E, "Pa");
        const State r = M::create_bond(s, bp, E);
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
        const State s = read(p[0]);
        require_state(s);
        thmc::HydrateProperties<double> h{};
        h.youngs_modulus = load(p[1]);
        h.compressive_strength = load(p[2]);
        h.tensile_strength = load(p[3]);
        thmc::detail::require_positive("hydrate.youngs_modulus", h.youngs_modulus, "Pa");
        thmc::detail::require_non_negative("hydrate.compressive_strength", h.compressive_strength, "Pa");
        thmc::detail::require_non_negative("hydrate.tensile_strength", h.tensile_strength, "Pa");
        const State r = M::update_environment(s, h);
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
      require_state(s);
      o[i] = M::bonded(s);
    });
    return finish(out, b.scalar());
  }

  static py::object stiffness(const Params& params, py::array states, py::handle ri, py::handle rj, py::handle gap) {
    thmc::validate(params);
    const Broadcast<4> b({std::move(states), real_array(ri, "radius_i"), real_array(rj, "radius_j"),
                          real_array(gap, "gap")},
                         {"state", "radius_i", "radius_j", "gap"});
    std::array<py::array_t<double>, 4> out;
    std::array<double*, 4> o{};
    for (std::size_t k = 0; k < 4; ++k) {
      out[k] = output<double>(b.shape());
      o[k] = out[k].mutable_data();
    }
    b.run([&](ssize i, const std::array<const char*, 4>& p) {
      const State s = read(p[0]);
      require_state(s);
      const double r_i = load(p[1]), r_j = load(p[2]), g = load(p[3]);
      thmc::detail::require_positive("radius_i", r_i, "m");
      thmc::detail::require_positive("radius_j", r_j, "m");
      thmc::detail::require_finite("gap", g, "m");
      const thmc::ContactStiffness<double> k = M::stiffness(params, s, r_i, r_j, g);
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

using Full = Model<thmc::feature::full>;
using ParticleOnly = Model<thmc::feature::particle_only>;
using All = Model<thmc::feature::all>;

const char* const kModels = "'full' (particle + bond, rolling, twisting), 'particle_only' or 'all' (full + "
                            "environment updates)";

/// Calls fn(Model<F>{}) for the model named by a string.
template <class Fn>
auto with_model_name(py::handle model, Fn&& fn) {
  const std::string name = py::isinstance<py::str>(model) ? model.cast<std::string>() : std::string();
  if (name == Full::name) return fn(Full{});
  if (name == ParticleOnly::name) return fn(ParticleOnly{});
  if (name == All::name) return fn(All{});
  throw_invalid_option("model", "= '" + std::string(py::str(model)) + "' (must be " + kModels + ")");
}

py::array structured(py::handle obj, const char* name) {
  py::array a = py::array::ensure(obj);
  if (!a) throw py::type_error(std::string("thmc: ") + name + " must be a numpy structured array");
  return a;
}

/// Calls fn(Model<F>{}, array) for the model whose state dtype the array has.
template <class Fn>
auto with_state_model(py::handle states, Fn&& fn) {
  py::array a = structured(states, "state");
  const py::dtype dt = a.dtype();
  if (dt.equal(Full::dtype())) return fn(Full{}, a);
  if (dt.equal(ParticleOnly::dtype())) return fn(ParticleOnly{}, a);
  if (dt.equal(All::dtype())) return fn(All{}, a);
  throw py::type_error("thmc: state must have dtype thmc.state_dtype(model), model " + std::string(kModels) +
                       "; got " + std::string(py::str(py::object(dt))) + " (create states with thmc.contact_state)");
}

std::vector<ssize> shape_of(py::handle shape) {
  if (shape.is_none()) return {};
  if (py::isinstance<py::int_>(shape)) return {shape.cast<ssize>()};
  std::vector<ssize> out;
  for (py::handle extent : shape) out.push_back(extent.cast<ssize>());
  return out;
}

py::tuple shape_tuple(const std::vector<ssize>& shape) {
  py::tuple t(shape.size());
  for (std::size_t i = 0; i < shape.size(); ++i) t[i] = py::int_(shape[i]);
  return t;
}

py::array reshaped(const py::array& a, const std::vector<ssize>& shape) {
  return py::reinterpret_steal<py::array>(a.attr("reshape")(shape_tuple(shape)).release());
}

std::vector<ssize> shape_vector(const py::array& a) { return std::vector<ssize>(a.shape(), a.shape() + a.ndim()); }

std::string particle_repr(const Particle& p) {
  return "ParticleParameters(youngs_modulus=" + number(p.youngs_modulus) + ", stiffness_ratio=" +
         number(p.stiffness_ratio) + ", rolling_coefficient=" + number(p.rolling_coefficient) +
         ", crushing_coefficient=" + number(p.crushing_coefficient) + ", friction=" + number(p.friction) + ")";
}

std::string params_repr(const Params& p) {
  return "ContactParameters(particle=" + particle_repr(p.particle) +
         ", bond_poisson_ratio=" + number(p.bond_poisson_ratio) + ")";
}

}  // namespace

// ---- testing hooks (thmc._core._testing): C++ member access, for the dtype round-trip tests ----

namespace law_testing {

template <class Mo>
py::dict fields(const typename Mo::State& s) {
  using M = typename Mo::M;
  py::dict d;
  const auto vec = [](const Vec& v) { return py::make_tuple(v.x, v.y, v.z); };
  d["normal"] = vec(s.normal);
  d["particle_shear_force"] = vec(s.particle_shear_force);
  if constexpr (M::has_rolling) d["particle_rolling_moment"] = vec(s.particle_rolling_moment);
  if constexpr (M::has_twisting) d["particle_twisting_moment"] = s.particle_twisting_moment;
  if constexpr (M::has_bond) {
    py::dict b;
    b["normal_stiffness"] = s.bond.normal_stiffness;
    b["rolling_stiffness"] = s.bond.rolling_stiffness;
    b["tensile_resistance"] = s.bond.tensile_resistance;
    b["compressive_resistance"] = s.bond.compressive_resistance;
    b["bond_radius"] = s.bond.bond_radius;
    d["bond"] = b;
    d["bond_normal_force"] = s.bond_normal_force;
    d["bond_shear_force"] = vec(s.bond_shear_force);
    d["breakage_step"] = s.breakage_step;
    d["bond_status"] = static_cast<int>(s.bond_status);
    d["failure_side"] = static_cast<int>(s.failure_side);
    d["failure_term"] = static_cast<int>(s.failure_term);
    if constexpr (M::has_rolling) d["bond_rolling_moment"] = vec(s.bond_rolling_moment);
    if constexpr (M::has_twisting) d["bond_twisting_moment"] = s.bond_twisting_moment;
  }
  if constexpr (M::has_environment_updates) d["bond_youngs_modulus"] = s.bond_youngs_modulus;
  return d;
}

template <class Mo>
typename Mo::State from_fields(const py::dict& d) {
  using M = typename Mo::M;
  typename Mo::State s{};
  const auto vec = [](py::handle h) {
    const py::tuple t = py::reinterpret_borrow<py::object>(h).cast<py::tuple>();
    return Vec{t[0].cast<double>(), t[1].cast<double>(), t[2].cast<double>()};
  };
  s.normal = vec(d["normal"]);
  s.particle_shear_force = vec(d["particle_shear_force"]);
  if constexpr (M::has_rolling) s.particle_rolling_moment = vec(d["particle_rolling_moment"]);
  if constexpr (M::has_twisting) s.particle_twisting_moment = d["particle_twisting_moment"].cast<double>();
  if constexpr (M::has_bond) {
    const py::dict b = d["bond"].cast<py::dict>();
    s.bond.normal_stiffness = b["normal_stiffness"].cast<double>();
    s.bond.rolling_stiffness = b["rolling_stiffness"].cast<double>();
    s.bond.tensile_resistance = b["tensile_resistance"].cast<double>();
    s.bond.compressive_resistance = b["compressive_resistance"].cast<double>();
    s.bond.bond_radius = b["bond_radius"].cast<double>();
    s.bond_normal_force = d["bond_normal_force"].cast<double>();
    s.bond_shear_force = vec(d["bond_shear_force"]);
    s.breakage_step = d["breakage_step"].cast<std::int64_t>();
    s.bond_status = static_cast<thmc::BondStatus>(d["bond_status"].cast<int>());
    s.failure_side = static_cast<thmc::FailureSide>(d["failure_side"].cast<int>());
    s.failure_term = static_cast<thmc::FailureTerm>(d["failure_term"].cast<int>());
    if constexpr (M::has_rolling) s.bond_rolling_moment = vec(d["bond_rolling_moment"]);
    if constexpr (M::has_twisting) s.bond_twisting_moment = d["bond_twisting_moment"].cast<double>();
  }
  if constexpr (M::has_environment_updates) s.bond_youngs_modulus = d["bond_youngs_modulus"].cast<double>();
  return s;
}

}  // namespace law_testing

void init_law_testing(py::module_& t) {
  t.def(
      "state_fields",
      [](py::object state) {
        return with_state_model(state, [](auto model, py::array a) {
          using Mo = decltype(model);
          if (a.size() != 1) throw py::value_error("state_fields: one state");
          const py::array c = py::array::ensure(a, py::array::c_style);
          return law_testing::fields<Mo>(Mo::read(static_cast<const char*>(c.data())));
        });
      },
      "The fields of one state read in C++ by member name (dict; bond as a nested dict).");
  t.def(
      "state_from_fields",
      [](py::object model, py::dict d) {
        return with_model_name(model, [&](auto mo) {
          using Mo = decltype(mo);
          const typename Mo::State s = law_testing::from_fields<Mo>(d);
          py::array out = Mo::new_states({});
          std::memcpy(out.mutable_data(), static_cast<const void*>(&s), sizeof s);
          return out;
        });
      },
      "A 0-d state written in C++ by member name from a dict like state_fields' result.");
  t.def(
      "state_size",
      [](py::object model) { return with_model_name(model, [](auto mo) { return sizeof(typename decltype(mo)::State); }); },
      "sizeof(ContactModel<double, F>::State) [bytes].");
  t.def("kinematics_size", [] { return sizeof(Kinematics); }, "sizeof(PairKinematics<double>) [bytes].");
}

void init_law(py::module_& m) {
  build_kinematics_dtype();
  Full::build();
  ParticleOnly::build();
  All::build();
  m.attr("kinematics_dtype") = kinematics_dtype();

  // ---- parameters ----
  py::class_<Particle>(m, "ParticleParameters",
                       "Material parameters of the grains, the particle part of the contact law (Table 2 top, "
                       "Jiang et al. 2015); defaults from the paper's Table 3.")
      .def(py::init([](double E, double xi, double beta, double zeta, double mu) {
             Particle p;
             p.youngs_modulus = E;
             p.stiffness_ratio = xi;
             p.rolling_coefficient = beta;
             p.crushing_coefficient = zeta;
             p.friction = mu;
             thmc::validate(p);
             return p;
           }),
           py::arg("youngs_modulus") = Particle{}.youngs_modulus, py::arg("stiffness_ratio") = Particle{}.stiffness_ratio,
           py::arg("rolling_coefficient") = Particle{}.rolling_coefficient,
           py::arg("crushing_coefficient") = Particle{}.crushing_coefficient, py::arg("friction") = Particle{}.friction)
      .def_readwrite("youngs_modulus", &Particle::youngs_modulus, "E_p [Pa] > 0: K_np = 2 E_p R (paper 7e8)")
      .def_readwrite("stiffness_ratio", &Particle::stiffness_ratio, "xi = K_np / K_sp [-] > 0 (paper 5)")
      .def_readwrite("rolling_coefficient", &Particle::rolling_coefficient,
                     "beta [-] > 0: contact-area radius R_c = beta R (paper 0.25)")
      .def_readwrite("crushing_coefficient", &Particle::crushing_coefficient,
                     "zeta_c [-] >= 0: rolling cap 0.25 zeta_c F_n R_c (paper 4 = no crushing)")
      .def_readwrite("friction", &Particle::friction, "mu [-] >= 0: sliding cap mu F_n (paper 0.5)")
      .def("validate", [](const Particle& p) { thmc::validate(p); }, "Raises thmc.InvalidArgument naming the field.")
      .def("__repr__", &particle_repr)
      .def(py::pickle(
          [](const Particle& p) {
            return py::make_tuple(p.youngs_modulus, p.stiffness_ratio, p.rolling_coefficient, p.crushing_coefficient,
                                  p.friction);
          },
          [](const py::tuple& t) {
            Particle p;
            p.youngs_modulus = t[0].cast<double>();
            p.stiffness_ratio = t[1].cast<double>();
            p.rolling_coefficient = t[2].cast<double>();
            p.crushing_coefficient = t[3].cast<double>();
            p.friction = t[4].cast<double>();
            return p;
          }));
  py::class_<Params>(m, "ContactParameters",
                     "Run-constant parameters of the contact law: the particle part and the bond Poisson ratio "
                     "(paper Table 3 defaults). Validated at every step call.")
      .def(py::init([](const Particle& particle, double nu_b) {
             Params p;
             p.particle = particle;
             p.bond_poisson_ratio = nu_b;
             thmc::validate(p);
             return p;
           }),
           py::arg("particle") = Particle{}, py::arg("bond_poisson_ratio") = Params{}.bond_poisson_ratio)
      .def_readwrite("particle", &Params::particle, "thmc.ParticleParameters of the grains")
      .def_readwrite("bond_poisson_ratio", &Params::bond_poisson_ratio,
                     "nu_b [-] in (-1, 0.5]: K_sb = K_nb / (2 (1 + nu_b)), K_tb = K_rb / (1 + nu_b)")
      .def("validate", [](const Params& p) { thmc::validate(p); }, "Raises thmc.InvalidArgument naming the field.")
      .def("__repr__", &params_repr)
      .def(py::pickle(
          [](const Params& p) { return py::make_tuple(py::cast(p.particle), p.bond_poisson_ratio); },
          [](const py::tuple& t) {
            Params p;
            p.particle = t[0].cast<Particle>();
            p.bond_poisson_ratio = t[1].cast<double>();
            return p;
          }));

  // ---- states ----
  m.def(
      "state_dtype", [](py::object model) { return with_model_name(model, [](auto mo) { return decltype(mo)::dtype(); }); },
      (std::string("numpy structured dtype of the per-contact state of a model (") + kModels +
       "). Fields mirror ContactModel<double, F>::State at its measured C++ offsets: normal [-], "
       "particle_shear_force [N], particle_rolling_moment [N m], particle_twisting_moment [N m], bond "
       "(normal_stiffness [N/m], rolling_stiffness [N m/rad], tensile_resistance [N], compressive_resistance [N], "
       "bond_radius [m]), bond_normal_force [N], bond_shear_force [N], breakage_step, bond_status "
       "(thmc.BondStatus code), failure_side, failure_term, bond_rolling_moment [N m], bond_twisting_moment [N m], "
       "bond_youngs_modulus [Pa] ('all' only).")
          .c_str(),
      py::arg("model") = "full");
  m.def(
      "contact_state",
      [](py::object model, py::object shape) {
        return with_model_name(model, [&](auto mo) { return decltype(mo)::fresh(shape_of(shape)); });
      },
      (std::string("New, unbonded contact states (value-initialised C++ State: zero forces [N] and moments "
                   "[N m], no bond) as a structured array of the given shape (default: one state, 0-d). model: ") +
       kModels + ".")
          .c_str(),
      py::arg("model") = "full", py::arg("shape") = py::tuple());

  // ---- the step ----
  m.def(
      "step",
      [](const Params& params, py::object state, py::object kinematics, double dt, std::int64_t step_index) {
        const bool as_scalar = !py::isinstance<py::array>(state);
        return with_state_model(state, [&](auto mo, py::array s) {
          using Mo = decltype(mo);
          const py::array k = kinematics_array(kinematics);
          if (s.size() != 1 || k.size() != 1)
            throw py::value_error("thmc.step takes one contact (state and kinematics of size 1); use step_batch");
          const std::vector<ssize> state_shape = shape_vector(s);
          py::tuple r = Mo::step(params, reshaped(s, {}), reshaped(k, {}), dt, step_index);
          py::array new_state = reshaped(r[1].cast<py::array>(), state_shape);
          py::object out_state = as_scalar ? py::object(new_state[py::tuple()]) : py::object(new_state);
          return py::make_tuple(r[0], out_state);
        });
      },
      "One explicit step of one contact: (forces, new_state) = step(params, state, kinematics, dt). Pure: the "
      "input state is not modified (paper eqs. 1-9, Table 2).\n\nparams: thmc.ContactParameters; state: one "
      "state of thmc.state_dtype(model) (0-d array, 1-element array or numpy.void; the model is the dtype's); "
      "kinematics: one element of thmc.kinematics_dtype or an object with position_i, position_j [m], "
      "velocity_i, velocity_j [m/s], angular_velocity_i, angular_velocity_j [rad/s], radius_i, radius_j [m]; "
      "dt [s] > 0; step_index: recorded as breakage_step if the bond fails in this step.\n\nReturns "
      "thmc.ContactForces (force_i, bond_force_i, torque_i, torque_j as shape-(3,) arrays [N, N m]; the force on "
      "j is -force_i) and the new state (same shape and kind as the input).",
      py::arg("params"), py::arg("state"), py::arg("kinematics"), py::arg("dt"), py::arg("step_index") = 0);
  m.def(
      "step_batch",
      [](const Params& params, py::object states, py::object kinematics, double dt, std::int64_t step_index) {
        return with_state_model(states, [&](auto mo, py::array s) {
          using Mo = decltype(mo);
          return Mo::step(params, s, structured(kinematics, "kinematics"), dt, step_index);
        });
      },
      "The step (eqs. 1-9, Table 2) over arrays of contacts: states (thmc.state_dtype(model)) and kinematics "
      "(thmc.kinematics_dtype) broadcast together, loop in C++; dt [s] > 0. Returns (thmc.ContactForces of "
      "(..., 3) arrays [N, N m], new states). Pure: the inputs are not modified.",
      py::arg("params"), py::arg("states"), py::arg("kinematics"), py::arg("dt"), py::arg("step_index") = 0);
  m.def(
      "create_bond",
      [](py::object states, py::object properties, py::object youngs_modulus) {
        return with_state_model(states, [&](auto mo, py::array s) {
          return decltype(mo)::create_bond(s, properties, youngs_modulus);
        });
      },
      "New states with an intact bond and zero bond forces (at hydrate formation). Pure.\n\nstates: "
      "thmc.state_dtype('full' or 'all'); properties: thmc.BondProperties (from bond_properties(); fields may be "
      "arrays, broadcast with the states); youngs_modulus: E_b [Pa] at formation (needed, > 0, by model 'all').",
      py::arg("states"), py::arg("properties"), py::arg("youngs_modulus") = 0.0);
  m.def(
      "update_environment",
      [](py::object states, py::object hydrate) {
        return with_state_model(states, [&](auto mo, py::array s) { return decltype(mo)::update_environment(s, hydrate); });
      },
      "Model 'all': new states following a change of T, P or w: stiffnesses scale with the new E_b, "
      "resistances become sigma A_b with the new strengths (eqs. 6a,b); bond forces carry over. Pure.\n\nhydrate: "
      "thmc.HydrateProperties (fields may be arrays).",
      py::arg("states"), py::arg("hydrate"));
  m.def(
      "bonded",
      [](py::object states) { return with_state_model(states, [](auto mo, py::array s) { return decltype(mo)::bonded(s); }); },
      "True where the contact carries an intact bond, i.e. the bond part of eqs. 1-4 is active (bool array; "
      "bool for one state).",
      py::arg("states"));
  m.def(
      "contact_stiffness",
      [](const Params& params, py::object states, py::object ri, py::object rj, py::object gap) {
        return with_state_model(states, [&](auto mo, py::array s) { return decltype(mo)::stiffness(params, s, ri, rj, gap); });
      },
      "Total stiffnesses of contacts in their current state (particle part while overlapping, bond part while "
      "intact) as thmc.ContactStiffness(normal, shear [N/m], rolling, twisting [N m/rad]); the input of "
      "critical_time_step.\n\nradius_i, radius_j [m] > 0; gap [m] (< 0 when overlapping).",
      py::arg("params"), py::arg("states"), py::arg("radius_i"), py::arg("radius_j"), py::arg("gap"));

  // ---- particle part and time step ----
  m.def(
      "particle_stiffness",
      [](const Particle& particle, py::object ri, py::object rj) {
        thmc::validate(particle);
        const Broadcast<2> b = broadcast_reals<2>({ri, rj}, std::array<const char*, 2>{"radius_i", "radius_j"});
        std::array<py::array_t<double>, 5> out;
        std::array<double*, 5> o{};
        for (std::size_t k = 0; k < 5; ++k) {
          out[k] = output<double>(b.shape());
          o[k] = out[k].mutable_data();
        }
        b.run([&](ssize i, const std::array<const char*, 2>& p) {
          const double r_i = load(p[0]), r_j = load(p[1]);
          thmc::detail::require_positive("radius_i", r_i, "m");
          thmc::detail::require_positive("radius_j", r_j, "m");
          const thmc::ParticleStiffness<double> k = thmc::particle_stiffness(particle, r_i, r_j);
          o[0][i] = k.normal;
          o[1][i] = k.shear;
          o[2][i] = k.rolling;
          o[3][i] = k.twisting;
          o[4][i] = k.contact_radius;
        });
        const bool sc = b.scalar();
        return make_result("ParticleStiffness", finish(out[0], sc), finish(out[1], sc), finish(out[2], sc),
                           finish(out[3], sc), finish(out[4], sc));
      },
      "Particle-part stiffnesses (Table 2 top; R = 2 r_i r_j / (r_i + r_j), R_c = beta R) as "
      "thmc.ParticleStiffness(normal, shear [N/m], rolling, twisting [N m/rad], contact_radius [m]).\n\n"
      "particle: thmc.ParticleParameters; radius_i, radius_j [m] > 0 (broadcast).",
      py::arg("particle"), py::arg("radius_i"), py::arg("radius_j"));
  m.def(
      "critical_time_step",
      [](py::object stiffness, py::object mi, py::object Ii, py::object ai, py::object mj, py::object Ij,
         py::object aj) {
        for (const char* f : {"normal", "shear", "rolling", "twisting"})
          if (!py::hasattr(stiffness, f))
            throw py::type_error(std::string("thmc: stiffness must be a thmc.ContactStiffness (has no ") + f + ")");
        const Broadcast<10> b(
            {real_array(stiffness.attr("normal"), "stiffness.normal"),
             real_array(stiffness.attr("shear"), "stiffness.shear"),
             real_array(stiffness.attr("rolling"), "stiffness.rolling"),
             real_array(stiffness.attr("twisting"), "stiffness.twisting"), real_array(mi, "mass_i"),
             real_array(Ii, "inertia_i"), real_array(ai, "lever_i"), real_array(mj, "mass_j"),
             real_array(Ij, "inertia_j"), real_array(aj, "lever_j")},
            {"stiffness.normal", "stiffness.shear", "stiffness.rolling", "stiffness.twisting", "mass_i", "inertia_i",
             "lever_i", "mass_j", "inertia_j", "lever_j"});
        py::array_t<double> out = output<double>(b.shape());
        double* o = out.mutable_data();
        b.run([&](ssize i, const std::array<const char*, 10>& p) {
          static const char* const names[10] = {"stiffness.normal", "stiffness.shear", "stiffness.rolling",
                                                "stiffness.twisting", "mass_i", "inertia_i", "lever_i",
                                                "mass_j", "inertia_j", "lever_j"};
          static const char* const units[10] = {"N/m", "N/m", "N m/rad", "N m/rad", "kg", "kg m^2", "m",
                                                "kg", "kg m^2", "m"};
          double x[10];
          for (int k = 0; k < 10; ++k) {
            x[k] = load(p[static_cast<std::size_t>(k)]);
            if (k == 4 || k == 5 || k == 7 || k == 8)
              thmc::detail::require_positive(names[k], x[k], units[k]);
            else
              thmc::detail::require_non_negative(names[k], x[k], units[k]);
          }
          const thmc::ContactStiffness<double> k{x[0], x[1], x[2], x[3]};
          o[i] = thmc::pair_critical_time_step(k, thmc::BodyInertia<double>{x[4], x[5], x[6]},
                                               thmc::BodyInertia<double>{x[7], x[8], x[9]});
        });
        return finish(out, b.scalar());
      },
      "Critical time step 2 / w_max of a contact for explicit (velocity Verlet) integration [s]; +inf without "
      "stiffness.\n\nstiffness: thmc.ContactStiffness (contact_stiffness()); mass_i, mass_j [kg] > 0; "
      "inertia_i, inertia_j [kg m^2] > 0; lever_i, lever_j: centre-to-contact distances [m] >= 0 (broadcast).",
      py::arg("stiffness"), py::arg("mass_i"), py::arg("inertia_i"), py::arg("lever_i"), py::arg("mass_j"),
      py::arg("inertia_j"), py::arg("lever_j"));
}

}  // namespace thmc_py
