// The servo model in ODE: the DC motor's torque-speed line, the rotor's inertia, the gear play,
// voltage scaling and the battery's discharge.
#include "world/servo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "stride/math/se2.h"
#include "world/simulation.h"

namespace {

using namespace stride::sim;
using stride::host::ServoSpec;

constexpr double kRadPerDeg = stride::math::kPiDouble / 180.0;

// A 100 kg base on the floor and a 1 kg arm (0.3 m box along x from the hinge) on a hinge about
// `axis`: about z gravity does not load it; about y gravity pulls it towards +q.
std::string rig_urdf(const char* axis) {
  return std::string(R"(<robot name="rig">
  <link name="base"><inertial><mass value="100"/>
    <inertia ixx="10" ixy="0" ixz="0" iyy="10" iyz="0" izz="10"/></inertial>
    <collision><origin xyz="0 0 0.05"/><geometry><box size="1 1 0.1"/></geometry></collision></link>
  <link name="arm"><inertial><origin xyz="0.15 0 0"/><mass value="1"/>
    <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0076" iyz="0" izz="0.0076"/></inertial></link>
  <joint name="j" type="continuous"><parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.5"/><axis xyz=")") +
         axis + R"("/></joint>
</robot>)";
}
// The arm's inertia about the hinge: 0.0076 + 1 kg x (0.15 m)^2.
constexpr double kArmInertia = 0.0076 + 0.0225;

// A servo of 2 N m stall and 5 rad/s no-load speed at the pack's full 8.4 V, without play,
// rotor or friction unless a test gives them.
ServoSpec test_servo() {
  ServoSpec s;
  s.model = "test";
  s.ratings = {{8.4, 2.0, 5.0, 2.0}};
  s.proportional_band_rad = 1.0 * kRadPerDeg;
  s.dead_band_rad = 0.0;
  return s;
}

WorldConfig rig_world(const ServoSpec& servo) {
  WorldConfig world;
  world.step_s = 0.0005;  // fine enough to sample the first milliseconds of a drive
  world.servo.joints = {servo};
  world.servo.battery.capacity_ah = 1e6;  // a steady 8.4 V
  world.servo.battery.internal_resistance_ohm = 0.0;
  return world;
}

TEST(Servo, OdeMotorRowGivesTheDcTorqueSpeedLine) {
  const RobotModel rig = parse_urdf(rig_urdf("0 0 1"), "rig");
  Simulation sim(rig, rig_world(test_servo()));
  sim.place({0.0});
  sim.command({1000.0}, 0.0);  // full drive from rest: the arm's inertia is the load
  int checked = 0;
  double ratio_at_090 = 0.0;  // the largest torque ratio before 0.9 of no-load speed
  const auto steps = static_cast<int>(1.5 / sim.config().step_s);  // 20 time constants
  for (int i = 0; i < steps; ++i) {
    sim.step();
    ASSERT_NEAR(sim.servo(0).motor().stall_nm, 2.0, 1e-9);
    const double w = sim.joint_velocity(0);
    if (w > 0.05 * 5.0 && w < 0.95 * 5.0) {
      // torque = stall - (stall / no-load) * speed, within 1 % of stall.
      EXPECT_NEAR(sim.joint_torque(0), 2.0 * (1.0 - w / 5.0), 0.02) << "at " << w << " rad/s";
      ++checked;
    }
    if (w < 0.9 * 5.0) ratio_at_090 = sim.max_torque_ratio();
  }
  EXPECT_GT(checked, 50);
  EXPECT_NEAR(sim.joint_velocity(0), 5.0, 0.05);  // the no-load speed
  EXPECT_NEAR(ratio_at_090, 1.0, 0.02);           // full drive all along the line
  // Reversed at full speed: the line gives -stall - 2 stall, the motor gives -stall.
  sim.command({-1000.0}, 0.0);
  sim.step();
  EXPECT_NEAR(sim.joint_torque(0), -2.0, 0.02);
}

TEST(Servo, RotorInertiaAddsToTheArms) {
  const RobotModel rig = parse_urdf(rig_urdf("0 0 1"), "rig");
  const auto speed_after = [&](double rotor_kg_m2, double seconds) {
    ServoSpec s = test_servo();
    s.rotor_inertia_kg_m2 = rotor_kg_m2;
    Simulation sim(rig, rig_world(s));
    sim.place({0.0});
    sim.command({1000.0}, 0.0);
    sim.run(seconds);
    return sim.joint_velocity(0);
  };
  // Early on the motor gives nearly stall: the speed grows as stall t / (arm + rotor).
  const double bare = speed_after(0.0, 0.004), loaded = speed_after(kArmInertia, 0.004);
  EXPECT_NEAR(bare, 2.0 * 0.004 / kArmInertia, 0.1 * bare);
  EXPECT_NEAR(loaded / bare, 0.5, 0.05);
  // The same no-load speed in the end.
  EXPECT_NEAR(speed_after(kArmInertia, 2.0), 5.0, 0.05);
}

TEST(Servo, OutputFallsFreelyThroughThePlay) {
  // Torque off, the gear train's friction (5 N m) above gravity's pull (1.47 N m): the arm falls
  // through the play, then the friction holds it.
  const RobotModel rig = parse_urdf(rig_urdf("0 1 0"), "rig");
  const auto fall = [&](double backlash_rad) {
    ServoSpec s = test_servo();
    s.rotor_inertia_kg_m2 = 0.001;
    s.friction_nm = 5.0;
    WorldConfig world = rig_world(s);
    world.servo.backlash_override_rad = backlash_rad;
    Simulation sim(rig, world);
    sim.place({0.0}, 0.0, 0.0, 0.0, 0.0005);
    sim.set_torque(false);
    sim.run(0.5);
    return sim.joint_angle(0);
  };
  const double play = 2.0 * kRadPerDeg;
  EXPECT_LT(std::abs(fall(0.0)), 0.01 * kRadPerDeg);
  // At most: free fall through the play, an inelastic mesh with the rotor, then the friction's net
  // 5 - 1.47 N m stops arm and rotor.
  const double gravity_nm = 9.81 * 0.15, rotor = 0.001;
  const double speed = std::sqrt(2.0 * gravity_nm / kArmInertia * play);
  const double meshed = speed * kArmInertia / (kArmInertia + rotor);
  const double stop = meshed * meshed * (kArmInertia + rotor) / (2.0 * (5.0 - gravity_nm));
  // The base settling on its floor contact takes some of gravity's pull off the arm early on:
  // the free-fall figure bounds the travel from above.
  const double fallen = fall(play);
  EXPECT_GT(fallen, play);
  EXPECT_LT(fallen, play + stop);
}

TEST(Servo, NoGearTorqueInsideThePlay) {
  // Full drive one way, then the other: the motor side turns back through the 2 deg play while
  // the arm coasts. Meshed, the rotor and friction rows load the arm; inside the play nothing
  // acts on it about the axis, so the servo's torque reads 0 there (the energy meter's input), up
  // to the hinge read-back's lever error of the step's rotation (under 1e-3 N m here).
  const RobotModel rig = parse_urdf(rig_urdf("0 0 1"), "rig");
  ServoSpec s = test_servo();
  s.backlash_rad = 2.0 * kRadPerDeg;
  s.rotor_inertia_kg_m2 = 0.001;
  s.friction_nm = 0.2;
  for (const bool fold : {false, true}) {
    WorldConfig world = rig_world(s);
    world.solver = WorldConfig::Solver::kExact;
    world.fold_servo_rows = fold;
    Simulation sim(rig, world);
    sim.place({0.0});
    sim.command({1000.0}, 0.0);
    sim.run(0.1);
    ASSERT_TRUE(sim.servo(0).engaged());
    EXPECT_GT(std::abs(sim.joint_torque(0)), 0.1);  // friction and rotor at speed
    sim.command({-1000.0}, 0.0);
    int apart = 0;
    for (int i = 0; i < 200; ++i) {
      sim.step();
      if (sim.servo(0).engaged()) continue;
      EXPECT_NEAR(sim.joint_torque(0), 0.0, 0.01)
          << "step " << i << (fold ? " folded" : " bounded");
      ++apart;
    }
    EXPECT_GT(apart, 3) << (fold ? "folded" : "bounded");
  }
}

TEST(Servo, BacklashOverrideAndStrengthScale) {
  const RobotModel rig = parse_urdf(rig_urdf("0 0 1"), "rig");
  ServoSpec s = test_servo();
  s.backlash_rad = 0.3 * kRadPerDeg;
  WorldConfig world = rig_world(s);
  world.servo.strength_scale = 0.85;
  world.servo.backlash_override_rad = 0.0;
  Simulation sim(rig, world);
  sim.place({0.0});
  EXPECT_EQ(sim.servo(0).backlash_rad(), 0.0);
  sim.step();
  EXPECT_NEAR(sim.servo(0).motor().stall_nm, 0.85 * 2.0, 1e-9);
}

TEST(Servo, RatingsScaleWithVoltage) {
  ServoSpec two = test_servo();
  two.ratings = {{6.0, 2.35, 6.16, 2.4}, {7.4, 2.94, 7.48, 3.0}};
  EXPECT_NEAR(motor_at(two, 6.0).stall_nm, 2.35, 1e-12);
  EXPECT_NEAR(motor_at(two, 6.7).stall_nm, (2.35 + 2.94) / 2.0, 1e-12);
  EXPECT_NEAR(motor_at(two, 8.4).no_load_rad_s, 7.48 + (7.48 - 6.16) / 1.4, 1e-9);
  EXPECT_NEAR(motor_at(two, 7.4, 1.15).stall_nm, 1.15 * 2.94, 1e-12);
  EXPECT_NEAR(motor_at(two, 7.4).torque_per_amp, 2.94 / 3.0, 1e-12);
  // One rating: both in proportion to the voltage.
  EXPECT_NEAR(motor_at(test_servo(), 4.2).stall_nm, 1.0, 1e-12);
  EXPECT_NEAR(motor_at(test_servo(), 4.2).no_load_rad_s, 2.5, 1e-12);
}

TEST(Servo, DriveLineAndAvailableTorque) {
  const MotorAt m{2.0, 5.0, 1.0};
  EXPECT_DOUBLE_EQ(dc_motor_torque(m, 0.5, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(dc_motor_torque(m, 1.0, 2.5), 1.0);
  EXPECT_DOUBLE_EQ(dc_motor_torque(m, 0.0, 2.5), -1.0);   // braking: the motor is a damper
  EXPECT_DOUBLE_EQ(dc_motor_torque(m, -1.0, 5.0), -2.0);  // capped at stall
  EXPECT_DOUBLE_EQ(available_torque(m, 1.0, 2.5), 1.0);
  EXPECT_DOUBLE_EQ(available_torque(m, 1.0, -2.5), 2.0);
  EXPECT_DOUBLE_EQ(available_torque(m, -1.0, -2.5), 1.0);
  EXPECT_DOUBLE_EQ(available_torque(m, 1.0, 6.0), 0.0);
  ServoSpec s = test_servo();
  s.dead_band_rad = 0.1 * kRadPerDeg;
  EXPECT_EQ(drive_fraction(s, 0.05 * kRadPerDeg), 0.0);
  EXPECT_NEAR(drive_fraction(s, 0.5 * kRadPerDeg), 0.5, 1e-12);
  EXPECT_EQ(drive_fraction(s, -3.0 * kRadPerDeg), -1.0);
}

TEST(Battery, DischargesAlongTheCurveAndSagsUnderLoad) {
  EXPECT_DOUBLE_EQ(li_ion_cell_voltage(1.0), 4.2);
  EXPECT_DOUBLE_EQ(li_ion_cell_voltage(0.0), 3.3);
  EXPECT_GT(li_ion_cell_voltage(0.6), li_ion_cell_voltage(0.4));
  stride::host::BatterySpec spec;
  spec.cells = 2;
  spec.capacity_ah = 2.0;
  spec.internal_resistance_ohm = 0.1;
  Battery pack(spec, 1.0);
  EXPECT_DOUBLE_EQ(pack.voltage_v(), 8.4);
  pack.draw(2.0, 1800.0);  // half an hour at 2 A: half the charge
  EXPECT_NEAR(pack.charge(), 0.5, 1e-12);
  EXPECT_NEAR(pack.voltage_v(), 2 * li_ion_cell_voltage(0.5) - 0.2, 1e-12);
  pack.draw(2.0, 1800.0);
  EXPECT_NEAR(pack.open_circuit_v(), 6.6, 1e-12);  // the hour's end
}

TEST(Battery, AnHourOfStandingSagsTheSimulatedPack) {
  // The servos draw their idle current and what holding the arm against nothing takes.
  const RobotModel rig = parse_urdf(rig_urdf("0 0 1"), "rig");
  ServoSpec s = test_servo();
  s.idle_current_a = 1.0;
  WorldConfig world = rig_world(s);
  world.servo.battery.capacity_ah = 1.0;
  world.step_s = 0.01;  // coarse steps: only the charge is measured
  Simulation sim(rig, world);
  sim.place({0.0});
  sim.run(1800.0);
  EXPECT_NEAR(sim.battery().charge(), 0.5, 0.01);
  EXPECT_LT(sim.servo(0).motor().stall_nm, 2.0 * 7.6 / 8.4);
}

// One unlimited joint for the command latch.
RobotModel latch_model() {
  RobotModel model;
  JointSpec joint;
  joint.limited = false;
  model.joints.push_back(joint);
  return model;
}

TEST(CommandLatchTest, ATargetSetWaitsForItsArrivalAndTheBoardsTick) {
  const RobotModel model = latch_model();
  CommandLatch latch;
  latch.reset({0.0});
  latch.command(model, {1.0}, 0.0, 0.005);  // sent at 0, arrives 5 ms later
  latch.update(0.004, 0.02);
  EXPECT_EQ(latch.setpoints()[0], 0.0);
  latch.update(0.005, 0.02);
  EXPECT_EQ(latch.setpoints()[0], 1.0);
  // The next set arrives at once but waits for the tick 20 ms after the last latch.
  latch.command(model, {2.0}, 0.0, 0.010);
  latch.update(0.024, 0.02);
  EXPECT_EQ(latch.setpoints()[0], 1.0);
  latch.update(0.025, 0.02);
  EXPECT_EQ(latch.setpoints()[0], 2.0);
}

TEST(CommandLatchTest, TheTickTakesTheNewestArrivedSetAndKeepsTheOnesInFlight) {
  const RobotModel model = latch_model();
  CommandLatch latch;
  latch.reset({0.0});
  latch.update(0.0, 0.02);  // a tick with nothing arrived
  latch.command(model, {1.0}, 0.0, 0.001);
  latch.command(model, {2.0}, 0.0, 0.002);
  latch.command(model, {3.0}, 0.0, 0.050);  // still on its way at the next tick
  latch.update(0.003, 0.02);
  EXPECT_EQ(latch.setpoints()[0], 2.0);
  latch.update(0.040, 0.02);
  EXPECT_EQ(latch.setpoints()[0], 2.0);
  latch.update(0.050, 0.02);
  EXPECT_EQ(latch.setpoints()[0], 3.0);
}

TEST(CommandLatchTest, ALatchedSetRampsOverItsMoveTime) {
  const RobotModel model = latch_model();
  CommandLatch latch;
  latch.reset({0.0});
  latch.command(model, {1.0}, 0.02, 0.0);
  latch.update(0.0, 0.02);
  latch.update(0.01, 0.02);
  EXPECT_NEAR(latch.setpoints()[0], 0.5, 1e-12);
  latch.update(0.03, 0.02);
  EXPECT_EQ(latch.setpoints()[0], 1.0);
}

}  // namespace
