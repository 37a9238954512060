# The study test/mpi.sh shares over MPI ranks: 2 groups x 12 push directions x 3 magnitudes =
# 72 short falls, with an IMU and extra files for four falls (sent by other ranks too).
scenario: ../../../models/scenarios/paper-push.yaml
design: grid
duration: 0.8
variables:
  group: [../../../models/ranges/elderly-65-85.yaml, ../../../models/ranges/adult-30-50.yaml]
  push:
    azimuth: {from: 0, to: 330, step: 30}
    magnitude: [600, 800, 1000]
imu:
  rate: 100
  sites:
    - {name: waist, link: pelvis, offset: [-0.12, 0, 0], rotation: [0, 0, 180]}
  noise: {accel: 0.05, gyro: 0.005, accel_bias: 0.1, gyro_bias: 0.01, seed: 7}
outputs: {files: [report, bvh], falls: [5, 13, 17, 30]}
