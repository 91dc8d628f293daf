segments:
  - arc: {radius: 2, angle_deg: [1]}
