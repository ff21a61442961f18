// thmc Python bindings: the contact law (paper eqs. 1-9, Table 2): parameters, the per-contact state
// as a numpy structured array, kinematics, the pure single step and the batched step, bond creation,
// environment updates, stiffness and the critical time step. The state's dtype, its checks and its
// dict form, and the parameters' keywords, attributes and docstrings come from the library's
// descriptors (descriptors.hpp): no field of the state or parameter is listed here.
#include <array>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "law_models.hpp"

namespace thmc_py {

using namespace law;

namespace {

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

std::string particle_repr(const Particle& p) { return "ParticleParameters(" + parameter_values_repr(p) + ")"; }

std::string params_repr(const Params& p) {
  return "ContactParameters(particle=" + particle_repr(p.particle) + ", bond=BondParameters(" +
         parameter_values_repr(p.bond) + "))";
}

/// state_dtype's docstring: each model's fields, from the descriptors.
std::string state_dtype_doc() {
  std::string s = std::string("numpy structured dtype of the per-contact state of a model (") + kModels +
                  "). Fields mirror ContactModel<double, F>::State at its measured C++ offsets, as its field "
                  "descriptors name them (codes: thmc.BondStatus, thmc.FailureSide, thmc.FailureTerm).";
  std::vector<std::pair<std::string, std::string>> before;
  std::string before_name;
  const auto add = [&](auto mo) {
    using Mo = decltype(mo);
    const auto fields = state_field_docs<typename Mo::State>();
    std::vector<std::pair<std::string, std::string>> added;
    for (const auto& f : fields) {
      bool seen = false;
      for (const auto& g : before) seen = seen || g.first == f.first;
      if (!seen) added.push_back(f);
    }
    s += std::string(before.empty() ? " " : "; ") + "'" + Mo::name + "': " +
         (before.empty() ? "" : "the fields of '" + before_name + "' and ") + fields_text(added);
    before = fields;
    before_name = Mo::name;
  };
  for_each_model(add);
  return s + ".";
}

}  // namespace

void init_law(py::module_& m) {
  build_kinematics_dtype();
  for_each_model([](auto mo) { decltype(mo)::build(); });
  m.attr("kinematics_dtype") = kinematics_dtype();

  // ---- parameters ----
  py::class_<Particle> particle(
      m, "ParticleParameters",
      (std::string("Material parameters of the grains, the particle part of the contact law (Table 2 top, Jiang et "
                   "al. 2015); defaults from the paper's Table 3. Validated on construction and at every step "
                   "call; messages name particle.<field>.\n\nFields:") +
       parameter_list_doc<Particle>())
          .c_str());
  def_parameter_init(particle, std::make_index_sequence<kParameterCount<Particle>>{});
  def_parameter_attributes(particle);
  def_parameter_methods(particle, "ParticleParameters", "Raises thmc.InvalidArgument naming the field.", false);
  using Bond = thmc::BondParameters<double>;
  py::class_<Params> contact(
      m, "ContactParameters",
      "Run-constant parameters of the contact law, one group per part (paper Table 3 defaults): particle "
      "(thmc.ParticleParameters of the grains) and bond (thmc.BondParameters of the hydrate bond: formation and "
      "nu_b). Validated on construction and at every step call; messages name particle.<field> or bond.<field>.");
  contact
      .def(py::init([](const Particle& particle, const Bond& bond) {
             Params p;
             p.particle = particle;
             p.bond = bond;
             thmc::validate(p);
             return p;
           }),
           py::arg("particle") = Particle{}, py::arg("bond") = Bond{})
      .def_readwrite("particle", &Params::particle, "thmc.ParticleParameters of the grains")
      .def_readwrite("bond", &Params::bond,
                     "thmc.BondParameters of the hydrate bond (formation: lambda, m_cri, m_floor; the step: nu_b)");
  contact.def("validate", [](const Params& p) { thmc::validate(p); }, "Raises thmc.InvalidArgument naming the field.")
      .def("__repr__", &params_repr)
      .def(py::pickle([](const Params& p) { return py::make_tuple(p.particle, p.bond); },
                      [](const py::tuple& t) {
                        if (t.size() != 2) throw py::value_error("thmc: pickled parameters of the wrong size");
                        Params p;
                        p.particle = t[0].cast<Particle>();
                        p.bond = t[1].cast<Bond>();
                        thmc::validate(p);
                        return p;
                      }));

  // ---- states ----
  m.def(
      "state_dtype", [](py::object model) { return with_model_name(model, [](auto mo) { return decltype(mo)::dtype(); }); },
      state_dtype_doc().c_str(), py::arg("model") = "full");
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

  m.def(
      "validate_kinematics",
      [](StructuredArg kinematics) {
        const Broadcast<1> b({kinematics_array(kinematics)}, {"kinematics"});
        b.run([](ssize, const std::array<const char*, 1>& p) {
          Kinematics k;
          std::memcpy(&k, p[0], sizeof k);
          thmc::validate(k);
        });
      },
      "Checks every element of a kinematics array (finite positions [m], velocities [m/s] and angular "
      "velocities [rad/s], positive radii [m]); raises thmc.InvalidArgument naming the field, its value "
      "and the element's index.",
      py::arg("kinematics"));

  // ---- the step ----
  m.def(
      "step",
      [](const Params& params, py::object state, StructuredArg kinematics, double dt, std::int64_t step_index) {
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
      "dt [s] >= 0 (0: an initial evaluation); step_index: recorded as breakage_step if the bond fails in this step.\n\nReturns "
      "thmc.ContactForces (force_i, bond_force_i, torque_i, torque_j as shape-(3,) arrays [N, N m]; the force on "
      "j is -force_i) and the new state (same shape and kind as the input).",
      py::arg("params"), py::arg("state"), py::arg("kinematics"), py::arg("dt"), py::arg("step_index") = 0);
  m.def(
      "step_batch",
      [](const Params& params, StructuredArg states, StructuredArg kinematics, double dt, std::int64_t step_index,
         StructuredArg out) {
        return with_state_model(states, [&](auto mo, py::array s) {
          using Mo = decltype(mo);
          return Mo::step(params, s, structured(kinematics, "kinematics"), dt, step_index, out);
        });
      },
      "The step (eqs. 1-9, Table 2) over arrays of contacts: states (thmc.state_dtype(model)) and kinematics "
      "(thmc.kinematics_dtype) broadcast together, loop in C++; dt [s] >= 0. Returns (thmc.ContactForces of "
      "(..., 3) arrays [N, N m], new states). Pure unless out is given: out (a C-contiguous array of the "
      "state dtype and the broadcast shape, `states` itself included) receives the new states in place "
      "and is returned as them, so a loop allocates no state arrays.",
      py::arg("params"), py::arg("states"), py::arg("kinematics"), py::arg("dt"), py::arg("step_index") = 0,
      py::kw_only(), py::arg("out") = py::none());
  m.def(
      "create_bond",
      [](StructuredArg states, py::object properties, ArrayLike youngs_modulus) {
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
      [](StructuredArg states, py::object hydrate) {
        return with_state_model(states, [&](auto mo, py::array s) { return decltype(mo)::update_environment(s, hydrate); });
      },
      "Model 'all': new states following a change of T, P or w: stiffnesses scale with the new E_b, "
      "resistances become sigma A_b with the new strengths (eqs. 6a,b); bond forces carry over. Pure.\n\nhydrate: "
      "thmc.HydrateProperties (fields may be arrays).",
      py::arg("states"), py::arg("hydrate"));
  m.def(
      "bonded",
      [](StructuredArg states) { return with_state_model(states, [](auto mo, py::array s) { return decltype(mo)::bonded(s); }); },
      "True where the contact carries an intact bond, i.e. the bond part of eqs. 1-4 is active (bool array; "
      "bool for one state).",
      py::arg("states"));
  m.def(
      "contact_stiffness",
      [](const Params& params, StructuredArg states, ArrayLike ri, ArrayLike rj, ArrayLike gap) {
        return with_state_model(states, [&](auto mo, py::array s) { return decltype(mo)::stiffness(params, s, ri, rj, gap); });
      },
      "Total stiffnesses of contacts in their current state (particle part while overlapping, bond part while "
      "intact) as thmc.ContactStiffness(normal, shear [N/m], rolling, twisting [N m/rad]); the input of "
      "critical_time_step.\n\nradius_i, radius_j [m] > 0; gap [m] (< 0 when overlapping).",
      py::arg("params"), py::arg("states"), py::arg("radius_i"), py::arg("radius_j"), py::arg("gap"));

  // ---- particle part and time step ----
  m.def(
      "particle_stiffness",
      [](const Particle& particle, ArrayLike ri, ArrayLike rj) {
        thmc::validate(particle);
        const Broadcast<2> b = broadcast_reals<2>({ri, rj}, std::array<const char*, 2>{"radius_i", "radius_j"});
        const Outputs<5> outputs(b.shape());
        const auto& out = outputs.arrays;
        const auto& o = outputs.data;
        b.run([&](ssize i, const std::array<const char*, 2>& p) {
          const double r_i = load(p[0]), r_j = load(p[1]);
          const thmc::ParticleStiffness<double> k = thmc::checked_particle_stiffness(particle, r_i, r_j);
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
      [](py::object stiffness, ArrayLike mi, ArrayLike Ii, ArrayLike ai, ArrayLike mj, ArrayLike Ij,
         ArrayLike aj) {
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
          double x[10];
          for (std::size_t k = 0; k < 10; ++k) x[k] = load(p[k]);
          o[i] = thmc::checked_pair_critical_time_step(thmc::ContactStiffness<double>{x[0], x[1], x[2], x[3]},
                                                       thmc::BodyInertia<double>{x[4], x[5], x[6]},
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
