# Latin hypercube over a uniform, a truncated normal and a list (the suite's design checks)
scenario: ../../../models/scenarios/paper-push.yaml
design: lhs
samples: 20
seed: 5
variables:
  body:
    stature: {uniform: [1.5, 1.9]}
    mass: {normal: [70, 15], within: [50, 90]}
  push:
    azimuth: [0, 90, 180, 270]
  reflex: [none, random]
