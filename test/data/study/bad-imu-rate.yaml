scenario: ../../../models/scenarios/paper-push.yaml
design: grid
variables:
  onset: 0
imu:
  rate: 5000
  sites: [{name: w, link: pelvis}]
