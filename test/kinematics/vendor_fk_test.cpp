// FK of the project's robot models against the UR10 DH model and the vendors' URDFs.
#include <gtest/gtest.h>

#include <random>

#include "lc3sim/kinematics/chain.h"
#include "lc3sim/scenario/robot_library.h"
#include "lc3sim/urdf/urdf.h"
#include "support/test_paths.h"

namespace lc3sim::kinematics {
namespace {

constexpr int kConfigurations = 1000;
constexpr double kTolerance = 1e-9;  // [m] and [rad]

// Standard DH of the UR10 (robots/ur10): T = Π Rz(θᵢ) Tz(dᵢ) Tx(aᵢ) Rx(αᵢ), with base_link
// rotated π about z from the DH base frame; tool0 is DH frame 6.
Eigen::Isometry3d Ur10DhForwardKinematics(const Eigen::VectorXd& q) {
  const double d[6] = {0.1273, 0, 0, 0.163941, 0.1157, 0.0922};
  const double a[6] = {0, -0.612, -0.5723, 0, 0, 0};
  const double alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  Eigen::Isometry3d T(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()));
  for (int i = 0; i < 6; ++i) {
    T = T * Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ()) *
        Eigen::Translation3d(a[i], 0, d[i]) * Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX());
  }
  return T;
}

struct PoseDifference {
  double position = 0.0;  // [m]
  double rotation = 0.0;  // [rad]
  void Add(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    position = std::max(position, (a.translation() - b.translation()).norm());
    rotation = std::max(rotation, Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle());
  }
};

Eigen::VectorXd RandomConfiguration(const JointLimits& limits, std::mt19937_64& rng) {
  Eigen::VectorXd q(limits.size());
  for (int i = 0; i < q.size(); ++i) {
    std::uniform_real_distribution<double> u(std::max(limits.q_min[i], -2 * M_PI),
                                             std::min(limits.q_max[i], 2 * M_PI));
    q[i] = u(rng);
  }
  return q;
}

TEST(VendorFkTest, Ur10EqualsDhModel) {
  const scenario::LoadedChain ours = scenario::LoadChain("ur10", "base_link", "tool0");
  ASSERT_EQ(ours.chain.dof(), 6);
  std::mt19937_64 rng(11);
  ChainData data(ours.chain);
  PoseDifference difference;
  for (int k = 0; k < kConfigurations; ++k) {
    const Eigen::VectorXd q = RandomConfiguration(ours.limits, rng);
    ForwardKinematics(ours.chain, q, data);
    difference.Add(data.X_BT, Ur10DhForwardKinematics(q));
  }
  EXPECT_LE(difference.position, kTolerance);
  EXPECT_LE(difference.rotation, kTolerance);
  RecordProperty("max_position_error_m", std::to_string(difference.position));
}

void ExpectSameFk(const std::string& vendor_urdf, const std::string& robot, const std::string& base,
                  const std::string& tip) {
  const scenario::LoadedChain ours = scenario::LoadChain(robot, base, tip);
  const RobotModel vendor_model = urdf::LoadUrdf(vendor_urdf);
  const ChainModel vendor = MakeChain(vendor_model, base, tip);
  ASSERT_EQ(ours.chain.dof(), vendor.dof());
  for (int i = 0; i < vendor.dof(); ++i) {
    EXPECT_EQ(ours.chain.joints()[i].name, vendor.joints()[i].name);
    EXPECT_NEAR(ours.chain.joints()[i].lower, vendor.joints()[i].lower, 1e-9);
    EXPECT_NEAR(ours.chain.joints()[i].upper, vendor.joints()[i].upper, 1e-9);
    EXPECT_NEAR(ours.chain.joints()[i].velocity, vendor.joints()[i].velocity, 1e-9);
  }
  std::mt19937_64 rng(13);
  ChainData our_data(ours.chain), vendor_data(vendor);
  PoseDifference difference;
  for (int k = 0; k < kConfigurations; ++k) {
    const Eigen::VectorXd q = RandomConfiguration(ours.limits, rng);
    ForwardKinematics(ours.chain, q, our_data);
    ForwardKinematics(vendor, q, vendor_data);
    difference.Add(our_data.X_BT, vendor_data.X_BT);
  }
  EXPECT_LE(difference.position, kTolerance) << robot << " " << base << " → " << tip;
  EXPECT_LE(difference.rotation, kTolerance) << robot << " " << base << " → " << tip;
}

TEST(VendorFkTest, Ur10EqualsVendorUrdf) {
  LC3SIM_REQUIRE_SHARED();
  ExpectSameFk(test::VendorUr10Urdf(), "ur10", "base_link", "tool0");
}

TEST(VendorFkTest, BaxterRightArmEqualsVendorUrdf) {
  LC3SIM_REQUIRE_SHARED();
  ExpectSameFk(test::VendorBaxterUrdf(), "baxter", "base", "right_hand");
}

TEST(VendorFkTest, BaxterLeftArmEqualsVendorUrdf) {
  LC3SIM_REQUIRE_SHARED();
  ExpectSameFk(test::VendorBaxterUrdf(), "baxter", "base", "left_hand");
}

}  // namespace
}  // namespace lc3sim::kinematics
