# Sensitivity of the starling controller (calibrated profile) to the
# threshold sensitivity alpha (eq. 11) and the evasion gain c5 (eq. 22) on the
# moving-threat experiment (S2), full factorial, with the Olfati-Saber
# baseline (which has neither key, so it runs once per seed) as reference:
#   starling sweep sweeps/sensitivity.yaml --out out/sensitivity --jobs 2
base: ../scenarios/dynamic_threat.yaml
controllers: [starling, olfati_saber]
seeds: 20
grid:
  controller.alpha: [1.0, 2.5, 5.0, 10.0]
  controller.c5: [0.5, 1.0, 2.0, 4.0]
