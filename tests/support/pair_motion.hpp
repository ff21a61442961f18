// Test helpers: drive one contact with prescribed kinematics, or integrate a free pair.
#pragma once

#include <thmc/bond/law.hpp>

#include <cmath>

namespace thmc_test {

using V = thmc::Vec3<double>;

/// Rotation matrix applied to a vector: about unit axis a by angle t (Rodrigues).
inline V rotate(const V& v, const V& a, double t) { return thmc::rotate_about(v, a, t); }

/// Kinematics of a pair of radii r_i, r_j, i at the origin, j along `normal` at centre distance d.
inline thmc::PairKinematics<double> pair_at(double ri, double rj, double d, V normal = {1, 0, 0}) {
  thmc::PairKinematics<double> k{};
  k.position_i = {0, 0, 0};
  k.position_j = normal * d;
  k.radius_i = ri;
  k.radius_j = rj;
  return k;
}

/// A host's drift between two calls: x_n = x_(n-1) + v_(n-1/2) dt for both spheres. The bond's
/// normal spring follows the positions, so a test that loads a contact through its velocities
/// moves the spheres with them, the way a host does.
inline void drift(thmc::PairKinematics<double>& k, double dt) {
  k.position_i += k.velocity_i * dt;
  k.position_j += k.velocity_j * dt;
}

/// A hand-made bond, numbers of the order of a 0.1 mm hydrate bond (independent of the
/// property-building code, so the law is tested on its own).
inline thmc::BondProperties<double> test_bond(double kn = 2e5, double kr = 1e-4, double rnt = 0.2,
                                              double rnc = 10.0, double rb = 9e-5) {
  return {kn, kr, rnt, rnc, rb};
}

}  // namespace thmc_test
