# The calibration study (paper-spec section 5; docs/model.md, "Readings"): the choices the paper
# leaves open, searched with f_p re-calibrated at every point by the paper's single-cell procedure
# (C03), scoring ONLY the anchor claims C01, C02, C03, C05, C24 and C25. Every other claim is
# validation and is never looked at. Built by `snakemake -j2 calibrate` (not part of `all`):
# results/calibration/points.csv (every point with each anchor's statistic),
# landscape.png (the score landscape) and chosen.json (the point that becomes
# params.READINGS["calibrated"]). Read and validated by woundheal.studies.calibration.load_study.

# seeds of the calibration runs: a range of their own, disjoint from every seed the figures use
# (those are sha256-derived 31-bit numbers, woundheal.pipeline.grid.seed_for; tested)
seeds: [1000, 1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009]
fp_seeds: [0, 1, 2]     # single-cell calibration seeds (C03), as calibration.FP_SEEDS
t_max: 240.0            # min; a run still open then is censored

grid:
  # the main grid: every combination, the purse-string cable as A14 states it (ends free)
  - mobility: [5.0, 7.5, 10.0, 15.0, 20.0]    # conservative-force mobility (S1 Fig step 4)
    L_max: [6.0, 20.0]                        # um, vertex spacing (A08)
    wound_t1: [all, no_gap_junction]          # boundary T1 rule (A25; the authors' Evolver rule)
    calibration_protrusion: [front_half, all] # protruding vertices of the C03 cell (A39)
    cable_ends: [free]
  # the cable's ends anchored at the junction with a crawler (issue item on C05 coverage)
  - mobility: [5.0, 7.5, 10.0, 15.0, 20.0]
    L_max: [20.0]
    wound_t1: [no_gap_junction]
    calibration_protrusion: [front_half, all]
    cable_ends: [anchored]

scales:
  quick:
    seeds: [1000, 1001, 1002]
    grid:
      mobility: [7.5, 10.0]
      L_max: [6.0]
      wound_t1: [no_gap_junction]
      calibration_protrusion: [front_half, all]
      cable_ends: [free]
  tiny:
    seeds: [1000]
    t_max: 60.0
    grid:
      mobility: [7.5]
      L_max: [6.0]
      wound_t1: [no_gap_junction]
      calibration_protrusion: [all]
      cable_ends: [free]
  ci:
    seeds: [1000]
    t_max: 60.0
    grid:
      mobility: [7.5]
      L_max: [6.0]
      wound_t1: [no_gap_junction]
      calibration_protrusion: [all]
      cable_ends: [free]
