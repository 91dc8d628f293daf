// The ARM cost probe: calls each core function of the marathon's loop on fixed inputs, each call
// between stride_probe_begin() and stride_probe_end(), whose guest instructions the project's
// qemu plugin (insn_count_plugin.c) counts. After each region it prints one JSON line, {"call",
// "reps", "result"}: run.py pairs the n-th line with the plugin's n-th count. `result` sums up
// what the call computed, so a change that alters results shows in the output.
//
//   stride-arm-probe --frames DIR [--list] [PREFIX...]
//
// runs every call whose name starts with one of the PREFIXes (all without any).
#include <cinttypes>
#include <cstddef>
#include <cstdio>
#include <cstring>

#include "bench_inputs.h"
#include "stride/decision/line_perception.h"
#include "stride/gait/keyframe_player.h"
#include "stride/marathon/marathon_loop.h"
#include "stride/math/se2.h"
#include "stride/planner/local_planner.h"
#include "stride/vision/seed_fill.h"

// The region markers: out of line, so that a call of each starts a translation block.
extern "C" __attribute__((noinline)) void stride_probe_begin() { __asm__ volatile(""); }
extern "C" __attribute__((noinline)) void stride_probe_end() { __asm__ volatile(""); }

// The calibration loop: exactly 2 n + 1 instructions for n >= 1 (subs, bne per turn; bx lr).
extern "C" void stride_calibration_loop(std::uint32_t n);
__asm__(
    ".text\n"
    ".global stride_calibration_loop\n"
    ".type stride_calibration_loop, %function\n"
    "stride_calibration_loop:\n"
    "1: subs r0, r0, #1\n"
    "   bne 1b\n"
    "   bx lr\n"
    ".size stride_calibration_loop, .-stride_calibration_loop\n");

namespace stride::bench_arm {
namespace {

const char* g_frames_dir = nullptr;
bool g_list = false;
int g_prefix_count = 0;
char** g_prefixes = nullptr;
int g_failures = 0;

bool selected(const char* name) {
  if (g_prefix_count == 0) return true;
  for (int i = 0; i < g_prefix_count; ++i) {
    if (std::strncmp(name, g_prefixes[i], std::strlen(g_prefixes[i])) == 0) return true;
  }
  return false;
}

void report(const char* name, int reps, const char* result) {
  std::printf("{\"call\": \"%s\", \"reps\": %d, \"result\": \"%s\"}\n", name, reps, result);
  std::fflush(stdout);
}

// Runs `call` as one counted region when `name` is selected, then prints its line.
template <class F>
void region(const char* name, int reps, F&& call) {
  if (!selected(name)) return;
  if (g_list) {
    std::printf("%s\n", name);
    return;
  }
  char result[256] = "";
  stride_probe_begin();
  call(result, sizeof result);
  stride_probe_end();
  report(name, reps, result);
}

void fail(const char* what) {
  std::fprintf(stderr, "stride-arm-probe: %s\n", what);
  ++g_failures;
}

// ---- frames

constexpr const char* kImages[] = {"0", "560", "740", "900"};
struct Size {
  int width_px, height_px;
};
constexpr Size kSizes[] = {{320, 240}, {640, 480}};
constexpr vision::PixelFormat kFormats[] = {vision::PixelFormat::kRgb24,
                                            vision::PixelFormat::kYuyv};

const char* format_name(vision::PixelFormat f) {
  return f == vision::PixelFormat::kYuyv ? "yuyv" : "rgb";
}

std::uint8_t g_frame[config::kMaxImagePixels * 3];

// Reads tests/data's frame `image` at `size` in `format` (gen_inputs.py made it).
bool load_frame(const char* image, Size size, vision::PixelFormat format, vision::ImageView& out) {
  char path[512];
  std::snprintf(path, sizeof path, "%s/image%s_%dx%d.%s", g_frames_dir, image, size.width_px,
                size.height_px, format_name(format));
  std::FILE* f = std::fopen(path, "rb");
  const std::size_t bytes = static_cast<std::size_t>(size.width_px * size.height_px) *
                            static_cast<std::size_t>(vision::bytes_per_pixel(format));
  const std::size_t got = f != nullptr ? std::fread(g_frame, 1, bytes, f) : 0;
  if (f != nullptr) std::fclose(f);
  if (got != bytes) {
    std::fprintf(stderr, "stride-arm-probe: %s: cannot read %zu bytes\n", path, bytes);
    ++g_failures;
    return false;
  }
  out = vision::ImageView{g_frame, size.width_px, size.height_px,
                          size.width_px * vision::bytes_per_pixel(format), format};
  return true;
}

// ---- vision

struct Vision {
  vision::ColorConfig colors = marathon_colors();
  vision::ColorTable table{};
};
Vision g_vision;
decision::PerceptionWork g_work;

// FNV-1a over the blobs' integer fields: a fingerprint of the segmentation.
std::uint32_t blob_hash(const vision::BlobList& blobs) {
  std::uint32_t h = 2166136261u;
  const auto mix = [&h](std::uint32_t v) {
    for (int k = 0; k < 4; ++k) h = (h ^ ((v >> (8 * k)) & 0xFFu)) * 16777619u;
  };
  for (std::size_t k = 0; k < blobs.count; ++k) {
    const vision::Blob& b = blobs.blobs[k];
    mix(b.color), mix(b.accepted), mix(b.n_high), mix(b.n_low);
    mix(b.x0), mix(b.y0), mix(b.x1), mix(b.y1), mix(b.seed_x), mix(b.seed_y);
  }
  return h;
}

decision::PerceptionConfig perception_config(Size size, bool markers) {
  decision::PerceptionConfig p;
  p.table = &g_vision.table;
  p.colors = &g_vision.colors;
  p.line_color = kColor_line;
  // The camera's intrinsics scaled to the frame, as host::CameraConfig::scaled_to.
  const float sx = static_cast<float>(size.width_px) / static_cast<float>(kCamera.width_px);
  const float sy = static_cast<float>(size.height_px) / static_cast<float>(kCamera.height_px);
  p.intrinsics.width_px = size.width_px;
  p.intrinsics.height_px = size.height_px;
  p.intrinsics.fx_px = kCamera.fx_px * sx;
  p.intrinsics.fy_px = kCamera.fy_px * sy;
  p.intrinsics.cx_px = (kCamera.cx_px + 0.5f) * sx - 0.5f;
  p.intrinsics.cy_px = (kCamera.cy_px + 0.5f) * sy - 0.5f;
  p.camera = vision::make_camera_pose(
      kCamera.x_m, kCamera.y_m, kCamera.height_m, math::deg_to_rad(kCamera.yaw_deg),
      math::deg_to_rad(kCamera.pitch_down_deg), math::deg_to_rad(kCamera.roll_deg));
  p.detect_markers = markers;
  p.marker_dark_color = kColor_marker_dark;
  p.marker_light_color = kColor_marker_light;
  return p;
}

void perception_result(const decision::Perception& p, char* result, std::size_t size) {
  std::snprintf(result, size, "line %d offset %.5f heading %.5f marker %d dir %d conf %.5f",
                p.line.found ? 1 : 0, static_cast<double>(p.line.offset_m),
                static_cast<double>(p.line.heading_rad), p.marker.found ? 1 : 0,
                static_cast<int>(p.marker_fit.direction),
                static_cast<double>(p.marker_fit.confidence));
}

void vision_calls() {
  if (vision::build_color_table(g_vision.colors, g_vision.table) != Status::kOk) {
    fail("marathon colours rejected by build_color_table");
    return;
  }
  for (const char* what : {"seed_fill", "perceive_line", "perceive_line_markers"}) {
    for (Size size : kSizes) {
      for (vision::PixelFormat format : kFormats) {
        for (const char* image : kImages) {
          char name[128];
          std::snprintf(name, sizeof name, "%s/%dx%d_%s/image%s", what, size.width_px,
                        size.height_px, format_name(format), image);
          if (!selected(name)) continue;
          vision::ImageView view;
          if (!g_list && !load_frame(image, size, format, view)) continue;
          if (std::strcmp(what, "seed_fill") == 0) {
            region(name, 1, [&](char* result, std::size_t n) {
              const Status s = vision::seed_fill(g_vision.table, g_vision.colors, view,
                                                 g_work.vision.fill, g_work.vision.blobs);
              std::snprintf(result, n, "status %d blobs %zu runs %" PRIu32 " hash %08" PRIx32,
                            static_cast<int>(s), g_work.vision.blobs.count,
                            g_work.vision.blobs.runs, blob_hash(g_work.vision.blobs));
            });
          } else {
            const decision::PerceptionConfig config =
                perception_config(size, std::strcmp(what, "perceive_line_markers") == 0);
            region(name, 1, [&](char* result, std::size_t n) {
              decision::Perception p;
              const Status s = decision::perceive_line(config, view, g_work, p);
              if (s != Status::kOk) fail("perceive_line failed");
              perception_result(p, result, n);
            });
          }
        }
      }
    }
  }
}

// ---- gait

gait::Motion g_forward;

bool make_forward() {
  if (gait::set_name(g_forward.name, "forward") != Status::kOk) return false;
  g_forward.duration_s = kForwardDuration_s;
  g_forward.displacement = {kMotionTable[0].dx_m, kMotionTable[0].dy_m, kMotionTable[0].dtheta_rad};
  for (std::size_t k = 0; k < kForwardKeyframes; ++k) {
    gait::Keyframe key;
    key.time_s = kForwardKeyframe[k][0];
    for (std::size_t j = 0; j < kNumJoints; ++j) key.angle_rad[j] = kForwardKeyframe[k][j + 1];
    if (gait::add_keyframe(g_forward, key) != Status::kOk) return false;
  }
  return true;
}

void gait_calls() {
  if (!make_forward()) {
    fail("forward motion rejected");
    return;
  }
  constexpr int kTicks = 300;  // the motion's 3 s at 100 Hz
  static const gait::RobotModel model = gait::hit2_fixture();
  gait::KeyframePlayer player(model, gait::PlayerParams{});
  if (player.enqueue(g_forward) != Status::kOk) fail("enqueue forward");
  JointArray<float> targets{};
  region("keyframe_player_tick/forward", kTicks, [&](char* result, std::size_t n) {
    float sum = 0.0f;
    for (int i = 0; i < kTicks; ++i) {
      player.tick(targets);
      sum += targets[static_cast<std::size_t>(Joint::kLeftKnee)];
    }
    std::snprintf(result, n, "left knee sum %.5f", static_cast<double>(sum));
  });
}

// ---- planner

struct Goal {
  const char* name;
  float x_m, y_m, theta_rad;
};
// The two goals, then goals of the marathon's range: ahead, off to a side, turned.
constexpr Goal kGoals[] = {
    {"0.5,0,0", 0.5f, 0.0f, 0.0f},         {"0.75,0.2,0.5", 0.75f, 0.2f, 0.5f},
    {"0.4,0.05,0.1", 0.4f, 0.05f, 0.1f},   {"0.3,-0.1,-0.3", 0.3f, -0.1f, -0.3f},
    {"0.6,0.1,0.2", 0.6f, 0.1f, 0.2f},     {"0.2,0,0.5", 0.2f, 0.0f, 0.5f},
    {"0.8,-0.2,-0.4", 0.8f, -0.2f, -0.4f}, {"0,0,0.8", 0.0f, 0.0f, 0.8f},
    {"1.2,0.3,0.6", 1.2f, 0.3f, 0.6f},     {"0.39,0,0", 0.39f, 0.0f, 0.0f},
};

// The goal of kGoals that no sequence of the marathon's tolerances reaches.
constexpr std::ptrdiff_t kUnreachableGoal = 5;

void plan_result(Status s, const planner::Plan& plan, char* result, std::size_t size) {
  int at =
      std::snprintf(result, size, "status %d plan %d reached %d energy %.5f nodes %" PRIu32 " seq",
                    static_cast<int>(s), static_cast<int>(plan.status), plan.reached ? 1 : 0,
                    static_cast<double>(plan.energy), plan.evaluated);
  for (std::size_t k = 0; k < plan.count && at > 0 && static_cast<std::size_t>(at) < size; ++k) {
    at += std::snprintf(result + at, size - static_cast<std::size_t>(at), " %d", plan.motion[k]);
  }
}

void planner_calls() {
  const planner::MotionTable table{kMotionTable, kMotionCount};
  const decision::PlanParams marathon_plan{};
  for (std::size_t horizon : {std::size_t{3}, std::size_t{6}}) {
    for (const Goal& goal : kGoals) {
      // Horizon 6 on the two goals, and on the one that nothing reaches (0.2,0,0.5),
      // which runs into the node budget: the rest repeat what horizon 3 shows.
      const std::ptrdiff_t goal_index = &goal - kGoals;
      if (horizon == 6 && goal_index >= 2 && goal_index != kUnreachableGoal) continue;
      char name[96];
      std::snprintf(name, sizeof name, "plan_exact/h%zu/%s", horizon, goal.name);
      planner::PlanRequest request;
      request.goal = math::Pose2{goal.x_m, goal.y_m, goal.theta_rad};
      request.horizon = horizon;
      request.pos_tol_m = marathon_plan.pos_tol_m;
      request.angle_tol_rad = marathon_plan.angle_tol_rad;
      request.angle_weight_m_per_rad = marathon_plan.angle_weight_m_per_rad;
      region(name, 1, [&](char* result, std::size_t n) {
        planner::Plan plan;
        const Status s = planner::plan_exact(table, request, plan);
        plan_result(s, plan, result, n);
      });
      // The same under PlanRequest's default tolerances (3 cm, 10 deg): a harder search.
      std::snprintf(name, sizeof name, "plan_exact/h%zu_tol3cm/%s", horizon, goal.name);
      if (goal_index >= 2) continue;
      const planner::PlanRequest defaults{request.goal, horizon};
      region(name, 1, [&](char* result, std::size_t n) {
        planner::Plan plan;
        const Status s = planner::plan_exact(table, defaults, plan);
        plan_result(s, plan, result, n);
      });
    }
  }
}

// ---- the marathon loop

class FrameCamera : public hal::Camera {
 public:
  Status grab(hal::FrameBuffer& frame) override {
    const std::size_t bytes = static_cast<std::size_t>(view.height_px * view.stride_bytes);
    if (frame.capacity_bytes < bytes) return Status::kCapacityExceeded;
    std::memcpy(frame.data, view.data, bytes);
    frame.width = static_cast<std::uint16_t>(view.width_px);
    frame.height = static_cast<std::uint16_t>(view.height_px);
    frame.format = hal::PixelFormat::kYuyv;
    return Status::kOk;
  }
  vision::ImageView view{};
};

class LevelTilt : public hal::TiltSensor {
 public:
  Status read(hal::Tilt& tilt) override {
    tilt = hal::Tilt{};
    return Status::kOk;
  }
};

class NullServos : public hal::ServoBus {
 public:
  Status set_targets(const JointArray<float>&, std::uint16_t) override { return Status::kOk; }
  Status read_status(JointArray<hal::ServoStatus>&) override { return Status::kOk; }
  Status set_torque(bool) override { return Status::kOk; }
};

class TickClock : public hal::Clock {
 public:
  std::uint64_t now_us() const override { return us += 10; }
  mutable std::uint64_t us = 0;
};

std::uint8_t g_loop_frame[config::kMaxImageWidth * config::kMaxImageHeight * 2];

// 8 s of the loop at 100 Hz on image0 at 320x240 YUYV, with the marathon's defaults; every
// entry of the table plays the `forward` keyframes (the probe embeds only that motion's).
void loop_calls() {
  constexpr Size kSize{320, 240};
  if (!selected("marathon_loop")) return;
  FrameCamera camera;
  if (!g_list && !load_frame("0", kSize, vision::PixelFormat::kYuyv, camera.view)) return;
  if (!g_list && g_forward.keyframe_count == 0 && !make_forward()) return fail("forward motion");
  static marathon::MarathonLoopConfig config;
  const marathon::MarathonParams params{};
  config.controller.decision = params.decision;
  config.controller.plan = params.plan;
  config.controller.intent_motion.fill(decision::kNoMotion);
  for (std::size_t intent = 0; intent < decision::kIntentCount; ++intent) {
    const char* name = decision::intent_motion_name(static_cast<decision::Intent>(intent));
    for (std::size_t k = 0; name != nullptr && k < kMotionCount; ++k) {
      if (std::strcmp(kMotionNames[k], name) == 0) {
        config.controller.intent_motion[intent] = static_cast<std::int16_t>(k);
      }
    }
  }
  config.perception = perception_config(kSize, true);
  config.perception.params = params.perception;
  config.table = planner::MotionTable{kMotionTable, kMotionCount};
  for (std::size_t k = 0; k < kMotionCount; ++k) config.motions[k] = &g_forward;
  config.loop = params.loop;
  LevelTilt tilt;
  NullServos servos;
  TickClock clock;
  static const gait::RobotModel model = gait::hit2_fixture();
  marathon::MarathonLoop loop(model, config, camera, tilt, servos, clock,
                              hal::FrameBuffer{g_loop_frame, sizeof g_loop_frame}, g_work);
  if (!g_list && loop.validate() != Status::kOk) return fail("marathon loop config rejected");
  loop.reset(JointArray<float>{});
  if (g_list) {
    std::printf("marathon_loop/tick\nmarathon_loop/look\nmarathon_loop/watch\n");
    return;
  }
  for (int i = 0; i < 800; ++i) {
    marathon::LoopTick tick;
    stride_probe_begin();
    loop.tick(static_cast<float>(i) * 0.01f, false, tick);
    stride_probe_end();
    char result[160];
    std::snprintf(result, sizeof result, "motion %d perception %d line %d", tick.step.motion,
                  static_cast<int>(tick.perception_status), tick.seen.line.found ? 1 : 0);
    const char* kind = tick.looked    ? "marathon_loop/look"
                       : tick.watched ? "marathon_loop/watch"
                                      : "marathon_loop/tick";
    report(kind, 1, tick.looked || tick.watched ? result : "");
  }
}

// ---- calibration

volatile std::uint32_t g_turns_small = 1000, g_turns_large = 100000;

void calibration_calls() {
  region("calibration/empty", 1, [](char*, std::size_t) {});
  region("calibration/loop_1000", 1,
         [](char*, std::size_t) { stride_calibration_loop(g_turns_small); });
  region("calibration/loop_100000", 1,
         [](char*, std::size_t) { stride_calibration_loop(g_turns_large); });
}

}  // namespace
}  // namespace stride::bench_arm

int main(int argc, char** argv) {
  using namespace stride::bench_arm;
  int i = 1;
  for (; i < argc && argv[i][0] == '-'; ++i) {
    if (std::strcmp(argv[i], "--frames") == 0 && i + 1 < argc) {
      g_frames_dir = argv[++i];
    } else if (std::strcmp(argv[i], "--list") == 0) {
      g_list = true;
    } else {
      std::fprintf(stderr, "stride-arm-probe: unknown flag '%s' (--frames DIR, --list)\n", argv[i]);
      return 2;
    }
  }
  if (g_frames_dir == nullptr && !g_list) {
    std::fprintf(stderr, "stride-arm-probe: --frames DIR is required\n");
    return 2;
  }
  g_prefix_count = argc - i;
  g_prefixes = argv + i;
  calibration_calls();
  vision_calls();
  gait_calls();
  planner_calls();
  loop_calls();
  return g_failures == 0 ? 0 : 1;
}
