# The built-in hurocup lap in yellow tape on grey concrete: its gaps and markers as they are, the tape and
# the floor of another venue. Run: build/bin/stride-sim marathon --track
# data/tracks/hurocup-yellow-grey.yaml --auto-colors (add --laps 15 for the whole marathon).
base: hurocup
line: {width_m: 0.04, rgb: [220, 185, 30]}
floor: {rgb: [128, 128, 128]}
