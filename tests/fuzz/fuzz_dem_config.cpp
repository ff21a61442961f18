// libFuzzer target: the reference DEM's scene parser (examples/dem/src/config.cpp). Text in:
// either dem::config_error, or a Config that passes dem::validate, whose numbers are finite and
// whose to_text() reads back to the same Config.
#include <cmath>
#include <cstdint>
#include <string>

#include "config.hpp"
#include "fuzz_common.hpp"

namespace {

void expect_finite_config(const dem::Config& c) {
  const double values[] = {c.mean_radius,
                           c.radius_spread,
                           c.aspect,
                           c.target_void_ratio,
                           c.initial_solid_fraction,
                           c.density,
                           c.prepare_stress,
                           c.prepare_friction,
                           c.prepare_strain_rate,
                           c.prepare_tolerance,
                           c.temperature,
                           c.pore_pressure,
                           c.salinity,
                           c.saturation,
                           c.final_stress,
                           c.log_stress_rate,
                           c.confining_stress,
                           c.final_strain,
                           c.axial_strain_rate,
                           c.stress_ratio,
                           c.damping,
                           c.density_scaling,
                           c.time_step_safety,
                           c.skin,
                           c.servo_gain,
                           c.servo_max_strain_rate,
                           c.progress_interval,
                           c.contact.bond.critical_slenderness,
                           c.contact.bond.slenderness_floor,
                           c.contact.bond.poisson_ratio,
                           c.contact.particle.youngs_modulus,
                           c.contact.particle.stiffness_ratio,
                           c.contact.particle.rolling_coefficient,
                           c.contact.particle.crushing_coefficient,
                           c.contact.particle.friction};
  for (double v : values)
    if (!std::isfinite(v)) fuzz::fail("dem::apply_text", "accepted a non-finite value", v);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  dem::Config c;
  try {
    dem::apply_text(c, text, "fuzz");
    dem::validate(c);
  } catch (const dem::config_error& e) {
    if (std::string(e.what()).empty()) fuzz::fail("dem::apply_text", "config_error without a message");
    if (fuzz::tracing()) std::fprintf(stderr, "rejected: %s\n", e.what());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\n==== %s: %s\n", typeid(e).name(), e.what());
    fuzz::fail("dem::apply_text", "exception other than dem::config_error");
  }
  expect_finite_config(c);
  const std::string written = dem::to_text(c);
  dem::Config back;
  try {
    dem::apply_text(back, written, "to_text");
    dem::validate(back);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\n==== %s\n---- text:\n%s", e.what(), written.c_str());
    fuzz::fail("dem::to_text", "an accepted Config does not read back");
  }
  if (dem::to_text(back) != written) fuzz::fail("dem::to_text", "read back to a different Config");
  return 0;
}
