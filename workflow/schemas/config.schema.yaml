$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  woundheal pipeline configuration (config/config.yaml). The structure is checked here; every
  parameter name and value is then checked against woundheal.Params by
  woundheal.pipeline.check_config (which names the figure, sweep and key).
type: object
additionalProperties: false
required: [scale, seeds, figures, grids, modes]

$defs:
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
    description: replicates of one parameter point per simulation job
    type: integer
    minimum: 1
    default: 5
  replicates_default: {type: integer, minimum: 1, default: 5}
  on_simulation_error:
    description: record a run the model cannot complete as failed and go on, or stop
    type: string
    enum: [record, stop]
    default: record
  defaults: {$ref: "#/$defs/params"}
  scene_defaults: {$ref: "#/$defs/scene"}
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
  scales:
    type: object
    additionalProperties: false
    properties:
      quick: {$ref: "#/$defs/scale"}
      tiny: {$ref: "#/$defs/scale"}
      ci: {$ref: "#/$defs/scale"}
