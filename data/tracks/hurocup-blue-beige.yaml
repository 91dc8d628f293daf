# The built-in hurocup lap in blue tape on beige lino: its gaps and markers as they are, the tape and
# the floor of another venue. Run: build/bin/stride-sim marathon --track
# data/tracks/hurocup-blue-beige.yaml --auto-colors (add --laps 15 for the whole marathon).
base: hurocup
line: {width_m: 0.04, rgb: [35, 70, 170]}
floor: {rgb: [205, 185, 150]}
