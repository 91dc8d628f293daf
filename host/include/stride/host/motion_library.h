// The ONE reader and writer of motion-library YAML files (docs/formats.md, "Motion library"), for
// stride-gait, stride-plan, stride-sim and stride-robot. Format:
//
//   robot: hit2
//   joints: [r_hip_yaw, ..., neck_pitch]   # column order of every keyframe's q_rad (optional;
//                                          # default the 24 names of stride/joints.h in order)
//   motions:
//     - name: forward
//       duration_s: 2.9
//       displacement: {dx: 0.25, dy: 0.0, dtheta_deg: 0.0}   # robot frame at the motion's start
//       energy: null            # null (or absent) = not yet measured; a number once measured
//       chain: walk             # optional: stand (absent), start, walk or stop (gait::Chain)
//       keyframes:              # t in s from the start; q_rad: 24 joint angles, rad
//         - {t: 0.0, q_rad: [0.0, ...]}
//
// Unknown keys are ignored (room to add fields). Any error throws Error with one line
// "FILE: FIELD: what is wrong", e.g. "lib.yaml: motions[2].keyframes[5].q_rad: expected 24
// numbers, got 23".
#pragma once

#include <memory>
#include <string>

#include "stride/gait/motion.h"

namespace stride::host {

/// Reads a motion library from `path`. Throws Error (file and field named) on a missing
/// or unreadable file, malformed YAML, a missing/ill-typed field, more than kMaxMotions motions
/// or kMaxKeyframes keyframes, duplicate names, or keyframe times not increasing from 0 to
/// duration_s. The library is large (a few hundred kB): it is returned on the heap.
std::unique_ptr<gait::MotionLibrary> load_motion_library(const std::string& path);

/// As load_motion_library, from YAML text; `source` names it in error messages.
std::unique_ptr<gait::MotionLibrary> parse_motion_library(const std::string& yaml_text,
                                                          const std::string& source);

/// The YAML text of `library` (floats written with round-trip precision). Throws Error
/// if a motion is invalid (gait::validate).
std::string motion_library_to_yaml(const gait::MotionLibrary& library);

/// The library's motion in chain state `chain` (e.g. kStart: its walk_start), or nullptr when
/// it has none. Throws Error naming `path` when it has two.
const gait::Motion* find_chain_motion(const gait::MotionLibrary& library, gait::Chain chain,
                                      const std::string& path);

/// Writes `library` to `path` atomically (never a half file over a good one). Throws Error.
void save_motion_library(const std::string& path, const gait::MotionLibrary& library);

}  // namespace stride::host
