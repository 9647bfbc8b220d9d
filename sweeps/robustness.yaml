# Robustness of both flocking controllers to real flight conditions
# (docs/ROBUSTNESS.md): the paper's three experiments, ideal against the
# realistic preset (docs/SCENARIOS.md, conditions), 30 seeds.
#   starling sweep sweeps/robustness.yaml --out out/robustness --jobs 2
# One factor at a time, from zero to beyond realistic: sweeps/robustness/*.yaml.
base:
  - ../scenarios/obstacle_dense.yaml
  - ../scenarios/dynamic_threat.yaml
  - ../scenarios/static_and_dynamic.yaml
controllers: [starling, olfati_saber]
seeds: 30
grid:
  conditions: [ideal, realistic]
# Panels of the figures: the degradation curves of docs/ROBUSTNESS.md.
plots: [safety.min, contacts.obstacle_contact_steps, min_uav_distance.min, contacts.uav_contact_steps, order.mean, final.tracking_error]
# The study was made with chains of flat clusters only (docs/ROBUSTNESS.md, "Perception")
# trackers without the manoeuvre restart (docs/MODEL.md, Sensing, "Manoeuvres") and
# clusters without the overhang split (Sensing, "Overhangs").
set: {sensor.chains: flat, sensor.track_manoeuvre_sigma: 0, sensor.split_overhangs: false}
