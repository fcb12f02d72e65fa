# woundheal pipeline configuration (read by the top-level Snakefile, validated against
# workflow/schemas/config.schema.yaml; parameter names and values are further checked against
# woundheal.Params, so a typo stops the workflow at parse time naming the key).
#
# Every simulated panel of the paper is a *sweep* of a figure: a grid of swept parameters (values
# from the named grids of paper-spec.md section 0), parameters held for that sweep, a replicate
# count and the scene outputs its observables need. Runs are deduplicated across all sweeps by
# their canonical parameter set (woundheal.pipeline.grid.run_id), so e.g. the default wound
# shared by Fig 1G, 3A and 4C is simulated once, with the union of the outputs its users ask for
# and the largest replicate count.
#
# Special sweep keys (not Params fields):
#   mode: a label from `modes` below (C, PS, M, CS), expanded into its parameters
#   p0:   target shape index; the run gets P0 = p0 * sqrt(A0) (spec A37)

# paper: the grids and replicate counts of the spec; quick: reduced (minutes on 2 cores);
# tiny: a smoke test (a handful of seconds-long runs per figure)
scale: paper

seeds:
  base: 20240607        # all seeds derive from this (woundheal.pipeline.grid.seed_for)
  common: true          # common random numbers: replicate k has the same seed in every grid cell (A46)

batch_size: 20          # runs (replicates of points used by the same figures) simulated in one job (one process)
# points summarized in one job (one process, its start-up paid once; results/summaries/<batch>.nc):
# points used by the same figures, at most this many together (woundheal.pipeline.batches)
summary_batch_size: 16
# a run the model cannot complete (SimulationError: a folded cell; TissueError: a wound that
# cannot be cut): record it as failed (failed = 1 in the summaries, NaN closure time, drawn as
# missing and marked "f") and go on, or stop the workflow
on_simulation_error: record
replicates_default: 5   # spec section 0: 5 where the paper gives no count
# zlib on the trajectories' 2-D integer arrays only (cell loops, bound nodes: tenfold smaller for
# a few ms); `all` also compresses the float arrays (displacements, positions): 25-30 % less disk
# for ten times the write time (about 0.4 s more per run, docs/pipeline.md); `none`. Changing it
# reruns nothing: it applies to the runs made after
trajectory_compression: integers

# overrides of the Params defaults (paper Table 1) for every run; empty = the paper's values
defaults: {}

# what every run records unless one of its sweeps asks for more (merged per run: booleans OR,
# intervals minimum). The substrate strain energy SE(t) is always computed (every frame).
scene_defaults:
  output_geometry: false
  output_substrate: false
  substrate_every: 10
  strain_energy_every: 1
  frame_interval: 10

# time series kept in the per-run summaries, resampled every `series_dt` minutes
series_dt: 0.6

# Real microscopy time-lapses (issue 6; docs/tracker.md, "Pipeline"; target `s12`): every
# sub-folder of `data` is one dataset, listed when the workflow is parsed, tracked by rule
# track_wound into results/tracker/<dataset>/ and drawn by render_s12 beside the simulated A(t)
# of Fig 1G in units of tau (results/s12/). A relative `data` is taken from the repository root.
# Default: the example shipped with the package (one 11-frame series, 2.1 MB, its README gives
# provenance and licence); the larger shared set (three datasets) is one switch away:
#   --config tracker='{data: ../shared/data/wound_images}'
# A `data` folder that does not exist stops the workflow naming tracker/data; `enabled: false`
# switches the tracker and S12 off. Runs at every scale (5 s for the example, about a minute
# for the shared set, independent of the scale). `options`: track_dataset keywords for every
# dataset; `datasets`: per sub-folder, from its README (times in minutes; `frames` picks frames
# from several files); entries for folders that `data` does not hold are not used, so the
# example's and the shared set's live side by side here.
tracker:
  enabled: true
  data: src/woundheal/data/example_wound
  options: {bin: 1}
  datasets:
    nu_scratchanalyseg_brightfield_bin2:   # the shipped example: the series below, 2 x 2 averaged
      label: "NU brightfield scratch (1 h, 2x2 averaged)"
      interval: 60
      modality: brightfield
    # ../shared/data/wound_images
    nu_scratchanalyseg_brightfield:     # 11 frames 1 h apart (README); pixel size not stated
      label: "NU brightfield scratch (1 h)"
      interval: 60
      modality: brightfield
    cellprofiler_example_wound_phase:   # 0 h and 24 h (file names); pixel size not stated
      label: "CellProfiler phase scratch (0, 24 h)"
      times: [0, 1440]
      modality: phase
    embl_htm_screen_brightfield:        # two 2-frame stacks sharing frame 0000 -> 0000, 0001, 0002;
      label: "EMBL brightfield scratch (frames)"   # interval and pixel size not stated
      frames: [A3ROI2_Slow_t0000_t0001.tif, "A3ROI2_Slow_t0000_t0002.tif[1]"]
      modality: brightfield
  exclude: []

modes:
  C: {k_p: 0.0}
  PS: {k_p: 1000.0}
  M: {k_p: 4.0}
  # curvature sensing at kappa* = 0.05 /um (proposed): replace by the argmin of S7 Fig B once run (A18)
  CS: {switching: curvature, kappa_star: 0.05}

grids:
  KP: [0.0, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 1000.0]
  ES3: [0.1, 0.5, 1.0, 4.0, 16.0]
  ES4: [0.5, 1.0, 2.0, 4.0, 8.0, 16.0]
  RAD: [5.0, 10.0, 15.0, 20.0, 25.0, 30.0]
  AR: [1.0, 1.5, 2.0, 3.0, 4.0]
  P0S: [2.6, 3.0, 3.4, 3.6, 3.8, 4.2, 4.6]
  V0S: [0.0, 5.0, 10.0, 15.0, 20.0, 30.0]
  NCELL: [50, 75, 100, 125, 150, 200, 250]
  RHO: [0.2, 0.4, 0.6, 0.8, 1.0, 1.2]
  KOFF: [5.0, 10.0, 25.0, 50.0, 100.0, 250.0, 500.0]
  GPS: [0.0, 75.0, 150.0, 300.0, 600.0, 1200.0]
  FP: [1.25, 2.5, 5.0, 10.0, 20.0]   # uN: x0.25-x4 of the calibrated reading's f_p (5.0 uN, C03; docs/model.md)
  KSTAR: [-0.10, -0.05, 0.0, 0.025, 0.05, 0.075, 0.10, 0.15, 0.20]
  SHAPES: [0.10, 0.15, 0.20]
  MODES3: [C, PS, M]
  MODES4: [C, PS, M, CS]
  S9P0: [3.0, 3.2, 3.4, 3.6, 3.8, 4.0]

# parameters that follow a swept value (RAD: N = 150 for R <= 15, 200 for 20-25, 250 for 30)
linked:
  R:
    "20.0": {N: 200}
    "25.0": {N: 200}
    "30.0": {N: 250}

figures:
  fig1:
    title: "Fig 1: mixed crawling and purse-string closure of a default wound"
    sweeps:
      G:          # main panel: log A(t), hue k_p; 10 replicates for C01/C02
        grid: {k_p: [0.0, 4.0, 1000.0]}
        replicates: 10
      G_inset:    # PS coverage(t) over the whole k_p range
        grid: {k_p: KP}
      G__literal:  # the literal reading of Table 1 beside the calibrated default (docs/model.md,
        grid: {k_p: [0.0, 4.0, 1000.0]}   # "Readings"): the claims on G are re-evaluated with it,
        replicates: 10                    # rows labelled literal
        held: {reading: literal}
      CF:         # snapshots, velocity and traction kymographs at k_p = 4 (C13-C16); the
        grid: {}  # runs of G at k_p = 4, all 10 (C14/C15 pair them: Wilcoxon needs 10)
        replicates: 10
        scene: {output_geometry: true, output_substrate: true, substrate_every: 1}
  fig2:
    title: "Fig 2: wound size and shape"
    sweeps:
      AB:         # closure time and <SE> over wound radius (N follows R, see `linked`)
        grid: {R: RAD, k_p: KP}
      CD:         # closure time and <SE> over aspect ratio at fixed area
        grid: {AR: AR, k_p: KP}
        held: {shape: ellipse}
      E:          # concave shapes x mode, n = 5, SEM (stated)
        grid: {flower_eps: SHAPES, mode: MODES4}
        held: {shape: flower}
      FG:         # curvature vs edge speed, outlines: right-most shape
        grid: {mode: MODES4}
        held: {shape: flower, flower_eps: 0.2}
        scene: {output_geometry: true}
  fig3:
    title: "Fig 3: substrate rigidity"
    sweeps:
      AB:         # each cell = mean of 5 (stated); 3C uses k_p = 0, 4, 1000 of this grid
        grid: {E_s: ES3, k_p: KP}
      F:          # effective friction, n = 5, SD (stated); needs tractions under the edge cells
        grid: {E_s: ES3, mode: MODES3}
        scene: {output_geometry: true, output_substrate: true, substrate_every: 2}
  fig4:
    title: "Fig 4: tissue fluidity, guidance and T1 transitions"
    sweeps:
      CDE:        # guidance, T1 rate, closure time over (p0, k_p)
        grid: {p0: P0S, k_p: KP}
        scene: {output_geometry: true}
      AB:         # theta distributions and velocity fields, pooled over 5
        grid: {mode: MODES3}
        scene: {output_geometry: true}
  s2:
    title: "S2 Fig: tractions, strain energy and force sensitivity"
    sweeps:
      AD:         # traction maps and kymographs for M, C and PS
        grid: {mode: MODES3}
        scene: {output_geometry: true, output_substrate: true, substrate_every: 1}
      E:          # SE(t) per mode
        grid: {mode: MODES3}
      F_gamma_ps: # closure time against purse-string tension (SEM)
        grid: {gamma_ps: GPS}
      F_f_p:      # closure time against protrusion force (SEM)
        grid: {f_p: FP}
  s3:
    title: "S3 Fig: adhesion orientation of leading-edge cells"
    sweeps:
      AE:
        grid: {mode: MODES3}
        scene: {output_geometry: true}
  s4:
    title: "S4 Fig: catch bonds and adhesion duty ratio"
    sweeps:
      BC:         # catch-bond (B) and constant (C) adhesions, 6 per point, SD (stated)
        grid: {adhesion: [catch, constant], E_s: ES4, mode: MODES3}
        replicates: 6
      D:          # duty ratio k_on/(k_on + k_off) at k_on = 500; C11 reads the traction magnitude
        grid: {k_off: KOFF, mode: MODES3}
        scene: {output_substrate: true}
  s5:
    title: "S5 Fig: morphology of an elongated wound (AR = 4)"
    sweeps:
      AC:
        grid: {mode: MODES3}
        held: {shape: ellipse, AR: 4.0}
        replicates: 1
        scene: {output_geometry: true}
  s6:
    title: "S6 Fig: mean traction magnitude over the main sweeps"
    sweeps:
      A: {same_as: fig3/AB, scene: {output_substrate: true}}
      B: {same_as: fig2/AB, scene: {output_substrate: true}}
      C: {same_as: fig2/CD, scene: {output_substrate: true}}
      D: {same_as: fig4/CDE, scene: {output_substrate: true}}
  s7:
    title: "S7 Fig: curvature-sensing threshold"
    sweeps:
      B:
        grid: {kappa_star: KSTAR}
        held: {switching: curvature, shape: flower, flower_eps: 0.2}
      B_modes:    # the dashed C, PS and M lines on the same shape
        grid: {mode: MODES3}
        held: {shape: flower, flower_eps: 0.2}
  s8:
    title: "S8 Fig: internal motility v0"
    sweeps:
      AB:
        grid: {v0: V0S, k_p: KP}
      CD:
        grid: {p0: P0S, v0: V0S}
  s9:
    title: "S9 Fig: tissue snapshots over p0"
    sweeps:
      A:
        grid: {p0: S9P0}
        replicates: 1
        scene: {output_geometry: true}
  s10:
    title: "S10 Fig: T1 transitions on and off"
    sweeps:
      AF:
        grid: {t1: [true, false]}
        scene: {output_geometry: true}
  s11:
    title: "S11 Fig: strain energy against closure time, every sweep pooled"
    sweeps:
      fig2_AB: {same_as: fig2/AB}
      fig2_CD: {same_as: fig2/CD}
      fig3_AB: {same_as: fig3/AB}
      fig4_CDE: {same_as: fig4/CDE}
      s8_AB: {same_as: s8/AB}
      s8_CD: {same_as: s8/CD}
      s4_BC: {same_as: s4/BC}
      s4_D: {same_as: s4/D}
      s2_F_gamma_ps: {same_as: s2/F_gamma_ps}
      s2_F_f_p: {same_as: s2/F_f_p}
  s13:
    title: "S13 Fig: velocity correlations"
    sweeps:
      AC:
        grid: {mode: MODES3}
        scene: {output_geometry: true}
  s14:
    title: "S14 Fig: finite-size checks"
    sweeps:
      A:
        grid: {N: NCELL}
      B:
        grid: {rho: RHO}
  s15:
    title: "S15 Fig: traction methods compared"
    sweeps:
      AD:
        grid: {}
        replicates: 1
        scene: {output_geometry: true, output_substrate: true, substrate_every: 1}

scales:
  quick:
    # named grids replaced by a few values (C, M, PS for k_p; both ends elsewhere); literal
    # lists are thinned to `thin` values (both ends and the middle); `keep_dims` never thinned
    grids:
      KP: [0.0, 4.0, 1000.0]
      ES3: [0.5, 16.0]
      ES4: [1.0, 16.0]
      RAD: [10.0, 25.0]
      AR: [1.0, 4.0]
      P0S: [3.0, 4.2]
      V0S: [0.0, 30.0]
      NCELL: [50, 150]
      RHO: [0.2, 1.2]
      KOFF: [5.0, 500.0]
      GPS: [0.0, 1200.0]
      FP: [0.5, 8.0]
      KSTAR: [-0.1, 0.05, 0.2]
      SHAPES: [0.2]
      S9P0: [3.0, 4.0]
    thin: 3
    keep_dims: [mode, adhesion, t1]
    max_replicates: 2
    held: {t_max: 10.0}   # never applied to a sweep's own swept keys
  tiny:
    thin: 2
    keep_dims: [t1]
    max_replicates: 1
    held: {t_max: 3.0, relax_time: 2.0, N: 40}
  ci:
    # the claims' CI trend run (tests/claims, docs/claims.md): every tier-1 claim's sweep with
    # 2-3 values per swept key, 5 replicates (the spec's minimum for C01) and t_max = 240 min:
    # under the calibrated reading crawling and purse-string wounds close in about 2.5 hr, so a
    # shorter cap would leave their comparisons to censoring (undefined: NOT RUN). Grids are
    # chosen to share runs with the default wound; one-value grids make the claims over them
    # NOT RUN. Build with the targets of tests/claims/conftest.py.
    grids:
      KP: [0.0, 4.0, 1000.0]
      ES3: [4.0, 16.0]
      ES4: [4.0]
      RAD: [10.0, 15.0]
      AR: [1.0, 2.0]
      P0S: [3.6, 4.2]
      V0S: [10.0]
      NCELL: [150]
      RHO: [0.6]
      KOFF: [25.0]
      GPS: [300.0]
      FP: [2.0]
      KSTAR: [0.05]
      SHAPES: [0.2]
      S9P0: [3.6]
    thin: 2
    keep_dims: [mode, adhesion, t1, k_p]
    max_replicates: 5
    held: {t_max: 240.0}

# Videos S1-S6 (docs/pipeline.md, "Videos"; `snakemake -j2 videos`, or `video_s1` ... `video_s6`):
# each video is a list of panels played on a common clock, each panel replicate 0 of a run the
# figures already simulate with geometry: `sweep: <figure>/<sweep>` plus `select` (one value per
# swept key, matched against the sweep's paper-scale grid), or explicit `params` of a run that
# exists. At a reduced scale a selected point that a thinned grid dropped is simulated for the
# video alone. `tractions`: draw traction arrows where the run stored substrate displacements.
videos:
  format: auto          # mp4 when an ffmpeg binary is found, else gif; or force mp4 / gif
  fps: 12
  max_frames: 150       # frames subsampled evenly over the longest panel (150 at 12 fps = 12.5 s)
  dpi: 100
  panel_size: 4.0       # inches per panel (x dpi = 400 px)
  view_radii: 2.5       # half-width of the view, in initial wound radii (0 = whole tissue)
  arrow_spacing: 3.0    # um between traction arrows
  s1:
    title: "S1 Video: mixed crawling and purse-string (k_p = 4 /hr)"
    tractions: true
    panels:
      - {sweep: fig1/CF, label: "mixed, k_p = 4 /hr"}
  s2:
    title: "S2 Video: pure purse-string (k_p = 1000 /hr)"
    tractions: true
    panels:
      - {sweep: s2/AD, select: {mode: PS}, label: "purse-string, k_p = 1000 /hr"}
  s3:
    title: "S3 Video: pure crawling (k_p = 0)"
    tractions: true
    panels:
      - {sweep: s2/AD, select: {mode: C}, label: "crawling, k_p = 0"}
  s4:
    title: "S4 Video: circular (AR = 1) and elliptical (AR = 4) wounds of equal area"
    tractions: false
    columns: 3
    panels:
      - {sweep: fig4/AB, select: {mode: C}, label: "circle, crawling"}
      - {sweep: fig4/AB, select: {mode: PS}, label: "circle, purse-string"}
      - {sweep: fig4/AB, select: {mode: M}, label: "circle, mixed"}
      - {sweep: s5/AC, select: {mode: C}, label: "AR = 4, crawling"}
      - {sweep: s5/AC, select: {mode: PS}, label: "AR = 4, purse-string"}
      - {sweep: s5/AC, select: {mode: M}, label: "AR = 4, mixed"}
  s5:
    title: "S5 Video: concave wound (flower, epsilon = 0.2)"
    tractions: false
    columns: 2
    panels:
      - {sweep: fig2/FG, select: {mode: C}, label: "crawling"}
      - {sweep: fig2/FG, select: {mode: PS}, label: "purse-string"}
      - {sweep: fig2/FG, select: {mode: M}, label: "mixed"}
      - {sweep: fig2/FG, select: {mode: CS}, label: "curvature sensing"}
  s6:
    title: "S6 Video: tissue fluidity, p0 = 2.6 (left) and 4.6 (right), k_p = 4 /hr"
    tractions: false
    panels:
      - {sweep: fig4/CDE, select: {p0: 2.6, k_p: 4.0}, label: "p0 = 2.6 (solid-like)"}
      - {sweep: fig4/CDE, select: {p0: 4.6, k_p: 4.0}, label: "p0 = 4.6 (fluid-like)"}
