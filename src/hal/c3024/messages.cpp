#include "stride/hal/c3024/messages.h"

#include <cmath>

namespace stride::hal::c3024 {
namespace {

constexpr float kWirePerRad = 10000.0f;  // 1 / kAngleUnitRad
constexpr float kMaxWire = 32767.0f;

void put_u16(std::uint8_t* out, std::uint16_t value) {
  out[0] = static_cast<std::uint8_t>(value & 0xFFu);
  out[1] = static_cast<std::uint8_t>(value >> 8);
}

std::uint16_t get_u16(const std::uint8_t* in) {
  return static_cast<std::uint16_t>(in[0] | (in[1] << 8));
}

std::int16_t to_signed(std::uint16_t value) {
  return value >= 0x8000u ? static_cast<std::int16_t>(static_cast<int>(value) - 0x10000)
                          : static_cast<std::int16_t>(value);
}

std::int8_t to_signed(std::uint8_t value) {
  return value >= 0x80u ? static_cast<std::int8_t>(static_cast<int>(value) - 0x100)
                        : static_cast<std::int8_t>(value);
}

std::int8_t load_to_wire(float torque_nm) {
  if (!std::isfinite(torque_nm)) return 0;
  float units = torque_nm / kLoadUnitNm;
  units = units > 127.0f ? 127.0f : (units < -127.0f ? -127.0f : units);
  return static_cast<std::int8_t>(units >= 0.0f ? units + 0.5f : units - 0.5f);
}

std::int16_t clamped_wire(float angle_rad) {
  const float clamped =
      angle_rad > 3.2767f ? 3.2767f : (angle_rad < -3.2767f ? -3.2767f : angle_rad);
  std::int16_t wire = 0;
  if (angle_to_wire(clamped, wire) != Status::kOk) wire = 0;  // NaN reports as 0
  return wire;
}

}  // namespace

Status angle_to_wire(float angle_rad, std::int16_t& wire) {
  if (!std::isfinite(angle_rad)) return Status::kOutOfRange;
  const float units = angle_rad * kWirePerRad;
  const float rounded = units >= 0.0f ? units + 0.5f : units - 0.5f;
  if (rounded >= kMaxWire + 1.0f || rounded <= -(kMaxWire + 1.0f)) return Status::kOutOfRange;
  wire = static_cast<std::int16_t>(rounded);
  return Status::kOk;
}

float wire_to_angle_rad(std::int16_t wire) { return static_cast<float>(wire) * kAngleUnitRad; }

Status make_set_targets(const JointArray<float>& target_rad, std::uint16_t move_time_ms,
                        Frame& frame) {
  JointArray<std::int16_t> wire{};
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    if (angle_to_wire(target_rad[j], wire[j]) != Status::kOk) {
      return report_error(Status::kOutOfRange, "c3024::make_set_targets: target not encodable");
    }
  }
  frame.command = static_cast<std::uint8_t>(Command::kSetTargets);
  frame.length = kSetTargetsPayloadBytes;
  put_u16(frame.payload.data(), move_time_ms);
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    put_u16(frame.payload.data() + 2 + 2 * j, static_cast<std::uint16_t>(wire[j]));
  }
  return Status::kOk;
}

Status parse_set_targets(const Frame& frame, JointArray<float>& target_rad,
                         std::uint16_t& move_time_ms) {
  if (frame.command != static_cast<std::uint8_t>(Command::kSetTargets) ||
      frame.length != kSetTargetsPayloadBytes) {
    return Status::kCorrupt;
  }
  move_time_ms = get_u16(frame.payload.data());
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    target_rad[j] = wire_to_angle_rad(to_signed(get_u16(frame.payload.data() + 2 + 2 * j)));
  }
  return Status::kOk;
}

void make_set_torque(bool on, Frame& frame) {
  frame.command = static_cast<std::uint8_t>(Command::kSetTorque);
  frame.length = 1;
  frame.payload[0] = on ? 1 : 0;
}

Status parse_set_torque(const Frame& frame, bool& on) {
  if (frame.command != static_cast<std::uint8_t>(Command::kSetTorque) || frame.length != 1 ||
      frame.payload[0] > 1) {
    return Status::kCorrupt;
  }
  on = frame.payload[0] == 1;
  return Status::kOk;
}

void make_empty(Command command, Frame& frame) {
  frame.command = static_cast<std::uint8_t>(command);
  frame.length = 0;
}

void make_status_reply(const JointArray<ServoStatus>& status, Frame& frame) {
  frame.command = reply_to(Command::kReadStatus);
  frame.length = kStatusPayloadBytes;
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    std::int16_t wire = 0;
    const float clamped = status[j].position_rad > 3.2767f    ? 3.2767f
                          : status[j].position_rad < -3.2767f ? -3.2767f
                                                              : status[j].position_rad;
    if (angle_to_wire(clamped, wire) != Status::kOk) wire = 0;  // NaN reports as 0
    std::uint8_t* out = frame.payload.data() + 4 * j;
    put_u16(out, static_cast<std::uint16_t>(wire));
    out[2] = static_cast<std::uint8_t>((status[j].responding ? kFlagResponding : 0) |
                                       (status[j].torque_on ? kFlagTorqueOn : 0));
    out[3] = static_cast<std::uint8_t>(load_to_wire(status[j].torque_nm));
  }
}

Status parse_status_reply(const Frame& frame, JointArray<ServoStatus>& status) {
  if (frame.command != reply_to(Command::kReadStatus) || frame.length != kStatusPayloadBytes) {
    return Status::kCorrupt;
  }
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    const std::uint8_t* in = frame.payload.data() + 4 * j;
    status[j].position_rad = wire_to_angle_rad(to_signed(get_u16(in)));
    status[j].responding = (in[2] & kFlagResponding) != 0;
    status[j].torque_on = (in[2] & kFlagTorqueOn) != 0;
    status[j].torque_nm = static_cast<float>(to_signed(in[3])) * kLoadUnitNm;
  }
  return Status::kOk;
}

void make_ping_reply(const PingInfo& info, Frame& frame) {
  frame.command = reply_to(Command::kPing);
  frame.length = kPingReplyPayloadBytes;
  frame.payload[0] = info.protocol_version;
  frame.payload[1] = info.servo_count;
  frame.payload[2] = info.firmware_major;
  frame.payload[3] = info.firmware_minor;
}

Status parse_ping_reply(const Frame& frame, PingInfo& info) {
  if (frame.command != reply_to(Command::kPing) || frame.length != kPingReplyPayloadBytes) {
    return Status::kCorrupt;
  }
  info.protocol_version = frame.payload[0];
  info.servo_count = frame.payload[1];
  info.firmware_major = frame.payload[2];
  info.firmware_minor = frame.payload[3];
  return Status::kOk;
}

void make_tilt_reply(const Tilt& tilt, Frame& frame) {
  frame.command = reply_to(Command::kReadTilt);
  frame.length = kTiltReplyPayloadBytes;
  put_u16(frame.payload.data(), static_cast<std::uint16_t>(clamped_wire(tilt.roll_rad)));
  put_u16(frame.payload.data() + 2, static_cast<std::uint16_t>(clamped_wire(tilt.pitch_rad)));
}

Status parse_tilt_reply(const Frame& frame, Tilt& tilt) {
  if (frame.command != reply_to(Command::kReadTilt) || frame.length != kTiltReplyPayloadBytes) {
    return Status::kCorrupt;
  }
  tilt.roll_rad = wire_to_angle_rad(to_signed(get_u16(frame.payload.data())));
  tilt.pitch_rad = wire_to_angle_rad(to_signed(get_u16(frame.payload.data() + 2)));
  return Status::kOk;
}

void make_ack(Command request, Frame& frame) {
  frame.command = reply_to(request);
  frame.length = 0;
}

void make_nak(std::uint8_t request_command, NakCode code, Frame& frame) {
  frame.command = static_cast<std::uint8_t>(Command::kNak);
  frame.length = 2;
  frame.payload[0] = request_command;
  frame.payload[1] = static_cast<std::uint8_t>(code);
}

}  // namespace stride::hal::c3024
