# The built-in hurocup lap in white tape on green carpet: its gaps and markers as they are, the tape and
# the floor of another venue. Run: build/bin/stride-sim marathon --track
# data/tracks/hurocup-white-green.yaml --auto-colors (add --laps 15 for the whole marathon).
base: hurocup
line: {width_m: 0.04, rgb: [235, 235, 230]}
floor: {rgb: [45, 110, 55]}
