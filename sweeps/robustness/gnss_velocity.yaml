# Robustness, one factor: GNSS velocity noise, m/s per axis (docs/ROBUSTNESS.md).
# Every other condition ideal; realistic value: 0.1 m/s.
#   starling sweep sweeps/robustness/gnss_velocity.yaml --out out/robustness/gnss_velocity --jobs 2
base:
  - ../../scenarios/obstacle_dense.yaml
  - ../../scenarios/dynamic_threat.yaml
  - ../../scenarios/static_and_dynamic.yaml
controllers: [starling, olfati_saber]
seeds: 30
grid:
  gnss.velocity_noise: [0, 0.05, 0.1, 0.2, 0.5, 1]
# Panels of the figures: the degradation curves of docs/ROBUSTNESS.md.
plots: [safety.min, contacts.obstacle_contact_steps, min_uav_distance.min, contacts.uav_contact_steps, order.mean, final.tracking_error]
# The study was made with chains of flat clusters only (docs/ROBUSTNESS.md, "Perception")
# trackers without the manoeuvre restart (docs/MODEL.md, Sensing, "Manoeuvres") and
# clusters without the overhang split (Sensing, "Overhangs").
set: {sensor.chains: flat, sensor.track_manoeuvre_sigma: 0, sensor.split_overhangs: false}
