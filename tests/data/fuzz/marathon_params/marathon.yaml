decision:
  correction_offset_m: 0.05
  heading_tolerance_rad: 0.17
  curve_threshold_rad: 0.2
  curve_goal_turn_fraction: 0.5
  warning_offset_m: 0.3
  violation_offset_m: 0.5
  lookahead_m: 0.5
  lookahead_open_m: 0.8
  marker_sight_m: 0.3
  marker_past_corner_m: 0.1
  fall_tilt_rad: 0.7
  search_angle_rad: 1.30899692        # 75 deg
  blind_forward_m: 0.3
  gap_cycles_max: 80
  gap_max_m: 2.6
  pursuit_m: 2
  corner_lead_steps: 0.5
  max_course_heading_error_rad: 0.785398185  # 45 deg
  max_course_bend_rad: 0.6
  line_streak_min: 3
perception:
  line_min_points: 3
  line_max_gap_px: 6
  marker_min_square_px: 150
  marker_min_confidence: 0.5
  min_bend_span_m: 0.1
plan:
  use_planner: true
  horizon: 3
  pos_tol_m: 0.08
  angle_tol_rad: 0.104719758          # 6 deg
  angle_weight_m_per_rad: 0.2
loop:
  look_ahead_s: 0
  settle_s: 0.3
  watch_period_s: 0.25
  tilt_gain_pitch: 0
  tilt_gain_roll: 0
  tilt_max_correction_rad: 0.08
