segments:
  - straight: 2
start: {x: .nan}
