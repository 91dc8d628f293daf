// HAL: the trunk tilt sensor (docs/method.md §10's "tilt sensor").
#pragma once

#include "stride/status.h"

namespace stride::hal {

struct Tilt {
  float roll_rad = 0.0f;   // positive: right side down (rotation about the forward axis)
  float pitch_rad = 0.0f;  // positive: leaning forward (rotation about the left axis)
};

class TiltSensor {
 public:
  virtual ~TiltSensor() = default;
  virtual Status read(Tilt& tilt) = 0;
};

}  // namespace stride::hal
