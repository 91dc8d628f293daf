segments:
  - straight: 1e7
