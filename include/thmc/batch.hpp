// thmc: the contact law for a block of W contacts at once (structure of arrays, one contact per
// vector lane). It is not a second copy of the law: the law's parts are written once over a lane
// type (thmc/math/lane.hpp), and a block runs the same ContactLaw::advance with L a SIMD pack, so
// each lane is the scalar law's arithmetic in the scalar law's order. Without floating-point
// contraction (-ffp-contract=off on FMA targets, CMake option THMC_NO_FP_CONTRACT) a lane is bit
// for bit the scalar result (tests/batch/batch_test.cpp). Every composition has a batch: linear
// and Hertz-Mindlin grains, with or without the bond, rolling, twisting, environment updates.
//
//   using Batch = thmc::batch::ContactBatch<double, thmc::feature::full>;   // W = Batch::width
//   // any composition: thmc::batch::LawBatch<thmc::ContactLaw<...>> (or <Model, Abi>)
//   Batch::StateBlock s;  Batch::KinematicsBlock k;  Batch::ForcesBlock f;
//   Batch::load(s, k, states, kinematics, count);      // AoS -> SoA, count <= W (the rest padded)
//   std::uint64_t broke = Batch::update(params, s, k, dt, step_index, f);   // lanes whose bond broke
//   Batch::store(s, states, count);  Batch::store(f, forces, count);       // SoA -> AoS
//   // or over a whole array, in blocks of W and a masked remainder:
//   Batch::update(params, states, kinematics, n, dt, step_index, forces);
//
// The blocks are the law's own structs over the pack (State over V, PairKinematics<V>,
// ContactForces<V>), and the AoS <-> SoA transfers are walks over their field descriptions
// (for_each_field_of), so a field added to a part is carried by the batch without a line here.
// The law's branches are lane masks, and a block whose lanes agree takes the branch whole
// (touching or apart, bond intact, breaking, at a cap, first step, coincident centres, reversed
// normal); the rare per-lane work (std::sin of a spin angle above 1e-3 rad, eq. 5's mode of a
// bond that breaks) runs lane by lane. dt and step_index are common to the block (one host step).
// The vector library is named only in thmc/batch/simd.hpp (std::experimental::simd; why there).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <utility>

#include "thmc/batch/simd.hpp"
#include "thmc/law.hpp"

namespace thmc {
namespace batch {

/// The law `Law` (a ContactLaw or ContactModel) on blocks of W = simd::width<Real, Abi> contacts.
/// Abi: simd::native_abi<Real> (default), simd::fixed_abi<Real, N> or simd::scalar_abi.
template <class Law, class Abi = simd::native_abi<typename Law::real_type>>
struct LawBatch {
  using Model = Law;
  using Real = typename Law::real_type;
  using State = typename Law::State;
  using Forces = typename Law::Forces;  ///< ContactForces<Real> (with the step's energy under the energy budget)
  using Parameters = typename Law::Parameters;
  static constexpr bool has_rolling = Law::has_rolling;
  static constexpr bool has_twisting = Law::has_twisting;
  static constexpr bool has_bond = Law::has_bond;
  static constexpr bool has_environment_updates = Law::has_environment_updates;
  static constexpr bool has_damping = Law::has_damping;
  static constexpr std::size_t width = simd::width<Real, Abi>;
  static_assert(width <= 64, "thmc::batch::LawBatch: at most 64 lanes (breakage lane bits)");
  using V = simd::pack<Real, Abi>;  ///< one Real per lane

  /// The per-contact states of W contacts, field by field (the law's State over V).
  using StateBlock = typename Law::template StateOf<V>;
  /// The PairKinematics of W contacts.
  using KinematicsBlock = PairKinematics<V>;
  /// The Forces of W contacts.
  using ForcesBlock = typename Law::template ForcesOf<V>;

  // ---- AoS <-> SoA, walks over the field descriptions -----------------------------------------
  static void set_lane(StateBlock& b, std::size_t l, const State& s) noexcept { for_each_field_of(Put{l}, b, s); }
  static void set_lane(KinematicsBlock& b, std::size_t l, const PairKinematics<Real>& k) noexcept {
    for_each_field_of(Put{l}, b, k);
  }
  static State get_lane(const StateBlock& b, std::size_t l) noexcept {
    State s{};
    for_each_field_of(Get{l}, b, s);
    return s;
  }
  static Forces get_lane(const ForcesBlock& b, std::size_t l) noexcept {
    Forces f{};
    for_each_field_of(Get{l}, b, f);
    return f;
  }

  /// Loads count (1..W) contacts into the blocks; lanes count..W-1 repeat contact 0 (their
  /// results are computed and never stored: the masked remainder of an array). Each field is
  /// gathered into a vector and stored whole (no narrow stores read back by wide loads).
  static void load(StateBlock& s, KinematicsBlock& k, const State* states, const PairKinematics<Real>* kinematics,
                   std::size_t count) noexcept {
    load(s, states, count);
    gather(k, kinematics, count, std::make_index_sequence<width>{});
  }
  /// Loads the states alone (count of them, 1..W; the rest padded with contact 0).
  static void load(StateBlock& s, const State* states, std::size_t count) noexcept {
    gather(s, states, count, std::make_index_sequence<width>{});
  }
  /// Writes lanes 0..count-1 back.
  static void store(const StateBlock& s, State* states, std::size_t count) noexcept {
    for (std::size_t l = 0; l < count; ++l) states[l] = get_lane(s, l);
  }
  static void store(const ForcesBlock& f, Forces* forces, std::size_t count) noexcept {
    for (std::size_t l = 0; l < count; ++l) forces[l] = get_lane(f, l);
  }

  /// Law::update for n contacts of an AoS array, in blocks of W and a masked remainder (with
  /// damping, `masses` holds each pair's masses).
  static void update(const Parameters& params, State* states, const PairKinematics<Real>* kinematics, std::size_t n,
                     Real dt, std::int64_t step_index, Forces* forces,
                     const PairMass<Real>* masses = nullptr) noexcept {
    THMC_ASSERT(!has_damping || masses);
    StateBlock s;
    KinematicsBlock k;
    ForcesBlock f;
    for (std::size_t first = 0; first < n; first += width) {
      const std::size_t count = std::min(width, n - first);
      load(s, k, states + first, kinematics + first, count);
      V mass(Real(0));
      if constexpr (has_damping)
        mass = V([&](auto l) { return Law::effective_mass(masses[first + (l < count ? std::size_t(l) : 0)]); });
      update(params, s, k, mass, dt, step_index, f);
      store(s, states + first, count);
      store(f, forces + first, count);
    }
  }

  // ---- the step: the law's own, over the lanes ------------------------------------------------
  /// Law::update on every lane: the state block is advanced in place, the forces block written.
  /// Returns the lanes whose bond broke in this step (bit l for lane l).
  static std::uint64_t update(const Parameters& params, StateBlock& s, const KinematicsBlock& k, Real dt,
                              std::int64_t step_index, ForcesBlock& out) noexcept {
    static_assert(!has_damping, "thmc::batch::LawBatch: a law with damping needs the pairs' effective masses");
    return update(params, s, k, V(Real(0)), dt, step_index, out);
  }
  /// The same with each lane's effective mass m* (kg), which the damping part needs.
  static std::uint64_t update(const Parameters& params, StateBlock& s, const KinematicsBlock& k,
                              const V& effective_mass, Real dt, std::int64_t step_index, ForcesBlock& out) noexcept {
    simd::mask<Real, Abi> broke(false);
    Law::template advance<V>(params, s, contact_frame(k, s.normal), k.radius_i, k.radius_j, V(dt), step_index, s, out,
                             effective_mass, &broke);
    return simd::bits(broke);
  }

  /// Law::update_environment on every lane (feature::environment_updates).
  static void update_environment(StateBlock& s, const typename Law::bond_part::Environment& hydrate) noexcept {
    Law::template follow_environment<V>(s, hydrate);
  }

  /// The spheres' arrays of a host (indexed by the contacts' sphere indices); the masses only
  /// for a law with damping.
  struct Spheres {
    const Vec3<Real>* position;
    const Vec3<Real>* velocity;
    const Vec3<Real>* angular_velocity;
    const Real* radius;
    const Real* mass = nullptr;
  };
  /// The same arrays as x, y, z interleaved Reals (sphere k at [3k, 3k+2]): LAMMPS's atom->x[0],
  /// atom->v[0], atom->omega[0].
  struct InterleavedSpheres {
    const Real* position;
    const Real* velocity;
    const Real* angular_velocity;
    const Real* radius;
    const Real* mass = nullptr;
  };
  /// The same step with the kinematics gathered straight from the spheres' arrays into the
  /// vector lanes: contact l of the block (l < count, 1 <= count <= W) is the pair i[l], j[l];
  /// lanes count..W-1 repeat contact 0 (the state block's lanes there are padding). A sphere may
  /// appear in several lanes (the arrays are only read).
  template <class SphereArrays>
  static std::uint64_t update(const Parameters& params, StateBlock& s, const SphereArrays& spheres,
                              const std::uint32_t* i, const std::uint32_t* j, std::size_t count, Real dt,
                              std::int64_t step_index, ForcesBlock& out) noexcept {
    THMC_ASSERT(count >= 1 && count <= width);
    const auto gather3 = [&](const auto* a, const std::uint32_t* index) {
      const auto at = [&](std::size_t l, int c) { return component(a, index[l < count ? l : 0], c); };
      return Vec3<V>{V([&](auto l) { return at(l, 0); }), V([&](auto l) { return at(l, 1); }),
                     V([&](auto l) { return at(l, 2); })};
    };
    const KinematicsBlock kin{gather3(spheres.position, i),
                              gather3(spheres.position, j),
                              gather3(spheres.velocity, i),
                              gather3(spheres.velocity, j),
                              gather3(spheres.angular_velocity, i),
                              gather3(spheres.angular_velocity, j),
                              V([&](auto l) { return spheres.radius[i[l < count ? std::size_t(l) : 0]]; }),
                              V([&](auto l) { return spheres.radius[j[l < count ? std::size_t(l) : 0]]; })};
    V mass(Real(0));
    if constexpr (has_damping) {
      THMC_ASSERT(spheres.mass);
      mass = V([&](auto l) {
        const std::size_t c = l < count ? std::size_t(l) : 0;
        return Law::effective_mass(PairMass<Real>{spheres.mass[i[c]], spheres.mass[j[c]]});
      });
    }
    return update(params, s, kin, mass, dt, step_index, out);
  }

 private:
  // Field visitors of the transfers: a Real field is a V in the block, a Vec3<Real> a Vec3<V>,
  // an integer or enum field a std::array of W codes (lane::code_t).
  struct Put {
    std::size_t l;
    void operator()(const FieldInfo&, V& to, const Real& v) const noexcept { to[l] = v; }
    void operator()(const FieldInfo&, Vec3<V>& to, const Vec3<Real>& v) const noexcept {
      to.x[l] = v.x;
      to.y[l] = v.y;
      to.z[l] = v.z;
    }
    template <class T>
    void operator()(const FieldInfo&, std::array<T, width>& to, const T& v) const noexcept { to[l] = v; }
  };
  struct Get {
    std::size_t l;
    void operator()(const FieldInfo&, const V& from, Real& v) const noexcept { v = from[l]; }
    void operator()(const FieldInfo&, const Vec3<V>& from, Vec3<Real>& v) const noexcept {
      v = {from.x[l], from.y[l], from.z[l]};
    }
    template <class T>
    void operator()(const FieldInfo&, const std::array<T, width>& from, T& v) const noexcept { v = from[l]; }
  };
  // Lane l of a field = the field of the l-th state (a compile-time pick: each lane is read
  // from its state straight into the vector being built).
  struct Gather {
    template <class... T>
    void operator()(const FieldInfo&, V& to, const T&... v) const noexcept {
      to = V([&](auto l) { return std::get<decltype(l)::value>(std::tie(v...)); });
    }
    template <class... T>
    void operator()(const FieldInfo&, Vec3<V>& to, const T&... v) const noexcept {
      to.x = V([&](auto l) { return std::get<decltype(l)::value>(std::tie(v...)).x; });
      to.y = V([&](auto l) { return std::get<decltype(l)::value>(std::tie(v...)).y; });
      to.z = V([&](auto l) { return std::get<decltype(l)::value>(std::tie(v...)).z; });
    }
    template <class T, class... U>
    void operator()(const FieldInfo&, std::array<T, width>& to, const U&... v) const noexcept {
      to = {v...};
    }
  };
  template <class Block, class Item, std::size_t... L>
  static void gather(Block& to, const Item* from, std::size_t count, std::index_sequence<L...>) noexcept {
    THMC_ASSERT(count >= 1 && count <= width);
    for_each_field_of(Gather{}, to, from[L < count ? L : 0]...);
  }
  static Real component(const Vec3<Real>* a, std::size_t k, int c) noexcept {
    return c == 0 ? a[k].x : c == 1 ? a[k].y : a[k].z;
  }
  static Real component(const Real* a, std::size_t k, int c) noexcept { return a[3 * k + std::size_t(c)]; }
};

/// The batch of ContactModel<Real, Features, ParticleTemplate> (Table 2 law by default).
template <class Real, unsigned Features = feature::full, class Abi = simd::native_abi<Real>,
          template <class, bool, bool> class ParticleTemplate = LinearParticle>
using ContactBatch = LawBatch<ContactModel<Real, Features, ParticleTemplate>, Abi>;

/// The batch for a neighbour-list host: the host walks its list as it would for the scalar law
/// and hands each contact that needs the law (touching, bonded, or with history to clear) to add();
/// every W contacts are stepped together, and the sink is called for each of them, in the order
/// they were added, with the contact's new state and forces:
///
///   thmc::batch::PairBatcher<double, thmc::feature::full> batcher(spheres, dt, step_index);
///   auto sink = [&](const auto& c, const State& state, const thmc::ContactForces<double>& f, bool broke) {
///     slot(c.tag) = state;  force[c.i] += f.force_i;  force[c.j] -= f.force_i;  ...
///   };
///   for (each listed pair (i, j) with state slot k) batcher.add(params, i, j, slot(k), k, sink);
///   batcher.flush(sink);                                   // the remainder, in masked lanes
///
/// The sink scatters: it runs lane by lane, so a sphere that is in several contacts of one batch
/// (the usual case in a neighbour list) gets each contribution in turn, and the host's sums come
/// out in the order of the scalar loop. Each contact's result is the scalar law's to the bit
/// where the host compiles without floating-point contraction (-ffp-contract=off with FMA
/// targets), so a host's whole run is then unchanged by switching to the batch.
///
/// States are copied in at add(), field by field into the block's lanes, so the host's slot still
/// holds the old state until the sink writes the new one (for thmc::bond_event). Contacts of one batch share dt and step_index, and a batch runs with one
/// Parameters object: add() with other parameters than the pending contacts' runs those first.
template <class BatchType, class SphereArrays = typename BatchType::Spheres>
class LawPairBatcher {
 public:
  using Batch = BatchType;
  using Real = typename Batch::Real;
  using State = typename Batch::State;
  using Parameters = typename Batch::Parameters;
  static constexpr std::size_t width = Batch::width;

  /// A contact as the sink sees it: the spheres and the host's tag (its slot index, say).
  struct Contact {
    std::uint32_t i, j;
    std::size_t tag;
  };

  LawPairBatcher(const SphereArrays& spheres, Real dt, std::int64_t step_index) noexcept
      : spheres_(spheres), dt_(dt), step_index_(step_index) {}

  /// Queues contact (i, j) with its state before this step; runs the batch when it is full.
  template <class Sink>
  void add(const Parameters& params, std::uint32_t i, std::uint32_t j, const State& state, std::size_t tag,
           Sink&& sink) {
    if (count_ > 0 && params_ != &params) flush(sink);
    params_ = &params;
    Batch::set_lane(states_, count_, state);  // straight into the block's lanes: no staging copy
    i_[count_] = i;
    j_[count_] = j;
    tag_[count_] = tag;
    if (++count_ == width) flush(sink);
  }
  /// The parameters are kept by address until the batch runs: a temporary (such as the full
  /// ContactParameters converted for a bond-free law) would dangle, and is refused. Convert once,
  /// into a Parameters object that outlives the batch.
  template <class Sink>
  void add(const Parameters&& params, std::uint32_t i, std::uint32_t j, const State& state, std::size_t tag,
           Sink&& sink) = delete;

  /// Runs the queued contacts (fewer than W: the other lanes are padding, computed and dropped).
  template <class Sink>
  void flush(Sink&& sink) {
    if (count_ == 0) return;
    if (count_ < width) {  // the remainder: padding lanes repeat contact 0 (valid values, results dropped)
      const State first = Batch::get_lane(states_, 0);
      for (std::size_t l = count_; l < width; ++l) Batch::set_lane(states_, l, first);
    }
    const std::uint64_t broke = Batch::update(*params_, states_, spheres_, i_, j_, count_, dt_, step_index_, forces_);
    const std::size_t count = count_;
    count_ = 0;  // (the sink must not add(): the lanes it reads are this batch's)
    for (std::size_t l = 0; l < count; ++l) {
      const State state = Batch::get_lane(states_, l);
      const typename Batch::Forces forces = Batch::get_lane(forces_, l);
      sink(Contact{i_[l], j_[l], tag_[l]}, state, forces, ((broke >> l) & 1u) != 0);
    }
  }

  /// Contacts queued and not yet run.
  std::size_t pending() const noexcept { return count_; }

 private:
  SphereArrays spheres_;
  Real dt_;
  std::int64_t step_index_;
  const Parameters* params_ = nullptr;
  std::size_t count_ = 0;
  std::uint32_t i_[width] = {};
  std::uint32_t j_[width] = {};
  std::size_t tag_[width] = {};
  typename Batch::StateBlock states_;
  typename Batch::ForcesBlock forces_;
};

/// The PairBatcher of ContactModel<Real, Features> (LawPairBatcher<LawBatch<...>> for any law).
template <class Real, unsigned Features = feature::full, class Abi = simd::native_abi<Real>,
          class SphereArrays = typename ContactBatch<Real, Features, Abi>::Spheres>
using PairBatcher = LawPairBatcher<ContactBatch<Real, Features, Abi>, SphereArrays>;

}  // namespace batch
}  // namespace thmc
