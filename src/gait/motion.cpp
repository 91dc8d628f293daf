#include "stride/gait/motion.h"

#include <cmath>

namespace stride::gait {

namespace {

bool finite(float value) { return std::isfinite(value); }

// What is wrong with `motion`, or nullptr when it is valid.
const char* motion_problem(const Motion& motion) {
  constexpr float kTimeTolerance_s = 1e-4f;
  if (motion.name[0] == '\0' || motion.name[kMaxNameLength] != '\0') {
    return "gait::validate: name";
  }
  if (!finite(motion.duration_s) || !(motion.duration_s > 0.0f)) return "gait::validate: duration";
  if (motion.keyframe_count == 0 || motion.keyframe_count > motion.keyframes.size()) {
    return "gait::validate: keyframe count";
  }
  const auto finite_displacement = [](const Displacement& d) {
    return finite(d.dx_m) && finite(d.dy_m) && finite(d.dtheta_rad);
  };
  if (!finite_displacement(motion.displacement)) return "gait::validate: displacement";
  if (motion.has_energy && !finite(motion.energy)) return "gait::validate: energy";
  if (motion.has_measured && !finite_displacement(motion.measured)) {
    return "gait::validate: measured displacement";
  }
  if (std::fabs(motion.keyframes[0].time_s) > kTimeTolerance_s) {
    return "gait::validate: first keyframe not at 0 s";
  }
  const float last_s = motion.keyframes[motion.keyframe_count - 1].time_s;
  if (std::fabs(last_s - motion.duration_s) > kTimeTolerance_s) {
    return "gait::validate: last keyframe not at the duration";
  }
  for (std::size_t k = 0; k < motion.keyframe_count; ++k) {
    const Keyframe& frame = motion.keyframes[k];
    if (!finite(frame.time_s) || (k > 0 && !(frame.time_s > motion.keyframes[k - 1].time_s))) {
      return "gait::validate: keyframe times";
    }
    for (float angle : frame.angle_rad) {
      if (!finite(angle)) return "gait::validate: keyframe angle";
    }
  }
  return nullptr;
}

// Finds the motion called `name`; false when there is none.
bool lookup(const MotionLibrary& library, const char* name, std::size_t& index) {
  const std::size_t count =
      library.count < library.motions.size() ? library.count : library.motions.size();
  for (std::size_t i = 0; i < count; ++i) {
    if (name_equals(library.motions[i].name, name)) {
      index = i;
      return true;
    }
  }
  return false;
}

}  // namespace

Status set_name(Name& name, const char* text) {
  if (text == nullptr || text[0] == '\0') {
    return report_error(Status::kInvalidArgument, "gait::set_name: empty name");
  }
  std::size_t length = 0;
  while (text[length] != '\0') {
    if (length == kMaxNameLength) {
      return report_error(Status::kCapacityExceeded, "gait::set_name: name too long");
    }
    ++length;
  }
  for (std::size_t i = 0; i < name.size(); ++i) name[i] = i < length ? text[i] : '\0';
  return Status::kOk;
}

bool name_equals(const Name& name, const char* text) {
  if (text == nullptr) return false;
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (name[i] != text[i]) return false;
    if (name[i] == '\0') return true;
  }
  return false;  // `text` is longer than any name
}

Status add_keyframe(Motion& motion, const Keyframe& keyframe) {
  if (motion.keyframe_count >= motion.keyframes.size()) {
    return report_error(Status::kCapacityExceeded, "gait::add_keyframe: motion full");
  }
  if (!finite(keyframe.time_s) || keyframe.time_s < 0.0f ||
      (motion.keyframe_count > 0 &&
       !(keyframe.time_s > motion.keyframes[motion.keyframe_count - 1].time_s))) {
    return report_error(Status::kInvalidArgument,
                        "gait::add_keyframe: time not after the last keyframe");
  }
  motion.keyframes[motion.keyframe_count++] = keyframe;
  return Status::kOk;
}

Status validate(const Motion& motion) {
  const char* problem = motion_problem(motion);
  if (problem != nullptr) return report_error(Status::kInvalidArgument, problem);
  return Status::kOk;
}

Status find_motion_index(const MotionLibrary& library, const char* name, std::size_t& index) {
  if (!lookup(library, name, index)) {
    return report_error(Status::kOutOfRange, "gait::find_motion_index: no such motion");
  }
  return Status::kOk;
}

const Motion* find_motion(const MotionLibrary& library, const char* name) {
  std::size_t index = 0;  // a lookup that may miss: no error
  return lookup(library, name, index) ? &library.motions[index] : nullptr;
}

Status add_motion(MotionLibrary& library, const Motion& motion) {
  const Status valid = validate(motion);  // reports what is wrong
  if (!ok(valid)) return valid;
  if (find_motion(library, motion.name.data()) != nullptr) {
    return report_error(Status::kInvalidArgument, "gait::add_motion: name already in the library");
  }
  if (library.count >= library.motions.size()) {
    return report_error(Status::kCapacityExceeded, "gait::add_motion: library full");
  }
  library.motions[library.count++] = motion;
  return Status::kOk;
}

}  // namespace stride::gait
