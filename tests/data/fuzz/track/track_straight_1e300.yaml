segments:
  - straight: 1e300
