keyframe:
  r_hip_y: {kp: -1, target: 20}
