# The marathon's parameters: the tuning of the decision, the perception, the plans and the
# loop's timing (marathon::MarathonParams, include/stride/marathon/marathon_params.h). Read by
# `stride-sim marathon --params` and `stride-robot --params` (host::load_marathon_params), over
# the core's defaults, which equal these values (a test checks it). A key left out keeps its
# default; a key the core does not know is an error. Ranges are closed. Distances in metres,
# angles in radians (+: left, counter-clockwise), times in seconds. Flags given to the tools
# (--look-ahead, --settle, --watch-period, --tilt-gain, --no-planner) override this file.
#
# The motion library gives the rest (host::derive_motion_steps, not in this file): the forward
# step (forward's advance), the side step (left's reach), the turns that make a quarter turn
# and those that make decision.search_angle_rad (from turn_left's angle), and which motion
# carries out each intent.
#
# key                                   unit    default      range            meaning
# decision.correction_offset_m          m       0.05         [0.005, 0.5]     |line offset| above this: step back onto the line (below warning_offset_m)
# decision.heading_tolerance_rad        rad     0.17         [0.01, 1]        |line heading| above this: turn to it; also the gap crossing's steering band
# decision.curve_threshold_rad          rad     0.2          [0.01, 1.5]      |bend alpha| above this: the curve gait
# decision.curve_goal_turn_fraction     -       0.5          [0, 1]           without a curvature, a curving goal faces the tangent turned by this part of alpha
# decision.warning_offset_m             m       0.3          [0.01, 1]        |offset| above this: warning in telemetry (between correction and violation)
# decision.violation_offset_m           m       0.5          [0.01, 2]        |offset| above this: off the track (the rule)
# decision.lookahead_m                  m       0.5          [0.05, 2]        local goal this far along the line (the far end of the view)
# decision.lookahead_open_m             m       0.8          [0, 3]           ... when the line runs on out of view (0: lookahead_m)
# decision.marker_sight_m               m       0.3          [0, 2]           a line end is closed in on until its marker would be this far ahead, then in goals this short (0: off)
# decision.marker_past_corner_m         m       0.1          [0, 1]           the marker stands this far past the line's end, where the course turns
# decision.fall_tilt_rad                rad     0.7          [0.1, 1.5]       |roll| or |pitch| above this: fallen
# decision.search_angle_rad             rad     1.30899692   [0.05, pi]       a lost line is searched for over this much turning (75 deg)
# decision.blind_forward_m              m       0.3          [0, 2]           a line lost straight ahead is walked on this far before a search
# decision.gap_cycles_max               count   80           [1, 1000]        decisions of a bounded walk across a gap
# decision.gap_max_m                    m       2.6          [0.1, 10]        a crossing that walks this far blind has missed the line: search
# decision.pursuit_m                    m       2            [0.1, 10]        across a gap, steer for the course this far on
# decision.corner_lead_steps            steps   0.5          [0, 2]           take a marker's corner once it is less than this many forward steps ahead
# decision.max_course_heading_error_rad rad     0.785398185  [0.05, pi]       past a corner, a line further off the course's direction is the old one (45 deg)
# decision.max_course_bend_rad          rad     0.6          [0.05, pi]       past a corner, a piece bent more than this is not the course
# decision.max_rejoin_heading_error_rad rad     1.04719758   [0.05, pi]       after a gap, a line further off the marker's course runs back (60 deg)
# decision.line_streak_min              count   3            [1, 255]         looks in a row with the line after a gap before its marker is spent
# perception.line_min_points            count   3            [2, 240]         centre points the line's fit needs in each half
# perception.line_max_gap_px            px      6            [0, 640]         a row's run of line pixels goes on across holes this wide
# perception.marker_min_square_px       px      150          [1, 307200]      least pixels of a marker square's own colour
# perception.marker_min_confidence      -       0.5          [0, 1]           least template correlation of a marker
# perception.min_bend_span_m            m       0.1          [0, 1]           near and far fits this far apart on the floor give a bend and a curvature
# plan.use_planner                      bool    true         true/false       plan with the exact local planner (false: the decision's motion)
# plan.horizon                          count   3            [1, 8]           at most this many motions a plan
# plan.pos_tol_m                        m       0.08         [0, 1]           a plan's end within this of the goal's position reaches it; a side step's first motion stops so
# plan.angle_tol_rad                    rad     0.104719758  [0, pi]          ... and within this of its heading (6 deg); a turn's first motion stops so
# plan.angle_weight_m_per_rad           m/rad   0.2          [0, 10]          heading error's weight in the miss of a plan that does not reach
# plan.max_nodes                        count   100000       [1, 4e9]         the exact planner's node budget: past it, the best plan so far
# plan.step_back_m                      m       0.05         [0, 1]           a motion back farther is a step back: none in a plan while the goal is ahead
# plan.walk_on_m                        m       0.05         [0, 1]           in follow and curve modes a plan's first motion walks on farther
# plan.side_turn_rad                    rad     0.05         [0, pi]          a motion turning more goes that way: none against a turn; on a straight, a turn opens so
# plan.side_shift_m                     m       0.02         [0, 1]           a motion moving sideways more goes that way: none against a side step; on a straight, one opens so
# loop.look_ahead_s                     s       0            [0, 2]           look and decide this long before a motion ends (0: after it and settle_s)
# loop.walk_look_ahead_s                s       0.3          [0, 2]           the same before a chained walk ends walking, so the next walk follows at speed
# loop.settle_s                         s       0.3          [0, 2]           when idle, stand this long before looking
# loop.watch_period_s                   s       0.25         [0, 5]           while walking, look for gap markers this often (0: never)
# loop.tilt_gain_pitch                  rad/rad 0            [0, 2]           on-line tilt correction gain, pitch (0: off)
# loop.tilt_gain_roll                   rad/rad 0            [0, 2]           on-line tilt correction gain, roll (0: off)
# loop.tilt_max_correction_rad          rad     0.08         [0, 0.5]         largest tilt correction of a joint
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
  max_rejoin_heading_error_rad: 1.04719758  # 60 deg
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
  max_nodes: 100000
  step_back_m: 0.05
  walk_on_m: 0.05
  side_turn_rad: 0.05
  side_shift_m: 0.02
loop:
  look_ahead_s: 0
  walk_look_ahead_s: 0.3
  settle_s: 0.3
  watch_period_s: 0.25
  tilt_gain_pitch: 0
  tilt_gain_roll: 0
  tilt_max_correction_rad: 0.08
