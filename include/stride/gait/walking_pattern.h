// The off-line walking pattern (docs/method.md §5): footsteps -> ZMP reference -> COM by ZMP
// preview control (cart-table model) -> swing-foot trajectories -> leg IK -> joint keyframes of
// a basic motion. A motion starts and ends standing still on both feet, COM centred between
// them, or walking, in one shared handover state (plan_chained_walk), so any sequence of
// motions whose ends meet composes; the displacement is that of the feet's midpoint.
#pragma once

#include <array>
#include <cstddef>

#include "stride/config.h"
#include "stride/gait/footsteps.h"
#include "stride/gait/leg_kinematics.h"
#include "stride/gait/motion.h"
#include "stride/gait/robot_model.h"
#include "stride/gait/zmp_preview.h"
#include "stride/status.h"

namespace stride::gait {

/// Most samples of one pattern at the control period (6.4 s at 10 ms).
inline constexpr std::size_t kMaxPatternSamples = config::kMaxPatternSamples;

/// Gait parameters. Units in the names; all times > 0.
struct GaitParams {
  float control_period_s = 0.01f;      // pattern sampling = the player's control period
  float keyframe_period_s = 0.02f;     // keyframe spacing in the motion (a multiple of the above)
  float step_time_s = 0.40f;           // one step: single support + double support
  float double_support_ratio = 0.12f;  // fraction of step_time_s on both feet, in [0.05, 0.9]
  float start_time_s = 0.25f;          // first double support: the ZMP shifts to the stance foot
  float settle_time_s = 0.35f;         // last double support: the COM comes to rest, centred
  float step_height_m = 0.020f;        // swing-foot lift
  // Fraction of single support at each end of a swing in which the foot only lifts or lands
  // (no travel), in [0, 0.4]: guards against scuffing; the travel takes the rest.
  float swing_lift_fraction = 0.10f;
  float pelvis_height_m = 0.245f;    // pelvis origin above the floor (0.265 = straight legs)
  float foot_separation_m = 0.074f;  // feet centre to centre when standing
  // ZMP reference under a stance foot, moved outward from its centre (m, >= 0): the cart-table
  // model sways only the upper body, the legs stay at the feet, so the whole robot sways less
  // than planned; this makes up for it.
  float zmp_outward_m = 0.005f;
  float preview_time_s = 1.0f;  // ZMP preview horizon
  float zmp_weight = 1.0f;      // preview-control weights (Kajita: q = 1, r = 1e-6)
  float jerk_weight = 1e-6f;
  // Camera looking down at the floor ahead, every motion: 1.0 rad puts the near edge of the
  // view ~0.15 m ahead of the feet, so the 1 m-radius arcs of the marathon stay in view (at 0.7
  // the line left the 50 deg field of view on the paper's circle).
  float neck_pitch_rad = 1.0f;
  float arm_roll_rad = 0.12f;  // arms held out from the body (left +, right -)
  float speed_margin = 0.8f;   // fraction of the servo speed a motion may use
  FootDistanceLimits foot_distance = {};
};

/// One control-period sample of a pattern (ground frame of the motion's start).
struct PatternSample {
  float com_x_m = 0.0f, com_y_m = 0.0f;          // planned COM (height: com_height_m)
  float zmp_ref_x_m = 0.0f, zmp_ref_y_m = 0.0f;  // ZMP reference
  float pelvis_x_m = 0.0f, pelvis_y_m = 0.0f, pelvis_yaw_rad = 0.0f;
  std::array<Footstep, 2> feet = {};   // indexed by Side; heights below
  std::array<float, 2> foot_z_m = {};  // sole height above the floor
  std::array<bool, 2> support = {};    // foot on the floor and bearing weight
};

/// A planned walking pattern, with what its checks need.
struct WalkingPattern {
  std::array<PatternSample, kMaxPatternSamples> samples = {};
  std::size_t count = 0;
  float period_s = 0.0f;
  float com_height_m = 0.0f;
  FootstepList footsteps = {};
  std::size_t clipped_steps = 0;  // footsteps moved by the foot-distance constraint
  Displacement displacement = {};
};

/// What pattern_to_motion measured.
struct MotionReport {
  float zmp_margin_m = 0.0f;         // least distance of the cart-table ZMP inside the support
  float peak_speed_fraction = 0.0f;  // highest joint speed / servo limit (player's peak)
  float worst_limit_gap_rad = 0.0f;  // least distance of a leg joint target to its limit
  float sole_clearance_m = 0.0f;     // least distance between the soles over the samples
};

/// Plans `count` steps from the standing pose, first swinging `first_swing`, each step given
/// relative to the previous footprint (eq. 4/5, footsteps.h), the feet kept to the params'
/// foot_distance limits with the model's soles. kInvalidArgument on bad params or gains of
/// another period/height, kCapacityExceeded when the pattern is too long, kOutOfRange when a
/// step cannot be kept to the limits.
Status plan_walk(const RobotModel& model, const GaitParams& params, const PreviewGains& gains,
                 Side first_swing, const StepCommand* steps, std::size_t count,
                 WalkingPattern& pattern);

/// The feet standing before a walk whose first step swings `first_swing`: either side of the
/// origin, foot_separation_m apart, heading 0.
StartFeet standing_feet(const GaitParams& params, Side first_swing);

/// The state in which chained walking patterns hand over: the middle of a double support of a
/// steady forward walk, the right foot step_length_m ahead of the left one, which swings next.
/// COM position, velocity and acceleration in the frame of the feet's midpoint (x along their
/// heading). Every pattern that begins or ends walking is in exactly this state there, so the
/// keyframes of one motion's end and the next one's start are the same.
struct WalkingHandover {
  float step_length_m = 0.0f;  // the steady stride, foot to foot along x
  float com_x_m = 0.0f, com_y_m = 0.0f;
  float com_vx_m_s = 0.0f, com_vy_m_s = 0.0f;
  float com_ax_m_s2 = 0.0f, com_ay_m_s2 = 0.0f;
};

/// How a pattern begins and ends: standing (COM centred over the feet at rest) or walking (in
/// the handover state).
struct PatternEnds {
  bool begins_walking = false;
  bool ends_walking = false;
};

/// The feet at the handover, in its frame: the right foot ahead bears the next step, the left
/// foot behind swings it.
StartFeet walking_feet(const GaitParams& params, float step_length_m);

/// The handover of a steady forward walk of `step_length_m` strides: the state the preview
/// control reaches after steady steps from standing, with steady steps ahead. kInvalidArgument
/// on bad params, gains or a stride that is not positive; the errors of plan_walk.
Status walking_handover(const RobotModel& model, const GaitParams& params,
                        const PreviewGains& gains, float step_length_m, WalkingHandover& handover);

/// Plans `count` steps as plan_walk does, the first swinging the left foot, from and to the
/// ends `ends` asks: a pattern that begins walking starts at the handover (feet as
/// walking_feet places them), one that ends walking ends in it (the right foot last, placed
/// handover.step_length_m straight ahead of the left at the foot separation). The preview
/// control runs over steady steps before and after the walking ends and the pattern keeps its
/// own part; the COM is then blended over one step at each walking end into the handover
/// state (position, velocity and acceleration). kInvalidArgument when a walking end breaks the
/// swing parity (the left foot first, the right foot last) or its last step is not the steady
/// one, and the errors of plan_walk.
Status plan_chained_walk(const RobotModel& model, const GaitParams& params,
                         const PreviewGains& gains, const WalkingHandover& handover,
                         PatternEnds ends, const StepCommand* steps, std::size_t count,
                         WalkingPattern& pattern);

/// The COM height the gains must be computed for: pelvis height plus the model's COM offset.
float com_height_m(const RobotModel& model, const GaitParams& params);

/// Least signed distance of the pattern's cart-table ZMP to the edge of its support polygon
/// (positive inside), over all samples. kInvalidArgument on an empty pattern.
Status zmp_margin(const RobotModel& model, const WalkingPattern& pattern, float& margin_m);

/// Signed distance of the point (x_m, y_m) to the edge of sample `s`'s support polygon (the
/// convex hull of the supporting soles), positive inside. kInvalidArgument when no foot
/// supports.
Status support_margin(const RobotModel& model, const PatternSample& s, float x_m, float y_m,
                      float& margin_m);

/// Turns a pattern into a named motion (leg IK at every sample; arms, waist and neck at the
/// params' pose), keyframes every keyframe_period_s. kUnreachable / kOutOfRange when a sample
/// breaks reach or a joint limit, kOutOfRange when the player would exceed speed_margin of a
/// servo's speed; `motion` untouched on failure. `report` filled on kOk.
Status pattern_to_motion(const RobotModel& model, const GaitParams& params,
                         const WalkingPattern& pattern, const char* name, Motion& motion,
                         MotionReport& report);

/// The joint targets of the standing pose of `params` (bent knees, neck pitched).
Status standing_pose(const RobotModel& model, const GaitParams& params,
                     JointArray<float>& angle_rad);

}  // namespace stride::gait
