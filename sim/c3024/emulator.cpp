#include "c3024/emulator.h"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "stride/hal/c3024/messages.h"

namespace stride::emu {
namespace c3024 = hal::c3024;

namespace {

// HSR-5990TG at 7.4 V, commonly quoted (not datasheet-checked): 0.14 s / 60 deg.
constexpr float kServoSpeedRadPerS = 7.48f;

void write_all(int fd, const std::uint8_t* data, std::size_t size) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
    } else if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      pollfd pfd{fd, POLLOUT, 0};
      ::poll(&pfd, 1, 10);
    } else {
      return;  // the other end is gone; a board would keep talking to nobody
    }
  }
}

}  // namespace

C3024Emulator::C3024Emulator(c3024::LinkKind kind, std::uint32_t baud, bool pace,
                             FaultConfig faults)
    : kind_(kind), baud_(baud), pace_(pace), faults_(faults), rng_(faults.seed) {}

C3024Emulator::~C3024Emulator() { stop(); }

std::uint64_t C3024Emulator::now_us() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                        std::chrono::steady_clock::now().time_since_epoch())
                                        .count());
}

void C3024Emulator::start() {
  if (running_) return;
  char name[256] = {};
  if (openpty(&master_fd_, &slave_fd_, name, nullptr, nullptr) != 0) {
    throw std::runtime_error(std::string("openpty failed: ") + std::strerror(errno));
  }
  termios tio{};
  tcgetattr(slave_fd_, &tio);
  cfmakeraw(&tio);
  tcsetattr(slave_fd_, TCSANOW, &tio);
  fcntl(master_fd_, F_SETFL, fcntl(master_fd_, F_GETFL) | O_NONBLOCK);
  fcntl(master_fd_, F_SETFD, FD_CLOEXEC);
  fcntl(slave_fd_, F_SETFD, FD_CLOEXEC);
  device_path_ = name;
  running_ = true;
  thread_ = std::thread([this] { run(); });
}

void C3024Emulator::stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
  if (master_fd_ >= 0) ::close(master_fd_);
  if (slave_fd_ >= 0) ::close(slave_fd_);
  master_fd_ = slave_fd_ = -1;
}

void C3024Emulator::set_motion(std::uint8_t code, std::vector<Keyframe> keyframes) {
  std::lock_guard<std::mutex> lock(mutex_);
  motions_[code] = std::move(keyframes);
}

void C3024Emulator::set_tilt(const hal::Tilt& tilt) {
  std::lock_guard<std::mutex> lock(mutex_);
  tilt_ = tilt;
}

void C3024Emulator::force(std::initializer_list<Fault> faults) {
  std::lock_guard<std::mutex> lock(mutex_);
  forced_.insert(forced_.end(), faults.begin(), faults.end());
}

void C3024Emulator::set_faults(const FaultConfig& faults) {
  std::lock_guard<std::mutex> lock(mutex_);
  faults_ = faults;
  rng_.seed(faults.seed);
}

EmulatorStats C3024Emulator::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  EmulatorStats s = stats_;
  s.decoder_crc_errors = decoder_.counters().crc_errors;
  s.decoder_resyncs = decoder_.counters().resyncs;
  return s;
}

std::vector<Executed> C3024Emulator::executed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return executed_;
}

std::vector<std::uint8_t> C3024Emulator::motions_played() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return played_;
}

bool C3024Emulator::torque_on() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return torque_on_;
}

JointArray<hal::ServoStatus> C3024Emulator::servos() const {
  std::lock_guard<std::mutex> lock(mutex_);
  JointArray<hal::ServoStatus> out{};
  const std::uint64_t now = now_us();
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    const bool dead = static_cast<int>(j) == faults_.dead_servo;
    out[j].responding = !dead;
    out[j].torque_on = torque_on_ && !dead;
    out[j].position_rad = position_locked(j, now);
    out[j].torque_nm = 0.0f;
  }
  return out;
}

float C3024Emulator::position_locked(std::size_t joint, std::uint64_t now) const {
  const Servo& s = servos_[joint];
  if (s.duration_us == 0 || now >= s.start_us + s.duration_us) return s.target_rad;
  if (now <= s.start_us) return s.start_rad;
  const float f = static_cast<float>(now - s.start_us) / static_cast<float>(s.duration_us);
  return s.start_rad + f * (s.target_rad - s.start_rad);
}

void C3024Emulator::move_to(const JointArray<float>& target_rad, std::uint32_t move_time_ms) {
  const std::uint64_t now = now_us();
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    if (static_cast<int>(j) == faults_.dead_servo) continue;  // it no longer follows commands
    Servo& s = servos_[j];
    s.start_rad = position_locked(j, now);
    s.target_rad = target_rad[j];
    s.start_us = now;
    const float fastest_s = std::fabs(s.target_rad - s.start_rad) / kServoSpeedRadPerS;
    const auto fastest_us = static_cast<std::uint64_t>(fastest_s * 1e6f);
    s.duration_us = std::max<std::uint64_t>(std::uint64_t{move_time_ms} * 1000u, fastest_us);
  }
}

bool C3024Emulator::chance(double rate) {
  if (rate <= 0.0) return false;
  return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < rate;
}

void C3024Emulator::pace(std::size_t bytes) const {
  if (!pace_) return;
  std::this_thread::sleep_for(
      std::chrono::microseconds(c3024::wire_time_us(static_cast<std::uint32_t>(bytes), baud_)));
}

void C3024Emulator::send(std::vector<std::uint8_t> bytes) {
  ++stats_.replies;
  Fault fault = Fault::kNone;
  if (!forced_.empty()) {
    fault = forced_.front();
    forced_.pop_front();
  } else if (chance(faults_.drop_rate)) {
    fault = Fault::kDrop;
  } else if (chance(faults_.truncate_rate)) {
    fault = Fault::kTruncate;
  } else if (chance(faults_.corrupt_rate)) {
    fault = Fault::kCorrupt;
  } else if (chance(faults_.garbage_rate)) {
    fault = Fault::kGarbage;
  } else if (chance(faults_.delay_rate)) {
    fault = Fault::kDelay;
  }
  switch (fault) {
    case Fault::kNone: break;
    case Fault::kDrop: ++stats_.dropped; return;
    case Fault::kTruncate:
      ++stats_.truncated;
      bytes.resize(bytes.size() > 1 ? rng_() % bytes.size() : 0);
      break;
    case Fault::kCorrupt: {
      ++stats_.corrupted;
      const std::size_t bit = rng_() % (bytes.size() * 8);
      bytes[bit / 8] = static_cast<std::uint8_t>(bytes[bit / 8] ^ (1u << (bit % 8)));
      break;
    }
    case Fault::kGarbage: {
      ++stats_.garbage_bursts;
      std::vector<std::uint8_t> junk(1 + rng_() % 40);
      for (auto& b : junk) b = static_cast<std::uint8_t>(rng_());
      bytes.insert(bytes.begin(), junk.begin(), junk.end());
      break;
    }
    case Fault::kDelay:
      ++stats_.delayed;
      std::this_thread::sleep_for(std::chrono::milliseconds(faults_.delay_ms));
      break;
  }
  pace(bytes.size());  // the last byte arrives one wire time after the first left
  write_all(master_fd_, bytes.data(), bytes.size());
}

void C3024Emulator::on_frame(const c3024::Frame& request) {
  ++stats_.requests;
  pace(c3024::frame_bytes(request.length));
  // A retransmission (same seq and command as the last request): answer again, do not redo.
  if (have_last_ && request.seq == last_seq_ && request.command == last_command_) {
    ++stats_.duplicates;
    send(last_reply_);
    return;
  }
  c3024::Frame reply;
  reply.seq = request.seq;
  switch (static_cast<c3024::Command>(request.command)) {
    case c3024::Command::kPing:
      if (request.length != 0) {
        c3024::make_nak(request.command, c3024::NakCode::kBadLength, reply);
      } else {
        c3024::make_ping_reply({c3024::kProtocolVersion, kNumJoints, 0, 1}, reply);
      }
      break;
    case c3024::Command::kSetTargets: {
      Executed done;
      done.seq = request.seq;
      if (c3024::parse_set_targets(request, done.target_rad, done.move_time_ms) != Status::kOk) {
        c3024::make_nak(request.command, c3024::NakCode::kBadLength, reply);
        break;
      }
      move_to(done.target_rad, done.move_time_ms);
      executed_.push_back(done);
      c3024::make_ack(c3024::Command::kSetTargets, reply);
      break;
    }
    case c3024::Command::kReadStatus: {
      JointArray<hal::ServoStatus> status{};
      const std::uint64_t now = now_us();
      for (std::size_t j = 0; j < kNumJoints; ++j) {
        const bool dead = static_cast<int>(j) == faults_.dead_servo;
        status[j].responding = !dead;
        status[j].torque_on = torque_on_ && !dead;
        status[j].position_rad = position_locked(j, now);
        status[j].torque_nm = 0.0f;
      }
      c3024::make_status_reply(status, reply);
      break;
    }
    case c3024::Command::kReadTilt:
      if (request.length != 0) {
        c3024::make_nak(request.command, c3024::NakCode::kBadLength, reply);
      } else {
        c3024::make_tilt_reply(tilt_, reply);
      }
      break;
    case c3024::Command::kSetTorque: {
      bool on = false;
      if (c3024::parse_set_torque(request, on) != Status::kOk) {
        c3024::make_nak(request.command, c3024::NakCode::kBadValue, reply);
        break;
      }
      torque_on_ = on;
      c3024::make_ack(c3024::Command::kSetTorque, reply);
      break;
    }
    default: c3024::make_nak(request.command, c3024::NakCode::kUnknownCommand, reply); break;
  }
  if (reply.command == static_cast<std::uint8_t>(c3024::Command::kNak)) ++stats_.naks;
  std::vector<std::uint8_t> bytes(c3024::kMaxFrameBytes);
  std::size_t size = 0;
  if (c3024::encode_frame(reply, bytes.data(), bytes.size(), size) != Status::kOk) return;
  bytes.resize(size);
  have_last_ = true;
  last_seq_ = request.seq;
  last_command_ = request.command;
  last_reply_ = bytes;
  send(bytes);
}

void C3024Emulator::on_code(std::uint8_t code) {
  const std::uint64_t now = now_us();
  if (now < busy_until_us_) {  // the RoboBASIC program is inside a MOVE, not at its ERX
    ++stats_.codes_ignored_busy;
    return;
  }
  ++stats_.codes_received;
  pace(1);
  send({code});  // ETX echo, then the program jumps to the motion
  const auto motion = motions_.find(code);
  if (motion == motions_.end()) {
    ++stats_.unknown_codes;
    return;
  }
  ++stats_.motions_played;
  played_.push_back(code);
  std::uint64_t at = now;
  for (const Keyframe& k : motion->second) {
    schedule_.push_back({at, k});
    at += std::uint64_t{k.duration_ms} * 1000u;
  }
  busy_until_us_ = at;
}

void C3024Emulator::on_byte(std::uint8_t byte) {
  if (chance(faults_.request_byte_loss)) {
    ++stats_.request_bytes_lost;
    return;
  }
  if (kind_ == c3024::LinkKind::kMotionCode) {
    on_code(byte);
    return;
  }
  if (decoder_.push(byte) != Status::kOk) decoder_.reset();
  c3024::Frame request;
  while (decoder_.next(request)) on_frame(request);
}

void C3024Emulator::run() {
  std::uint8_t chunk[256];
  while (running_) {
    pollfd pfd{master_fd_, POLLIN, 0};
    const int ready = ::poll(&pfd, 1, 5);
    std::lock_guard<std::mutex> lock(mutex_);
    if (ready > 0 && (pfd.revents & POLLIN) != 0) {
      const ssize_t n = ::read(master_fd_, chunk, sizeof chunk);
      for (ssize_t k = 0; k < n; ++k) on_byte(chunk[k]);
    }
    const std::uint64_t now = now_us();
    while (!schedule_.empty() && schedule_.front().at_us <= now) {
      move_to(schedule_.front().keyframe.angle_rad, schedule_.front().keyframe.duration_ms);
      schedule_.pop_front();
    }
  }
}

}  // namespace stride::emu
