robot: fuzz
motions:
  - name: sway
    duration_s: 0.5
    displacement: {dx: 0.01, dy: 0, dtheta_deg: 2}
    measured: null
    energy: 1.5
    keyframes:
      - {t: 0, q_rad: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]}
      - {t: 0.5, q_rad: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]}
