loop:
  look_ahead_s: .nan
