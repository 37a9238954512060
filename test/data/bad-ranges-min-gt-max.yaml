# a range table for mini.yaml
name: mini-ranges
dofs:
  arm_y: {min: -5, max: 80, start: 10}
  arm_x: {min: 40, max: 30, start: 0}
