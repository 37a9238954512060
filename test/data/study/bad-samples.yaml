scenario: ../../../models/scenarios/paper-push.yaml
design: random
variables:
  onset: {uniform: [0, 0.2]}
