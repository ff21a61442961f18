// thmc Python bindings: testing hooks of the contact law (thmc._core._testing).
#include <cstring>

#include "law_models.hpp"

namespace thmc_py {

using namespace law;

// ---- testing hooks (thmc._core._testing): states as dicts, each field read and written in C++ through
// its reference from the field descriptors (not through the dtype), for the dtype round-trip tests ----

void init_law_testing(py::module_& t) {
  t.def(
      "state_fields",
      [](py::object state) {
        return with_state_model(state, [](auto model, py::array a) {
          using Mo = decltype(model);
          if (a.size() != 1) throw py::value_error("state_fields: one state");
          const py::array c = py::array::ensure(a, py::array::c_style);
          return state_to_dict(Mo::read(static_cast<const char*>(c.data())));
        });
      },
      "The fields of one state read in C++ through the field descriptors (dict; bond as a nested dict).");
  t.def(
      "state_from_fields",
      [](py::object model, py::dict d) {
        return with_model_name(model, [&](auto mo) {
          using Mo = decltype(mo);
          const typename Mo::State s = state_from_dict<typename Mo::State>(d);
          py::array out = Mo::new_states({});
          std::memcpy(out.mutable_data(), static_cast<const void*>(&s), sizeof s);
          return out;
        });
      },
      "A 0-d state written in C++ through the field descriptors from a dict like state_fields' result.");
  t.def(
      "state_size",
      [](py::object model) { return with_model_name(model, [](auto mo) { return sizeof(typename decltype(mo)::State); }); },
      "sizeof(ContactModel<double, F>::State) [bytes].");
  t.def("kinematics_size", [] { return sizeof(Kinematics); }, "sizeof(PairKinematics<double>) [bytes].");
}

}  // namespace thmc_py
