# Robustness, one factor: mean wind along x, m/s (docs/ROBUSTNESS.md).
# Every other condition ideal; realistic value: 1.5 m/s (and 1.5 m/s along y).
#   starling sweep sweeps/robustness/wind_mean.yaml --out out/robustness/wind_mean --jobs 2
base:
  - ../../scenarios/obstacle_dense.yaml
  - ../../scenarios/dynamic_threat.yaml
  - ../../scenarios/static_and_dynamic.yaml
controllers: [starling, olfati_saber]
seeds: 30
grid:
  wind.mean.0: [0, 1.5, 3, 6, 10]
set: {wind.mean: [0, 0, 0], sensor.chains: flat, sensor.track_manoeuvre_sigma: 0, sensor.split_overhangs: false}  # chains, gate, overhangs: docs/ROBUSTNESS.md
# Panels of the figures: the degradation curves of docs/ROBUSTNESS.md.
plots: [safety.min, contacts.obstacle_contact_steps, min_uav_distance.min, contacts.uav_contact_steps, order.mean, final.tracking_error]
