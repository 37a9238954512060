# a body whose links choose their contact geometry: a sphere, a capsule, a box, the default box
name: shapes
stature: 2.0
mass: 10
sex: female
links:
  - name: base
    segment: {direction: -z, length: 0.1, mass: 0.5, com: 0.5, gyration: [0.3, 0.3, 0.2]}
    geometry: {type: sphere, center: [0, 0, -0.05], radius: {male: 0.04, female: 0.03}}
  - name: arm
    parent: base
    joint: shoulder
    attach: end
    segment: {direction: -z, length: 0.2, mass: 0.3, com: 0.5, gyration: [0.3, 0.3, 0.1]}
    geometry: {type: capsule, center: [0, 0, -0.1], axis: x, radius: 0.02, length: 0.15}
    dofs:
      - {name: shoulder_y, axis: Y, sign: +1, motion: flexion}
  - name: hand
    parent: arm
    joint: wrist
    attach: end
    segment: {direction: -z, length: 0.05, mass: 0.1, com: 0.5, gyration: [0.3, 0.3, 0.1]}
    geometry: {type: box, center: [0, 0, -0.02], size: [0.01, 0.02, 0.03]}
    dofs:
      - {name: wrist_y, axis: Y, sign: +1, motion: flexion}
  - name: tip
    parent: hand
    joint: knuckle
    attach: end
    segment: {direction: -z, length: 0.02, mass: 0.1, com: 0.5, gyration: [0.3, 0.3, 0.1]}
    dofs:
      - {name: knuckle_y, axis: Y, sign: +1, motion: flexion}
