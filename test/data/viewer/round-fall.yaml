# The paper's push (models/scenarios/paper-push.yaml as of this file) on the round-limbed body
# round-body.yaml: the fall whose frames test/viewer_golden.sh draws. round-fall.csv is its
# trajectory, written once (the goldens depend on the drawing only) by
#   tentou fall test/data/viewer/round-fall.yaml -o DIR
# and kept with its header's body named bare (round-body.yaml, found beside it).
body: round-body.yaml
ranges: ../../../models/ranges/elderly-65-85.yaml   # tentou fall --ranges replaces it (e.g. adult-30-50.yaml)
duration: 1.3
timestep: 0.001          # s, the paper's RK4 step
integrator: rk4
floor:
  height: 0.0
  stiffness: 5.0e4       # N/m per box corner: soft-tissue-like per link (the pelvis measures
                         # 25-36 kN/m: Choi, Park, Choi 2023, J Biomech 162:111885) and stable
                         # at 1 ms RK4 on the 0.4 kg hand (docs/scenario-format.md, "Stability")
  damping: 150           # N s/m per corner, about critical for the hand's corners
  friction: 0.8          # Coulomb coefficient, shoe or skin on a floor
push:
  - link: torso
    point: [0.09, 0.0, 0.30]   # torso frame (origin at the waist): the chest's front surface
    force: [-1000, 0, 0]       # N, from the front, pushing backward
    start: 0.0
    duration: 0.1
reaction:
  onset: 0.0               # s: the paper's reflex starts with the push
  # standing gains hold the stance until the onset; the legs and trunk need more than the
  # inverted-pendulum stiffness m g h (about 600 N m/rad for the whole body) to stand
  stand_kp: {default: 600, neck_x: 60, neck_y: 60, neck_z: 60, r_shoulder_z: 60, r_shoulder_y: 60,
             l_shoulder_z: 60, l_shoulder_y: 60, r_elbow_y: 30, l_elbow_y: 30,
             r_wrist_x: 5, l_wrist_x: 5}
  stand_kv: {default: 30, neck_x: 3, neck_y: 3, neck_z: 3, r_shoulder_z: 3, r_shoulder_y: 3,
             l_shoulder_z: 3, l_shoulder_y: 3, r_elbow_y: 1, l_elbow_y: 1,
             r_wrist_x: 0.2, l_wrist_x: 0.2, r_ankle_y: 5, l_ankle_y: 5}
  # reflex gains toward the keyframe (a keyframe file or the evolution sets kp and targets);
  # kv is the paper's constant damping. The defaults equal the standing gains, so that without a
  # push and without a keyframe the body keeps standing.
  kp: {default: 600, neck_x: 60, neck_y: 60, neck_z: 60, r_shoulder_z: 60, r_shoulder_y: 60,
       l_shoulder_z: 60, l_shoulder_y: 60, r_elbow_y: 30, l_elbow_y: 30,
       r_wrist_x: 5, l_wrist_x: 5}
  kv: {default: 30, neck_x: 3, neck_y: 3, neck_z: 3, r_shoulder_z: 3, r_shoulder_y: 3,
       l_shoulder_z: 3, l_shoulder_y: 3, r_elbow_y: 1, l_elbow_y: 1,
       r_wrist_x: 0.2, l_wrist_x: 0.2, r_ankle_y: 5, l_ankle_y: 5}
  kp_range: [1, 1000]      # N m/rad, bounds of the evolved reflex stiffness (log scale)
stance:
  feet: [r_foot, l_foot]           # the body stands on these
  balance: [r_ankle_y, l_ankle_y]  # ankle angles adjusted so the CoM is over the feet
damage:
  head: head
  # w_i = 1 / tolerance (kN), so D sums factors of risk (applied load / failure load): head
  # impacts of ~1 kN are the most dangerous, the hip (pelvis, thighs) fails at ~3-4 kN (femora
  # of elderly donors in a sideways-fall set-up: 3.9 +- 1.7 kN, Eckstein et al. 2004, J Bone
  # Miner Res 19:379), the wrist (hands) at ~1-2 kN (2.1 +- 1.2 kN dynamic, Burkhart, Andrews,
  # Dunning 2012, J Orthop Res 30:885)
  weights: {head: 3.0, torso: 0.5, pelvis: 0.3, r_thigh: 0.3, l_thigh: 0.3,
            r_hand: 0.7, l_hand: 0.7, r_forearm: 0.7, l_forearm: 0.7,
            r_upper_arm: 0.5, l_upper_arm: 0.5, r_shank: 0.3, l_shank: 0.3,
            r_foot: 0.0, l_foot: 0.0}
record_rate: 20            # trajectory frames per second: enough for the goldens
rest:
  speed: 0.1               # m/s: every link slower than this ...
  time: 0.2                # ... for this long ends the episode (no later peak was seen
                           # to change D when stopping this early, in both groups)
