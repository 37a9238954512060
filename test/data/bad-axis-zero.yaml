# a two-link body for the loader tests
name: mini
stature: 1.0
mass: 10
sex: male
links:
  - name: base
    segment: {direction: -z, length: 0.1, mass: 0.5, com: 0.5, gyration: [0.3, 0.3, 0.2]}
  - name: arm
    parent: base
    joint: hinge
    attach: end
    segment: {direction: -z, length: 0.2, mass: 0.5, com: 0.5, gyration: [0.3, 0.3, 0.1]}
    dofs:
      - {name: arm_y, axis: Y, sign: +1, motion: flexion, range: [-10, 90], start: 0}
      - {name: arm_x, axis: [0, 0, 0], motion: abduction}
