# The example humanoid (models/humanoid.yaml as of this file) with round contact geometry:
# the head a sphere, the upper arms, forearms, thighs and shanks capsules along their
# segments; the trunk, hands and feet keep their boxes. A frozen copy for the viewer's
# golden images of spheres and capsules (test/viewer_golden.sh), so that retuning the
# example body does not move them. Geometry in fractions of stature (docs/model-format.md).
name: round

stature: 1.70   # m; an example subject (male, 1.70 m, 65 kg)
mass: 65.0      # kg; same example
sex: male       # picks the male or female column of every {male:, female:} value below
floating: true  # the pelvis is free: position + unit quaternion

# Body-wide defaults of every DOF, overridden per DOF below. The paper gives no values.
defaults:
  damage_weight: 1      # w_i of the damage sum (paper eq. 5.1): all links alike unless set
  damping: 1.0          # N m s/rad, viscous friction inside the range (paper eq. 3.4). Passive
                        # joint damping of human joints is of order 0.1-2 N m s/rad (pendulum
                        # tests of the knee and elbow); 1 is a middle value, lowered per joint
                        # for the light distal segments.
  limit_stiffness: 300  # N m/rad, restoring spring past a limit (eq. 3.5). Chosen so that a limb
                        # carrying its own weight overshoots a limit by a few degrees only
                        # (e.g. 20 N m on a hip -> 4 degrees), within the 100-500 N m/rad of
                        # passive end-range stiffness models; per joint below.
  limit_damping: 10     # N m s/rad, restoring damper past a limit (eq. 3.5); per joint below
                        # about half of critical, 2 sqrt(k I), for the distal inertia I.
  torque_limit: 100     # N m, bound on |actuator torque| (paper 4.1); per joint below from
                        # adult isometric strength (approximate, order of magnitude).

links:
  - name: pelvis        # de Leva lower trunk LPT, navel (OMPH) to mid-hip (MIDH); de Leva 1996
    segment:
      direction: -z
      length: {male: 0.0837, female: 0.1046}   # L/H, de Leva 1996, Table 4; female value depends on unverified trunk sub-lengths
      mass: {male: 0.1117, female: 0.1247}     # of body mass, de Leva 1996, Table 4
      com: {male: 0.6115, female: 0.492}      # from the proximal end, de Leva 1996, Table 4 (from OMPH)
      gyration: {male: [0.615, 0.551, 0.587], female: [0.433, 0.402, 0.444]}
                # sag/trans/long over L, de Leva 1996, Table 4

  - name: torso         # upper + middle trunk (CERV-XYPH + XYPH-OMPH), C7 to navel; de Leva 1996
    parent: pelvis
    joint: waist        # at the navel (omphalion), the top of the pelvis link: de Leva 1996
    attach: origin
    segment:
      direction: +z
      proximal: end   # de Leva's proximal end is CERV, the far end from the waist
      length: {male: 0.2628, female: 0.2497}   # L/H, de Leva 1996, Table 4 (derived UPT+MPT); female value depends on unverified sub-lengths
      mass: {male: 0.3229, female: 0.301}     # of body mass, de Leva 1996, Table 4
      com: {male: 0.5073, female: 0.4965}      # from the proximal end, de Leva 1996, Table 4 (derived, from CERV)
      gyration: {male: [0.342, 0.294, 0.233], female: [0.328, 0.29, 0.218]}
                # sag/trans/long over L, de Leva 1996, Table 4 (derived, parallel axes)
    dofs:               # composed Y then Z (R = Ry Rz), as in the paper's list
      - name: waist_y
        axis: Y
        sign: -1
        motion: extension
        range: [-45, 30]   # JOA thoracolumbar flexion 45 / extension 30; - = flexion (JOA/JARM 1995)
        damping: 1.0   # default
        limit_stiffness: 500   # trunk carries ~60 % of the mass: stiffer
        limit_damping: 30   # ~1/2 critical for the upper body, I ~ 2 kg m^2 about the waist
        torque_limit: 150   # trunk extensor strength ~150-250 N m (approximate)
      - name: waist_z
        axis: Z
        sign: +1
        motion: left_rotation
        range: [-40, 40]   # JOA thoracolumbar rotation 40 each side (JOA/JARM 1995); + = turn to the left
        damping: 1.0   # default
        limit_stiffness: 500   # trunk carries ~60 % of the mass: stiffer
        limit_damping: 30   # ~1/2 critical for the upper body, I ~ 2 kg m^2 about the waist
        torque_limit: 150   # trunk extensor strength ~150-250 N m (approximate)

  - name: head          # de Leva head VERT-CERV, neck included
    parent: torso
    joint: neck         # at the cervicale C7, the top of the torso segment: de Leva 1996
    attach: end
    segment:
      direction: +z
      proximal: end   # de Leva's proximal end is the vertex, the far end from C7
      length: {male: 0.1395, female: 0.1405}   # L/H, de Leva 1996, Table 4
      mass: {male: 0.0694, female: 0.0668}     # of body mass, de Leva 1996, Table 4
      com: {male: 0.5002, female: 0.4841}      # from the proximal end, de Leva 1996, Table 4 (from the vertex)
      gyration: {male: [0.303, 0.315, 0.261], female: [0.271, 0.295, 0.261]}
                # sag/trans/long over L, de Leva 1996, Table 4
    geometry: {type: sphere, center: [0, 0, 0.075], radius: 0.058}
    dofs:               # composed X, Y, Z (R = Rx Ry Rz)
      - name: neck_x
        axis: X
        sign: -1
        motion: left_lateral_flexion
        range: [-50, 50]   # JOA lateral bending 50 each side (JOA/JARM 1995); + = bend to the left (side unresolved in the paper)
        damping: 0.5   # head: lighter than the trunk
        limit_stiffness: 100   # head I ~ 0.09 kg m^2 about C7
        limit_damping: 3   # ~1/2 critical, 2 sqrt(100 * 0.09) = 6
        torque_limit: 30   # neck muscle strength ~20-50 N m (approximate)
      - name: neck_y
        axis: Y
        sign: +1
        motion: flexion
        range: [-50, 60]   # JOA extension 50 / flexion 60 (JOA/JARM 1995); + = flexion
        damping: 0.5   # head: lighter than the trunk
        limit_stiffness: 100   # head I ~ 0.09 kg m^2 about C7
        limit_damping: 3   # ~1/2 critical, 2 sqrt(100 * 0.09) = 6
        torque_limit: 30   # neck muscle strength ~20-50 N m (approximate)
      - name: neck_z
        axis: Z
        sign: +1
        motion: left_rotation
        range: [-60, 60]   # JOA rotation 60 each side (JOA/JARM 1995); + = turn to the left (side unresolved)
        damping: 0.5   # head: lighter than the trunk
        limit_stiffness: 100   # head I ~ 0.09 kg m^2 about C7
        limit_damping: 3   # ~1/2 critical, 2 sqrt(100 * 0.09) = 6
        torque_limit: 30   # neck muscle strength ~20-50 N m (approximate)

  - name: r_upper_arm   # de Leva upper arm SJC-EJC
    parent: torso
    joint: r_shoulder
    attach: end         # at C7 height, the top of the upper trunk (HeiMan via de Leva 1996)
    offset: [0, -0.12005, 0]   # half the shoulder width 0.2401 H (Dumas 2007 via de Leva 1996)
    segment:
      direction: -z
      length: {male: 0.1618, female: 0.1586}   # L/H, de Leva 1996, Table 4
      mass: {male: 0.0271, female: 0.0255}     # of body mass, de Leva 1996, Table 4
      com: {male: 0.5772, female: 0.5754}      # from the proximal end, de Leva 1996, Table 4
      gyration: {male: [0.285, 0.269, 0.158], female: [0.278, 0.26, 0.148]}
                # sag/trans/long over L, de Leva 1996, Table 4
    geometry: {type: capsule, center: [0, 0, -0.0809], axis: z, radius: 0.026, length: 0.11}
    dofs:               # Z then Y: R = Rz Ry, Z a plane of elevation (docs/model-format.md, "Frames and conventions")
      - name: r_shoulder_z
        axis: Z
        sign: -1
        motion: horizontal_abduction
        range: [-45, 120]   # derived from JOA horizontal flexion 135 / extension 30 from 90 deg abduction: 90-135, 90+30 (JOA/JARM 1995); + = plane moves laterally
        damping: 0.5   # arm: I ~ 0.35 kg m^2 about the shoulder
        limit_stiffness: 200
        limit_damping: 8   # ~1/2 critical, 2 sqrt(200 * 0.35) = 17
        torque_limit: 60   # shoulder flexor/abductor strength ~40-80 N m (approximate)
      - name: r_shoulder_y
        axis: Y
        sign: +1
        motion: extension
        range: [-180, 50]   # JOA flexion 180 / extension 50 (JOA/JARM 1995); - = flexion/elevation
        damping: 0.5   # arm: I ~ 0.35 kg m^2 about the shoulder
        limit_stiffness: 200
        limit_damping: 8   # ~1/2 critical, 2 sqrt(200 * 0.35) = 17
        torque_limit: 60   # shoulder flexor/abductor strength ~40-80 N m (approximate)

  - name: r_forearm     # de Leva forearm EJC-WJC
    parent: r_upper_arm
    joint: r_elbow
    attach: end
    segment:
      direction: -z
      sagittal: y   # forearm in neutral (palm to the thigh): de Leva's supinated axes turned 90 deg
      length: {male: 0.1545, female: 0.1523}   # L/H, de Leva 1996, Table 4
      mass: {male: 0.0162, female: 0.0138}     # of body mass, de Leva 1996, Table 4
      com: {male: 0.4574, female: 0.4559}      # from the proximal end, de Leva 1996, Table 4
      gyration: {male: [0.276, 0.265, 0.121], female: [0.261, 0.257, 0.094]}
                # sag/trans/long over L, de Leva 1996, Table 4
    geometry: {type: capsule, center: [0, 0, -0.0773], axis: z, radius: 0.02, length: 0.115}
    dofs:
      - name: r_elbow_y
        axis: Y
        sign: -1
        motion: flexion
        range: [-5, 145]   # JOA flexion 145 / extension 5 (JOA/JARM 1995)
        damping: 0.3   # forearm + hand: I ~ 0.07 kg m^2 about the elbow
        limit_stiffness: 100
        limit_damping: 2   # ~1/2 critical, 2 sqrt(100 * 0.07) = 5
        torque_limit: 60   # elbow flexor strength ~50-70 N m (approximate)

  - name: r_hand        # de Leva hand WJC-DAC3 (to the fingertip)
    parent: r_forearm
    joint: r_wrist
    attach: end
    segment:
      direction: -z
      sagittal: y   # palm faces the thigh: the hand's width runs along x
      length: {male: 0.1079, female: 0.098}   # L/H, de Leva 1996, Table 4
      mass: {male: 0.0061, female: 0.0056}     # of body mass, de Leva 1996, Table 4
      com: {male: 0.3624, female: 0.3427}      # from the proximal end, de Leva 1996, Table 4
      gyration: {male: [0.288, 0.235, 0.184], female: [0.244, 0.208, 0.154]}
                # sag/trans/long over L, de Leva 1996, Table 4
    dofs:
      - name: r_wrist_x
        axis: X
        sign: +1
        motion: flexion
        range: [-70, 90]   # JOA dorsal 70 / palmar 90 (JOA/JARM 1995); + = palmar flexion, toward the midline
        damping: 0.1   # hand: I ~ 0.003 kg m^2 about the wrist
        limit_stiffness: 20   # keeps sqrt(k/I) ~ 80 rad/s, far inside RK4 stability at 1 ms
        limit_damping: 0.2   # ~1/2 critical, 2 sqrt(20 * 0.003) = 0.5
        torque_limit: 10   # wrist flexor strength ~8-15 N m (approximate)

  - name: l_upper_arm   # de Leva upper arm SJC-EJC
    parent: torso
    joint: l_shoulder
    attach: end         # at C7 height, the top of the upper trunk (HeiMan via de Leva 1996)
    offset: [0, 0.12005, 0]   # half the shoulder width 0.2401 H (Dumas 2007 via de Leva 1996)
    segment:
      direction: -z
      length: {male: 0.1618, female: 0.1586}   # L/H, de Leva 1996, Table 4
      mass: {male: 0.0271, female: 0.0255}     # of body mass, de Leva 1996, Table 4
      com: {male: 0.5772, female: 0.5754}      # from the proximal end, de Leva 1996, Table 4
      gyration: {male: [0.285, 0.269, 0.158], female: [0.278, 0.26, 0.148]}
                # sag/trans/long over L, de Leva 1996, Table 4
    geometry: {type: capsule, center: [0, 0, -0.0809], axis: z, radius: 0.026, length: 0.11}
    dofs:               # Z then Y: R = Rz Ry, Z a plane of elevation (docs/model-format.md, "Frames and conventions")
      - name: l_shoulder_z
        axis: Z
        sign: +1
        motion: horizontal_abduction
        range: [-45, 120]   # derived from JOA horizontal flexion 135 / extension 30 from 90 deg abduction: 90-135, 90+30 (JOA/JARM 1995); + = plane moves laterally (mirrored)
        damping: 0.5   # arm: I ~ 0.35 kg m^2 about the shoulder
        limit_stiffness: 200
        limit_damping: 8   # ~1/2 critical, 2 sqrt(200 * 0.35) = 17
        torque_limit: 60   # shoulder flexor/abductor strength ~40-80 N m (approximate)
      - name: l_shoulder_y
        axis: Y
        sign: +1
        motion: extension
        range: [-180, 50]   # JOA flexion 180 / extension 50 (JOA/JARM 1995); - = flexion/elevation
        damping: 0.5   # arm: I ~ 0.35 kg m^2 about the shoulder
        limit_stiffness: 200
        limit_damping: 8   # ~1/2 critical, 2 sqrt(200 * 0.35) = 17
        torque_limit: 60   # shoulder flexor/abductor strength ~40-80 N m (approximate)

  - name: l_forearm     # de Leva forearm EJC-WJC
    parent: l_upper_arm
    joint: l_elbow
    attach: end
    segment:
      direction: -z
      sagittal: y   # forearm in neutral (palm to the thigh): de Leva's supinated axes turned 90 deg
      length: {male: 0.1545, female: 0.1523}   # L/H, de Leva 1996, Table 4
      mass: {male: 0.0162, female: 0.0138}     # of body mass, de Leva 1996, Table 4
      com: {male: 0.4574, female: 0.4559}      # from the proximal end, de Leva 1996, Table 4
      gyration: {male: [0.276, 0.265, 0.121], female: [0.261, 0.257, 0.094]}
                # sag/trans/long over L, de Leva 1996, Table 4
    geometry: {type: capsule, center: [0, 0, -0.0773], axis: z, radius: 0.02, length: 0.115}
    dofs:
      - name: l_elbow_y
        axis: Y
        sign: -1
        motion: flexion
        range: [-5, 145]   # JOA flexion 145 / extension 5 (JOA/JARM 1995)
        damping: 0.3   # forearm + hand: I ~ 0.07 kg m^2 about the elbow
        limit_stiffness: 100
        limit_damping: 2   # ~1/2 critical, 2 sqrt(100 * 0.07) = 5
        torque_limit: 60   # elbow flexor strength ~50-70 N m (approximate)

  - name: l_hand        # de Leva hand WJC-DAC3 (to the fingertip)
    parent: l_forearm
    joint: l_wrist
    attach: end
    segment:
      direction: -z
      sagittal: y   # palm faces the thigh: the hand's width runs along x
      length: {male: 0.1079, female: 0.098}   # L/H, de Leva 1996, Table 4
      mass: {male: 0.0061, female: 0.0056}     # of body mass, de Leva 1996, Table 4
      com: {male: 0.3624, female: 0.3427}      # from the proximal end, de Leva 1996, Table 4
      gyration: {male: [0.288, 0.235, 0.184], female: [0.244, 0.208, 0.154]}
                # sag/trans/long over L, de Leva 1996, Table 4
    dofs:
      - name: l_wrist_x
        axis: X
        sign: -1
        motion: flexion
        range: [-70, 90]   # JOA dorsal 70 / palmar 90 (JOA/JARM 1995); + = palmar flexion, toward the midline (mirrored)
        damping: 0.1   # hand: I ~ 0.003 kg m^2 about the wrist
        limit_stiffness: 20   # keeps sqrt(k/I) ~ 80 rad/s, far inside RK4 stability at 1 ms
        limit_damping: 0.2   # ~1/2 critical, 2 sqrt(20 * 0.003) = 0.5
        torque_limit: 10   # wrist flexor strength ~8-15 N m (approximate)

  - name: r_thigh       # de Leva thigh HJC-KJC
    parent: pelvis
    joint: r_hip
    attach: end         # at mid-hip (MIDH), the bottom of the pelvis segment
    offset: [0, -0.0465, 0]   # half the hip joint distance 0.093 H (Dumas 2007 via de Leva 1996)
    segment:
      direction: -z
      length: {male: 0.2425, female: 0.2124}   # L/H, de Leva 1996, Table 4
      mass: {male: 0.1416, female: 0.1478}     # of body mass, de Leva 1996, Table 4
      com: {male: 0.4095, female: 0.3612}      # from the proximal end, de Leva 1996, Table 4
      gyration: {male: [0.329, 0.329, 0.149], female: [0.369, 0.364, 0.162]}
                # sag/trans/long over L, de Leva 1996, Table 4
    geometry: {type: capsule, center: [0, 0, -0.1213], axis: z, radius: 0.04, length: 0.163}
    dofs:               # X then Y (R = Rx Ry)
      - name: r_hip_x
        axis: X
        sign: -1
        motion: abduction
        range: [-20, 45]   # JOA adduction 20 / abduction 45 (JOA/JARM 1995); + = abduction, away from the midline
        damping: 1.0   # default
        limit_stiffness: 500   # whole leg: I ~ 1.8 kg m^2 about the hip
        limit_damping: 30   # ~1/2 critical, 2 sqrt(500 * 1.8) = 60
        torque_limit: 150   # hip extensor/abductor strength ~100-250 N m (approximate)
      - name: r_hip_y
        axis: Y
        sign: -1
        motion: flexion
        range: [-15, 125]   # JOA extension 15 / flexion 125 (JOA/JARM 1995)
        damping: 1.0   # default
        limit_stiffness: 500   # whole leg: I ~ 1.8 kg m^2 about the hip
        limit_damping: 30   # ~1/2 critical, 2 sqrt(500 * 1.8) = 60
        torque_limit: 150   # hip extensor/abductor strength ~100-250 N m (approximate)

  - name: r_shank       # de Leva shank KJC-LMAL ("shank 2")
    parent: r_thigh
    joint: r_knee
    attach: end
    segment:
      direction: -z
      length: {male: 0.2493, female: 0.2492}   # L/H, de Leva 1996, Table 4 (biobuddy length)
      mass: {male: 0.0433, female: 0.0481}     # of body mass, de Leva 1996, Table 4
      com: {male: 0.4459, female: 0.4416}      # from the proximal end, de Leva 1996, Table 4
      gyration: {male: [0.255, 0.249, 0.103], female: [0.271, 0.267, 0.093]}
                # sag/trans/long over L, de Leva 1996, Table 4
    geometry: {type: capsule, center: [0, 0, -0.1247], axis: z, radius: 0.03, length: 0.189}
    dofs:
      - name: r_knee_y
        axis: Y
        sign: -1
        motion: extension
        range: [-130, 0]   # JOA flexion 130 / extension 0 (JOA/JARM 1995); - = flexion, as in the paper's table
        damping: 1.0   # default
        limit_stiffness: 400   # shank + foot: I ~ 0.3 kg m^2 about the knee
        limit_damping: 10   # ~1/2 critical, 2 sqrt(400 * 0.3) = 22
        torque_limit: 150   # knee extensor strength ~150-250 N m (approximate)

  - name: r_foot        # de Leva foot HEEL-TTIP
    parent: r_shank
    joint: r_ankle
    attach: end         # at the lateral malleolus, the bottom of the shank segment
    segment:
      direction: +x
      start: {male: [-0.0296, 0, -0.0195], female: [-0.0263, 0, -0.0195]}
             # the heel: assumed 20 % of the foot length behind the ankle (no source found), at half the ankle height 0.039 H (Winter) so the CoM lies inside the foot
      length: {male: 0.1482, female: 0.1316}   # L/H, de Leva 1996, Table 4
      mass: {male: 0.0137, female: 0.0129}     # of body mass, de Leva 1996, Table 4
      com: {male: 0.4415, female: 0.4014}      # from the proximal end, de Leva 1996, Table 4 (from the heel)
      gyration: {male: [0.257, 0.245, 0.124], female: [0.299, 0.279, 0.139]}
                # sag/trans/long over L, de Leva 1996, Table 4
    geometry:           # Winter 2009 foot proportions (docs/model-format.md, "Body file"): the sole at the ankle height
      type: box
      center: {male: [0.0445, 0, -0.0195], female: [0.0395, 0, -0.0195]}
              # x: heel + L/2; z: half the ankle height 0.039 H below the ankle
      size: {male: [0.1482, 0.055, 0.039], female: [0.1316, 0.055, 0.039]}
            # foot length (de Leva), foot width 0.055 H, ankle height 0.039 H (Winter via docs/model-format.md, "Body file")
    dofs:
      - name: r_ankle_y
        axis: Y
        sign: -1
        motion: dorsiflexion
        range: [-45, 20]   # JOA plantarflexion 45 / dorsiflexion 20 (JOA/JARM 1995); + = dorsiflexion
        damping: 0.5   # foot: I ~ 0.01 kg m^2 about the ankle
        limit_stiffness: 200   # sqrt(k/I) ~ 140 rad/s, inside RK4 stability at 1 ms
        limit_damping: 1.5   # ~1/2 critical, 2 sqrt(200 * 0.01) = 2.8
        torque_limit: 120   # plantarflexor strength ~100-150 N m (approximate)

  - name: l_thigh       # de Leva thigh HJC-KJC
    parent: pelvis
    joint: l_hip
    attach: end         # at mid-hip (MIDH), the bottom of the pelvis segment
    offset: [0, 0.0465, 0]   # half the hip joint distance 0.093 H (Dumas 2007 via de Leva 1996)
    segment:
      direction: -z
      length: {male: 0.2425, female: 0.2124}   # L/H, de Leva 1996, Table 4
      mass: {male: 0.1416, female: 0.1478}     # of body mass, de Leva 1996, Table 4
      com: {male: 0.4095, female: 0.3612}      # from the proximal end, de Leva 1996, Table 4
      gyration: {male: [0.329, 0.329, 0.149], female: [0.369, 0.364, 0.162]}
                # sag/trans/long over L, de Leva 1996, Table 4
    geometry: {type: capsule, center: [0, 0, -0.1213], axis: z, radius: 0.04, length: 0.163}
    dofs:               # X then Y (R = Rx Ry)
      - name: l_hip_x
        axis: X
        sign: +1
        motion: abduction
        range: [-20, 45]   # JOA adduction 20 / abduction 45 (JOA/JARM 1995); + = abduction, away from the midline (mirrored)
        damping: 1.0   # default
        limit_stiffness: 500   # whole leg: I ~ 1.8 kg m^2 about the hip
        limit_damping: 30   # ~1/2 critical, 2 sqrt(500 * 1.8) = 60
        torque_limit: 150   # hip extensor/abductor strength ~100-250 N m (approximate)
      - name: l_hip_y
        axis: Y
        sign: -1
        motion: flexion
        range: [-15, 125]   # JOA extension 15 / flexion 125 (JOA/JARM 1995)
        damping: 1.0   # default
        limit_stiffness: 500   # whole leg: I ~ 1.8 kg m^2 about the hip
        limit_damping: 30   # ~1/2 critical, 2 sqrt(500 * 1.8) = 60
        torque_limit: 150   # hip extensor/abductor strength ~100-250 N m (approximate)

  - name: l_shank       # de Leva shank KJC-LMAL ("shank 2")
    parent: l_thigh
    joint: l_knee
    attach: end
    segment:
      direction: -z
      length: {male: 0.2493, female: 0.2492}   # L/H, de Leva 1996, Table 4 (biobuddy length)
      mass: {male: 0.0433, female: 0.0481}     # of body mass, de Leva 1996, Table 4
      com: {male: 0.4459, female: 0.4416}      # from the proximal end, de Leva 1996, Table 4
      gyration: {male: [0.255, 0.249, 0.103], female: [0.271, 0.267, 0.093]}
                # sag/trans/long over L, de Leva 1996, Table 4
    geometry: {type: capsule, center: [0, 0, -0.1247], axis: z, radius: 0.03, length: 0.189}
    dofs:
      - name: l_knee_y
        axis: Y
        sign: -1
        motion: extension
        range: [-130, 0]   # JOA flexion 130 / extension 0 (JOA/JARM 1995); - = flexion, as in the paper's table
        damping: 1.0   # default
        limit_stiffness: 400   # shank + foot: I ~ 0.3 kg m^2 about the knee
        limit_damping: 10   # ~1/2 critical, 2 sqrt(400 * 0.3) = 22
        torque_limit: 150   # knee extensor strength ~150-250 N m (approximate)

  - name: l_foot        # de Leva foot HEEL-TTIP
    parent: l_shank
    joint: l_ankle
    attach: end         # at the lateral malleolus, the bottom of the shank segment
    segment:
      direction: +x
      start: {male: [-0.0296, 0, -0.0195], female: [-0.0263, 0, -0.0195]}
             # the heel: assumed 20 % of the foot length behind the ankle (no source found), at half the ankle height 0.039 H (Winter) so the CoM lies inside the foot
      length: {male: 0.1482, female: 0.1316}   # L/H, de Leva 1996, Table 4
      mass: {male: 0.0137, female: 0.0129}     # of body mass, de Leva 1996, Table 4
      com: {male: 0.4415, female: 0.4014}      # from the proximal end, de Leva 1996, Table 4 (from the heel)
      gyration: {male: [0.257, 0.245, 0.124], female: [0.299, 0.279, 0.139]}
                # sag/trans/long over L, de Leva 1996, Table 4
    geometry:           # Winter 2009 foot proportions (docs/model-format.md, "Body file"): the sole at the ankle height
      type: box
      center: {male: [0.0445, 0, -0.0195], female: [0.0395, 0, -0.0195]}
              # x: heel + L/2; z: half the ankle height 0.039 H below the ankle
      size: {male: [0.1482, 0.055, 0.039], female: [0.1316, 0.055, 0.039]}
            # foot length (de Leva), foot width 0.055 H, ankle height 0.039 H (Winter via docs/model-format.md, "Body file")
    dofs:
      - name: l_ankle_y
        axis: Y
        sign: -1
        motion: dorsiflexion
        range: [-45, 20]   # JOA plantarflexion 45 / dorsiflexion 20 (JOA/JARM 1995); + = dorsiflexion
        damping: 0.5   # foot: I ~ 0.01 kg m^2 about the ankle
        limit_stiffness: 200   # sqrt(k/I) ~ 140 rad/s, inside RK4 stability at 1 ms
        limit_damping: 1.5   # ~1/2 critical, 2 sqrt(200 * 0.01) = 2.8
        torque_limit: 120   # plantarflexor strength ~100-150 N m (approximate)
