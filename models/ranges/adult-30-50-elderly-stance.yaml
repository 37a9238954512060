# The adult table (adult-30-50.yaml) with the elderly table's start angles: the sensitivity
# study's "one stance for both groups" (scripts/sensitivity.sh, variant stance-shared), so that
# the groups differ in their ranges only. Every range is adult-30-50.yaml's; every start is
# elderly-65-85.yaml's (test/sensitivity_variants.sh checks both).
# Movable ranges of middle-aged adults (30-50 y), variant A: clinical reference values (JOA/JARM
# 1995, the reference ranges of the Japanese Orthopaedic Association and the Japanese Association
# of Rehabilitation Medicine) measured from anatomical zero. Degrees, in the model's anatomical signs
# (models/humanoid.yaml); the left side mirrored (the same anatomical numbers). Note: these come
# from clinical goniometry, the elderly table from another protocol (docs/model-format.md, "Frames and conventions"): do not
# credit the whole difference to age. Schema: docs/model-format.md.
#
# Start stance: near upright, knees and hips slightly flexed, shanks leaning 3 forward.
name: adult-30-50-elderly-stance
description: adult-30-50 ranges, started from the elderly table's stance (sensitivity study)

dofs:
  waist_y:   # + = extension, - = flexion
    min: -45   # JOA/JARM 1995 reference ROM, variant A: thoracolumbar flexion 45
    max: 30   # JOA/JARM 1995 reference ROM, variant A: extension 30
    start: -12   # the elderly table's start
  waist_z:   # + = rotation to the left
    min: -40   # JOA/JARM 1995 reference ROM, variant A: rotation 40
    max: 40   # JOA/JARM 1995 reference ROM, variant A
    start: 0   # the elderly table's start
  neck_x:   # + = lateral flexion to the left
    min: -50   # JOA/JARM 1995 reference ROM, variant A: lateral bending 50
    max: 50   # JOA/JARM 1995 reference ROM, variant A
    start: 0   # the elderly table's start
  neck_y:   # + = flexion
    min: -50   # JOA/JARM 1995 reference ROM, variant A: extension 50
    max: 60   # JOA/JARM 1995 reference ROM, variant A: flexion 60
    start: -15   # the elderly table's start
  neck_z:   # + = rotation to the left
    min: -60   # JOA/JARM 1995 reference ROM, variant A: rotation 60
    max: 60   # JOA/JARM 1995 reference ROM, variant A
    start: 0   # the elderly table's start
  r_shoulder_z:   # + = plane of elevation moves laterally
    min: -45   # derived from JOA horizontal flexion 135 (90 - 135), JOA/JARM 1995
    max: 120   # derived from JOA horizontal extension 30 (90 + 30), JOA/JARM 1995
    start: 0   # the elderly table's start
  r_shoulder_y:   # + = extension, - = flexion/elevation
    min: -180   # JOA/JARM 1995 reference ROM, variant A: flexion 180
    max: 50   # JOA/JARM 1995 reference ROM, variant A: extension 50
    start: -30   # the elderly table's start
  r_elbow_y:   # + = flexion
    min: -5   # JOA/JARM 1995 reference ROM, variant A: extension 5
    max: 145   # JOA/JARM 1995 reference ROM, variant A: flexion 145
    start: 30   # the elderly table's start
  r_wrist_x:   # + = palmar flexion
    min: -70   # JOA/JARM 1995 reference ROM, variant A: dorsal flexion 70
    max: 90   # JOA/JARM 1995 reference ROM, variant A: palmar flexion 90
    start: 0   # the elderly table's start
  l_shoulder_z:   # + = plane of elevation moves laterally (left: mirrored, the same anatomical numbers)
    min: -45   # derived from JOA horizontal flexion 135 (90 - 135), JOA/JARM 1995
    max: 120   # derived from JOA horizontal extension 30 (90 + 30), JOA/JARM 1995
    start: 0   # the elderly table's start
  l_shoulder_y:   # + = extension, - = flexion/elevation (left: mirrored, the same anatomical numbers)
    min: -180   # JOA/JARM 1995 reference ROM, variant A: flexion 180
    max: 50   # JOA/JARM 1995 reference ROM, variant A: extension 50
    start: -30   # the elderly table's start
  l_elbow_y:   # + = flexion (left: mirrored, the same anatomical numbers)
    min: -5   # JOA/JARM 1995 reference ROM, variant A: extension 5
    max: 145   # JOA/JARM 1995 reference ROM, variant A: flexion 145
    start: 30   # the elderly table's start
  l_wrist_x:   # + = palmar flexion (left: mirrored, the same anatomical numbers)
    min: -70   # JOA/JARM 1995 reference ROM, variant A: dorsal flexion 70
    max: 90   # JOA/JARM 1995 reference ROM, variant A: palmar flexion 90
    start: 0   # the elderly table's start
  r_hip_x:   # + = abduction
    min: -20   # JOA/JARM 1995 reference ROM, variant A: adduction 20
    max: 45   # JOA/JARM 1995 reference ROM, variant A: abduction 45
    start: 0   # the elderly table's start
  r_hip_y:   # + = flexion
    min: -15   # JOA/JARM 1995 reference ROM, variant A: extension 15
    max: 125   # JOA/JARM 1995 reference ROM, variant A: flexion 125
    start: 30   # the elderly table's start
  r_knee_y:   # + = extension, - = flexion
    min: -130   # JOA/JARM 1995 reference ROM, variant A: flexion 130
    max: 0   # JOA/JARM 1995 reference ROM, variant A: extension 0
    start: -35   # the elderly table's start
  r_ankle_y:   # + = dorsiflexion
    min: -45   # JOA/JARM 1995 reference ROM, variant A: plantarflexion 45
    max: 20   # JOA/JARM 1995 reference ROM, variant A: dorsiflexion 20
    start: 17   # the elderly table's start
  l_hip_x:   # + = abduction (left: mirrored, the same anatomical numbers)
    min: -20   # JOA/JARM 1995 reference ROM, variant A: adduction 20
    max: 45   # JOA/JARM 1995 reference ROM, variant A: abduction 45
    start: 0   # the elderly table's start
  l_hip_y:   # + = flexion (left: mirrored, the same anatomical numbers)
    min: -15   # JOA/JARM 1995 reference ROM, variant A: extension 15
    max: 125   # JOA/JARM 1995 reference ROM, variant A: flexion 125
    start: 30   # the elderly table's start
  l_knee_y:   # + = extension, - = flexion (left: mirrored, the same anatomical numbers)
    min: -130   # JOA/JARM 1995 reference ROM, variant A: flexion 130
    max: 0   # JOA/JARM 1995 reference ROM, variant A: extension 0
    start: -35   # the elderly table's start
  l_ankle_y:   # + = dorsiflexion (left: mirrored, the same anatomical numbers)
    min: -45   # JOA/JARM 1995 reference ROM, variant A: plantarflexion 45
    max: 20   # JOA/JARM 1995 reference ROM, variant A: dorsiflexion 20
    start: 17   # the elderly table's start
