# The built-in circle (the paper's 6.2 m test) in white tape on green carpet: a course no colour
# configuration here was tuned for. Run: build/bin/stride-sim marathon --track
# data/tracks/circle-white-green.yaml --auto-colors (the shipped red-line colours do not see this line).
base: circle
line: {width_m: 0.04, rgb: [235, 235, 230]}
floor: {rgb: [45, 110, 55]}
