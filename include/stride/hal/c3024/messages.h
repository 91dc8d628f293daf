// Payloads of the C3024 streaming link's commands (docs/c3024-protocol.md), little-endian as the
// board's ATmega128. Angles travel as int16 in units of 1e-4 rad (+-3.2767 rad), loads as int8
// in units of 0.025 N m (+-3.175 N m). Every function is allocation-free; a failed call leaves
// its outputs untouched.
#pragma once

#include <cstdint>

#include "stride/hal/c3024/frame.h"
#include "stride/hal/servo_bus.h"
#include "stride/hal/tilt_sensor.h"
#include "stride/joints.h"
#include "stride/status.h"

namespace stride::hal::c3024 {

/// Version of the frame layout and command set in this header.
inline constexpr std::uint8_t kProtocolVersion = 1;

/// Angle unit on the wire.
inline constexpr float kAngleUnitRad = 1.0e-4f;
/// Load unit on the wire.
inline constexpr float kLoadUnitNm = 0.025f;

/// Payload sizes.
inline constexpr std::uint8_t kSetTargetsPayloadBytes = 2 + 2 * kNumJoints;
inline constexpr std::uint8_t kStatusPayloadBytes = 4 * kNumJoints;
inline constexpr std::uint8_t kPingReplyPayloadBytes = 4;
inline constexpr std::uint8_t kTiltReplyPayloadBytes = 4;
static_assert(kStatusPayloadBytes <= kMaxPayloadBytes);

/// Status flag bits of one servo in a READ_STATUS reply.
inline constexpr std::uint8_t kFlagResponding = 0x01;
inline constexpr std::uint8_t kFlagTorqueOn = 0x02;

/// Converts an angle to wire units. kOutOfRange if not finite or beyond +-3.2767 rad.
Status angle_to_wire(float angle_rad, std::int16_t& wire);
/// Converts wire units to an angle.
float wire_to_angle_rad(std::int16_t wire);

/// What the board says in answer to PING.
struct PingInfo {
  std::uint8_t protocol_version = 0;
  std::uint8_t servo_count = 0;
  std::uint8_t firmware_major = 0;
  std::uint8_t firmware_minor = 0;
};

/// Fills a SET_TARGETS request (seq left as is). kOutOfRange if any target cannot be encoded.
Status make_set_targets(const JointArray<float>& target_rad, std::uint16_t move_time_ms,
                        Frame& frame);
/// Reads a SET_TARGETS payload. kCorrupt if command or length do not match.
Status parse_set_targets(const Frame& frame, JointArray<float>& target_rad,
                         std::uint16_t& move_time_ms);

/// Fills a SET_TORQUE request.
void make_set_torque(bool on, Frame& frame);
/// Reads a SET_TORQUE payload. kCorrupt if malformed (a byte other than 0 or 1 too).
Status parse_set_torque(const Frame& frame, bool& on);

/// Fills a request with no payload (PING, READ_STATUS).
void make_empty(Command command, Frame& frame);

/// Fills a READ_STATUS reply from the servos' states (loads saturate at the wire's range).
void make_status_reply(const JointArray<ServoStatus>& status, Frame& frame);
/// Reads a READ_STATUS reply. kCorrupt if command or length do not match.
Status parse_status_reply(const Frame& frame, JointArray<ServoStatus>& status);

/// Fills a PING reply.
void make_ping_reply(const PingInfo& info, Frame& frame);
/// Reads a PING reply.
Status parse_ping_reply(const Frame& frame, PingInfo& info);

/// Fills a READ_TILT reply (angles clamped to the wire's range, NaN sent as 0).
void make_tilt_reply(const Tilt& tilt, Frame& frame);
/// Reads a READ_TILT reply.
Status parse_tilt_reply(const Frame& frame, Tilt& tilt);

/// Fills an empty acknowledgement of `request`.
void make_ack(Command request, Frame& frame);
/// Fills a NAK of `request`.
void make_nak(std::uint8_t request_command, NakCode code, Frame& frame);

}  // namespace stride::hal::c3024
