// thmc Python bindings: module entry point, errors, enums, result types, input conversion.
#include <string>
#include <unordered_map>

#include "common.hpp"
#include "descriptors.hpp"
#include "enums.hpp"
#include "thmc/config.hpp"
#include "thmc/contact/timestep.hpp"
#include "thmc/hydrate/properties.hpp"

namespace thmc_py {

// ---- errors ---------------------------------------------------------------------------------

namespace {

PyObject* invalid_argument_type = nullptr;  // thmc.InvalidArgument, kept for the module's lifetime
PyObject* fitted_range_warning_type = nullptr;  // thmc.FittedRangeWarning, kept for the module's lifetime

void raise_invalid(const std::string& message, const std::string& parameter, bool has_value, double value,
                   py::object index) {
  py::handle type(invalid_argument_type);
  py::object exc = type(message);
  exc.attr("parameter") = parameter;
  exc.attr("value") = has_value ? py::object(py::float_(value)) : py::object(py::none());
  exc.attr("index") = std::move(index);
  PyErr_SetObject(invalid_argument_type, exc.ptr());
}

/// A new exception (or warning) class thmc.<name> deriving from base, kept for the module's lifetime.
PyObject* add_exception_type(py::module_& m, const char* name, const char* doc, PyObject* base) {
  PyObject* type = PyErr_NewExceptionWithDoc((std::string("thmc.") + name).c_str(), doc, base, nullptr);
  if (type == nullptr) throw py::error_already_set();
  m.attr(name) = py::handle(type);
  return type;
}

}  // namespace

void register_errors(py::module_& m) {
  invalid_argument_type = add_exception_type(
      m, "InvalidArgument",
      "Invalid input to a thmc function (a ValueError). The message names the parameter, its value and unit and "
      "the requirement. Attributes: parameter (str), value (float or None) and index (tuple: the first invalid "
      "element of an array input, or None).",
      PyExc_ValueError);
  fitted_range_warning_type = add_exception_type(
      m, "FittedRangeWarning",
      "An accepted input outside the data the correlations were fitted on (a UserWarning; docs/physics.md 17). "
      "One warning per cause and call site (Python's default filter); the message names the cause "
      "(thmc.Caveat) and says what is extrapolated. Silence it with warnings.simplefilter('ignore', "
      "thmc.FittedRangeWarning), or make it an error with 'error'.",
      PyExc_UserWarning);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InvalidInput& e) {
      py::object index = py::none();
      if (e.has_index) {
        py::tuple t(e.index.size());
        for (std::size_t i = 0; i < e.index.size(); ++i) t[i] = py::int_(e.index[i]);
        index = t;
      }
      raise_invalid(e.message, e.parameter, e.has_value, e.value, index);
    } catch (const thmc::invalid_argument& e) {
      raise_invalid(e.what(), e.parameter(), true, static_cast<double>(e.value()), py::none());
    }
  });
}

void warn_fitted_range(thmc::Caveats caveats) {
  caveats.for_each([](thmc::Caveat c) {
    const std::string message = std::string("thmc: ") + thmc::to_string(c) + ": " + thmc::domain::explain(c);
    if (PyErr_WarnEx(fitted_range_warning_type, message.c_str(), 1) < 0) throw py::error_already_set();
  });
}

// ---- enums ------------------------------------------------------------------------------------

namespace {

template <class E>
void add_enum(py::module_& m) {
  py::list members;
  for (const auto& member : EnumInfo<E>::members())
    members.append(py::make_tuple(member.first, static_cast<int>(member.second)));
  py::object cls = py::module_::import("enum").attr("IntEnum")(EnumInfo<E>::name, members, py::arg("module") = "thmc");
  cls.attr("__doc__") = EnumInfo<E>::doc;
  // str() and print() give the name, as the library's to_string does (IntEnum gives the number).
  cls.attr("__str__") = py::cpp_function([](py::handle self) { return self.attr("name"); }, py::name("__str__"),
                                         py::is_method(cls));
  EnumInfo<E>::type = cls.release().ptr();  // one reference kept for the module's lifetime
  m.attr(EnumInfo<E>::name) = py::handle(EnumInfo<E>::type);
}

}  // namespace

void init_enums(py::module_& m) {
  add_enum<thmc::Zone>(m);
  add_enum<thmc::Normalisation>(m);
  add_enum<thmc::TensileSolver>(m);
  add_enum<thmc::SizeEffectKind>(m);
  add_enum<thmc::FailureSide>(m);
  add_enum<thmc::FailureTerm>(m);
  add_enum<thmc::BondStatus>(m);
  add_enum<thmc::math::RootStatus>(m);
  add_enum<thmc::RadiusMultiplierStatus>(m);
  add_enum<EquilibriumCurve>(m);
  add_enum<thmc::Caveat>(m);
}

// ---- result types -------------------------------------------------------------------------------

namespace {
std::unordered_map<std::string, PyObject*>& result_types() {
  static auto* types = new std::unordered_map<std::string, PyObject*>();  // never destroyed: outlives Python
  return *types;
}
}  // namespace

py::object make_result_type(py::module_& m, const char* name, const char* doc,
                            const std::vector<std::pair<const char*, const char*>>& fields) {
  py::list names;
  for (const auto& f : fields) names.append(f.first);
  py::object cls = py::module_::import("collections").attr("namedtuple")(name, names, py::arg("module") = "thmc");
  cls.attr("__doc__") = doc;
  for (const auto& f : fields) cls.attr(f.first).attr("__doc__") = f.second;
  result_types()[name] = cls.inc_ref().ptr();
  m.attr(name) = cls;
  return cls;
}

/// A result type whose fields are those of a described library struct (thmc::for_each_field): its
/// names, and "meaning [unit]" as each field's doc.
template <class T>
py::object make_described_result_type(py::module_& m, const char* name, const char* doc) {
  std::vector<std::string> names, docs;
  const T sample{};
  thmc::for_each_field(sample, [&](const thmc::FieldInfo& f, const auto&) {
    names.emplace_back(f.name);
    docs.emplace_back(std::string(f.meaning) + (*f.unit ? std::string(" [") + f.unit + "]" : f.codes ? "" : " [-]"));
  });
  std::vector<std::pair<const char*, const char*>> fields;
  for (std::size_t k = 0; k < names.size(); ++k) fields.emplace_back(names[k].c_str(), docs[k].c_str());
  return make_result_type(m, name, doc, fields);
}

py::handle result_type(const char* name) {
  const auto it = result_types().find(name);
  if (it == result_types().end()) throw std::logic_error(std::string("thmc: unknown result type ") + name);
  return py::handle(it->second);
}

void init_results(py::module_& m) {
  make_result_type(m, "Stability", "Stability distance and zone (eqs. 21/22).",
                   {{"distance", "L [-], 0 in Zone III"}, {"zone", "thmc.Zone (uint8 codes for arrays)"}});
  make_result_type(m, "TensileSolution", "Solution of eq. 23 (second line) for the tensile strength.",
                   {{"tensile_strength", "sigma_t = P - s [Pa], 0 outside the stability field"},
                    {"failure_stress", "s, the minor principal stress at tensile failure [Pa]"},
                    {"zone", "zone whose L is active just above s (thmc.Zone)"},
                    {"iterations", "Wright-omega iterations (closed form) or residual evaluations"},
                    {"status", "thmc.RootStatus"}});
  make_described_result_type<thmc::HydrateProperties<double>>(
      m, "HydrateProperties", "Hydrate bond properties from T, P, w (eqs. 17, 21-24).");
  make_result_type(m, "BondGeometry", "Derived geometry of one bond (eqs. 10-13), lengths in m.",
                   {{"bond_radius", "R_b = lambda min(r1, r2) [m]"},
                    {"bond_width", "w_MH = 2 R_b [m]"},
                    {"cap_height_1", "h1, cap of particle 1 inside the bond cylinder [m] (eq. 11a)"},
                    {"cap_height_2", "h2, cap of particle 2 inside the bond cylinder [m] (eq. 11b)"},
                    {"lens_cap_height_1", "h4, particle 1's cap of the overlap lens [m] (eq. 13b); 0 when g >= 0"},
                    {"lens_cap_height_2", "h3, particle 2's cap of the overlap lens [m] (eq. 13a); 0 when g >= 0"},
                    {"centre_distance", "d = r1 + r2 + g [m]"},
                    {"rim_height", "g + h1 + h2, the bond height at its rim [m]"},
                    {"equivalent_diameter", "D_b = 4 r1 r2 / (r1 + r2) [m]"},
                    {"slenderness", "m = g / w_MH [-]"},
                    {"diameter_ratio", "n = D_b / w_MH [-]"}});
  make_result_type(m, "BondStiffness", "The four bond stiffnesses (Table 2 bottom, docs/physics.md section 4).",
                   {{"kn", "K_nb, normal [N/m]"},
                    {"ks", "K_sb = K_nb / (2 (1 + nu_b)), shear [N/m]"},
                    {"kr", "K_rb, rolling [N m/rad]"},
                    {"kt", "K_tb = K_rb / (1 + nu_b), twisting [N m/rad]"}});
  make_result_type(m, "BondResistances", "Normal resistances and radius of a bond (eqs. 6a,b).",
                   {{"tensile", "R_nt = sigma_t A_b [N]"},
                    {"compressive", "R_nc = sigma_c A_b [N]"},
                    {"bond_radius", "R_b [m]"}});
  make_result_type(m, "EnvelopeResult", "Outcome of the failure criterion (eq. 5).",
                   {{"utilisation", "LHS of eq. 5 [-]; +inf where the envelope has collapsed"},
                    {"broken", "utilisation >= 1 (bool)"},
                    {"side", "thmc.FailureSide at the current normal force"},
                    {"dominant", "thmc.FailureTerm, the largest term of eq. 5"}});
  make_result_type(m, "SaturationResult", "Hydrate saturation of a packing (eq. 14).",
                   {{"saturation", "S_MH = V_MH / V_V [-]"},
                    {"hydrate_volume", "V_MH summed over the bonded pairs [m^3]"},
                    {"bonded_pairs", "pairs that satisfy the creation rule g <= m_cri w_MH"}});
  make_result_type(m, "RadiusMultiplierResult", "lambda for a target S_MH (eq. 14 inverted).",
                   {{"lambda_", "the evaluated radius multiplier closest to the target [-]"},
                    {"achieved_saturation", "S_MH at lambda_ [-]"},
                    {"bonded_pairs", "bonded pairs at lambda_"},
                    {"iterations", "passes over the pairs made by the solver"},
                    {"status", "thmc.RadiusMultiplierStatus"},
                    {"lambda_below", "largest evaluated lambda with S_MH < target (0: none) [-]"},
                    {"saturation_below", "S_MH at lambda_below [-]"},
                    {"lambda_above", "smallest evaluated lambda with S_MH > target [-]"},
                    {"saturation_above", "S_MH at lambda_above [-]"}});
  {
    // The fields of the state's bond group (thmc::BondProperties), from the field descriptors.
    std::vector<std::string> docs;
    for (const BondPropertyField& f : bond_property_fields()) docs.push_back(f.meaning + " [" + f.unit + "]");
    std::vector<std::pair<const char*, const char*>> fields;
    for (std::size_t k = 0; k < docs.size(); ++k)
      fields.emplace_back(bond_property_fields()[k].name.c_str(), docs[k].c_str());
    make_result_type(m, "BondProperties", "Per-bond constants used every step by the contact law.", fields);
  }
  make_result_type(m, "ParticleStiffness", "Particle-part stiffnesses (Table 2 top, Jiang et al. 2015).",
                   {{"normal", "K_np = 2 E_p R [N/m]"},
                    {"shear", "K_sp = K_np / xi [N/m]"},
                    {"rolling", "K_rp = 0.25 K_np R_c^2 [N m/rad]"},
                    {"twisting", "K_tp = 0.5 K_sp R_c^2 [N m/rad]"},
                    {"contact_radius", "R_c = beta R [m]"}});
  make_described_result_type<thmc::ContactStiffness<double>>(
      m, "ContactStiffness", "Total (particle + intact bond) stiffnesses of a contact.");
  make_result_type(m, "ContactForces", "Forces and torques of a contact step; the force on j is -force_i.",
                   {{"force_i", "total force on i [N], shape (..., 3)"},
                    {"bond_force_i", "bond part of force_i [N], shape (..., 3)"},
                    {"torque_i", "total torque on i [N m], shape (..., 3)"},
                    {"torque_j", "total torque on j [N m], shape (..., 3)"}});
}

// ---- input conversion -------------------------------------------------------------------------

py::array real_array(py::handle obj, const char* name) {
  auto& api = py::detail::npy_api::get();
  PyObject* raw = api.PyArray_FromAny_(obj.ptr(), nullptr, 0, 0, py::detail::npy_api::NPY_ARRAY_ENSUREARRAY_, nullptr);
  if (raw == nullptr) throw py::error_already_set();
  py::array a = py::reinterpret_steal<py::array>(raw);
  py::dtype dt = a.dtype();
  const char kind = dt.kind();
  if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b')
    throw py::type_error(std::string("thmc: ") + name + " must be real numbers, not an array of dtype " +
                         std::string(py::str(py::object(dt))));
  py::dtype f8 = py::dtype::of<double>();
  if (dt.equal(f8)) return a;
  raw = api.PyArray_FromAny_(a.ptr(), f8.release().ptr(), 0, 0,
                             py::detail::npy_api::NPY_ARRAY_ENSUREARRAY_ | py::detail::npy_api::NPY_ARRAY_FORCECAST_,
                             nullptr);
  if (raw == nullptr) throw py::error_already_set();
  return py::reinterpret_steal<py::array>(raw);
}

double real_scalar(py::handle obj, const char* name) {
  const py::array a = real_array(obj, name);
  if (a.size() != 1 || a.ndim() > 1)
    throw py::type_error(std::string("thmc: ") + name + " must be a single number");
  return load(static_cast<const char*>(a.data()));
}

}  // namespace thmc_py

PYBIND11_MODULE(_core, m) {
  m.doc() =
      "thmc: the THMC bond contact model for methane-hydrate-bearing sediments (C++ core bindings). "
      "SI units everywhere (Pa, K, m, N, N/m, N m/rad) except salinity w in wt% NaCl.";
  m.attr("__version__") = std::to_string(THMC_VERSION_MAJOR) + "." + std::to_string(THMC_VERSION_MINOR) + "." +
                          std::to_string(THMC_VERSION_PATCH);
  thmc_py::register_errors(m);
  thmc_py::init_enums(m);
  thmc_py::init_results(m);
  thmc_py::init_hydrate(m);
  thmc_py::init_bond(m);
  thmc_py::init_law(m);
  thmc_py::init_internal(m);
}
