# The starling controller's safe profile on the paper's three experiments under
# the realistic flight conditions (docs/SCENARIOS.md, "conditions"), ray-cast
# sensing, 100 seeds; the same in ideal conditions is sweeps/safe_profile.yaml
# (docs/RESULTS.md, "The safe profile under realistic conditions").
#   starling sweep sweeps/safe_profile_realistic.yaml --out out/safe_profile_realistic --jobs 2
base:
  - ../scenarios/obstacle_dense.yaml
  - ../scenarios/dynamic_threat.yaml
  - ../scenarios/static_and_dynamic.yaml
controllers: [starling]
seeds: 100
set:
  controller.profile: safe
grid:
  conditions: [realistic]
plots: [safety.min, contacts.obstacle_contact_steps, min_uav_distance.min, contacts.uav_contact_steps, order.mean, final.tracking_error]
