scenario: ../../../models/scenarios/paper-push.yaml
design: grid
variables:
  push:
    azimuth: {from: 0, to: 400, step: 30}
