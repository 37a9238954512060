scenario: ../../../models/scenarios/paper-push.yaml
design: grid
variables:
  push:
    link: [torso, tail]
