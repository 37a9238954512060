scenario: ../../../models/scenarios/paper-push.yaml
design: grid
variables:
  body:
    stature: [1.6, 2.4]
    bmi: [22, 60]
