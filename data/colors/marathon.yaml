# Colours of the FIRA HuroCup marathon frames in tests/data/images (red tape on grey concrete,
# a black marker with a white arrow). Units of docs/method.md §1 (H, S, I all 0..255).
# Tuned with `stride-vision calibrate` and `segment --overlay` on fira-marathon_image{0,560,900}.
connectivity: 8
min_blob: 20
lambda_table: [[20, 0.15], [40, 0.25], [80, 0.45], [160, 0.5], [320, 0.5],
               [640, 0.45], [1280, 0.4], [2560, 0.4], [5120, 0.35], [10240, 0.3]]
colors:
  # The red line: its hue wraps through 0 (core pixels H 243..2). The eq. 2 gate (a = 3) asks
  # dark pixels for more saturation: at I = 40 a pixel needs S > 135, from I = 85 on any S.
  - name: line
    kind: chromatic
    gate_a: 3.0
    seed: {h: [243, 3], s: [120, 255], i: [35, 200]}
    grow: {h: [232, 14], s: [30, 255], i: [25, 230]}
  # The grey concrete floor.
  - name: floor
    kind: achromatic
    seed: {h: [0, 255], s: [0, 18], i: [115, 200]}
    grow: {h: [0, 255], s: [0, 40], i: [85, 235]}
  # The marker's black square and white arrow (docs/method.md §11). Under a colour cast a black
  # pixel's saturation is mostly noise (S 74 at RGB 19, 10, 9), so the dark class takes up to
  # S 90 (grown: 100). A box, not an eq. 2 gate: a gate is tested per pixel, and the look's
  # ARM budget has no room for that on every dark pixel.
  - name: marker_dark
    kind: achromatic
    seed: {h: [0, 255], s: [0, 90], i: [0, 55]}
    grow: {h: [0, 255], s: [0, 100], i: [0, 75]}
  - name: marker_light
    kind: achromatic
    gate_a: 0.6
    seed: {h: [0, 255], s: [0, 20], i: [178, 255]}
    grow: {h: [0, 255], s: [0, 30], i: [160, 255]}
