// HAL: the trunk's yaw-rate gyro (the z axis of the IMU beside the tilt sensor), and the heading
// integrated from it with its bias estimated while the robot stands.
#pragma once

#include <cstdint>

#include "stride/status.h"

namespace stride::hal {

/// One reading of the gyro.
struct YawRate {
  float rate_rad_s = 0.0f;  // about the trunk's up axis, + counter-clockwise (turning left)
};

class Gyro {
 public:
  virtual ~Gyro() = default;
  /// The latest sample; on failure `rate` is left untouched.
  virtual Status read(YawRate& rate) = 0;
};

/// How the heading is integrated and the bias learnt, each in its closed range [min, max].
struct HeadingParams {
  // The bias is the mean rate over the samples taken while standing, the last ones weighing
  // most once this many have been taken: long enough to average the noise away, short enough
  // to follow the bias's drift across the stands of a run. [1, 100000]
  std::uint32_t bias_samples = 500;
  // A rate above this while standing is a push or a servo's twitch, not the bias: the sample
  // is integrated and left out of the bias. [0.001, 10]
  float still_max_rate_rad_s = 0.1f;
  // A gap longer than this between samples (a missed read) is not integrated: the heading is
  // kept, and the gap shows in sample_gaps(). [0.001, 1]
  float max_sample_gap_s = 0.1f;
  // The robot stands still this long after its last motion ends before its samples count as
  // standing: until then it sways on from the motion (measured in the simulator: learnt from
  // the loop's 0.3 s settles after 0.2 s, the bias took up a third of a deg/s of the turns).
  // s [0, 5]
  float still_after_s = 0.5f;
  // With a gyro the robot stands this long at the start before its first look, so that its
  // bias is learnt (from the last start_stand_s - still_after_s of it). s [0, 10]
  float start_stand_s = 2.0f;
};

/// kOutOfRange for a field outside its range.
Status validate(const HeadingParams& params);

/// The heading integrated from yaw-rate samples, less a bias learnt while standing: it stays at
/// 0 until the first standing sample, since a raw rate may be off by the part's whole bias.
/// Pure arithmetic: no device, no heap.
class HeadingEstimator {
 public:
  explicit HeadingEstimator(const HeadingParams& params = {}) : params_(params) {}

  /// Back to heading 0, the bias unknown.
  void reset();

  /// One sample `rate_rad_s` taken at `time_s` (monotonic); `standing`: the robot stands still
  /// (no motion playing), so the sample's mean is the bias. The first sample only starts the
  /// clock.
  void update(float time_s, float rate_rad_s, bool standing);

  /// Integrated heading, rad, + counter-clockwise, wrapped to (-pi, pi].
  float heading_rad() const { return heading_rad_; }
  /// The bias subtracted from each sample, rad/s (0 until a standing sample is taken).
  float bias_rad_s() const { return bias_rad_s_; }
  /// The bias has been learnt from at least one standing sample.
  bool bias_known() const { return bias_count_ > 0; }
  /// Gaps between samples too long to integrate, so far.
  std::uint32_t sample_gaps() const { return sample_gaps_; }

 private:
  HeadingParams params_;
  bool started_ = false;
  float last_time_s_ = 0.0f;
  float heading_rad_ = 0.0f;
  float bias_rad_s_ = 0.0f;
  std::uint32_t bias_count_ = 0;
  std::uint32_t sample_gaps_ = 0;
};

}  // namespace stride::hal
