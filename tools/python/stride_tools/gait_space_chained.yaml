# The search space of stride-tune --chained (docs/sweeps.md), of the same form as gait_space.yaml:
# each key of `parameters` is a flag of `stride-gait generate` without its dashes, searched
# uniformly between low and high inside the flag's own range; `fixed` flags go to every trial.
# The trials generate the chained library, whose walks hand over at walking speed, so the stride
# alone sets the speed: the space reaches past the leg's comfortable reach and the servo's speed,
# and stride-gait refuses the trials that break either.
parameters:
  step-length: {low: 0.06, high: 0.11}      # forward step, m
  step-time: {low: 0.28, high: 0.46}        # one step, s
  double-support: {low: 0.05, high: 0.25}   # share of a step on both feet
  step-height: {low: 0.012, high: 0.03}     # swing-foot lift, m
  swing-lift: {low: 0.0, high: 0.2}         # share of single support lifting without travel
  pelvis-height: {low: 0.225, high: 0.25}   # pelvis above the floor, m
  zmp-outward: {low: 0.0, high: 0.012}      # ZMP reference outward under the stance foot, m
# The servo's speed as in gait_space.yaml; the curves' radius of the shipped chained library
# (data/motions/hit2.yaml), which the marathon's planner is tuned for.
fixed:
  speed-margin: 0.95
  curve-radius: 0.8
