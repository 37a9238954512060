scenario: ../../../models/scenarios/paper-push.yaml
design: grid
variables:
  floor:
    stiffness: {from: 1e4, to: 5e4, step: 0}
