# The example study: the paper's push from 12 directions at 3 magnitudes, on 5 body sizes, for
# both age groups -- 2 x 5 x 12 x 3 = 360 falls. Schema: docs/study-format.md. Paths are
# relative to this file. `make study` runs it and writes out/study/report.md with pictures.
scenario: ../scenarios/paper-push.yaml
design: grid            # every combination; the first variable varies slowest
duration: 2.5           # s; a fall also ends once the body is at rest
variables:
  group: [../ranges/elderly-65-85.yaml, ../ranges/adult-30-50.yaml]
  body:
    stature: [1.50, 1.60, 1.70, 1.80, 1.90]   # m (segments by de Leva 1996)
    bmi: 25                                   # kg/m^2: the mass follows, 56.3-90.3 kg
  push:
    azimuth: {from: 0, to: 330, step: 30}     # deg: the force's direction, 0 forward, 90 left
    magnitude: [600, 800, 1000]               # N, for the scenario's 0.1 s on the chest
imu:
  rate: 100                                   # Hz
  sites:                                      # offsets in the link frame (m), rotations in deg
    - {name: waist, link: pelvis, offset: [-0.12, 0, 0], rotation: [0, 0, 180]}  # on the back, x backward
    - {name: chest, link: torso, offset: [0.11, 0, 0.30]}                        # on the sternum
    - {name: wrist, link: r_hand, offset: [0, -0.03, 0.05]}                      # a watch on the right wrist
    - {name: thigh, link: r_thigh, offset: [0, -0.08, -0.15], rotation: [-90, 0, 0]}  # a pocket, y up the thigh's side
    - {name: head, link: head, offset: [0, 0, 0.12]}
  noise: {accel: 0.02, gyro: 0.003, accel_bias: 0.05, gyro_bias: 0.002, seed: 1}  # MEMS-grade
outputs:
  files: [trajectory, report, bvh, filmstrip]
  falls: [74, 83, 92, 254, 263, 272]   # 1.70 m, 1000 N, pushed forward, left, backward: elderly, then adult
