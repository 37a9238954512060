# A small study for the suite: 2 groups x 3 push directions x 2 magnitudes = 12 short falls.
scenario: ../../../models/scenarios/paper-push.yaml
design: grid
duration: 1.0
variables:
  group: [../../../models/ranges/elderly-65-85.yaml, ../../../models/ranges/adult-30-50.yaml]
  push:
    azimuth: {from: 0, to: 240, step: 120}
    magnitude: [700, 1000]
imu:
  rate: 100
  sites:
    - {name: waist, link: pelvis, offset: [-0.12, 0, 0], rotation: [0, 0, 180]}
    - {name: wrist, link: r_hand, offset: [0, -0.03, 0]}
  noise: {accel: 0.05, gyro: 0.005, accel_bias: 0.1, gyro_bias: 0.01, seed: 3}
outputs: [report, bvh]
