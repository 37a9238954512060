# PAL Robotics' Talos (talos_reduced.urdf of the example-robot-data package) pushed on the chest
# as in the paper's experiment. test/urdf_fall.sh puts the package's robots folder in place of
# @ROBOTS@; docs/scenario-format.md ("Robots") shows how to run it. The light links (wrists,
# grippers, head) get softer gains and the floor a lower damping than the paper's, so that a
# 1 ms RK4 step integrates them (the loader's stability check).
urdf: @ROBOTS@/talos_data/robots/talos_reduced.urdf
duration: 3.0
timestep: 0.001
floor: {stiffness: 5.0e4, damping: 100, friction: 0.8}
push:
  - {link: torso_2_link, point: [0.1, 0.0, 0.2], force: [-1000, 0, 0], start: 0.0, duration: 0.1}
reaction:
  onset: 0.0
  stand_kp: {default: 1000, head_1_joint: 20, head_2_joint: 20,
             gripper_left_joint: 5, gripper_right_joint: 5}
  stand_kv: {default: 20, head_1_joint: 0.5, head_2_joint: 0.5,
             gripper_left_joint: 0.01, gripper_right_joint: 0.01,
             arm_left_5_joint: 2, arm_left_6_joint: 2, arm_left_7_joint: 2,
             arm_right_5_joint: 2, arm_right_6_joint: 2, arm_right_7_joint: 2}
  kp: {default: 1000, head_1_joint: 20, head_2_joint: 20,
       gripper_left_joint: 5, gripper_right_joint: 5}
  kv: {default: 20, head_1_joint: 0.5, head_2_joint: 0.5,
       gripper_left_joint: 0.01, gripper_right_joint: 0.01,
       arm_left_5_joint: 2, arm_left_6_joint: 2, arm_left_7_joint: 2,
       arm_right_5_joint: 2, arm_right_6_joint: 2, arm_right_7_joint: 2}
  kp_range: [1, 1000]
stance:
  feet: [leg_right_6_link, leg_left_6_link]
  balance: [leg_right_5_joint, leg_left_5_joint]
damage:
  head: head_2_link
record_rate: 100
rest: {speed: 0.1, time: 0.2}

