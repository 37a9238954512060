keyframe:
  r_hip_y: {kp: 100, target: 20}
  r_tail_y: {kp: 1, target: 0}
