// The C3024 board emulator behind stride-servo-emu: 24 simulated servos behind a pseudo-terminal,
// speaking both links of docs/c3024-protocol.md with the core's own codec, and injecting faults
// (dropped, corrupted, delayed, truncated replies, garbage, lost request bytes, a dead servo).
#pragma once

#include <atomic>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "stride/hal/c3024/frame.h"
#include "stride/hal/c3024/link_config.h"
#include "stride/hal/servo_bus.h"
#include "stride/hal/tilt_sensor.h"
#include "stride/joints.h"

namespace stride::emu {

/// Random faults, each drawn per reply (per echo on the motion-code link) or per request byte.
struct FaultConfig {
  double drop_rate = 0.0;      // the reply is never sent
  double corrupt_rate = 0.0;   // one random bit of the reply flipped
  double truncate_rate = 0.0;  // the reply cut short at a random byte
  double delay_rate = 0.0;     // the reply held back by delay_ms
  std::uint32_t delay_ms = 0;
  double garbage_rate = 0.0;       // 1-40 random bytes sent before the reply
  double request_byte_loss = 0.0;  // a byte from the host lost on its way in
  int dead_servo = -1;             // joint index of a servo that stops answering, -1 none
  std::uint32_t seed = 1;
};

/// A fault forced on the next reply, for deterministic tests.
enum class Fault : std::uint8_t { kNone, kDrop, kCorrupt, kTruncate, kDelay, kGarbage };

/// One keyframe of a stored basic motion, as the board's RoboBASIC program would MOVE to it.
struct Keyframe {
  JointArray<float> angle_rad{};
  std::uint32_t duration_ms = 0;
};

/// What the emulator saw and did.
struct EmulatorStats {
  std::uint64_t requests = 0;  // good request frames
  std::uint64_t replies = 0;   // replies or echoes handed to the line (faulted or not)
  std::uint64_t dropped = 0;
  std::uint64_t corrupted = 0;
  std::uint64_t truncated = 0;
  std::uint64_t delayed = 0;
  std::uint64_t garbage_bursts = 0;
  std::uint64_t request_bytes_lost = 0;
  std::uint64_t duplicates = 0;  // retransmissions answered without re-executing
  std::uint64_t naks = 0;
  std::uint64_t codes_received = 0;  // motion-code bytes read while idle
  std::uint64_t codes_ignored_busy = 0;
  std::uint64_t unknown_codes = 0;
  std::uint64_t motions_played = 0;
  std::uint32_t decoder_crc_errors = 0;
  std::uint32_t decoder_resyncs = 0;
};

/// A SET_TARGETS the board executed.
struct Executed {
  std::uint8_t seq = 0;
  JointArray<float> target_rad{};
  std::uint16_t move_time_ms = 0;
};

class C3024Emulator {
 public:
  /// `pace`: hold each request and reply for its time on the wire at `baud`, as a real UART.
  C3024Emulator(hal::c3024::LinkKind kind, std::uint32_t baud, bool pace, FaultConfig faults);
  ~C3024Emulator();
  C3024Emulator(const C3024Emulator&) = delete;
  C3024Emulator& operator=(const C3024Emulator&) = delete;

  /// Creates the pseudo-terminal (raw mode) and starts serving it on a thread.
  /// Throws std::runtime_error when openpty fails.
  void start();
  /// Stops the thread and closes the pty (idempotent).
  void stop();

  /// Path of the pty's slave side: open this as the serial port.
  const std::string& device_path() const { return device_path_; }

  /// Stores basic motion `code` (motion-code link).
  void set_motion(std::uint8_t code, std::vector<Keyframe> keyframes);
  /// Sets what the board's tilt sensor reads (READ_TILT).
  void set_tilt(const hal::Tilt& tilt);
  /// Forces faults on the next replies, in order.
  void force(std::initializer_list<Fault> faults);
  /// Replaces the random faults (the seed restarts the generator).
  void set_faults(const FaultConfig& faults);

  EmulatorStats stats() const;
  std::vector<Executed> executed() const;
  std::vector<std::uint8_t> motions_played() const;
  /// The servos now (positions interpolated to this instant).
  JointArray<hal::ServoStatus> servos() const;
  bool torque_on() const;

 private:
  struct Servo {
    float start_rad = 0.0f;
    float target_rad = 0.0f;
    std::uint64_t start_us = 0;
    std::uint64_t duration_us = 0;
  };
  struct Scheduled {
    std::uint64_t at_us = 0;
    Keyframe keyframe;
  };

  void run();
  void on_byte(std::uint8_t byte);
  void on_frame(const hal::c3024::Frame& request);
  void on_code(std::uint8_t code);
  void send(std::vector<std::uint8_t> bytes);
  void move_to(const JointArray<float>& target_rad, std::uint32_t move_time_ms);
  float position_locked(std::size_t joint, std::uint64_t now_us) const;
  bool chance(double rate);
  static std::uint64_t now_us();
  void pace(std::size_t bytes) const;

  const hal::c3024::LinkKind kind_;
  const std::uint32_t baud_;
  const bool pace_;
  FaultConfig faults_;
  std::mt19937 rng_;

  int master_fd_ = -1;
  int slave_fd_ = -1;
  std::string device_path_;
  std::thread thread_;
  std::atomic<bool> running_{false};

  mutable std::mutex mutex_;  // guards everything below
  hal::c3024::FrameDecoder decoder_;
  std::array<Servo, kNumJoints> servos_{};
  bool torque_on_ = false;
  hal::Tilt tilt_{};
  bool have_last_ = false;
  std::uint8_t last_seq_ = 0;
  std::uint8_t last_command_ = 0;
  std::vector<std::uint8_t> last_reply_;
  std::deque<Fault> forced_;
  std::map<std::uint8_t, std::vector<Keyframe>> motions_;
  std::deque<Scheduled> schedule_;
  std::uint64_t busy_until_us_ = 0;
  EmulatorStats stats_;
  std::vector<Executed> executed_;
  std::vector<std::uint8_t> played_;
};

}  // namespace stride::emu
