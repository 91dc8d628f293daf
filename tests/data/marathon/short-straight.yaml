# The integration test's course: a straight whose finish lies 1.2 m out, with line painted on
# past it (as a real finish line crosses the track) so the camera still sees it at the finish.
line: {width_m: 0.04, rgb: [150, 25, 40]}
floor: {rgb: [139, 133, 128]}
start: {x: 0.0, y: 0.0, heading_deg: 0.0}
segments:
  - straight: 2.0
finish: 1.2
