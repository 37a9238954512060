keyframe:
  r_hip_y: {kp: 100, target: 20}
  l_hip_y: {kp: 100, target: 25}
