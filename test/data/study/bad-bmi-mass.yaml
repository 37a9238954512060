scenario: ../../../models/scenarios/paper-push.yaml
design: grid
variables:
  body:
    mass: [60, 80]
    bmi: [22, 28]
