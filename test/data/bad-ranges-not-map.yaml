name: mini-ranges
dofs:
  - arm_y
  - arm_x
