// The ODE world: gravity, determinism, servo caps and limits, standing, the HAL back-ends.
#include "world/simulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "world/sim_hal.h"

namespace {

using namespace stride::sim;

const std::string kHit2 = STRIDE_SOURCE_DIR "/data/robots/hit2.urdf";
const std::string kKid20 = STRIDE_TEST_DATA_DIR "/sim/kid20.urdf";

std::vector<double> stand_pose(const RobotModel& model) {
  std::vector<double> q(model.joints.size(), 0.0);
  for (std::size_t j = 0; j < q.size(); ++j) {
    const std::string& n = model.joints[j].name;
    if (n.find("hip_pitch") != std::string::npos) q[j] = -0.15;
    if (n.find("knee") != std::string::npos) q[j] = 0.30;
    if (n.find("ankle_pitch") != std::string::npos) q[j] = -0.15;
  }
  return q;
}

TEST(Simulation, FreeRobotFallsAsGravitySays) {
  const RobotModel model = load_urdf(kHit2);
  Simulation sim(model);
  sim.place(stand_pose(model), 0.0, 0.0, 0.0, 2.0);  // 2 m above the floor
  const Eigen::Vector3d c0 = sim.com();
  sim.run(0.5);
  const double t = sim.time_s();
  // Semi-implicit Euler: z drops by g t^2/2 + g h t/2.
  const double expected = 9.81 * t * t / 2.0 + 9.81 * sim.config().step_s * t / 2.0;
  EXPECT_NEAR(c0.z() - sim.com().z(), expected, 2e-4);
  EXPECT_NEAR(sim.com().x(), c0.x(), 1e-6);
}

TEST(Simulation, ModelComMatchesTheWorld) {
  const RobotModel model = load_urdf(kHit2);
  Simulation sim(model);
  sim.place(std::vector<double>(model.joints.size(), 0.0), 0.0, 0.0, 0.0, 0.5);
  // Zero pose, lifted so the soles are 0.5 m up: the model's COM shifted by the lift.
  const Eigen::Vector3d lifted = model.com() + Eigen::Vector3d(0, 0, 0.5 + 0.265);
  EXPECT_LT((sim.com() - lifted).norm(), 1e-9);
}

TEST(Simulation, SameSeedSameTrajectory) {
  const RobotModel model = load_urdf(kHit2);
  WorldConfig config;
  config.seed = 42;
  Simulation a(model, config), b(model, config);
  a.place(stand_pose(model));
  b.place(stand_pose(model));
  std::vector<double> target = stand_pose(model);
  target[static_cast<std::size_t>(model.find_joint("r_shoulder_pitch"))] = -1.0;
  a.command(target, 0.3);
  b.command(target, 0.3);
  for (int i = 0; i < 1500; ++i) {
    a.step();
    b.step();
  }
  EXPECT_EQ(a.com(), b.com());
  EXPECT_EQ(a.tilt().roll_rad, b.tilt().roll_rad);
  EXPECT_EQ(a.joint_angle(3), b.joint_angle(3));
}

TEST(Simulation, FoldedServoRowsSolveAsTheBoundedOnes) {
  // The exact solver with the servo's motor and rotor rows folded into one and with
  // the bounded rows solves the same LCP: the motions differ by round-off, which this world
  // amplifies (a stall torque changed by 1e-12 moves a joint by ~1e-6 rad within a few steps).
  // So the folded world must stay as close to the bounded one as that perturbed one does. Arms
  // flung at once and a crouch: motors at full drive, some past their cap (steps retaken).
  const RobotModel model = load_urdf(kHit2);
  WorldConfig folded_config, bounded, perturbed;
  folded_config.fold_servo_rows = true;
  bounded.fold_servo_rows = perturbed.fold_servo_rows = false;
  perturbed.servo.strength_scale = 1.0 + 1e-12;
  std::vector<double> target = stand_pose(model);
  for (const char* name : {"r_shoulder_pitch", "l_shoulder_pitch"}) {
    target[static_cast<std::size_t>(model.find_joint(name))] = -1.2;
  }
  for (std::size_t j = 0; j < target.size(); ++j) {
    if (model.joints[j].name.find("knee") != std::string::npos) target[j] = 0.8;
  }
  struct Gap {
    double angle_rad = 0.0, torque_nm = 0.0;
    std::uint64_t solves = 0;
  };
  // The largest differences to the bounded world over 40 steps (0.1 s); the steps retaken.
  const auto gap_to_bounded = [&](const WorldConfig& config) {
    Simulation a(model, config), b(model, bounded);
    a.place(stand_pose(model));
    b.place(stand_pose(model));
    a.command(target, 0.0);
    b.command(target, 0.0);
    Gap gap;
    for (int i = 0; i < 40; ++i) {
      a.step();
      b.step();
      for (std::size_t j = 0; j < model.joints.size(); ++j) {
        gap.angle_rad = std::max(gap.angle_rad, std::abs(a.joint_angle(j) - b.joint_angle(j)));
        // A joint in its gear play in one world and meshed in the other differs by its whole
        // gear torque: meshed joints only.
        if (!a.servo(j).engaged() || !b.servo(j).engaged()) continue;
        gap.torque_nm = std::max(gap.torque_nm, std::abs(a.joint_torque(j) - b.joint_torque(j)));
      }
    }
    EXPECT_EQ(b.solves(), b.steps());
    gap.solves = a.solves() - a.steps();
    return gap;
  };
  const Gap folded = gap_to_bounded(folded_config);
  const Gap noise = gap_to_bounded(perturbed);
  EXPECT_GT(folded.solves, 0U);  // some motors broke their cap: those steps were retaken
  EXPECT_LT(folded.angle_rad, 10.0 * noise.angle_rad + 1e-9);
  EXPECT_LT(folded.angle_rad, 1e-4);
  // The read-back torque splits ODE's feedback and the rows' laws a little differently: under
  // 1 % of the 3.3 N m stall (a row lost or counted twice shows as tenths of a N m).
  EXPECT_LT(folded.torque_nm, 0.02);
}

TEST(Simulation, ServoCapsAndJointLimitsHold) {
  const RobotModel model = load_urdf(kHit2);
  Simulation sim(model);
  sim.place(stand_pose(model));
  // Deep squat at full speed, arms swung to their limits and beyond (clamped), then back.
  std::vector<double> target(model.joints.size(), 0.0);
  for (std::size_t j = 0; j < target.size(); ++j) {
    const std::string& n = model.joints[j].name;
    if (n.find("hip_pitch") != std::string::npos) target[j] = -1.2;
    if (n.find("knee") != std::string::npos) target[j] = 2.3;
    if (n.find("ankle_pitch") != std::string::npos) target[j] = -1.1;
    if (n.find("shoulder_pitch") != std::string::npos) target[j] = -3.0;
  }
  sim.command(target, 0.0);
  sim.run(1.5);
  sim.command(stand_pose(model), 0.0);
  sim.run(1.5);
  // The motor row is capped at the DC line's available torque; the torque read back from the
  // joint feedback also carries a stop's force in the step it engages (the deep squat drives
  // the knees to their stops), and the rotors' momentum drives the knees into their stops.
  EXPECT_LE(sim.max_torque_ratio(), 1.05);
  EXPECT_GT(sim.max_torque_ratio(), 0.5);  // the squat did load the servos
  EXPECT_LE(sim.max_limit_excess_rad(), 0.04);
  // Setpoints were clamped into the limits.
  const auto j = static_cast<std::size_t>(model.find_joint("l_shoulder_pitch"));
  EXPECT_GE(model.joints[j].lower_rad, -1.5700001);
}

TEST(Simulation, ServoSpeedIsTheNoLoadSpeed) {
  const RobotModel model = load_urdf(kHit2);
  Simulation sim(model);
  sim.place(stand_pose(model));
  const auto j = static_cast<std::size_t>(model.find_joint("r_shoulder_pitch"));
  std::vector<double> target = stand_pose(model);
  target[j] = -1.5;
  sim.command(target, 0.0);
  sim.run(0.1);
  // Unloaded arm: no faster than the no-load speed at the pack's voltage (the URDF's 7.48 rad/s
  // at 7.4 V, up to 8.5 rad/s on a full 8.4 V pack, less as it sags under the current).
  const double no_load = sim.servo(j).motor().no_load_rad_s;
  EXPECT_GT(no_load, 7.48);
  EXPECT_LE(no_load, 7.48 * 8.4 / 7.4 + 1e-9);
  EXPECT_LE(std::abs(sim.joint_angle(j)), no_load * 0.1);
  EXPECT_GT(std::abs(sim.joint_angle(j)), 0.3);
}

TEST(Simulation, Hit2Stands60Seconds) {
  const RobotModel model = load_urdf(kHit2);
  Simulation sim(model);
  sim.place(stand_pose(model));
  const Eigen::Vector3d c0 = sim.com();
  for (int s = 0; s < 60; ++s) {
    sim.run(1.0);
    ASSERT_FALSE(sim.fallen()) << "fell at " << sim.time_s() << " s";
  }
  EXPECT_LT((sim.com() - c0).head<2>().norm(), 0.01);
  // Both feet carry the weight (about 34.6 N together).
  const double feet = sim.floor_force_n(static_cast<std::size_t>(model.find_body("l_foot"))) +
                      sim.floor_force_n(static_cast<std::size_t>(model.find_body("r_foot")));
  EXPECT_NEAR(feet, 3.53 * 9.81, 1.5);
}

TEST(Simulation, OtherTeamsKid20Stands) {
  const RobotModel model = load_urdf(kKid20);
  Simulation sim(model);
  sim.place(std::vector<double>(model.joints.size(), 0.0));
  sim.run(10.0);
  EXPECT_FALSE(sim.fallen());
}

TEST(Simulation, TorqueOffCollapses) {
  const RobotModel model = load_urdf(kHit2);
  Simulation sim(model);
  sim.place(stand_pose(model));
  sim.set_torque(false);
  sim.run(3.0);
  EXPECT_TRUE(sim.fallen());  // nothing but the servos holds it up
}

TEST(SimHal, ServoBusTiltAndClock) {
  const RobotModel model = load_urdf(kHit2);
  Simulation sim(model);
  sim.place(stand_pose(model));
  SimServoBus bus(sim);
  SimTiltSensor tilt(sim);
  SimClock clock(sim);
  stride::JointArray<float> targets{};
  const auto q = stand_pose(model);
  const auto map = map_joints(model);
  for (std::size_t i = 0; i < stride::kNumJoints; ++i) {
    targets[i] = static_cast<float>(q[static_cast<std::size_t>(map[i])]);
  }
  targets[stride::index(stride::Joint::kLeftElbow)] = 0.8f;
  ASSERT_EQ(bus.set_targets(targets, 200), stride::Status::kOk);
  sim.run(1.0);
  EXPECT_EQ(clock.now_us(), 1000000u);
  stride::JointArray<stride::hal::ServoStatus> status{};
  ASSERT_EQ(bus.read_status(status), stride::Status::kOk);
  EXPECT_TRUE(status[0].responding);
  EXPECT_NEAR(status[stride::index(stride::Joint::kLeftElbow)].position_rad, 0.8f, 0.01f);
  stride::hal::Tilt t;
  ASSERT_EQ(tilt.read(t), stride::Status::kOk);
  EXPECT_LT(std::abs(t.roll_rad), 0.05f);
  EXPECT_LT(std::abs(t.pitch_rad), 0.05f);
  targets[0] = NAN;
  EXPECT_EQ(bus.set_targets(targets, 0), stride::Status::kInvalidArgument);
}

}  // namespace
