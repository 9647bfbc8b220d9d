# The trackers' manoeuvre restart (sensor.track_manoeuvre_sigma) with the safety
# filter's two ways of moving estimates over its horizon, on the experiment whose
# threats go back and forth: the safe profile, ray-cast, 100 seeds, ideal and
# realistic (docs/MODEL.md, Sensing, "Tracking", "Manoeuvres").
#   starling sweep sweeps/manoeuvre_gate.yaml --out out/manoeuvre_gate --jobs 2
base: ../scenarios/static_and_dynamic.yaml
controllers: [starling]
seeds: 100
set:
  controller.profile: safe
  # Measured before the safe profile's latch gave way (c_r_latch_max_turn_deg: 45,
  # docs/MODEL.md, "The safe profile"): the latch as it was; and before the
  # overhang split (Sensing, "Overhangs").
  controller.c_r_latch_max_turn_deg: 180
  sensor.split_overhangs: false
grid:
  conditions: [ideal, realistic]
  sensor.track_manoeuvre_sigma: [0, 4]
  controller.safety_filter_motion: [swept, reversing]
plots: [safety.min, contacts.uavs_ever_in_obstacle_zone, order.mean, final.tracking_error]
