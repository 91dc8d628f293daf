// The marathon loop over fake devices: when it looks (after settling when idle, or ahead of a
// motion's end so the next follows without a stop), what it hands the servo bus, and how it
// stops. The camera paints a straight line ahead, so the decision walks forward.
#include "stride/marathon/marathon_loop.h"
#include "stride/math/se2.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "core_errors.h"

namespace stride::marathon {
namespace {

using hal::Camera;
using hal::Clock;
using hal::FrameBuffer;
using hal::PixelFormat;
using hal::ServoBus;
using hal::ServoStatus;
using hal::Tilt;
using hal::TiltSensor;

using math::kPi;
constexpr float kPeriodS = 0.01f;
constexpr int kWidth = 160, kHeight = 120;

// Inside a forward arrow marker's unit square (u across, v down the image): its light arrow.
bool in_up_arrow(float u, float v) {
  if (v >= 0.15f && v <= 0.45f && std::fabs(u - 0.5f) <= 0.28f * (v - 0.15f) / 0.3f) return true;
  return v > 0.45f && v <= 0.85f && std::fabs(u - 0.5f) <= 0.09f;
}

// A grey floor with a red band down the image's middle: seen from a camera with no roll or
// yaw, a line straight ahead of the robot. `fail` makes grab() refuse, `fail_first` the first
// grabs only; grab number
// `marker_on_grab` also shows a forward arrow marker (a dark square) left of the line.
class FakeCamera : public Camera {
 public:
  Status grab(FrameBuffer& frame) override {
    ++grabs;
    if (fail || grabs <= fail_first) return Status::kIoError;
    const std::size_t bytes = static_cast<std::size_t>(kWidth * kHeight * 3);
    if (frame.capacity_bytes < bytes) return Status::kCapacityExceeded;
    for (int v = 0; v < kHeight; ++v) {
      for (int u = 0; u < kWidth; ++u) {
        std::uint8_t* px = frame.data + (v * kWidth + u) * 3;
        const bool line = u >= kWidth / 2 - 6 && u <= kWidth / 2 + 5;
        px[0] = line ? 200 : 150;
        px[1] = line ? 30 : 150;
        px[2] = line ? 35 : 145;
        const float mu = static_cast<float>(u - 3) / 70.0f, mv = static_cast<float>(v - 10) / 70.0f;
        if (grabs == marker_on_grab && mu >= 0.0f && mu <= 1.0f && mv >= 0.0f && mv <= 1.0f) {
          px[0] = px[1] = px[2] = in_up_arrow(mu, mv) ? 214 : 36;
        }
      }
    }
    frame.width = kWidth;
    frame.height = kHeight;
    frame.format = PixelFormat::kRgb24;
    return Status::kOk;
  }
  bool fail = false;
  int fail_first = 0;  // grabs refused before the camera works
  int grabs = 0;
  int marker_on_grab = 0;
};

class FakeTilt : public TiltSensor {
 public:
  Status read(Tilt& tilt) override {
    tilt = value;
    return Status::kOk;
  }
  Tilt value{};
};

// A gyro reading `bias` plus `rate` (set by the test as the robot turns); `fail` refuses.
class FakeGyro : public hal::Gyro {
 public:
  Status read(hal::YawRate& out) override {
    ++reads;
    if (fail) return Status::kIoError;
    out.rate_rad_s = bias + rate;
    return Status::kOk;
  }
  float bias = 0.0f, rate = 0.0f;
  bool fail = false;
  int reads = 0;
};

class FakeServos : public ServoBus {
 public:
  Status set_targets(const JointArray<float>& target_rad, std::uint16_t move_time_ms) override {
    last = target_rad;
    last_move_ms = move_time_ms;
    ++writes;
    return Status::kOk;
  }
  Status read_status(JointArray<ServoStatus>&) override { return Status::kOk; }
  Status set_torque(bool) override { return Status::kOk; }
  JointArray<float> last{};
  std::uint16_t last_move_ms = 0;
  int writes = 0;
};

class FakeClock : public Clock {
 public:
  std::uint64_t now_us() const override { return us += 7; }
  mutable std::uint64_t us = 0;
};

// A motion of `duration_s` that bends the left knee and back, with a displacement.
gait::Motion make_motion(const char* name, float duration_s, float dx_m, float dtheta_rad) {
  gait::Motion m;
  EXPECT_EQ(gait::set_name(m.name, name), Status::kOk);
  m.duration_s = duration_s;
  m.displacement = {dx_m, 0.0f, dtheta_rad};
  gait::Keyframe k;
  EXPECT_EQ(gait::add_keyframe(m, k), Status::kOk);
  k.time_s = duration_s / 2.0f;
  k.angle_rad[static_cast<std::size_t>(Joint::kLeftKnee)] = 0.3f;
  EXPECT_EQ(gait::add_keyframe(m, k), Status::kOk);
  k.time_s = duration_s;
  k.angle_rad[static_cast<std::size_t>(Joint::kLeftKnee)] = 0.0f;
  EXPECT_EQ(gait::add_keyframe(m, k), Status::kOk);
  return m;
}

class MarathonLoopTest : public test::CoreTest {
 protected:
  void SetUp() override {
    test::CoreTest::SetUp();
    colors_.color_count = 1;
    colors_.colors[0].seed = {245, 5, 120, 255, 40, 255};
    colors_.colors[0].grow = {235, 12, 80, 255, 30, 255};
    // The marker's dark square and light arrow, as the marker detector's own test has them.
    colors_.colors[1] = {vision::HsiBox{0, 255, 0, 30, 0, 55}, vision::HsiBox{0, 255, 0, 45, 0, 75},
                         vision::ColorKind::kAchromatic, false, 0};
    colors_.colors[2] = {vision::HsiBox{0, 255, 0, 20, 178, 255},
                         vision::HsiBox{0, 255, 0, 30, 160, 255}, vision::ColorKind::kAchromatic,
                         true, 600};
    colors_.color_count = 3;
    vision::set_paper_lambda_table(colors_);
    ASSERT_EQ(vision::build_color_table(colors_, table_), Status::kOk);
    decision::PerceptionConfig& p = config_.perception;
    p.marker_dark_color = 1;
    p.marker_light_color = 2;
    p.table = &table_;
    p.colors = &colors_;
    p.intrinsics.width_px = kWidth;
    p.intrinsics.height_px = kHeight;
    p.intrinsics.fx_px = p.intrinsics.fy_px = 140.0f;
    p.intrinsics.cx_px = 79.5f;
    p.intrinsics.cy_px = 59.5f;
    p.camera = vision::make_camera_pose(0.0f, 0.0f, 0.40f, 0.0f, 35.0f * kPi / 180.0f, 0.0f);

    motions_ = {make_motion("forward", 0.6f, 0.06f, 0.0f),
                make_motion("turn_left", 0.5f, 0.0f, 0.3f),
                make_motion("turn_right", 0.5f, 0.0f, -0.3f)};
    use_table(motions_, table_entries_);
    decision::ControllerConfig& c = config_.controller;
    c.plan.use_planner = false;
    c.intent_motion.fill(decision::kNoMotion);
    c.intent_motion[static_cast<std::size_t>(decision::Intent::kForward)] = 0;
    c.intent_motion[static_cast<std::size_t>(decision::Intent::kTurnLeft)] = 1;
    c.intent_motion[static_cast<std::size_t>(decision::Intent::kTurnRight)] = 2;
    c.intent_motion[static_cast<std::size_t>(decision::Intent::kCurveLeft)] = 1;
    c.intent_motion[static_cast<std::size_t>(decision::Intent::kCurveRight)] = 2;
    config_.player.control_period_s = kPeriodS;
  }

  // Plays `motions` as the table `entries` (the durations as their costs).
  template <std::size_t N>
  void use_table(std::array<gait::Motion, N>& motions,
                 std::array<planner::BasicMotion, N>& entries) {
    for (std::size_t k = 0; k < N; ++k) {
      const gait::Motion& m = motions[k];
      entries[k] = {m.displacement.dx_m, m.displacement.dy_m, m.displacement.dtheta_rad,
                    m.duration_s, m.duration_s};
      config_.motions[k] = &motions[k];
    }
    config_.table = planner::MotionTable{entries.data(), N};
  }

  MarathonLoop make_loop(hal::Gyro* gyro = nullptr) {
    return MarathonLoop(model_, config_, camera_, tilt_, servos_, clock_,
                        FrameBuffer{frame_.data(), frame_.size()}, work_, gyro);
  }

  // Runs `ticks` periods; returns the ticks at which the loop looked.
  std::size_t run(MarathonLoop& loop, int ticks, bool finish, std::array<int, 64>& looked_at) {
    std::size_t looks = 0;
    for (int i = 0; i < ticks; ++i) {
      LoopTick tick;
      loop.tick(static_cast<float>(i) * kPeriodS, finish, tick);
      if (tick.looked && looks < looked_at.size()) looked_at[looks++] = i;
      last_ = tick;
    }
    return looks;
  }

  // What the vision makes of the camera's grab number `grab`.
  decision::Perception perceive_grab(int grab) {
    camera_.grabs = grab - 1;
    FrameBuffer frame{frame_.data(), frame_.size()};
    EXPECT_EQ(camera_.grab(frame), Status::kOk);
    const vision::ImageView view{frame_.data(), kWidth, kHeight, kWidth * 3,
                                 vision::PixelFormat::kRgb24};
    decision::Perception seen;
    EXPECT_EQ(decision::perceive_line(config_.perception, view, work_, seen), Status::kOk);
    return seen;
  }

  const gait::RobotModel model_ = gait::hit2_fixture();
  vision::ColorConfig colors_;
  vision::ColorTable table_;
  std::array<gait::Motion, 3> motions_;
  std::array<planner::BasicMotion, 3> table_entries_{};
  MarathonLoopConfig config_;
  FakeCamera camera_;
  FakeTilt tilt_;
  FakeServos servos_;
  FakeClock clock_;
  std::array<std::uint8_t, kWidth * kHeight * 3> frame_{};
  static decision::PerceptionWork work_;
  LoopTick last_;
};

decision::PerceptionWork MarathonLoopTest::work_;

TEST_F(MarathonLoopTest, IdleItSettlesThenLooksAndWalksForwardOnAStraightLine) {
  config_.loop.settle_s = 0.2f;
  MarathonLoop loop = make_loop();
  ASSERT_EQ(loop.validate(), Status::kOk);
  loop.reset(JointArray<float>{});
  LoopTick tick;
  for (int i = 0; i < 40 && !tick.looked; ++i)
    loop.tick(static_cast<float>(i) * kPeriodS, false, tick);
  ASSERT_TRUE(tick.looked);
  EXPECT_TRUE(tick.frame_ok);
  EXPECT_TRUE(tick.seen.line.found);
  EXPECT_NEAR(tick.seen.line.offset_m, 0.0f, 0.02f);
  EXPECT_EQ(tick.step.motion, 0);  // forward
  EXPECT_TRUE(tick.queued);
  EXPECT_GT(tick.perception_us, 0u);
  EXPECT_EQ(camera_.grabs, 1);
  EXPECT_EQ(servos_.last_move_ms, 10);
}

TEST_F(MarathonLoopTest, TheGyroIsReadEachTickItsBiasLearntStandingAndItsHeadingDecided) {
  config_.loop.settle_s = 0.3f;
  config_.heading.start_stand_s = 0.8f;
  FakeGyro gyro;
  gyro.bias = 0.2f;
  MarathonLoop loop = make_loop(&gyro);
  ASSERT_EQ(loop.validate(), Status::kOk);
  loop.reset(JointArray<float>{});
  LoopTick tick;
  int i = 0;
  for (; i < 200 && !tick.looked; ++i) {
    loop.tick(static_cast<float>(i) * kPeriodS, false, tick);
    // Standing, but not yet for still_after_s: the bias is not learnt.
    if (static_cast<float>(i) * kPeriodS < config_.heading.still_after_s - 0.005f) {
      EXPECT_FALSE(tick.integrated_heading.valid) << i;
    }
  }
  ASSERT_TRUE(tick.looked);
  EXPECT_EQ(i, 81) << "the first look after standing start_stand_s, not settle_s";
  EXPECT_EQ(gyro.reads, i);
  EXPECT_TRUE(tick.heading.valid) << "the frame's heading, the bias learnt by then";
  EXPECT_NEAR(tick.gyro_bias_rad_s, 0.2f, 1e-6f);
  EXPECT_NEAR(tick.integrated_heading.heading_rad, 0.0f, 1e-5f) << "nothing before the bias";
  EXPECT_NEAR(tick.yaw_rate_rad_s, 0.2f, 1e-6f);
  EXPECT_TRUE(loop.state().heading.valid);
  // Turning at 0.5 rad/s while the forward motion plays: the bias is taken off.
  gyro.rate = 0.5f;
  for (int k = 0; k < 20; ++k, ++i) loop.tick(static_cast<float>(i) * kPeriodS, false, tick);
  EXPECT_NEAR(tick.integrated_heading.heading_rad, 0.1f, 1e-4f);
  EXPECT_NEAR(loop.heading().bias_rad_s(), 0.2f, 1e-6f);
}

TEST_F(MarathonLoopTest, AFailingGyroLeavesTheHeadingInvalid) {
  FakeGyro gyro;
  gyro.fail = true;
  MarathonLoop loop = make_loop(&gyro);
  loop.reset(JointArray<float>{});
  LoopTick tick;
  for (int i = 0; i < 300 && !tick.looked; ++i) {
    loop.tick(static_cast<float>(i) * kPeriodS, false, tick);
    EXPECT_EQ(tick.gyro_status, Status::kIoError);
  }
  ASSERT_TRUE(tick.looked);
  EXPECT_FALSE(tick.heading.valid);
  EXPECT_TRUE(tick.queued) << "the walk goes on without it";
}

TEST_F(MarathonLoopTest, WithoutLookAheadEachMotionEndsInARestOfSettleSeconds) {
  config_.loop.settle_s = 0.2f;
  config_.loop.look_ahead_s = 0.0f;
  MarathonLoop loop = make_loop();
  loop.reset(JointArray<float>{});
  std::array<int, 64> at{};
  const std::size_t looks = run(loop, 300, false, at);
  ASSERT_GE(looks, 3u);
  // Settle (20 ticks), then a 0.6 s motion (60 ticks), settle again: looks 80 ticks apart.
  for (std::size_t k = 1; k < looks; ++k) EXPECT_NEAR(at[k] - at[k - 1], 80, 2) << k;
}

TEST_F(MarathonLoopTest, WithLookAheadTheNextMotionIsQueuedBeforeTheCurrentEnds) {
  config_.loop.settle_s = 0.2f;
  config_.loop.look_ahead_s = 0.15f;
  MarathonLoop loop = make_loop();
  loop.reset(JointArray<float>{});
  std::array<int, 64> at{};
  const std::size_t looks = run(loop, 300, false, at);
  ASSERT_GE(looks, 4u);
  // One look per motion, each 0.15 s before its end: looks a motion's length apart, the player
  // never idle in between.
  for (std::size_t k = 2; k < looks; ++k) EXPECT_NEAR(at[k] - at[k - 1], 60, 2) << k;
  EXPECT_TRUE(loop.player().busy());
  EXPECT_EQ(servos_.writes, 300);
}

// The look's result arrives perception_delay_s after its frame: the robot stands on meanwhile,
// and each cycle grows by the delay.
TEST_F(MarathonLoopTest, ADecisionWaitsForItsFramesPerception) {
  config_.loop.settle_s = 0.2f;
  config_.perception_delay_s = 0.06f;
  MarathonLoop loop = make_loop();
  ASSERT_EQ(loop.validate(), Status::kOk);
  loop.reset(JointArray<float>{});
  std::array<int, 64> at{};
  std::array<float, 64> frame_at{};
  std::size_t looks = 0;
  for (int i = 0; i < 300; ++i) {
    LoopTick tick;
    loop.tick(static_cast<float>(i) * kPeriodS, false, tick);
    if (i == 20) {
      EXPECT_EQ(camera_.grabs, 1) << "the frame is read once settled";
      EXPECT_FALSE(tick.looked) << "but decided on only once perceived";
      EXPECT_FALSE(loop.player().busy());
    }
    if (!tick.looked) continue;
    EXPECT_TRUE(tick.seen.line.found);
    EXPECT_TRUE(tick.queued);
    at[looks] = i;
    frame_at[looks++] = tick.frame_time_s;
  }
  ASSERT_GE(looks, 3u);
  EXPECT_EQ(at[0], 26) << "settle 20 ticks, then the 6-tick perception";
  for (std::size_t k = 0; k < looks; ++k) {
    EXPECT_NEAR(static_cast<float>(at[k]) * kPeriodS - frame_at[k], 0.06f, 1e-4f) << k;
  }
  // The 0.6 s motion, settle, perception: looks 86 ticks apart.
  for (std::size_t k = 1; k < looks; ++k) EXPECT_EQ(at[k] - at[k - 1], 86) << k;
  EXPECT_EQ(static_cast<std::size_t>(camera_.grabs), looks) << "one frame per decision";
}

// One perception at a time: a watch under way when the motion ends holds the look back until
// its result is in; without watching, the look waits settle_s only.
TEST_F(MarathonLoopTest, ALookDueWhileAWatchIsPerceivedWaitsForIt) {
  config_.loop.settle_s = 0.0f;
  config_.loop.watch_period_s = 0.3f;  // watches 0 s and 0.3 s into the 0.6 s motion ...
  config_.perception.detect_markers = true;
  config_.perception_delay_s = 0.35f;  // ... the second arriving 0.05 s after its end
  MarathonLoop loop = make_loop();
  ASSERT_EQ(loop.validate(), Status::kOk);
  loop.reset(JointArray<float>{});
  std::array<int, 64> at{};
  const std::size_t looks = run(loop, 200, false, at);
  ASSERT_GE(looks, 2u);
  EXPECT_EQ(at[0], 35) << "the look's own perception";
  // The motion plays from tick 35: the first watch reads at 36 and its result arrives at 71; the
  // next reads at 72 and arrives at 107, after the motion's end at 95; only then does the look
  // read its frame, at 108, and decide at 143 (without waiting, at about 131).
  EXPECT_EQ(at[1], 143);
}

TEST_F(MarathonLoopTest, TheFinishStopsItAndTheServosHoldTheLastPose) {
  config_.loop.settle_s = 0.1f;
  MarathonLoop loop = make_loop();
  loop.reset(JointArray<float>{});
  std::array<int, 64> at{};
  EXPECT_EQ(run(loop, 50, true, at), 1u);
  EXPECT_TRUE(loop.stopped());
  EXPECT_TRUE(last_.stopped);
  EXPECT_EQ(loop.state().mode, decision::Mode::kFinished);
  EXPECT_EQ(servos_.writes, 50);
  EXPECT_FLOAT_EQ(servos_.last[static_cast<std::size_t>(Joint::kLeftKnee)], 0.0f);
}

TEST_F(MarathonLoopTest, ACameraThatFailsIsNoLineNotACrash) {
  camera_.fail = true;
  config_.loop.settle_s = 0.0f;
  MarathonLoop loop = make_loop();
  loop.reset(JointArray<float>{});
  LoopTick tick;
  std::uint32_t ticks = 0;
  for (; ticks < 100 && !tick.looked; ++ticks) {
    loop.tick(0.01f * static_cast<float>(ticks), false, tick);
    if (!tick.looked) {
      EXPECT_TRUE(tick.grab_failed) << ticks;
    }
  }
  ASSERT_TRUE(tick.looked);
  EXPECT_EQ(ticks, MarathonLoop::kMaxGrabRetries + 1) << "retried, then decided";
  EXPECT_FALSE(tick.frame_ok);
  EXPECT_FALSE(tick.seen.line.found);
  EXPECT_EQ(tick.perception_us, 0u);
  EXPECT_EQ(loop.grab_failures(), MarathonLoop::kMaxGrabRetries + 1);
}

// A frame refused once (a dropped frame) is read again the next tick: the decision sees the
// line instead of searching for it.
TEST_F(MarathonLoopTest, ARefusedFrameIsReadAgainNextTick) {
  camera_.fail_first = 1;
  config_.loop.settle_s = 0.0f;
  MarathonLoop loop = make_loop();
  loop.reset(JointArray<float>{});
  LoopTick tick;
  loop.tick(0.0f, false, tick);
  EXPECT_FALSE(tick.looked);
  EXPECT_TRUE(tick.grab_failed);
  loop.tick(0.01f, false, tick);
  ASSERT_TRUE(tick.looked);
  EXPECT_FALSE(tick.grab_failed);
  EXPECT_TRUE(tick.frame_ok);
  EXPECT_TRUE(tick.seen.line.found);
  EXPECT_EQ(camera_.grabs, 2);
  EXPECT_EQ(loop.grab_failures(), 1u);
}

// A marker seen only while the robot walked (a long motion can walk past one the look before
// could not see yet) reaches the next decision, nearer by what the motion walked after it: as
// measured, by which the line is carried too, not as the motion's nominal displacement says.
TEST_F(MarathonLoopTest, AMarkerWatchedForWhileWalkingReachesTheNextDecision) {
  motions_[0].has_measured = true;
  motions_[0].measured = {0.09f, 0.0f, 0.0f};
  config_.loop.settle_s = 0.2f;
  config_.loop.watch_period_s = 0.25f;
  config_.perception.detect_markers = true;
  camera_.marker_on_grab = 3;  // the second watch of the first motion
  MarathonLoop loop = make_loop();
  ASSERT_EQ(loop.validate(), Status::kOk);
  loop.reset(JointArray<float>{});
  LoopTick tick;
  int looks = 0, watches = 0;
  for (int i = 0; i < 200 && looks < 2; ++i) {
    loop.tick(static_cast<float>(i) * kPeriodS, false, tick);
    looks += tick.looked ? 1 : 0;
    watches += tick.watched ? 1 : 0;
  }
  ASSERT_EQ(looks, 2);
  EXPECT_EQ(watches, 3) << "at the 0.6 s motion's start, 0.25 s and 0.5 s into it";
  EXPECT_FALSE(tick.seen.marker.found) << "the look's own frame shows none";
  ASSERT_TRUE(tick.marker.found);
  EXPECT_EQ(tick.marker.direction, decision::MarkerDirection::kForward);
  // Where that frame put it, less what the motion (0.09 m measured) still walked after 0.25 s
  // of its 0.6.
  const decision::Perception seen = perceive_grab(camera_.marker_on_grab);
  ASSERT_TRUE(seen.marker.found);
  EXPECT_NEAR(tick.marker.distance_m, seen.marker.distance_m - 0.09f * (1.0f - 0.25f / 0.6f),
              0.004f);
  EXPECT_EQ(loop.state().marker, decision::MarkerDirection::kForward) << "the decision took it";
}

TEST_F(MarathonLoopTest, WithoutWatchingTheCameraIsReadOnlyToLook) {
  config_.loop.settle_s = 0.2f;
  config_.loop.watch_period_s = 0.0f;
  config_.perception.detect_markers = true;
  MarathonLoop loop = make_loop();
  loop.reset(JointArray<float>{});
  std::array<int, 64> at{};
  const std::size_t looks = run(loop, 300, false, at);
  EXPECT_EQ(static_cast<std::size_t>(camera_.grabs), looks);
}

// A chained library: forward and the turns are walks, a side step stands, and walk_start and
// walk_stop lead into and out of the walking.
class ChainedLoopTest : public MarathonLoopTest {
 protected:
  void SetUp() override {
    MarathonLoopTest::SetUp();
    chained_ = {chain(make_motion("forward", 0.6f, 0.06f, 0.0f), gait::Chain::kWalk),
                chain(make_motion("turn_left", 0.6f, 0.05f, 0.3f), gait::Chain::kWalk),
                chain(make_motion("turn_right", 0.6f, 0.05f, -0.3f), gait::Chain::kWalk),
                make_motion("side", 0.4f, 0.0f, 0.0f)};
    use_table(chained_, chained_entries_);
    walk_start_ = chain(make_motion("walk_start", 0.3f, 0.02f, 0.0f), gait::Chain::kStart);
    walk_stop_ = chain(make_motion("walk_stop", 0.3f, 0.01f, 0.0f), gait::Chain::kStop);
    config_.walk_start = &walk_start_;
    config_.walk_stop = &walk_stop_;
    config_.loop.settle_s = 0.2f;
    config_.loop.look_ahead_s = 0.0f;
    config_.loop.walk_look_ahead_s = 0.15f;
  }

  static gait::Motion chain(gait::Motion m, gait::Chain state) {
    m.chain = state;
    return m;
  }

  // Runs `ticks` periods from `first` on, recording each motion as it begins to play (in
  // `played_`) and the ticks the player stood idle after the first motion began.
  void play(MarathonLoop& loop, int first, int ticks, bool finish = false) {
    for (int i = first; i < first + ticks; ++i) {
      LoopTick tick;
      loop.tick(static_cast<float>(i) * kPeriodS, finish, tick);
      if (tick.looked) looks_.push_back(tick);
      const gait::Motion* now = loop.player().current();
      if (now != nullptr && (now != last_playing_ || loop.player().motions_completed() != count_)) {
        if (played_.size() < played_.capacity()) played_.push_back(now);
      }
      if (now == nullptr && !played_.empty()) ++idle_ticks_;
      last_playing_ = now;
      count_ = loop.player().motions_completed();
    }
  }

  // A fixed-capacity list (the test runs under the core's no-heap checks too).
  template <class T>
  struct List {
    std::array<T, 32> items{};
    std::size_t count = 0;
    void push_back(const T& t) {
      if (count < items.size()) items[count++] = t;
    }
    std::size_t size() const { return count; }
    std::size_t capacity() const { return items.size(); }
    bool empty() const { return count == 0; }
    const T& operator[](std::size_t i) const { return items[i]; }
  };

  std::array<gait::Motion, 4> chained_;
  std::array<planner::BasicMotion, 4> chained_entries_{};
  gait::Motion walk_start_, walk_stop_;
  List<const gait::Motion*> played_;
  List<LoopTick> looks_;
  const gait::Motion* last_playing_ = nullptr;
  std::size_t count_ = 0;
  int idle_ticks_ = 0;
};

TEST_F(ChainedLoopTest, AWalkChosenStandingStartsWithWalkStartAndWalksFollowWalksWithoutAStop) {
  MarathonLoop loop = make_loop();
  ASSERT_EQ(loop.validate(), Status::kOk);
  loop.reset(JointArray<float>{});
  play(loop, 0, 300);
  ASSERT_GE(played_.size(), 5u);
  EXPECT_EQ(played_[0], &walk_start_);
  for (std::size_t k = 1; k < played_.size(); ++k) EXPECT_EQ(played_[k], &chained_[0]) << k;
  EXPECT_EQ(idle_ticks_, 0) << "the walks follow each other, looked for while walking";
  ASSERT_GE(looks_.size(), 2u);
  EXPECT_EQ(looks_[0].bridge, &walk_start_);
  EXPECT_TRUE(looks_[0].queued);
  EXPECT_EQ(looks_[1].bridge, nullptr);
  // The first look while walking comes 0.15 s before the first forward ends: after the settle
  // (20 ticks), walk_start (30) and 45 ticks of forward.
  EXPECT_NEAR(looks_[1].frame_time_s, 0.95f, 0.021f);
}

TEST_F(ChainedLoopTest, AStandingMotionWhileWalkingGetsWalkStopFirstAndWalkingAgainWalkStart) {
  MarathonLoop loop = make_loop();
  loop.reset(JointArray<float>{});
  play(loop, 0, 120);  // walking forward
  ASSERT_GE(played_.size(), 2u);
  // The decision now asks for the side step, a standing motion.
  config_.controller.intent_motion[static_cast<std::size_t>(decision::Intent::kForward)] = 3;
  const std::size_t before = played_.size();
  play(loop, 120, 100);
  config_.controller.intent_motion[static_cast<std::size_t>(decision::Intent::kForward)] = 0;
  play(loop, 220, 200);
  ASSERT_GE(played_.size(), before + 4);
  EXPECT_EQ(played_[before], &walk_stop_);
  EXPECT_EQ(played_[before + 1], &chained_[3]);
  EXPECT_EQ(played_[before + 2], &walk_start_);
  EXPECT_EQ(played_[before + 3], &chained_[0]);
  bool stop_bridged = false;
  for (std::size_t k = 0; k < looks_.size(); ++k) {
    if (looks_[k].step.motion == 3) stop_bridged = looks_[k].bridge == &walk_stop_;
  }
  EXPECT_TRUE(stop_bridged);
}

TEST_F(ChainedLoopTest, TheFinishWhileWalkingStopsThroughWalkStop) {
  MarathonLoop loop = make_loop();
  loop.reset(JointArray<float>{});
  play(loop, 0, 120);
  ASSERT_GE(played_.size(), 2u);
  const std::size_t before = played_.size();
  play(loop, 120, 200, true);
  EXPECT_TRUE(loop.stopped());
  ASSERT_EQ(played_.size(), before + 1);
  EXPECT_EQ(played_[before], &walk_stop_);
  EXPECT_FALSE(loop.player().busy()) << "standing after walk_stop";
}

// The decision plans from where the chosen motion begins. A turning walk still turns when the
// loop looks ahead; the straight line ahead will lie turned the other way by then.
TEST_F(ChainedLoopTest, TheLineIsCarriedToWhereTheNextMotionBegins) {
  config_.controller.intent_motion[static_cast<std::size_t>(decision::Intent::kForward)] = 1;
  config_.controller.decision.heading_tolerance_rad = 0.5f;  // the decision follows the line
  walk_start_.displacement.dtheta_rad = 0.2f;                // a start that turns, to show its part
  MarathonLoop loop = make_loop();
  loop.reset(JointArray<float>{});
  play(loop, 0, 120);
  ASSERT_GE(looks_.size(), 2u);
  // From standing, past walk_start: the line lies 0.2 rad to the right of the robot then.
  EXPECT_NEAR(looks_[0].seen.line.heading_rad, 0.0f, 0.02f);
  EXPECT_NEAR(looks_[0].step.decision.goal_theta_rad, -0.2f, 0.03f);
  // While turn_left plays, 0.15 s of its 0.6 s (a quarter of 0.3 rad) are still to come.
  EXPECT_NEAR(looks_[1].step.decision.goal_theta_rad - looks_[1].seen.line.heading_rad, -0.075f,
              0.03f);
  EXPECT_NEAR(looks_[1].heading.heading_rad, 0.075f, 1e-4f) << "the heading cue turns with it";
}

// A marker watched for while walk_start plays reaches the decision after the walk behind it:
// nearer by what walk_start still walked after its frame and by all of the walk, not by the
// walk's rest after the look alone. Left 0.2 m too far, a corner's marker let the robot take
// the corner that far past it and miss the line beyond.
TEST_F(ChainedLoopTest, AMarkerWatchedInTheBridgeIsCarriedByTheWalkAfterIt) {
  chained_[0].has_measured = true;
  chained_[0].measured = {0.3f, 0.0f, 0.0f};
  config_.loop.watch_period_s = 0.25f;
  config_.perception.detect_markers = true;
  // Grab 1 is the first look, standing; grab 2 the watch at walk_start's start, grab 3 the one
  // 0.25 s into its 0.3 s.
  camera_.marker_on_grab = 3;
  MarathonLoop loop = make_loop();
  ASSERT_EQ(loop.validate(), Status::kOk);
  loop.reset(JointArray<float>{});
  play(loop, 0, 120);
  ASSERT_GE(looks_.size(), 2u);
  ASSERT_EQ(looks_[0].bridge, &walk_start_);
  const LoopTick& look = looks_[1];
  EXPECT_FALSE(look.seen.marker.found) << "the look's own frame shows none";
  ASSERT_TRUE(look.marker.found);
  const decision::Perception seen = perceive_grab(camera_.marker_on_grab);
  ASSERT_TRUE(seen.marker.found);
  // walk_start's last 0.05 s of 0.02 m, then forward's 0.45 s of 0.6 s of 0.3 m before the
  // look's frame.
  const float walked_m = 0.02f * (0.05f / 0.3f) + 0.3f * (0.45f / 0.6f);
  EXPECT_NEAR(look.marker.distance_m, seen.marker.distance_m - walked_m, 0.011f);
  // The decision plans from forward's end.
  EXPECT_NEAR(loop.state().marker_ahead_m, seen.marker.distance_m - walked_m - 0.3f * 0.25f,
              0.011f);
}

TEST_F(ChainedLoopTest, ValidateRefusesWalksWithoutAStartOrStop) {
  config_.walk_stop = nullptr;
  {
    MarathonLoop loop = make_loop();
    expect_core_error(Status::kInvalidArgument);
    EXPECT_EQ(loop.validate(), Status::kInvalidArgument);
  }
  config_.walk_stop = &walk_start_;  // not a stop
  MarathonLoop loop = make_loop();
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(loop.validate(), Status::kInvalidArgument);
}

TEST_F(MarathonLoopTest, ValidateRefusesMissingMotionsAndNegativeTimes) {
  config_.motions[1] = nullptr;
  {
    MarathonLoop loop = make_loop();
    expect_core_error(Status::kInvalidArgument);
    EXPECT_EQ(loop.validate(), Status::kInvalidArgument);
  }
  config_.motions[1] = &motions_[1];
  config_.loop.look_ahead_s = -0.1f;
  {
    MarathonLoop loop = make_loop();
    expect_core_error(Status::kOutOfRange);  // naming look_ahead_s
    expect_core_error(Status::kInvalidArgument);
    EXPECT_EQ(loop.validate(), Status::kInvalidArgument);
  }
  config_.loop.look_ahead_s = 0.0f;
  config_.perception_delay_s = -0.01f;
  {
    MarathonLoop loop = make_loop();
    expect_core_error(Status::kInvalidArgument);
    EXPECT_EQ(loop.validate(), Status::kInvalidArgument);
  }
  config_.perception_delay_s = 0.0f;
  config_.loop.watch_period_s = -0.25f;
  MarathonLoop loop = make_loop();
  expect_core_error(Status::kOutOfRange);
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(loop.validate(), Status::kInvalidArgument);
}

}  // namespace
}  // namespace stride::marathon
