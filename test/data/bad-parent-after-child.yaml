# links listed child first: a cycle or a misordering
name: mini
stature: 1.0
mass: 10
sex: male
links:
  - name: base
    segment: {direction: -z, length: 0.1, mass: 0.5, com: 0.5, gyration: [0.3, 0.3, 0.2]}
  - name: hand
    parent: arm
    joint: wrist
    segment: {direction: -z, length: 0.1, mass: 0.5, com: 0.5, gyration: [0.3, 0.3, 0.1]}
    dofs: [{name: wrist_x, axis: X, sign: +1, motion: flexion}]
  - name: arm
    parent: hand
    joint: hinge
    segment: {direction: -z, length: 0.2, mass: 0.5, com: 0.5, gyration: [0.3, 0.3, 0.1]}
    dofs: [{name: arm_y, axis: Y, sign: +1, motion: flexion}]
