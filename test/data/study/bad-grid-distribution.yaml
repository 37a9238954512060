scenario: ../../../models/scenarios/paper-push.yaml
design: grid
variables:
  body:
    stature: {normal: [1.7, 0.1]}
