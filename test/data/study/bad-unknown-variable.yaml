scenario: ../../../models/scenarios/paper-push.yaml
design: grid
variables:
  push:
    force: [1]
