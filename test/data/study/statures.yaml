# Two subjects far apart, each fall's trajectory kept (test_study.c: the body file written
# beside it is the model the fall ran): a 1.45 m and a 1.95 m woman of body mass index 24.
scenario: ../../../models/scenarios/paper-push.yaml
design: grid
duration: 0.1
variables:
  body:
    sex: female
    stature: [1.45, 1.95]
    bmi: 24
outputs: [trajectory]
