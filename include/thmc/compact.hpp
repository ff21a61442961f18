// thmc: a contact state in compact storage, for a host that keeps many contacts and allows their
// history in single precision (the LAMMPS pair's `storage float`). The record holds the state's
// fields in their description's order, packed: each real as a float, except the lengths (unit
// "m"), integers and codes as they are. The gap stays a double because the bond's normal spring
// advances by the gap's change since the last step (section 11 of docs/physics.md): a gap rounded
// to float would put its rounding, about 1e-7 of the gap, into the bond force at every step of a
// pair at rest, a drift without bound. The other fields are rounded once per step, to 6e-8 of their
// size (a direction to 6e-8 rad; the history rotation carries a stored vector into the new tangent
// plane exactly, so that does not build up). Generated from the descriptors: a field added to a
// part is carried here without a line.
//
//   using Compact = thmc::CompactState<Model::State>;
//   unsigned char record[Compact::bytes()];       // or Compact::bytes() / 8 doubles
//   Compact::pack(state, record);  state = Compact::unpack(record);
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "thmc/describe.hpp"

// The walks of pack and unpack inlined whole, so that each field's place and precision are
// constants (they run per contact and step).
#if defined(__GNUC__) || defined(__clang__)
#define THMC_FLATTEN __attribute__((flatten))
#else
#define THMC_FLATTEN
#endif

namespace thmc {

template <class State>
struct CompactState {
  /// Whether a real field keeps double precision in the record (the lengths: see above).
  static constexpr bool keeps_precision(const FieldInfo& f) noexcept { return detail::same_text(f.unit, "m"); }

  /// Bytes of a record: the fields packed, rounded up to a multiple of 8 (hosts that store records
  /// in doubles take bytes() / 8 of them).
  static std::size_t bytes() noexcept {
    static const std::size_t n = (walk_size() + 7) / 8 * 8;
    return n;
  }

  /// The record's layout: the state's (state_layout_fingerprint) and each field's size in the
  /// record. A host that stores records writes it and refuses a file whose fingerprint differs.
  static std::uint64_t fingerprint() noexcept {
    Fnv1a64 h;
    h.add(state_layout_fingerprint<State>());
    h.add(bytes());
    const State s{};
    for_each_field(s, [&](const FieldInfo& f, const auto& v) { h.add(field_bytes(f, v)); });
    return h.value;
  }

  /// Offset of the field `name` in a record (the first byte of its value), or -1 if there is none.
  static std::ptrdiff_t offset(const char* name) noexcept {
    std::ptrdiff_t found = -1;
    std::size_t at = 0;
    const State s{};
    for_each_field(s, [&](const FieldInfo& f, const auto& v) {
      if (found < 0 && detail::same_text(f.name, name)) found = static_cast<std::ptrdiff_t>(at);
      at += field_bytes(f, v);
    });
    return found;
  }

  /// Writes the record of `s` into bytes() bytes at `record` (the padding zeroed).
  THMC_FLATTEN static void pack(const State& s, void* record) noexcept {
    auto* out = static_cast<unsigned char*>(record);
    std::size_t at = 0;
    for_each_field(s, [&](const FieldInfo& f, const auto& v) {
      using T = std::decay_t<decltype(v)>;
      if constexpr (std::is_floating_point_v<T>) {
        put(f, v, out, at);
      } else if constexpr (std::is_integral_v<T> || std::is_enum_v<T>) {
        std::memcpy(out + at, &v, sizeof v);
        at += sizeof v;
      } else {  // Vec3<Real>
        put(f, v.x, out, at);
        put(f, v.y, out, at);
        put(f, v.z, out, at);
      }
    });
    for (; at % 8 != 0; ++at) out[at] = 0;  // the padding to bytes()
  }

  /// The state a record holds.
  THMC_FLATTEN static State unpack(const void* record) noexcept {
    const auto* in = static_cast<const unsigned char*>(record);
    State s{};
    std::size_t at = 0;
    for_each_field(s, [&](const FieldInfo& f, auto& v) {
      using T = std::decay_t<decltype(v)>;
      if constexpr (std::is_floating_point_v<T>) {
        get(f, v, in, at);
      } else if constexpr (std::is_integral_v<T> || std::is_enum_v<T>) {
        std::memcpy(&v, in + at, sizeof v);
        at += sizeof v;
      } else {
        get(f, v.x, in, at);
        get(f, v.y, in, at);
        get(f, v.z, in, at);
      }
    });
    return s;
  }

 private:
  template <class T>
  static std::size_t field_bytes(const FieldInfo& f, const T& v) noexcept {
    if constexpr (std::is_floating_point_v<T>) return keeps_precision(f) ? sizeof(double) : sizeof(float);
    else if constexpr (std::is_integral_v<T> || std::is_enum_v<T>) return sizeof v;
    else return 3 * field_bytes(f, v.x);
  }
  static std::size_t walk_size() noexcept {
    std::size_t at = 0;
    const State s{};
    for_each_field(s, [&](const FieldInfo& f, const auto& v) { at += field_bytes(f, v); });
    return at;
  }
  template <class Real>
  static void put(const FieldInfo& f, Real v, unsigned char* out, std::size_t& at) noexcept {
    if (keeps_precision(f)) {
      const double d = static_cast<double>(v);
      std::memcpy(out + at, &d, sizeof d);
      at += sizeof d;
    } else {
      const float x = static_cast<float>(v);
      std::memcpy(out + at, &x, sizeof x);
      at += sizeof x;
    }
  }
  template <class Real>
  static void get(const FieldInfo& f, Real& v, const unsigned char* in, std::size_t& at) noexcept {
    if (keeps_precision(f)) {
      double d;
      std::memcpy(&d, in + at, sizeof d);
      v = static_cast<Real>(d);
      at += sizeof d;
    } else {
      float x;
      std::memcpy(&x, in + at, sizeof x);
      v = static_cast<Real>(x);
      at += sizeof x;
    }
  }
};

}  // namespace thmc
