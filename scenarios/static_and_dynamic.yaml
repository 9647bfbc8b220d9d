# Paper §4.4 (docs/MODEL.md §8, S3): the leader flies one full ellipse
# q_L(t) = [160(1 - cos(t/16)), 80 sin(t/16), 10(1 - cos(t/5))] past seven static
# cylinders (13 m to alternating sides of its path) and two cylinders moving back
# and forth at 15 m/s across it. Horizon: 4021 steps of 0.025 s (32 pi s rounded
# down to a whole step).
name: static_and_dynamic
seed: 1
duration: 100.525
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
  velocity: ["10*sin(t/16)", "5*cos(t/16)", "2*sin(t/5)"]
obstacles:
  - {shape: cylinder, center: [150, 75], radius: 10, z: [-50, 400], motion: {type: back_and_forth, to: [200, 75], speed: 15}}  # Dyn1
  - {shape: cylinder, center: [295, 0], radius: 10, z: [-50, 400], motion: {type: back_and_forth, to: [295, 50], speed: 15}}   # Dyn2
  - {shape: cylinder, center: [10.8, 47.9], radius: 10, z: [-50, 400]}     # static 1, t_k = 8 s, left
  - {shape: cylinder, center: [62.4, 49.4], radius: 10, z: [-50, 400]}     # static 2, t_k = 14 s, right
  - {shape: cylinder, center: [238.9, 83.1], radius: 10, z: [-50, 400]}    # static 3, t_k = 33 s, left
  - {shape: cylinder, center: [299.4, -20.3], radius: 10, z: [-50, 400]}   # static 4, t_k = 56 s, right
  - {shape: cylinder, center: [252.8, -78.9], radius: 10, z: [-50, 400]}   # static 5, t_k = 66 s, left
  - {shape: cylinder, center: [135.2, -66.0], radius: 10, z: [-50, 400]}   # static 6, t_k = 78 s, right
  - {shape: cylinder, center: [26.4, -59.9], radius: 10, z: [-50, 400]}    # static 7, t_k = 90 s, left
