#include <thmc/bond/law.hpp>
#include <thmc/eigen.hpp>

#include <gtest/gtest.h>

namespace {

TEST(EigenInterop, RoundTripAndKinematicsFromEigen) {
  const Eigen::Vector3d a(1.5, -2.0, 3.25);
  const thmc::Vec3<double> v = thmc::from_eigen(a);
  EXPECT_EQ(thmc::to_eigen(v), a);
  // The same contact through Eigen inputs and through Vec3 inputs gives identical forces.
  const Eigen::Vector3d xi(0, 0, 0), xj(1.9e-4, 0, 0), vi(0.01, 0, 0), z(0, 0, 0), wi(0, 0, 5);
  const auto k = thmc::pair_kinematics<double>(xi, xj, vi, z, wi, z, 1e-4, 1e-4);
  const thmc::PairKinematics<double> direct{{0, 0, 0}, {1.9e-4, 0, 0}, {0.01, 0, 0}, {}, {0, 0, 5}, {}, 1e-4, 1e-4};
  using M = thmc::ContactModel<double, thmc::feature::particle_only>;
  const auto a1 = M::step({}, M::State{}, k, 1e-8, 0), a2 = M::step({}, M::State{}, direct, 1e-8, 0);
  EXPECT_EQ(thmc::to_eigen(a1.forces.force_i), thmc::to_eigen(a2.forces.force_i));
  EXPECT_EQ(thmc::to_eigen(a1.forces.torque_i), thmc::to_eigen(a2.forces.torque_i));
}

}  // namespace
