# The paper's three experiments (docs/MODEL.md §8: S1 obstacle_dense, S2
# dynamic_threat, S3 static_and_dynamic) with both flocking controllers over
# many seeds: the statistical section of docs/RESULTS_SWEEPS.md.
#   starling sweep sweeps/paper_statistics.yaml --out out/paper_statistics --jobs 2
# Each run is a full-length, 50-UAV paper scenario (about 1, 10 and 17 s of
# one core each); the seed changes the initial positions, speeds and headings.
base:
  - ../scenarios/obstacle_dense.yaml
  - ../scenarios/dynamic_threat.yaml
  - ../scenarios/static_and_dynamic.yaml
controllers: [starling, olfati_saber]
seeds: 100
