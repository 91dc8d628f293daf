# The search space of stride-tune (docs/sweeps.md): each key of `parameters` is a flag of
# `stride-gait generate` without its dashes, searched uniformly between low and high (log: true
# for a log scale, type: int for an integer flag); both must lie in the flag's own range
# (stride-gait generate --help). `fixed` flags go to every trial as they are.
parameters:
  step-length: {low: 0.06, high: 0.09}      # forward step, m
  step-time: {low: 0.34, high: 0.48}        # one step, s
  double-support: {low: 0.05, high: 0.25}   # share of a step on both feet
  step-height: {low: 0.012, high: 0.03}     # swing-foot lift, m
  swing-lift: {low: 0.0, high: 0.2}         # share of single support lifting without travel
  pelvis-height: {low: 0.225, high: 0.25}   # pelvis above the floor, m
  zmp-outward: {low: 0.0, high: 0.012}      # ZMP reference outward under the stance foot, m
# The joints may use 0.95 of the servo's no-load speed, more than the generator's default: the
# simulated servo's speed-dependent torque (max_torque_ratio) is a constraint of the study.
fixed:
  speed-margin: 0.95
