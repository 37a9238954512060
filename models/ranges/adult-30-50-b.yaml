# Movable ranges of middle-aged adults (30-50 y), variant B ("NITE-style",
# derived, weak): the elderly Table 1 widened by adult/elderly ratios from studies that measured both
# ages with one method. Neck, waist and ankle keep the elderly values (no same-method data).
# Degrees, in the model's anatomical signs; the left side mirrored (the same anatomical numbers).
# Schema: docs/model-format.md.
#
# Variant B keeps the flexed inner limits of Table 1 (knee never straighter than 32, hip 3, elbow 23,
# waist 1), so its start stance is flexed too, close to the elderly one (only the knee is 2 degrees straighter).
name: adult-30-50-b
description: elderly Table 1 widened by same-method age ratios (variant B)

dofs:
  waist_y:   # + = extension, - = flexion
    min: -13   # the paper's Table 1, Elderly column: 13 of flexion (no same-method age data: elderly value kept, variant B)
    max: -1   # the paper's Table 1, Elderly column: never straighter than 1 of flexion
    start: -12   # trunk flexed 12, as the elderly stoop
  waist_z:   # + = rotation to the left
    min: -6   # the paper's Table 1, Elderly column (no same-method age data: elderly value kept, variant B)
    max: 7   # the paper's Table 1, Elderly column
    start: 0   # no twist
  neck_x:   # + = lateral flexion to the left
    min: -13   # the paper's Table 1, Elderly column (no same-method age data: elderly value kept, variant B)
    max: 15   # the paper's Table 1, Elderly column (side unresolved, docs/model-format.md, "Frames and conventions")
    start: 0   # head level sideways
  neck_y:   # + = flexion
    min: -21   # the paper's Table 1, Elderly column: extension 21 (no same-method age data: elderly value kept, variant B)
    max: 30   # the paper's Table 1, Elderly column: flexion 30 (sign unresolved, docs/model-format.md, "Frames and conventions")
    start: -15   # head raised against the stoop to look ahead
  neck_z:   # + = rotation to the left
    min: -30   # the paper's Table 1, Elderly column (no same-method age data: elderly value kept, variant B)
    max: 35   # the paper's Table 1, Elderly column
    start: 0   # looking straight
  r_shoulder_z:   # + = plane of elevation moves laterally
    min: -1   # the paper's Table 1, Elderly column (unchanged in variant B)
    max: 122   # variant B (derived): 109 x 184/165
    start: 0   # elevation plane forward
  r_shoulder_y:   # + = extension, - = flexion/elevation
    min: -110   # variant B (derived): 109 x 167/165
    max: 6   # variant B (derived): 4 x 62/44
    start: -30   # arms held forward, as the elderly stance
  r_elbow_y:   # + = flexion
    min: 23   # variant B (derived): extension end moved 5 (Walker -4 vs Boone +1)
    max: 110   # variant B (derived) (143/143)
    start: 25   # just inside the flexed inner limit
  r_wrist_x:   # + = palmar flexion
    min: -57   # variant B (derived): 48 x 75/63
    max: 48   # variant B (derived): 40 x 76/64
    start: 0   # neutral
  l_shoulder_z:   # + = plane of elevation moves laterally (left: mirrored, the same anatomical numbers)
    min: -1   # the paper's Table 1, Elderly column (unchanged in variant B)
    max: 122   # variant B (derived): 109 x 184/165
    start: 0   # elevation plane forward
  l_shoulder_y:   # + = extension, - = flexion/elevation (left: mirrored, the same anatomical numbers)
    min: -110   # variant B (derived): 109 x 167/165
    max: 6   # variant B (derived): 4 x 62/44
    start: -30   # arms held forward, as the elderly stance
  l_elbow_y:   # + = flexion (left: mirrored, the same anatomical numbers)
    min: 23   # variant B (derived): extension end moved 5 (Walker -4 vs Boone +1)
    max: 110   # variant B (derived) (143/143)
    start: 25   # just inside the flexed inner limit
  l_wrist_x:   # + = palmar flexion (left: mirrored, the same anatomical numbers)
    min: -57   # variant B (derived): 48 x 75/63
    max: 48   # variant B (derived): 40 x 76/64
    start: 0   # neutral
  r_hip_x:   # + = abduction
    min: -5   # the paper's Table 1, Elderly column (unchanged in variant B)
    max: 20   # variant B (derived): 19 x 42/39
    start: 0   # neutral
  r_hip_y:   # + = flexion
    min: 3   # variant B (derived): extension end +1 (Roach)
    max: 71   # variant B (derived): 70 x 120/118
    start: 30   # variant B keeps the flexed inner limits: a stoop like the elderly one
  r_knee_y:   # + = extension, - = flexion
    min: -128   # variant B (derived): 127 x 132/131
    max: -32   # the paper's Table 1, Elderly column (unchanged in variant B)
    start: -33   # variant B excludes a straight knee: 33 of flexion
  r_ankle_y:   # + = dorsiflexion
  # + = dorsiflexion: docs/model-format.md, "Frames and conventions" leaves the sign open. Read as plantarflexion, Table 1
  # allows 1 degree of dorsiflexion, and no stance with the knee flexed >= 32 degrees and flat feet
  # keeps the centre of mass over the feet (it falls 5-7 cm behind the ankles). Read as
  # dorsiflexion, the crouched elderly stance stands, which is why this reading is taken.
    min: -1   # the paper's Table 1, Elderly column: 1 of plantarflexion (no same-method age data: elderly value kept, variant B)
    max: 28   # the paper's Table 1, Elderly column: 28 of dorsiflexion
    start: 17   # shank leaning forward over the foot in the crouch (balanced at load)
  l_hip_x:   # + = abduction (left: mirrored, the same anatomical numbers)
    min: -5   # the paper's Table 1, Elderly column (unchanged in variant B)
    max: 20   # variant B (derived): 19 x 42/39
    start: 0   # neutral
  l_hip_y:   # + = flexion (left: mirrored, the same anatomical numbers)
    min: 3   # variant B (derived): extension end +1 (Roach)
    max: 71   # variant B (derived): 70 x 120/118
    start: 30   # variant B keeps the flexed inner limits: a stoop like the elderly one
  l_knee_y:   # + = extension, - = flexion (left: mirrored, the same anatomical numbers)
    min: -128   # variant B (derived): 127 x 132/131
    max: -32   # the paper's Table 1, Elderly column (unchanged in variant B)
    start: -33   # variant B excludes a straight knee: 33 of flexion
  l_ankle_y:   # + = dorsiflexion (left: mirrored, the same anatomical numbers)
  # + = dorsiflexion: docs/model-format.md, "Frames and conventions" leaves the sign open. Read as plantarflexion, Table 1
  # allows 1 degree of dorsiflexion, and no stance with the knee flexed >= 32 degrees and flat feet
  # keeps the centre of mass over the feet (it falls 5-7 cm behind the ankles). Read as
  # dorsiflexion, the crouched elderly stance stands, which is why this reading is taken.
    min: -1   # the paper's Table 1, Elderly column: 1 of plantarflexion (no same-method age data: elderly value kept, variant B)
    max: 28   # the paper's Table 1, Elderly column: 28 of dorsiflexion
    start: 17   # shank leaning forward over the foot in the crouch (balanced at load)
