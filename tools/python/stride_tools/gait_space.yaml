# The search space of stride-tune (docs/sweeps.md): each key of `parameters` is a flag of
# `stride-gait generate` without its dashes, searched uniformly between low and high (log: true
# for a log scale, type: int for an integer flag); both must lie in the flag's own range
# (stride-gait generate --help). `fixed` flags go to every trial as they are.
parameters:
  step-length: {low: 0.06, high: 0.10}      # forward step, m (0.075 shipped)
  step-time: {low: 0.30, high: 0.48}        # one step, s (0.40)
  double-support: {low: 0.05, high: 0.30}   # share of a step on both feet (0.12)
  step-height: {low: 0.01, high: 0.035}     # swing-foot lift, m (0.020)
  swing-lift: {low: 0.0, high: 0.3}         # share of single support lifting without travel (0.10)
  pelvis-height: {low: 0.225, high: 0.255}  # pelvis above the floor, m (0.245)
  zmp-outward: {low: 0.0, high: 0.015}      # ZMP reference outward under the stance foot, m (0.005)
# The joints may use 0.95 of the servo's no-load speed (the shipped library keeps to 0.75);
# the simulated servo's speed-dependent torque (max_torque_ratio) is a constraint of the study.
fixed:
  speed-margin: 0.95
