# Robustness, one factor: the GNSS position error shared by all UAVs, m per axis (docs/ROBUSTNESS.md).
# Every other condition ideal; realistic value: 1.5 m.
#   starling sweep sweeps/robustness/gnss_common.yaml --out out/robustness/gnss_common --jobs 2
base:
  - ../../scenarios/obstacle_dense.yaml
  - ../../scenarios/dynamic_threat.yaml
  - ../../scenarios/static_and_dynamic.yaml
controllers: [starling, olfati_saber]
seeds: 30
grid:
  gnss.common_noise: [0, 0.75, 1.5, 3, 6]
# Panels of the figures: the degradation curves of docs/ROBUSTNESS.md.
plots: [safety.min, contacts.obstacle_contact_steps, min_uav_distance.min, contacts.uav_contact_steps, order.mean, final.tracking_error]
# The study was made with chains of flat clusters only (docs/ROBUSTNESS.md, "Perception")
# trackers without the manoeuvre restart (docs/MODEL.md, Sensing, "Manoeuvres") and
# clusters without the overhang split (Sensing, "Overhangs").
set: {sensor.chains: flat, sensor.track_manoeuvre_sigma: 0, sensor.split_overhangs: false}
