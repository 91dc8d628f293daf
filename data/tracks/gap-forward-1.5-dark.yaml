# A forward gap of 1.5 m, its marker a black square with a white arrow: 1.2 m of line, the gap, then
# 1.6 m of line, finished 1.0 m into it (the line runs on past the finish so the camera still
# sees it). A cell of the gap grid (docs/formats.md); gap-forward.yaml is its 1.0 m dark cell.
# Run: build/bin/stride-sim marathon --track data/tracks/gap-forward-1.5-dark.yaml
segments:
  - straight: 1.2
  - gap: {length: 1.5, marker: forward, style: dark}
  - straight: 1.6
finish: 3.7
