# Paper §4.2 (docs/MODEL.md §8, S1): 50 UAVs follow a virtual leader climbing
# diagonally through 12 vertical cylinders staggered on both sides of its track.
# Obstacle positions are not given in the paper; these are MODEL.md's layout
# (along-track s, cross-track offset o: centre = s(1,1)/sqrt2 + o(-1,1)/sqrt2).
name: obstacle_dense
seed: 1
duration: 40.0
dt: 0.025
record_every: 4
safety_margin: 0.0
swarm:
  count: 50
  init: {x: [0, 10], y: [0, 10], h: [0, 10], speed: [0, 10], climb_rate: [0, 1], heading: [-1.5708, 1.5708]}
vehicle: {tau_v: 5, tau_psi: 0.75, tau_hdot: 0.3, tau_h: 1, v_min: 5, v_max: 15, n_max: 5, climb_max: 5, glide_min: -5, g: 10, body_radius: 0.5}
controller: {type: starling}
sensor: {type: raycast, range: 15, azimuth_rays: 36, elevation_rays: 5, elevation_spread_deg: 60, rate_hz: 40}
leader:
  start: [0, 0, 0]
  velocity: [6, 6, 4]
  stop_at: [220, 220, 160]     # x, y stop at 36.67 s, altitude at 40 s (docs/MODEL.md, Virtual leader)
obstacles:
  - {shape: cylinder, center: [58.7, 40.3], radius: 10, z: [-50, 400]}    # s = 70,  o = -13
  - {shape: cylinder, center: [50.2, 70.0], radius: 10, z: [-50, 400]}    # s = 85,  o = +14
  - {shape: cylinder, center: [86.3, 69.3], radius: 10, z: [-50, 400]}    # s = 110, o = -12
  - {shape: cylinder, center: [79.2, 97.6], radius: 10, z: [-50, 400]}    # s = 125, o = +13
  - {shape: cylinder, center: [113.1, 84.9], radius: 10, z: [-50, 400]}   # s = 140, o = -20
  - {shape: cylinder, center: [97.6, 114.6], radius: 10, z: [-50, 400]}   # s = 150, o = +12
  - {shape: cylinder, center: [132.9, 114.6], radius: 10, z: [-50, 400]}  # s = 175, o = -13
  - {shape: cylinder, center: [123.0, 145.7], radius: 10, z: [-50, 400]}  # s = 190, o = +16
  - {shape: cylinder, center: [157.0, 140.0], radius: 10, z: [-50, 400]}  # s = 210, o = -12
  - {shape: cylinder, center: [157.0, 175.4], radius: 10, z: [-50, 400]}  # s = 235, o = +13
  - {shape: cylinder, center: [188.1, 165.5], radius: 10, z: [-50, 400]}  # s = 250, o = -16
  - {shape: cylinder, center: [182.4, 199.4], radius: 10, z: [-50, 400]}  # s = 270, o = +12
