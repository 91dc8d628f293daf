// stride-servo-emu: a C3024 board with 24 simulated servos on a pseudo-terminal, for users
// without hardware and for the tests. Tells the pty's path on stderr when ready, and prints one
// JSON object (the link and its statistics) when stopped (SIGINT, SIGTERM or --duration-s).
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <thread>

#include "c3024/emulator.h"
#include "stride/host/c3024_config.h"
#include "stride/host/cli.h"
#include "stride/host/motion_library.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

nlohmann::json stats_json(const stride::emu::EmulatorStats& s) {
  return {{"requests", s.requests},
          {"replies", s.replies},
          {"dropped", s.dropped},
          {"corrupted", s.corrupted},
          {"truncated", s.truncated},
          {"delayed", s.delayed},
          {"garbage_bursts", s.garbage_bursts},
          {"request_bytes_lost", s.request_bytes_lost},
          {"duplicates", s.duplicates},
          {"naks", s.naks},
          {"codes_received", s.codes_received},
          {"codes_ignored_busy", s.codes_ignored_busy},
          {"unknown_codes", s.unknown_codes},
          {"motions_played", s.motions_played},
          {"crc_errors", s.decoder_crc_errors},
          {"resyncs", s.decoder_resyncs}};
}

// Three demonstration motions a stock board program might hold: 1 stand, 2 crouch, 3 wave.
void add_demo_motions(stride::emu::C3024Emulator& emu) {
  using stride::index;
  using stride::Joint;
  stride::emu::Keyframe stand;
  stand.duration_ms = 300;
  stride::emu::Keyframe crouch;
  crouch.duration_ms = 400;
  for (Joint hip : {Joint::kRightHipPitch, Joint::kLeftHipPitch})
    crouch.angle_rad[index(hip)] = -0.4f;
  for (Joint knee : {Joint::kRightKnee, Joint::kLeftKnee}) crouch.angle_rad[index(knee)] = 0.8f;
  for (Joint ankle : {Joint::kRightAnklePitch, Joint::kLeftAnklePitch}) {
    crouch.angle_rad[index(ankle)] = -0.4f;
  }
  stride::emu::Keyframe up = stand;
  up.angle_rad[index(Joint::kRightShoulderRoll)] = -1.4f;
  stride::emu::Keyframe elbow = up;
  elbow.angle_rad[index(Joint::kRightElbow)] = 0.8f;
  emu.set_motion(1, {stand});
  emu.set_motion(2, {crouch, stand});
  emu.set_motion(3, {up, elbow, up, elbow, stand});
}

// A motion library as the board's stored basic motions: code k plays motions[k - 1], each
// keyframe reached at its time (RoboBASIC MOVE with the time since the previous keyframe).
std::size_t add_library_motions(stride::emu::C3024Emulator& emu, const std::string& path) {
  const auto library = stride::host::load_motion_library(path);
  for (std::size_t m = 0; m < library->count; ++m) {
    const stride::gait::Motion& motion = library->motions[m];
    std::vector<stride::emu::Keyframe> keyframes;
    float previous_s = 0.0f;
    for (std::size_t k = 0; k < motion.keyframe_count; ++k) {
      stride::emu::Keyframe frame;
      frame.angle_rad = motion.keyframes[k].angle_rad;
      frame.duration_ms =
          static_cast<std::uint32_t>((motion.keyframes[k].time_s - previous_s) * 1000.0f + 0.5f);
      previous_s = motion.keyframes[k].time_s;
      keyframes.push_back(frame);
    }
    emu.set_motion(static_cast<std::uint8_t>(m + 1), std::move(keyframes));
  }
  return library->count;
}

// What the command line asks for.
struct EmuOptions {
  std::string config_path;
  std::string link;
  std::uint32_t baud = 0;
  bool no_pace = false;
  stride::emu::FaultConfig faults;
  std::string dead_servo;
  std::string link_path;
  double duration_s = 0.0;
  std::string motions_path;
};

void add_options(CLI::App& app, EmuOptions& o) {
  app.add_option("--config", o.config_path, "C3024 link config (YAML), e.g. data/hal/c3024.yaml")
      ->check(CLI::ExistingFile);
  app.add_option("--link", o.link, "motion_code or streaming (overrides the config)");
  app.add_option("--baud", o.baud, "baud rate to pace the line at (default: config, else 9600)");
  app.add_flag("--no-pace", o.no_pace, "answer instantly instead of at the wire's speed");
  stride::emu::FaultConfig& faults = o.faults;
  app.add_option("--drop", faults.drop_rate, "probability a reply is lost")
      ->check(stride::host::FiniteRange(0.0, 1.0));
  app.add_option("--corrupt", faults.corrupt_rate, "probability a reply has a flipped bit")
      ->check(stride::host::FiniteRange(0.0, 1.0));
  app.add_option("--truncate", faults.truncate_rate, "probability a reply is cut short")
      ->check(stride::host::FiniteRange(0.0, 1.0));
  app.add_option("--garbage", faults.garbage_rate, "probability of junk bytes before a reply")
      ->check(stride::host::FiniteRange(0.0, 1.0));
  app.add_option("--delay-rate", faults.delay_rate, "probability a reply is held back")
      ->check(stride::host::FiniteRange(0.0, 1.0));
  app.add_option("--delay-ms", faults.delay_ms, "how long a delayed reply is held back")
      ->check(CLI::Range(0u, 10000u));
  app.add_option("--request-byte-loss", faults.request_byte_loss,
                 "probability a byte from the host is lost")
      ->check(stride::host::FiniteRange(0.0, 1.0));
  app.add_option("--dead-servo", o.dead_servo, "joint name of a servo that stops answering");
  app.add_option("--seed", faults.seed, "seed of the fault generator");
  app.add_option("--link-path", o.link_path, "also make a symlink to the pty here");
  app.add_option("--motions", o.motions_path,
                 "motion library (YAML): code k plays motions[k-1] (default: 3 demo motions)")
      ->check(CLI::ExistingFile);
  app.add_option("--duration-s", o.duration_s, "stop after this many seconds (0: run until killed)")
      ->check(stride::host::FiniteRange(0.0, 1e6));
}

// The link kind and baud rate from the config, --link and --baud; the dead servo's index.
stride::hal::c3024::LinkKind resolve_link(EmuOptions& o) {
  stride::hal::c3024::LinkKind kind = stride::hal::c3024::LinkKind::kMotionCode;
  std::uint32_t config_baud = 9600;
  if (!o.config_path.empty()) {
    const auto settings = stride::host::load_c3024_settings(o.config_path, o.link);
    kind = settings.link.kind;
    config_baud = settings.link.baud;
  } else if (!o.link.empty()) {
    kind = stride::host::parse_link_kind(o.link, "--link");
    config_baud = kind == stride::hal::c3024::LinkKind::kStreaming ? 115200 : 9600;
  }
  if (o.baud == 0) o.baud = config_baud;
  if (!stride::hal::c3024::valid(stride::hal::c3024::LinkConfig{kind, o.baud})) {
    throw stride::host::Error("--baud: " + std::to_string(o.baud) + " is not a standard rate");
  }
  if (!o.dead_servo.empty()) {
    for (std::size_t j = 0; j < stride::kNumJoints; ++j) {
      if (o.dead_servo == stride::kJointNames[j]) o.faults.dead_servo = static_cast<int>(j);
    }
    if (o.faults.dead_servo < 0) {
      throw stride::host::Error("--dead-servo: '" + o.dead_servo + "' is not a joint name");
    }
  }
  return kind;
}

// The target of the symlink at `path`; empty when there is none (no file, or not a symlink).
std::string link_target(const std::string& path) {
  char target[4096];
  const ssize_t n = ::readlink(path.c_str(), target, sizeof target - 1);
  return n > 0 ? std::string(target, static_cast<std::size_t>(n)) : std::string();
}

// --link-path takes the place of nothing or of a pty link (an earlier emulator's, left behind
// by a kill): any other file there is someone's, and is neither replaced nor deleted.
void make_link(const std::string& path, const std::string& device) {
  struct stat info {};
  if (::lstat(path.c_str(), &info) == 0) {
    if (!S_ISLNK(info.st_mode) || link_target(path).rfind("/dev/pts/", 0) != 0) {
      throw stride::host::Error("--link-path: " + path +
                                " exists and is not a pty link; it is left as it is");
    }
    ::unlink(path.c_str());
  }
  if (::symlink(device.c_str(), path.c_str()) != 0) {
    throw stride::host::Error("--link-path: cannot create symlink " + path + " (" +
                              std::strerror(errno) + ")");
  }
}

// Runs the emulator until a signal or --duration-s; tells the device on stderr at the start
// (a user connects to it while it runs), then prints the link and its statistics.
void run(EmuOptions& o) {
  const stride::hal::c3024::LinkKind kind = resolve_link(o);
  stride::emu::C3024Emulator emu(kind, o.baud, !o.no_pace, o.faults);
  nlohmann::json motions = {1, 2, 3};
  if (o.motions_path.empty()) {
    add_demo_motions(emu);
  } else {
    const std::size_t count = add_library_motions(emu, o.motions_path);
    motions = nlohmann::json::array();
    for (std::size_t m = 1; m <= count; ++m) motions.push_back(m);
  }
  try {
    emu.start();
  } catch (const std::runtime_error& e) {
    throw stride::host::Error(e.what());
  }
  if (!o.link_path.empty()) make_link(o.link_path, emu.device_path());
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::cerr << "stride-servo-emu: ready on " << emu.device_path()
            << (o.link_path.empty() ? "" : " (" + o.link_path + ")") << ", "
            << stride::host::link_kind_name(kind) << " at " << o.baud << " baud" << std::endl;
  const auto start = std::chrono::steady_clock::now();
  while (g_stop == 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    if (o.duration_s > 0.0 && elapsed.count() >= o.duration_s) break;
  }
  const auto stats = emu.stats();
  emu.stop();
  // Only the link made above, if it is still there.
  if (!o.link_path.empty() && link_target(o.link_path) == emu.device_path()) {
    ::unlink(o.link_path.c_str());
  }
  stride::host::print_json({{"device", emu.device_path()},
                            {"link", stride::host::link_kind_name(kind)},
                            {"baud", o.baud},
                            {"servos", stride::kNumJoints},
                            {"motion_codes", motions},
                            {"stats", stats_json(stats)}});
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"C3024 servo board emulator on a pseudo-terminal (both links, fault injection)",
               "stride-servo-emu"};
  EmuOptions options;
  add_options(app, options);
  app.callback([&] { run(options); });
  return stride::host::run_tool(app, argc, argv);
}
