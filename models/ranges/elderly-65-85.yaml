# Movable ranges of the elderly (65-85 y): the paper's Table 1 (Zhao, Zhou, Cai), "Elderly"
# column. Degrees, in the model's anatomical signs (models/humanoid.yaml
# gives each DOF's meaning of +q). The right side is as printed; the left side is mirrored, which in
# anatomical signs means the same numbers. Schema: docs/model-format.md.
#
# Four ranges exclude 0 on the flexed side (elbow, knee, hip Y, waist Y), so the start stance is
# stooped: knees flexed 35 (never straighter than 32), hips flexed, trunk bent forward.
name: elderly-65-85
description: paper Table 1, elderly 65-85 y (NITE-style measurements)

dofs:
  waist_y:   # + = extension, - = flexion
    min: -13   # the paper's Table 1, Elderly column: 13 of flexion
    max: -1   # the paper's Table 1, Elderly column: never straighter than 1 of flexion
    start: -12   # stoop: trunk flexed 12 (inside -13..-1)
  waist_z:   # + = rotation to the left
    min: -6   # the paper's Table 1, Elderly column
    max: 7   # the paper's Table 1, Elderly column
    start: 0   # no twist
  neck_x:   # + = lateral flexion to the left
    min: -13   # the paper's Table 1, Elderly column
    max: 15   # the paper's Table 1, Elderly column (side unresolved, docs/model-format.md, "Frames and conventions")
    start: 0   # head level sideways
  neck_y:   # + = flexion
    min: -21   # the paper's Table 1, Elderly column: extension 21
    max: 30   # the paper's Table 1, Elderly column: flexion 30 (sign unresolved, docs/model-format.md, "Frames and conventions")
    start: -15   # head raised against the stoop to look ahead
  neck_z:   # + = rotation to the left
    min: -30   # the paper's Table 1, Elderly column
    max: 35   # the paper's Table 1, Elderly column
    start: 0   # looking straight
  r_shoulder_z:   # + = plane of elevation moves laterally
    min: -1   # the paper's Table 1, Elderly column
    max: 109   # the paper's Table 1, Elderly column: plane of elevation (docs/model-format.md, "Frames and conventions")
    start: 0   # elevation plane forward
  r_shoulder_y:   # + = extension, - = flexion/elevation
    min: -109   # the paper's Table 1, Elderly column: 109 of elevation
    max: 4   # the paper's Table 1, Elderly column: 4 of extension
    start: -30   # arms held forward, which also brings the CoM forward
  r_elbow_y:   # + = flexion
    min: 28   # the paper's Table 1, Elderly column: never straighter than 28
    max: 110   # the paper's Table 1, Elderly column
    start: 30   # just inside the flexed inner limit
  r_wrist_x:   # + = palmar flexion
    min: -48   # the paper's Table 1, Elderly column
    max: 40   # the paper's Table 1, Elderly column
    start: 0   # neutral
  l_shoulder_z:   # + = plane of elevation moves laterally (left: mirrored, the same anatomical numbers)
    min: -1   # the paper's Table 1, Elderly column
    max: 109   # the paper's Table 1, Elderly column: plane of elevation (docs/model-format.md, "Frames and conventions")
    start: 0   # elevation plane forward
  l_shoulder_y:   # + = extension, - = flexion/elevation (left: mirrored, the same anatomical numbers)
    min: -109   # the paper's Table 1, Elderly column: 109 of elevation
    max: 4   # the paper's Table 1, Elderly column: 4 of extension
    start: -30   # arms held forward, which also brings the CoM forward
  l_elbow_y:   # + = flexion (left: mirrored, the same anatomical numbers)
    min: 28   # the paper's Table 1, Elderly column: never straighter than 28
    max: 110   # the paper's Table 1, Elderly column
    start: 30   # just inside the flexed inner limit
  l_wrist_x:   # + = palmar flexion (left: mirrored, the same anatomical numbers)
    min: -48   # the paper's Table 1, Elderly column
    max: 40   # the paper's Table 1, Elderly column
    start: 0   # neutral
  r_hip_x:   # + = abduction
    min: -5   # the paper's Table 1, Elderly column
    max: 19   # the paper's Table 1, Elderly column: + = abduction (docs/model-format.md, "Frames and conventions")
    start: 0   # neutral
  r_hip_y:   # + = flexion
    min: 4   # the paper's Table 1, Elderly column: never straighter than 4 of flexion
    max: 70   # the paper's Table 1, Elderly column
    start: 30   # stoop: the trunk leans forward over the crouch
  r_knee_y:   # + = extension, - = flexion
    min: -127   # the paper's Table 1, Elderly column: flexion 127
    max: -32   # the paper's Table 1, Elderly column: never straighter than 32 of flexion
    start: -35   # crouch: 35 of flexion (>= 32, docs/model-format.md, "Frames and conventions")
  r_ankle_y:   # + = dorsiflexion
  # + = dorsiflexion: docs/model-format.md, "Frames and conventions" leaves the sign open. Read as plantarflexion, Table 1
  # allows 1 degree of dorsiflexion, and no stance with the knee flexed >= 32 degrees and flat feet
  # keeps the centre of mass over the feet (it falls 5-7 cm behind the ankles). Read as
  # dorsiflexion, the crouched elderly stance stands, which is why this reading is taken.
    min: -1   # the paper's Table 1, Elderly column: 1 of plantarflexion
    max: 28   # the paper's Table 1, Elderly column: 28 of dorsiflexion
    start: 17   # shank leaning forward over the foot in the crouch (balanced at load)
  l_hip_x:   # + = abduction (left: mirrored, the same anatomical numbers)
    min: -5   # the paper's Table 1, Elderly column
    max: 19   # the paper's Table 1, Elderly column: + = abduction (docs/model-format.md, "Frames and conventions")
    start: 0   # neutral
  l_hip_y:   # + = flexion (left: mirrored, the same anatomical numbers)
    min: 4   # the paper's Table 1, Elderly column: never straighter than 4 of flexion
    max: 70   # the paper's Table 1, Elderly column
    start: 30   # stoop: the trunk leans forward over the crouch
  l_knee_y:   # + = extension, - = flexion (left: mirrored, the same anatomical numbers)
    min: -127   # the paper's Table 1, Elderly column: flexion 127
    max: -32   # the paper's Table 1, Elderly column: never straighter than 32 of flexion
    start: -35   # crouch: 35 of flexion (>= 32, docs/model-format.md, "Frames and conventions")
  l_ankle_y:   # + = dorsiflexion (left: mirrored, the same anatomical numbers)
  # + = dorsiflexion: docs/model-format.md, "Frames and conventions" leaves the sign open. Read as plantarflexion, Table 1
  # allows 1 degree of dorsiflexion, and no stance with the knee flexed >= 32 degrees and flat feet
  # keeps the centre of mass over the feet (it falls 5-7 cm behind the ankles). Read as
  # dorsiflexion, the crouched elderly stance stands, which is why this reading is taken.
    min: -1   # the paper's Table 1, Elderly column: 1 of plantarflexion
    max: 28   # the paper's Table 1, Elderly column: 28 of dorsiflexion
    start: 17   # shank leaning forward over the foot in the crouch (balanced at load)
