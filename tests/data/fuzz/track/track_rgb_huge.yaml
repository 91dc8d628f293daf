segments:
  - straight: 2
line: {rgb: [1, 2, 1e10]}
