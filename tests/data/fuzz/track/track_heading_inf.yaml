segments:
  - straight: 2
start: {heading_deg: .inf}
