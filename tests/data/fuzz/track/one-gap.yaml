# The gap-crossing integration test's course: 1.2 m of line, a 1.0 m gap with a forward arrow
# marker (black square, white arrow), then line again; finished 1.0 m after the gap, with the
# line painted on past the finish so the camera still sees it there.
line: {width_m: 0.04, rgb: [150, 25, 40]}
floor: {rgb: [139, 133, 128]}
start: {x: 0.0, y: 0.0, heading_deg: 0.0}
segments:
  - straight: 1.2
  - gap: {length: 1.0, marker: forward, style: dark}
  - straight: 1.6
finish: 3.2
