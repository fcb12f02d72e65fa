$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  woundheal pipeline configuration (config/config.yaml). The structure is checked here; every
  parameter name and value is then checked against woundheal.Params by
  woundheal.pipeline.configuration.check_config (which names the figure, sweep and key).
type: object
additionalProperties: false
required: [scale, seeds, figures, grids, modes]

$defs:
  tracker_options:
    # woundheal.tracker.track_dataset keywords (docs/tracker.md); lengths in input px, times in min
    description: track_dataset keywords for every tracked dataset
    type: object
    additionalProperties: false
    properties: &tracker_keywords
      pixel_size: {description: um per input pixel (areas in um^2; none = px^2), type: number, exclusiveMinimum: 0}
      interval: {description: minutes between frames (none = frame numbers), type: number, exclusiveMinimum: 0}
      times: {description: frame times (min), type: array, minItems: 1, items: {type: number}}
      channel: {type: integer, minimum: 0}
      bin: {description: process b x b binned frames, type: integer, minimum: 1}
      overlays: {type: boolean}
      save_masks: {type: boolean}
      modality: {type: string, enum: [transmitted, brightfield, phase, dic, fluorescence]}
      texture_sigma: {type: number, exclusiveMinimum: 0}
      window: {type: number, exclusiveMinimum: 0}
      threshold: {type: string, enum: [otsu, li, triangle]}
      refine: {type: boolean}
      debris: {type: boolean}
      debris_contrast: {type: number, exclusiveMinimum: 0}
      edge_offset: {type: number}
      seed_point: {description: "[x, y] input px inside the wound", type: array, minItems: 2, maxItems: 2, items: {type: number}}
      max_hole: {type: number, exclusiveMinimum: 0}
      dark_fraction: {type: number, minimum: 0, maximum: 1}
  tracker_dataset:
    description: one dataset (a sub-folder of tracker/data); track_dataset keywords plus what to read
    type: object
    additionalProperties: false
    properties:
      <<: *tracker_keywords  # the keywords above (YAML merge key)
      input: {description: file or sub-folder inside the dataset folder (default the folder), type: string}
      frames:
        description: frames picked from several files, "file" or "file[k]" (0-based), in time order
        type: array
        minItems: 1
        items: {type: string}
      label: {description: legend label in the S12 figure, type: string}
      skip: {type: boolean}
  params:
    description: Params overrides (key = a woundheal.Params field; see `woundheal params`)
    type: object
    propertyNames: {pattern: "^[A-Za-z_][A-Za-z0-9_]*$"}
    additionalProperties:
      type: [number, string, boolean, integer]
  scene:
    description: what a sweep's runs must record (merged per run across sweeps)
    type: object
    additionalProperties: false
    properties:
      output_geometry: {type: boolean}
      output_substrate: {type: boolean}
      substrate_every: {type: integer, minimum: 1}
      strain_energy_every: {type: integer, minimum: 1}
      frame_interval: {type: integer, minimum: 1}
  values:
    description: a list of grid values, or the name of a grid under `grids`
    oneOf:
      - {type: string}
      - {type: array, minItems: 1, items: {type: [number, string, boolean, integer]}}
  sweep:
    type: object
    additionalProperties: false
    properties:
      same_as:
        description: reuse another sweep's grid, held values and replicates ("figure/sweep")
        type: string
        pattern: "^[A-Za-z0-9_]+/[A-Za-z0-9_]+$"
      grid:
        type: object
        additionalProperties: {$ref: "#/$defs/values"}
      held: {$ref: "#/$defs/params"}
      replicates: {type: integer, minimum: 1, maximum: 1000}
      scene: {$ref: "#/$defs/scene"}
  video_panel:
    description: >
      one panel of a video: replicate 0 of a figure sweep's run (sweep + select) or of an
      explicit parameter point (params); woundheal.pipeline.videos.video_panels resolves it
    type: object
    additionalProperties: false
    properties:
      sweep:
        description: "<figure>/<sweep> whose runs record geometry"
        type: string
        pattern: "^[A-Za-z0-9_]+/[A-Za-z0-9_]+$"
      select:
        description: one value per swept key of the sweep (matched against its paper-scale grid)
        type: object
        additionalProperties: {type: [number, string, boolean, integer]}
      params: {$ref: "#/$defs/params"}
      label: {type: string}
    oneOf:
      - {required: [sweep], not: {required: [params]}}
      - {required: [params], not: {anyOf: [{required: [sweep]}, {required: [select]}]}}
  video:
    type: object
    additionalProperties: false
    required: [panels]
    properties:
      title: {type: string}
      tractions:
        description: draw traction arrows for panels whose run stored substrate displacements
        type: boolean
        default: true
      columns: {description: panels per row (default all in one row), type: integer, minimum: 1}
      panels:
        type: array
        minItems: 1
        items: {$ref: "#/$defs/video_panel"}
  scale:
    type: object
    additionalProperties: false
    properties:
      grids:
        type: object
        additionalProperties: {type: array, minItems: 1}
      thin: {type: integer, minimum: 0}
      keep_dims: {type: array, items: {type: string}}
      max_replicates: {type: integer, minimum: 1}
      held: {$ref: "#/$defs/params"}

properties:
  tracker:
    description: real time-lapses tracked by `woundheal track` and drawn beside the simulated A(t) (target s12; docs/tracker.md)
    type: object
    additionalProperties: false
    properties:
      enabled: {type: boolean, default: true}
      data: {description: "folder whose sub-folders are the datasets (relative = from the repository root; default the shipped example; must exist unless enabled is false)", type: string, default: src/woundheal/data/example_wound}
      options: {$ref: "#/$defs/tracker_options"}
      datasets:
        type: object
        propertyNames: {pattern: "^[A-Za-z0-9][A-Za-z0-9_.-]*$"}
        additionalProperties: {$ref: "#/$defs/tracker_dataset"}
      exclude: {type: array, items: {type: string}}
  scale:
    description: paper (the spec's grids), quick (minutes on 2 cores), tiny (smoke test) or ci (the claims' CI grid)
    type: string
    enum: [paper, quick, tiny, ci]
    default: paper
  seeds:
    type: object
    additionalProperties: false
    required: [base]
    properties:
      base: {type: integer, minimum: 0}
      common:
        description: common random numbers across grid cells (spec A46)
        type: boolean
        default: true
  batch_size:
    description: runs per simulation job (replicates of points used by the same figures; woundheal.pipeline.batches)
    type: integer
    minimum: 1
    default: 20
  summary_batch_size:
    description: parameter points summarized in one job (woundheal.pipeline.batches)
    type: integer
    minimum: 1
    default: 16
  replicates_default: {type: integer, minimum: 1, default: 5}
  trajectory_compression:
    description: which 2-D arrays of the trajectories are zlib-compressed (woundheal.model.trajectory.COMPRESSION)
    type: string
    enum: [integers, all, none]
    default: integers
  on_simulation_error:
    description: record a run the model cannot complete as failed and go on, or stop
    type: string
    enum: [record, stop]
    default: record
  defaults: {$ref: "#/$defs/params"}
  scene_defaults: {$ref: "#/$defs/scene"}
  report_figures:
    description: the figures the claims report reads (`--config report_figures=fig1,fig3`; workflow/rules/report.smk); default from the targets
    type: [string, array]
    items: {type: string}
  series_dt:
    description: resampling interval (min) of the time series kept in summaries
    type: number
    exclusiveMinimum: 0
    default: 0.6
  modes:
    type: object
    additionalProperties: {$ref: "#/$defs/params"}
  grids:
    type: object
    additionalProperties: {type: array, minItems: 1}
  linked:
    type: object
    additionalProperties:
      type: object
      additionalProperties: {$ref: "#/$defs/params"}
  figures:
    type: object
    propertyNames:
      enum: [fig1, fig2, fig3, fig4, s2, s3, s4, s5, s6, s7, s8, s9, s10, s11, s13, s14, s15]
    additionalProperties:
      type: object
      additionalProperties: false
      required: [sweeps]
      properties:
        title: {type: string}
        held: {$ref: "#/$defs/params"}
        sweeps:
          type: object
          minProperties: 1
          additionalProperties: {$ref: "#/$defs/sweep"}
  videos:
    description: >
      Videos S1-S6 (docs/pipeline.md, "Videos"): rendering settings, then one entry per video
      named s<n> (S<n> Video of the paper)
    type: object
    additionalProperties: false
    properties:
      format:
        description: auto (mp4 when an ffmpeg binary is found, else gif), mp4 or gif
        type: string
        enum: [auto, mp4, gif]
        default: auto
      fps: {type: number, exclusiveMinimum: 0, maximum: 60, default: 12}
      max_frames: {type: integer, minimum: 1, default: 150}
      dpi: {type: integer, minimum: 20, maximum: 600, default: 100}
      panel_size: {description: inches per panel, type: number, exclusiveMinimum: 0, default: 4.0}
      view_radii:
        description: half-width of the view in initial wound radii (0 = the whole tissue)
        type: number
        minimum: 0
        default: 2.5
      arrow_spacing: {description: um between traction arrows, type: number, exclusiveMinimum: 0, default: 3.0}
    patternProperties:
      "^s[0-9]+$": {$ref: "#/$defs/video"}
  scales:
    type: object
    additionalProperties: false
    properties:
      quick: {$ref: "#/$defs/scale"}
      tiny: {$ref: "#/$defs/scale"}
      ci: {$ref: "#/$defs/scale"}
