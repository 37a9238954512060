# Body size as stature and body mass index: each fall's mass is bmi x stature^2.
scenario: ../../../models/scenarios/paper-push.yaml
design: lhs
samples: 20
seed: 5
variables:
  body:
    stature: {uniform: [1.50, 1.85]}
    bmi: {normal: [26.5, 4.0], within: [18.5, 40]}
