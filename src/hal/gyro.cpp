#include <cmath>

#include "stride/hal/gyro.h"
#include "stride/math/se2.h"

namespace stride::hal {

Status validate(const HeadingParams& params) {
  const bool in_range = params.bias_samples >= 1 && params.bias_samples <= 100000 &&
                        params.still_max_rate_rad_s >= 0.001f &&
                        params.still_max_rate_rad_s <= 10.0f && params.max_sample_gap_s >= 0.001f &&
                        params.max_sample_gap_s <= 1.0f && params.still_after_s >= 0.0f &&
                        params.still_after_s <= 5.0f && params.start_stand_s >= 0.0f &&
                        params.start_stand_s <= 10.0f;
  return in_range ? Status::kOk : report_error(Status::kOutOfRange, "HeadingParams");
}

void HeadingEstimator::reset() { *this = HeadingEstimator(params_); }

void HeadingEstimator::update(float time_s, float rate_rad_s, bool standing) {
  if (!std::isfinite(rate_rad_s) || !std::isfinite(time_s)) return;
  const float dt_s = time_s - last_time_s_;
  const bool first = !started_;
  started_ = true;
  last_time_s_ = time_s;
  // A standing sample near the bias learnt so far (any sample before the first) is the bias.
  if (standing &&
      (bias_count_ == 0 || std::fabs(rate_rad_s - bias_rad_s_) <= params_.still_max_rate_rad_s)) {
    if (bias_count_ < params_.bias_samples) ++bias_count_;
    bias_rad_s_ += (rate_rad_s - bias_rad_s_) / static_cast<float>(bias_count_);
  }
  if (first || !(dt_s > 0.0f) || bias_count_ == 0) return;
  if (dt_s > params_.max_sample_gap_s) {
    ++sample_gaps_;
    return;
  }
  heading_rad_ = math::wrap_angle(heading_rad_ + (rate_rad_s - bias_rad_s_) * dt_s);
}

}  // namespace stride::hal
