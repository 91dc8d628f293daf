segments:
  - arc: {radius: 1e300, angle_deg: 90}
