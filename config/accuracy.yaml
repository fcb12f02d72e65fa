# Speed against accuracy (issue 7; docs/accuracy.md): one resolution knob at a time is varied
# around the defaults, every other parameter held, the same seeds at every value (paired), and
# each run's closure time, time-mean strain energy <SE> and wound-area curve A(t)/A(0) are
# compared with the finest value's (the reference). Wall time is the simulation's own (the
# initial tissue is cached per seed and not counted). Read and validated by woundheal.studies.accuracy;
# built by `snakemake -j2 accuracy` (not part of `all`).

# the scene every knob is measured on: the default wound (R = 15 um, k_p = 4) under the default
# (calibrated) reading, whose mixed wounds close in about 2 hr (docs/model.md, "Readings"). Under
# this reading L_max is a model choice (friction and forces are per vertex) and f_p follows C03
# at every L_max (f_p left to the reading: re-calibrated per value), so the L_max rows measure the
# model's sensitivity to that choice, not a discretisation error that vanishes as L_max -> 0.
scenario: {k_p: 4.0, output_geometry: false}
seeds: [1, 2, 3]

knobs:
  dt:            # s; the paper's step is 3.6 s; from well below it to past the stable limit
    values: [0.45, 0.9, 1.8, 3.6, 7.2, 14.4, 28.8]
    reference: 0.45
    paper: 3.6
    default: 3.6
  rho:           # substrate node density, um^-2 (S14 Fig B range 0.2-1.2, and beyond)
    values: [0.2, 0.4, 0.6, 1.2, 2.4]
    reference: 2.4
    paper: 0.6
    default: 0.6
  L_max:         # um; edge refinement (L_min held at 0.5 um); the calibrated reading's 6 um
    values: [3.0, 4.5, 6.0, 9.0, 12.0]
    reference: 3.0
    default: 6.0
  N:             # cells (S14 Fig A range)
    values: [50, 100, 150, 250]
    reference: 250
    paper: 150
    default: 150
  frame_interval:  # steps between recorded frames (output only: <SE> and A(t) are sampled per frame)
    values: [1, 2, 5, 10, 50]
    reference: 1
    default: 10
  substrate:     # elastic (node friction) against rigid and quasi-static (a 20 min window:
                 # the quasi-static CG solve costs 1-3 s per step, docs/model.md)
    values: [elastic, rigid, quasistatic]
    reference: elastic
    paper: elastic
    default: elastic
    held: {t_max: 20.0}
    seeds: [1]

  output_geometry:   # scene switch: vertex positions, polygons and bonds in every frame
    values: [false, true]
    reference: true
    default: false
  output_substrate:  # scene switch: node displacements every frame (traction figures)
    values: [false, true]
    reference: true
    default: false

# reduced studies for the quick and tiny scales (the `scale` of config/config.yaml)
scales:
  quick:
    seeds: [1]
    held: {t_max: 30.0}
    values:
      dt: [0.9, 1.8, 3.6, 7.2]
      rho: [0.4, 0.6, 1.2]
      L_max: [3.0, 6.0, 12.0]
      N: [100, 150]
      frame_interval: [1, 10]
      substrate: [elastic, rigid]
      output_geometry: [false, true]
      output_substrate: [false, true]
  tiny:
    seeds: [1]
    held: {t_max: 2.0, N: 40, relax_time: 2.0}
    values:
      dt: [1.8, 3.6]
      rho: [0.6, 1.2]
      L_max: [4.5, 6.0]
      N: [40]
      frame_interval: [1, 10]
      substrate: [elastic, rigid]
      output_geometry: [false, true]
      output_substrate: [false, true]
