# Not YAML a library can come from: an unclosed flow sequence.
robot: hit2
motions: [ {name: forward, duration_s: 0.8
