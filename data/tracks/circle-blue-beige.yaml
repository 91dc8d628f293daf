# The built-in circle (the paper's 6.2 m test) in blue tape on beige lino: a course no colour
# configuration here was tuned for. Run: build/bin/stride-sim marathon --track
# data/tracks/circle-blue-beige.yaml --auto-colors (the shipped red-line colours do not see this line).
base: circle
line: {width_m: 0.04, rgb: [35, 70, 170]}
floor: {rgb: [205, 185, 150]}
