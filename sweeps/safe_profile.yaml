# The starling controller's safe profile on the
# paper's three experiments, ray-cast sensing, 100 seeds; the calibrated profile
# on the same seeds is sweeps/paper_statistics.yaml (docs/RESULTS.md,
# "The safe profile"; docs/MODEL.md, "The safe profile").
#   starling sweep sweeps/safe_profile.yaml --out out/safe_profile --jobs 2
base:
  - ../scenarios/obstacle_dense.yaml
  - ../scenarios/dynamic_threat.yaml
  - ../scenarios/static_and_dynamic.yaml
controllers: [starling]
seeds: 100
grid:
  controller.profile: [safe]
