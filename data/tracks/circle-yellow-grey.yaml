# The built-in circle (the paper's 6.2 m test) in yellow tape on grey concrete: a course no colour
# configuration here was tuned for. Run: build/bin/stride-sim marathon --track
# data/tracks/circle-yellow-grey.yaml --auto-colors (the shipped red-line colours do not see this line).
base: circle
line: {width_m: 0.04, rgb: [220, 185, 30]}
floor: {rgb: [128, 128, 128]}
