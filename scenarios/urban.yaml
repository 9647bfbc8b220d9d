# A street of buildings (docs/SCENARIOS.md, urban): 20 UAVs follow a virtual
# leader 20 m above the ground down a 20 m wide street lined with OBJ
# buildings (assets/buildings, written by scripts/make_buildings.py): towers,
# blocks, an L-shaped building whose short wing juts 6 m into
# the street (to 4 m from the leader's line), a wedge
# with an oblique face and a block turned by 0.15 rad. Walls are not round:
# perception describes them as chains of small circles (docs/MODEL.md).
name: urban
seed: 1
duration: 28.0
dt: 0.025
record_every: 4
safety_margin: 1.0
swarm:
  count: 20
  init: {x: [-12, 0], y: [-6, 6], h: [17, 23], speed: [6, 9], climb_rate: [0, 0.5], heading: [-0.3, 0.3]}
vehicle: {tau_v: 5, tau_psi: 0.75, tau_hdot: 0.3, tau_h: 1, v_min: 5, v_max: 15, n_max: 5, climb_max: 5, glide_min: -5, g: 10, body_radius: 0.5}
controller: {type: starling}
sensor: {type: raycast, range: 15, azimuth_rays: 36, elevation_rays: 5, elevation_spread_deg: 60, rate_hz: 40}
leader:
  start: [0, 0, 20]
  velocity: [8, 0, 0]
ground: {height: 0}
obstacles:
  # South side of the street (faces at y = -10).
  - {shape: mesh, file: ../assets/buildings/block.obj, position: [45, -17, 0]}
  - {shape: mesh, file: ../assets/buildings/tower.obj, position: [85, -18, 0]}
  - {shape: mesh, file: ../assets/buildings/wedge.obj, position: [130, -20, 0], yaw: 3.14159265358979}
  - {shape: mesh, file: ../assets/buildings/block.obj, position: [175, -17, 0]}
  # North side (faces at y = +10; the L's short wing at x 91..101 reaches y = 4).
  - {shape: mesh, file: ../assets/buildings/tower.obj, position: [60, 18, 0]}
  - {shape: mesh, file: ../assets/buildings/lshape.obj, position: [105, 16, 0]}
  - {shape: mesh, file: ../assets/buildings/wedge.obj, position: [145, 20, 0]}
  - {shape: mesh, file: ../assets/buildings/block.obj, position: [190, 19.5, 0], yaw: 0.15, scale: 1.0}
