# The safety filter's neighbour check (docs/MODEL.md, "The safety filter",
# `safety_filter_neighbours`) on the starling safe profile: the paper's three
# experiments, ray-cast sensing, ideal and realistic conditions, 20 seeds, the
# check off and on (docs/RESULTS.md, "The other UAVs in the safety filter").
#   starling sweep sweeps/safe_neighbours.yaml --out out/safe_neighbours --jobs 2
base:
  - ../scenarios/obstacle_dense.yaml
  - ../scenarios/dynamic_threat.yaml
  - ../scenarios/static_and_dynamic.yaml
controllers: [starling]
seeds: 20
set:
  controller.profile: safe
  # Measured with the safe profile and trackers as they were before the
  # manoeuvre restart and the latch's give-way (docs/RESULTS.md), and
  # before the overhang split (docs/MODEL.md, Sensing, "Overhangs").
  controller.c_r_latch_max_turn_deg: 180
  controller.safety_filter_motion: swept
  sensor.track_manoeuvre_sigma: 0
  sensor.split_overhangs: false
grid:
  conditions: [ideal, realistic]
  controller.safety_filter_neighbours: [false, true]
plots: [safety.min, contacts.uav_contact_steps, min_uav_distance.min, order.mean, final.tracking_error, contacts.uavs_ever_in_obstacle_zone]
