# One gap with a left marker (docs/method.md §11): 1.2 m of line, a 1.0 m gap whose marker says
# left, then 1.6 m of line, finished 0.6 m before its end (the line runs on past the finish so
# the camera still sees it). Add "style: light" to the gap for a white square with a black
# arrow. Run: build/bin/stride-sim marathon --track data/tracks/gap-left.yaml
segments:
  - straight: 1.2
  - gap: {length: 1.0, marker: left}
  - straight: 1.6
finish: 3.2
