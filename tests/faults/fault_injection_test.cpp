// Fault injection of stride-sim marathon --faults: the SPEC parser, the servo commands on the
// faulty C3024 link (seeded rates, no command from a corrupted frame reaching a servo, checked
// against the log of what was sent and applied), and the injector's camera, tilt and push faults.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "faults/fault_injector.h"
#include "faults/fault_spec.h"
#include "faults/servo_line.h"
#include "stride/fault_t.hpp"
#include "stride/hal/c3024/messages.h"
#include "stride/host/error.h"
#include "stride/math/se2.h"
#include "world/sim_hal.h"

namespace stride::sim {
namespace {

constexpr double kRadPerDeg = math::kPiDouble / 180.0;

// The error of a bad SPEC, or "" when it parses.
std::string error_of(const std::string& spec) {
  try {
    (void)parse_fault_spec(spec);
  } catch (const host::Error& e) {
    return e.what();
  }
  return "";
}

TEST(FaultSpec, ParsesEveryFaultWithAndWithoutUnits) {
  const FaultSpec s = parse_fault_spec(
      "frame_drop=0.05,frame_late=0.02:150ms,frame_corrupt=0.01,servo_drop=0.01,"
      "servo_corrupt=0.01, tilt_stuck=20:5,tilt_noise=2deg,push=15:20N,push=30s:10:0.3s:-90deg");
  EXPECT_DOUBLE_EQ(s.frame_drop, 0.05);
  EXPECT_DOUBLE_EQ(s.frame_late, 0.02);
  EXPECT_DOUBLE_EQ(s.frame_late_s, 0.15);
  EXPECT_DOUBLE_EQ(s.frame_corrupt, 0.01);
  EXPECT_DOUBLE_EQ(s.servo_drop, 0.01);
  EXPECT_DOUBLE_EQ(s.servo_corrupt, 0.01);
  EXPECT_NEAR(s.tilt_noise_rad, 2.0 * kRadPerDeg, 1e-12);
  ASSERT_EQ(s.tilt_stuck.size(), 1u);
  EXPECT_DOUBLE_EQ(s.tilt_stuck[0].start_s, 20.0);
  EXPECT_DOUBLE_EQ(s.tilt_stuck[0].duration_s, 5.0);
  ASSERT_EQ(s.pushes.size(), 2u);
  EXPECT_DOUBLE_EQ(s.pushes[0].start_s, 15.0);
  EXPECT_DOUBLE_EQ(s.pushes[0].force_n, 20.0);
  EXPECT_DOUBLE_EQ(s.pushes[0].duration_s, 0.1);
  EXPECT_NEAR(s.pushes[0].direction_rad, 90.0 * kRadPerDeg, 1e-12);
  EXPECT_DOUBLE_EQ(s.pushes[1].duration_s, 0.3);
  EXPECT_NEAR(s.pushes[1].direction_rad, -90.0 * kRadPerDeg, 1e-12);
  EXPECT_TRUE(s.any());
  EXPECT_TRUE(s.servo_link());
  EXPECT_DOUBLE_EQ(parse_fault_spec("frame_late=0.1").frame_late_s, 0.1) << "the default delay";
}

TEST(FaultSpec, AnEmptySpecIsNoFaults) {
  EXPECT_FALSE(parse_fault_spec("").any());
  EXPECT_FALSE(parse_fault_spec("frame_drop=0").any());
  EXPECT_FALSE(parse_fault_spec("tilt_noise=0").servo_link());
}

TEST(FaultSpec, ABadItemIsOneErrorNamingIt) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"frame_drop=2", "'frame_drop=2': the rate 2 is not in [0, 1]"},
      {"frame_drop=nan", "'frame_drop=nan'"},
      {"frame_drop=-0.1", "not in [0, 1]"},
      {"frame_drop", "'frame_drop': expected NAME=VALUE"},
      {"frame_drop=", "is not a number"},
      {"frame_drop=0.1x", "'frame_drop=0.1x'"},
      {"frame_drop=0.1,frame_drop=0.2", "given twice"},
      {"frame_drop=0.1,", "an empty item"},
      {"bogus=1", "unknown fault 'bogus'"},
      {"push=15", "'push=15': expected 2 to 4 numbers"},
      {"push=15:20kg", "the force '20kg' is not a number (unit: N"},
      {"push=15:0", "the force 0 is not in"},
      {"push=1e300:20", "the start time 1e300 is not in"},
      {"tilt_stuck=20", "'tilt_stuck=20': expected 2 numbers"},
      {"tilt_stuck=20:5:1", "expected 2 numbers"},
      {"tilt_noise=inf", "'tilt_noise=inf'"},
      {"frame_late=0.1:0ms", "the delay 0ms is not in [1, 1000]"},
      {"servo_corrupt=0.01:3", "expected 1 number"},
  };
  for (const auto& [spec, words] : cases) {
    const std::string error = error_of(spec);
    EXPECT_EQ(error.rfind("--faults: ", 0), 0u) << spec << " gave '" << error << "'";
    EXPECT_NE(error.find(words), std::string::npos) << spec << " gave '" << error << "'";
    EXPECT_EQ(error.find('\n'), std::string::npos) << "one line: " << error;
  }
}

JointArray<float> random_targets(std::mt19937_64& rng) {
  std::uniform_real_distribution<float> angle(-2.0f, 2.0f);
  JointArray<float> t{};
  for (float& a : t) a = angle(rng);
  return t;
}

TEST(ServoLine, ASoundLineAppliesEveryCommandAtTheWiresResolution) {
  ServoLine line(0.0, 0.0, 1);
  std::mt19937_64 rng(7);
  for (int k = 0; k < 600; ++k) {
    const JointArray<float> sent = random_targets(rng);
    JointArray<float> arrived = sent;
    std::uint16_t move_ms = 10;
    ASSERT_TRUE(line.send(arrived, move_ms));
    EXPECT_EQ(move_ms, 10);
    for (std::size_t i = 0; i < kNumJoints; ++i) EXPECT_NEAR(arrived[i], sent[i], 0.6e-4f);
  }
  const ServoLineCounters c = line.counters();
  EXPECT_EQ(c.sent, 600u);
  EXPECT_EQ(c.applied, 600u);
  EXPECT_EQ(c.rejected(), 0u);
  EXPECT_EQ(c.decoder.crc_errors, 0u);
}

TEST(ServoLine, SeededRatesAreWithinToleranceAndNoCorruptedFrameReachesAServo) {
  constexpr int kFrames = 20000;
  constexpr double kDrop = 0.02, kCorrupt = 0.05;
  ServoLine line(kDrop, kCorrupt, 3);
  line.keep_log();
  std::mt19937_64 rng(11);
  int held = 0;
  for (int k = 0; k < kFrames; ++k) {
    const JointArray<float> sent = random_targets(rng);
    JointArray<float> arrived = sent;
    std::uint16_t move_ms = 10;
    if (!line.send(arrived, move_ms)) {
      ++held;
      EXPECT_EQ(arrived, sent) << "a rejected command leaves the targets as given";
    }
  }
  const ServoLineCounters c = line.counters();
  // Binomial counts: 5 standard deviations.
  const auto within = [](std::uint64_t count, double p) {
    const double n = kFrames, sd = std::sqrt(n * p * (1.0 - p));
    return std::fabs(static_cast<double>(count) - n * p) < 5.0 * sd;
  };
  EXPECT_TRUE(within(c.byte_dropped, kDrop)) << c.byte_dropped;
  EXPECT_TRUE(within(c.corrupted, kCorrupt * (1.0 - kDrop))) << c.corrupted;
  EXPECT_EQ(c.sent, static_cast<std::uint64_t>(kFrames));
  EXPECT_EQ(c.rejected(), c.sent - c.applied);
  EXPECT_GE(c.rejected(), c.corrupted) << "every corrupted frame is refused";
  EXPECT_EQ(static_cast<std::uint64_t>(held), c.rejected());
  EXPECT_GT(c.decoder.crc_errors, 0u);
  EXPECT_EQ(c.mismatched, 0u);

  // The log: each applied command is the last frame sent with its sequence number by then,
  // sent intact (or with a lost byte that cost nothing but the next frame's first), and equal.
  const std::vector<ServoLine::Sent>& sent = line.sent_log();
  const std::vector<ServoLine::Applied>& applied = line.applied_log();
  ASSERT_EQ(sent.size(), c.sent);
  ASSERT_EQ(applied.size(), c.applied);
  std::vector<bool> was_applied(sent.size(), false);
  std::size_t corrupted_applied = 0;
  for (const ServoLine::Applied& a : applied) {
    ASSERT_GE(a.frames_sent, 1u);
    std::size_t k = a.frames_sent - 1;
    while (k > 0 && sent[k].seq != a.seq) --k;
    ASSERT_EQ(sent[k].seq, a.seq);
    ASSERT_FALSE(was_applied[k]) << "frame " << k << " applied twice";
    was_applied[k] = true;
    if (sent[k].fault == ServoLine::Fault::kCorrupt) ++corrupted_applied;
    EXPECT_EQ(a.wire, sent[k].wire) << "frame " << k;
    EXPECT_EQ(a.move_time_ms, sent[k].move_time_ms);
  }
  EXPECT_EQ(corrupted_applied, 0u);
  // A fault costs its own frame and at most the next one.
  for (std::size_t k = 2; k < sent.size(); ++k) {
    const bool clean = sent[k].fault == ServoLine::Fault::kNone &&
                       sent[k - 1].fault == ServoLine::Fault::kNone &&
                       sent[k - 2].fault == ServoLine::Fault::kNone;
    if (clean) {
      EXPECT_TRUE(was_applied[k]) << "intact frame " << k << " after intact ones lost";
    }
  }
}

TEST(ServoLine, TheSameSeedGivesTheSameFaults) {
  const auto run = [](std::uint64_t seed) {
    ServoLine line(0.05, 0.05, seed);
    line.keep_log();
    std::mt19937_64 rng(5);
    for (int k = 0; k < 2000; ++k) {
      JointArray<float> t = random_targets(rng);
      std::uint16_t ms = 10;
      (void)line.send(t, ms);
    }
    std::vector<int> faults;
    for (const ServoLine::Sent& s : line.sent_log()) faults.push_back(static_cast<int>(s.fault));
    return faults;
  };
  EXPECT_EQ(run(4), run(4));
  EXPECT_NE(run(4), run(5));
}

// A standing HIT-2 for the injector's devices.
struct Robot {
  RobotModel model = load_urdf(STRIDE_SOURCE_DIR "/data/robots/hit2.urdf");
  Simulation sim{model};
  Robot() {
    sim.place(std::vector<double>(model.joints.size(), 0.0));
    sim.run(0.1);
  }
  int camera() const { return model.find_frame("camera_link"); }
};

TEST(FaultInjector, FrameFaultsComeAtTheirRates) {
  Robot robot;
  FaultInjector faults(parse_fault_spec("frame_drop=0.05,frame_late=0.1,frame_corrupt=0.02"), 9,
                       robot.sim, robot.camera());
  constexpr int kFrames = 20000;
  std::vector<std::uint8_t> bytes(4 * 3 * 8, 77);
  for (int k = 0; k < kFrames; ++k) {
    vision::CameraPose pose;
    double t = robot.sim.time_s();
    if (!faults.camera_exposure(pose, t)) continue;
    hal::FrameBuffer frame{bytes.data(), bytes.size(), 8, 4, hal::PixelFormat::kRgb24, 0};
    std::fill(bytes.begin(), bytes.end(), 77);
    faults.camera_frame(frame);
  }
  const FaultCounters c = faults.counters();
  EXPECT_EQ(c.frames, static_cast<std::uint64_t>(kFrames));
  EXPECT_NEAR(static_cast<double>(c.frames_dropped) / kFrames, 0.05, 0.008);
  EXPECT_NEAR(static_cast<double>(c.frames_corrupted) / kFrames, 0.02 * 0.95, 0.005);
  EXPECT_GT(c.frames_truncated, 0u);
  EXPECT_LT(c.frames_truncated, c.frames_corrupted);
  EXPECT_EQ(c.frames_late, 0u) << "no earlier pose recorded yet: nothing to be late with";
}

TEST(FaultInjector, ALateFrameShowsTheSceneFromItsDelayBefore) {
  Robot robot;
  FaultInjector faults(parse_fault_spec("frame_late=1:50ms"), 1, robot.sim, robot.camera());
  const double t0 = robot.sim.time_s();
  JointArray<float> targets{};
  std::uint16_t ms = 10;
  for (int k = 0; k < 10; ++k) {  // ten control periods, a pose recorded in each
    ASSERT_TRUE(faults.servo_command(targets, ms));
    robot.sim.run(0.01);
  }
  vision::CameraPose pose = camera_pose(robot.sim, robot.camera());
  double t = robot.sim.time_s();
  ASSERT_TRUE(faults.camera_exposure(pose, t));
  EXPECT_NEAR(t, t0 + 0.05, 1e-9);
  EXPECT_EQ(faults.counters().frames_late, 1u);
}

TEST(FaultInjector, ACorruptedFrameHasGarbageRowsOrABlackTail) {
  Robot robot;
  FaultInjector faults(parse_fault_spec("frame_corrupt=1"), 2, robot.sim, robot.camera());
  constexpr std::size_t kW = 16, kH = 12;
  std::vector<std::uint8_t> bytes(kW * kH * 3);
  for (int k = 0; k < 50; ++k) {
    std::fill(bytes.begin(), bytes.end(), 77);
    vision::CameraPose pose;
    double t = 0.0;
    ASSERT_TRUE(faults.camera_exposure(pose, t));
    hal::FrameBuffer frame{bytes.data(), bytes.size(), kW, kH, hal::PixelFormat::kRgb24, 0};
    faults.camera_frame(frame);
    const auto changed = static_cast<std::size_t>(
        std::count_if(bytes.begin(), bytes.end(), [](std::uint8_t b) { return b != 77; }));
    EXPECT_GT(changed, 0u);
    EXPECT_LT(changed, bytes.size()) << "the first quarter of a truncated frame arrives";
  }
  EXPECT_EQ(faults.counters().frames_corrupted, 50u);
}

TEST(FaultInjector, TheTiltSensorIsNoisyAndSticks) {
  Robot robot;
  FaultInjector faults(parse_fault_spec("tilt_noise=2,tilt_stuck=0.05:0.03"), 4, robot.sim,
                       robot.camera());
  // Noise: 2 deg of standard deviation on each axis.
  double sum = 0.0, sum2 = 0.0;
  constexpr int kReads = 20000;
  for (int k = 0; k < kReads; ++k) {
    hal::Tilt tilt{0.0f, 0.0f};
    faults.tilt_reading(tilt);
    sum += tilt.roll_rad;
    sum2 += static_cast<double>(tilt.pitch_rad) * tilt.pitch_rad;
  }
  EXPECT_NEAR(sum / kReads, 0.0, 0.001);
  EXPECT_NEAR(std::sqrt(sum2 / kReads), 2.0 * kRadPerDeg, 0.05 * 2.0 * kRadPerDeg);
  // Stuck from walk time 0.05 s for 0.03 s: the reading at 0.05 s is repeated, then it follows.
  robot.sim.run(0.05);
  hal::Tilt first{0.1f, 0.2f};
  faults.tilt_reading(first);
  robot.sim.run(0.02);
  hal::Tilt later{-0.3f, -0.4f};
  faults.tilt_reading(later);
  EXPECT_EQ(later.roll_rad, first.roll_rad);
  EXPECT_EQ(later.pitch_rad, first.pitch_rad);
  robot.sim.run(0.02);
  hal::Tilt after{-0.3f, -0.4f};
  faults.tilt_reading(after);
  EXPECT_NEAR(after.roll_rad, -0.3f, 0.2f);
  EXPECT_EQ(faults.counters().tilt_stuck_reads, 2u);
}

TEST(FaultInjector, APushMovesTheTrunkTowardsItsSide) {
  Robot pushed, still;
  FaultInjector faults(parse_fault_spec("push=0:100N:0.1s:90deg"), 1, pushed.sim, pushed.camera());
  JointArray<float> targets{};
  for (int k = 0; k < 10; ++k) {
    std::uint16_t ms = 10;
    ASSERT_TRUE(faults.servo_command(targets, ms));
    pushed.sim.run(0.01);
    still.sim.run(0.01);
  }
  const double dy = pushed.sim.body_velocity(0).y() - still.sim.body_velocity(0).y();
  EXPECT_GT(dy, 0.1) << "towards the robot's left (+y at heading 0)";
  EXPECT_EQ(faults.counters().pushes, 1u);
}

TEST(FaultInjector, ServoCommandsFromCorruptedFramesNeverReachTheServos) {
  Robot robot;
  const std::size_t knee = static_cast<std::size_t>(robot.model.find_joint("r_knee"));
  const double held = robot.sim.joint_setpoint(knee);
  SimServoBus servos(robot.sim);
  SimTiltSensor tilt(robot.sim);
  const FaultSpec spec = parse_fault_spec("servo_corrupt=1");
  FaultInjector faults(spec, 1, robot.sim, robot.camera());
  servos.set_faults(&faults);
  JointArray<float> targets{};
  targets[static_cast<std::size_t>(Joint::kRightKnee)] = 0.5f;
  for (int k = 0; k < 20; ++k) {
    ASSERT_EQ(servos.set_targets(targets, 10), Status::kOk);
    robot.sim.run(0.01);
  }
  EXPECT_EQ(robot.sim.joint_setpoint(knee), held) << "the servos hold the previous targets";
  EXPECT_EQ(faults.counters().servo.rejected(), 20u);
  EXPECT_EQ(faults.counters().servo.applied, 0u);
  // The same commands on a sound line arrive.
  FaultInjector sound(parse_fault_spec("frame_drop=0.5"), 1, robot.sim, robot.camera());
  servos.set_faults(&sound);
  ASSERT_EQ(servos.set_targets(targets, 10), Status::kOk);
  robot.sim.run(0.05);
  EXPECT_NEAR(robot.sim.joint_setpoint(knee), 0.5, 1e-6);
}

TEST(FaultInjector, TheSummaryCountsEveryFault) {
  Robot robot;
  FaultInjector faults(parse_fault_spec("servo_drop=0.5"), 1, robot.sim, robot.camera());
  JointArray<float> targets{};
  for (int k = 0; k < 100; ++k) {
    std::uint16_t ms = 10;
    (void)faults.servo_command(targets, ms);
  }
  const nlohmann::ordered_json j = faults.summary();
  EXPECT_EQ(j["servo_link"], "c3024");
  EXPECT_EQ(j["servo_frames_sent"], 100);
  EXPECT_GT(j["servo_frames_byte_dropped"].get<int>(), 20);
  EXPECT_EQ(j["servo_frames_rejected"].get<int>() + j["servo_frames_applied"].get<int>(), 100);
  EXPECT_EQ(j["servo_frames_mismatched"], 0);
  for (const char* key : {"frames", "frames_dropped", "frames_late", "frames_corrupted",
                          "tilt_reads", "tilt_stuck_reads", "tilt_noisy_reads", "pushes"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(fault_t{}.getEncodedSize(), 92) << "docs/telemetry.md's size";
}

}  // namespace
}  // namespace stride::sim
