# make bench's sweep: the paper's push (1000 N backward on the chest for 0.1 s, 3 s at most,
# ending at rest) for both groups, 40 directions within 20 degrees of the paper's = 80 falls,
# with the labels and a 5-site 100 Hz IMU written per fall.
scenario: ../models/scenarios/paper-push.yaml
design: grid
variables:
  group: [../models/ranges/elderly-65-85.yaml, ../models/ranges/adult-30-50.yaml]
  push:
    azimuth: {from: 170, to: 189.5, step: 0.5}
imu:
  rate: 100
  sites:
    - {name: waist, link: pelvis, offset: [-0.12, 0, 0], rotation: [0, 0, 180]}
    - {name: chest, link: torso, offset: [0.11, 0, 0.30]}
    - {name: wrist, link: r_hand, offset: [0, -0.03, 0.05]}
    - {name: thigh, link: r_thigh, offset: [0, -0.08, -0.15], rotation: [-90, 0, 0]}
    - {name: head, link: head, offset: [0, 0, 0.12]}
  noise: {accel: 0.02, gyro: 0.003, accel_bias: 0.05, gyro_bias: 0.002}
