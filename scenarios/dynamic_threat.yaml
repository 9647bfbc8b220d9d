# Paper §4.3 (docs/MODEL.md §8, S2): the S1 mission without static obstacles;
# one cylindrical threat (radius 10 m) flies head-on against the leader's track
# at 15 m/s on a line 12 m to its left, closest approach to the leader at t = 15 s
# (c_T(t) = (s_m + 15 t_m - 15 t)(1,1)/sqrt2 + 12(-1,1)/sqrt2, s_m = 127.28 m, t_m = 15 s).
name: dynamic_threat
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
  stop_at: [220, 220, 160]
obstacles:
  - shape: cylinder
    center: [240.6137, 257.5843]
    radius: 10
    z: [-50, 400]
    motion: {type: constant_velocity, velocity: [-10.6066, -10.6066]}
