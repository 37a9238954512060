name: mini
stature: 1.0
mass: 10
sex: male
links:
  base: {}
