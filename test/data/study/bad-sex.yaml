scenario: ../../../models/scenarios/paper-push.yaml
design: grid
variables:
  body:
    sex: [male, other]
