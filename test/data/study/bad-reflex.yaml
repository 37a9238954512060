scenario: ../../../models/scenarios/paper-push.yaml
design: grid
variables:
  reflex: [none, nowhere.yaml]
