# tentou fall report
scenario: models/scenarios/paper-push.yaml
body: models/humanoid.yaml
ranges: models/ranges/elderly-65-85.yaml
keyframe: null
end: rest
damage: 23028.8644            # D = sum of w_i * peak vertical floor force (N)
floor:
  stiffness: 50000       # N/m per box corner
  damping: 150         # N s/m per box corner
timestep: 0.001
integrator: rk4
time: 1.854                # s simulated
head:
  link: head
  hic15: 792.368973
  hic15_window: [0.68, 0.689]   # s
  peak_acceleration: 1104.82176   # m/s^2, gravity removed
links:
  pelvis:
    weight: 0.3
    peak_force: 3128.25683       # N, vertical
    peak_time: 0.654          # s
    impulse: 450.107476          # N s, vertical
    first_impact: 0.636     # s (0: touching from the start)
    impact_speed: 3.39333805     # m/s, downward CoM speed at first impact
  torso:
    weight: 0.5
    peak_force: 3792.9834       # N, vertical
    peak_time: 0.689          # s
    impulse: 64.510669          # N s, vertical
    first_impact: 0.68     # s (0: touching from the start)
    impact_speed: 2.93523154     # m/s, downward CoM speed at first impact
  head:
    weight: 3
    peak_force: 6319.31723       # N, vertical
    peak_time: 0.684          # s
    impulse: 102.88798          # N s, vertical
    first_impact: 0.681     # s (0: touching from the start)
    impact_speed: 6.65005645     # m/s, downward CoM speed at first impact
  r_upper_arm:
    weight: 0.5
    peak_force: 0       # N, vertical
    peak_time: null         # never touched the floor
    impulse: 0          # N s, vertical
    first_impact: null      # never touched the floor
    impact_speed: 0     # m/s, downward CoM speed at first impact
  r_forearm:
    weight: 0.7
    peak_force: 0       # N, vertical
    peak_time: null         # never touched the floor
    impulse: 0          # N s, vertical
    first_impact: null      # never touched the floor
    impact_speed: 0     # m/s, downward CoM speed at first impact
  r_hand:
    weight: 0.7
    peak_force: 0       # N, vertical
    peak_time: null         # never touched the floor
    impulse: 0          # N s, vertical
    first_impact: null      # never touched the floor
    impact_speed: 0     # m/s, downward CoM speed at first impact
  l_upper_arm:
    weight: 0.5
    peak_force: 0       # N, vertical
    peak_time: null         # never touched the floor
    impulse: 0          # N s, vertical
    first_impact: null      # never touched the floor
    impact_speed: 0     # m/s, downward CoM speed at first impact
  l_forearm:
    weight: 0.7
    peak_force: 0       # N, vertical
    peak_time: null         # never touched the floor
    impulse: 0          # N s, vertical
    first_impact: null      # never touched the floor
    impact_speed: 0     # m/s, downward CoM speed at first impact
  l_hand:
    weight: 0.7
    peak_force: 0       # N, vertical
    peak_time: null         # never touched the floor
    impulse: 0          # N s, vertical
    first_impact: null      # never touched the floor
    impact_speed: 0     # m/s, downward CoM speed at first impact
  r_thigh:
    weight: 0.3
    peak_force: 2059.90666       # N, vertical
    peak_time: 0.649          # s
    impulse: 186.1397          # N s, vertical
    first_impact: 0.641     # s (0: touching from the start)
    impact_speed: 2.27830602     # m/s, downward CoM speed at first impact
  r_shank:
    weight: 0.3
    peak_force: 0       # N, vertical
    peak_time: null         # never touched the floor
    impulse: 0          # N s, vertical
    first_impact: null      # never touched the floor
    impact_speed: 0     # m/s, downward CoM speed at first impact
  r_foot:
    weight: 0
    peak_force: 358.365347       # N, vertical
    peak_time: 0.04          # s
    impulse: 94.614622          # N s, vertical
    first_impact: 0     # s (0: touching from the start)
    impact_speed: 0     # m/s, downward CoM speed at first impact
  l_thigh:
    weight: 0.3
    peak_force: 2059.90666       # N, vertical
    peak_time: 0.649          # s
    impulse: 186.1397          # N s, vertical
    first_impact: 0.641     # s (0: touching from the start)
    impact_speed: 2.27830602     # m/s, downward CoM speed at first impact
  l_shank:
    weight: 0.3
    peak_force: 0       # N, vertical
    peak_time: null         # never touched the floor
    impulse: 0          # N s, vertical
    first_impact: null      # never touched the floor
    impact_speed: 0     # m/s, downward CoM speed at first impact
  l_foot:
    weight: 0
    peak_force: 358.365347       # N, vertical
    peak_time: 0.04          # s
    impulse: 94.614622          # N s, vertical
    first_impact: 0     # s (0: touching from the start)
    impact_speed: 0     # m/s, downward CoM speed at first impact
