// thmc: a user's input by name, for hosts that read one (the reference DEM's configuration files
// and command line, the LAMMPS pair's pair_coeff keywords): "key = value" text parsed once, the
// law's parameters named as everywhere (thmc::qualified_name: "particle.friction"), numbers read
// as the user wrote them, every value checked by its table and its unit's physical range, and an
// unknown name answered with the closest known one.
#pragma once

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "thmc/contact/part.hpp"
#include "thmc/describe.hpp"
#include "thmc/error.hpp"

namespace thmc {

/// One "key = value" of an input, and where it came from ("scene.cfg:12", "command line").
struct Assignment {
  std::string key;
  std::string value;
  std::string origin;
};

namespace detail {
inline std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}
}  // namespace detail

/// Splits "key = value" (spaces around either trimmed). Throws thmc::invalid_argument, naming
/// the origin, for text without '=' or without a key.
inline Assignment parse_assignment(const std::string& text, const std::string& origin) {
  const auto eq = text.find('=');
  Assignment a{detail::trim(text.substr(0, eq == std::string::npos ? 0 : eq)),
               eq == std::string::npos ? "" : detail::trim(text.substr(eq + 1)), origin};
  if (eq == std::string::npos || a.key.empty())
    throw invalid_argument(origin, 0, origin + ": expected key = value, got '" + text + "'");
  return a;
}

/// Calls f(assignment) for every assignment of a text, in order: one per line; '#' starts a
/// comment that runs to the end of its line; blank lines are skipped. Origins are
/// "<origin>:<line>". A line without '=' throws when it is reached (after f saw the lines before).
template <class F>
void for_each_assignment(const std::string& text, const std::string& origin, F&& f) {
  std::size_t line = 1;
  for (std::size_t at = 0; at <= text.size(); ++line) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string t = detail::trim(text.substr(at, std::min(text.find('#', at), end) - at));
    if (!t.empty()) f(parse_assignment(t, origin + ":" + std::to_string(line)));
    at = end + 1;
  }
}

/// Every assignment of a text (for_each_assignment), as a list.
inline std::vector<Assignment> parse_assignments(const std::string& text, const std::string& origin) {
  std::vector<Assignment> out;
  for_each_assignment(text, origin, [&out](Assignment a) { out.push_back(std::move(a)); });
  return out;
}

/// The number a user wrote: the whole text must be one finite number ("3 wt%", "", "nan" are
/// not); nullopt otherwise.
inline std::optional<double> parse_number(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (*end != '\0' || !std::isfinite(v) || errno == ERANGE) return std::nullopt;
  return v;
}

/// Why `text` is not a number parse_number accepts, for a message that then shows the text as
/// given (no unit after it): "not a number: 'wt%' after 3 (give the number alone, in wt%)".
/// "" when it is one. unit: the quantity's SI unit, "" when dimensionless.
inline std::string number_problem(const std::string& text, const char* unit) {
  if (parse_number(text)) return "";
  const std::string in_unit = unit[0] ? std::string(", in ") + unit : std::string();
  if (text.empty()) return "empty (a number" + (unit[0] ? std::string(" in ") + unit : std::string()) + " is needed)";
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || std::isspace(static_cast<unsigned char>(text[0])))
    return "not a number" + (unit[0] ? std::string(" (a number in ") + unit + ")" : std::string());
  if (*end != '\0') {
    std::string rest(end);
    rest.erase(0, rest.find_first_not_of(" \t"));
    return "not a number: '" + rest + "' after " + text.substr(0, std::size_t(end - text.c_str())) +
           " (give the number alone" + in_unit + ")";
  }
  if (errno == ERANGE) return "out of the range of a double";
  if (!std::isfinite(v)) return "must be finite";
  return "not a number";
}

/// " (did you mean 'x'?)" for the name of `names` closest to `name` (closest_name), or "".
inline std::string did_you_mean(const std::string& name, const std::vector<std::string>& names) {
  const std::string best = closest_name(name, names);
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

/// One parameter of a law's parts, by its name everywhere.
template <class Parameters, class Real = double>
struct ParameterKey {
  std::string name;      ///< qualified: "particle.friction", "bond.poisson_ratio"
  const char* unit;      ///< SI, "" when dimensionless
  const char* meaning;
  std::function<Real&(Parameters&)> field;
  std::function<std::string(Real)> problem;  ///< parameter_problem of the value; empty when valid
};

namespace detail {
template <class Parameters, class Real, class Params>
void add_parameter_keys(std::vector<ParameterKey<Parameters, Real>>& keys, Params& (*group)(Parameters&)) {
  for (const auto& e : parameter_table<Params>()) {
    const auto member = e.member;
    keys.push_back({qualified_name(e), e.unit, e.meaning,
                    [group, member](Parameters& p) -> Real& { return group(p).*member; },
                    [e](Real v) { return parameter_problem(e, v); }});
  }
}
}  // namespace detail

/// The keys of a law's parameters (ContactParametersOf: particle.*, then bond.* and damping.*
/// when the law has those parts), in table order.
template <class Real, class ParticleParams, class BondParams, class DampingParams>
std::vector<ParameterKey<ContactParametersOf<ParticleParams, BondParams, DampingParams>, Real>> parameter_keys(
    const ContactParametersOf<ParticleParams, BondParams, DampingParams>* = nullptr) {
  using P = ContactParametersOf<ParticleParams, BondParams, DampingParams>;
  std::vector<ParameterKey<P, Real>> keys;
  detail::add_parameter_keys<P, Real>(keys, +[](P& p) -> ParticleParams& { return p.particle; });
  if constexpr (!std::is_same_v<BondParams, NoParameters>)
    detail::add_parameter_keys<P, Real>(keys, +[](P& p) -> BondParams& { return p.bond; });
  if constexpr (!std::is_same_v<DampingParams, NoParameters>)
    detail::add_parameter_keys<P, Real>(keys, +[](P& p) -> DampingParams& { return p.damping; });
  return keys;
}

/// The key named `name` of `keys`, or nullptr.
template <class Key>
const Key* find_key(const std::vector<Key>& keys, const std::string& name) {
  for (const Key& k : keys)
    if (k.name == name) return &k;
  return nullptr;
}

/// The names of `keys`, for did_you_mean.
template <class Key>
std::vector<std::string> key_names(const std::vector<Key>& keys) {
  std::vector<std::string> names;
  for (const Key& k : keys) names.push_back(k.name);
  return names;
}

/// Sets the parameter `name` of p from the text of its value. Throws thmc::invalid_argument
/// naming the key: an unknown name (with the closest known one), a text that is not a number, a
/// value outside its table's range or its unit's physical range.
template <class Parameters>
void set_parameter(Parameters& p, const std::string& name, const std::string& text) {
  using Real = std::remove_reference_t<decltype(p.particle.friction)>;
  static const std::vector<ParameterKey<Parameters, Real>> keys = parameter_keys<Real>(&p);
  const ParameterKey<Parameters, Real>* k = find_key(keys, name);
  if (k == nullptr)
    throw invalid_argument(name, 0, "thmc: unknown parameter '" + name + "'" + did_you_mean(name, key_names(keys)));
  const std::optional<double> v = parse_number(text);
  if (!v) throw invalid_argument(name, 0, "thmc: invalid " + name + " = '" + text + "': " + number_problem(text, k->unit));
  const std::string why = k->problem(Real(*v));
  if (!why.empty()) detail::throw_invalid(name.c_str(), *v, k->unit, why);
  k->field(p) = Real(*v);
}

}  // namespace thmc
