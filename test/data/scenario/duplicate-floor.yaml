body: ../../../models/humanoid.yaml
ranges: ../../../models/ranges/adult-30-50.yaml
duration: 1.0
floor: {stiffness: 5.0e4, damping: 150, friction: 0.8}
reaction:
  onset: 0
  stand_kp: {default: 600, r_wrist_x: 5, l_wrist_x: 5}
  stand_kv: {default: 3, r_wrist_x: 0.2, l_wrist_x: 0.2, r_ankle_y: 3, l_ankle_y: 3}
  kp: 100
  kv: {default: 1, r_wrist_x: 0.1, l_wrist_x: 0.1}
floor: {stiffness: 5.0e4}
