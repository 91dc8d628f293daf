#include "stride/gait/motion.h"

#include <cmath>

namespace stride::gait {

namespace {

bool finite(float value) { return std::isfinite(value); }

}  // namespace

Status set_name(Name& name, const char* text) {
  if (text == nullptr || text[0] == '\0') return Status::kInvalidArgument;
  std::size_t length = 0;
  while (text[length] != '\0') {
    if (length == kMaxNameLength) return Status::kCapacityExceeded;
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
  if (motion.keyframe_count >= motion.keyframes.size()) return Status::kCapacityExceeded;
  if (!finite(keyframe.time_s) || keyframe.time_s < 0.0f) return Status::kInvalidArgument;
  if (motion.keyframe_count > 0 &&
      !(keyframe.time_s > motion.keyframes[motion.keyframe_count - 1].time_s)) {
    return Status::kInvalidArgument;
  }
  motion.keyframes[motion.keyframe_count++] = keyframe;
  return Status::kOk;
}

Status validate(const Motion& motion) {
  constexpr float kTimeTolerance_s = 1e-4f;
  if (motion.name[0] == '\0' || motion.name[kMaxNameLength] != '\0') {
    return Status::kInvalidArgument;
  }
  if (!finite(motion.duration_s) || !(motion.duration_s > 0.0f)) return Status::kInvalidArgument;
  if (motion.keyframe_count == 0 || motion.keyframe_count > motion.keyframes.size()) {
    return Status::kInvalidArgument;
  }
  const auto finite_displacement = [](const Displacement& d) {
    return finite(d.dx_m) && finite(d.dy_m) && finite(d.dtheta_rad);
  };
  if (!finite_displacement(motion.displacement)) return Status::kInvalidArgument;
  if (motion.has_energy && !finite(motion.energy)) return Status::kInvalidArgument;
  if (motion.has_measured && !finite_displacement(motion.measured)) {
    return Status::kInvalidArgument;
  }
  if (std::fabs(motion.keyframes[0].time_s) > kTimeTolerance_s) return Status::kInvalidArgument;
  const float last_s = motion.keyframes[motion.keyframe_count - 1].time_s;
  if (std::fabs(last_s - motion.duration_s) > kTimeTolerance_s) return Status::kInvalidArgument;
  for (std::size_t k = 0; k < motion.keyframe_count; ++k) {
    const Keyframe& frame = motion.keyframes[k];
    if (!finite(frame.time_s)) return Status::kInvalidArgument;
    if (k > 0 && !(frame.time_s > motion.keyframes[k - 1].time_s)) return Status::kInvalidArgument;
    for (float angle : frame.angle_rad) {
      if (!finite(angle)) return Status::kInvalidArgument;
    }
  }
  return Status::kOk;
}

Status find_motion_index(const MotionLibrary& library, const char* name, std::size_t& index) {
  const std::size_t count =
      library.count < library.motions.size() ? library.count : library.motions.size();
  for (std::size_t i = 0; i < count; ++i) {
    if (name_equals(library.motions[i].name, name)) {
      index = i;
      return Status::kOk;
    }
  }
  return Status::kOutOfRange;
}

const Motion* find_motion(const MotionLibrary& library, const char* name) {
  std::size_t index = 0;
  if (!ok(find_motion_index(library, name, index))) return nullptr;
  return &library.motions[index];
}

Status add_motion(MotionLibrary& library, const Motion& motion) {
  if (!ok(validate(motion))) return Status::kInvalidArgument;
  if (find_motion(library, motion.name.data()) != nullptr) return Status::kInvalidArgument;
  if (library.count >= library.motions.size()) return Status::kCapacityExceeded;
  library.motions[library.count++] = motion;
  return Status::kOk;
}

}  // namespace stride::gait
