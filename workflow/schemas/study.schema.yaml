$schema: "https://json-schema.org/draft/2020-12/schema"
title: one study (an entry of `studies` in config/config.yaml, or a file config/sweeps/<name>.yaml)
description: >
  What to compute (kind), for which bodies or origami patterns, under which model or scene,
  and which parameters to sweep. Unknown keys are errors. lasmp.sweep.plan_study checks the
  rest (which sweep keys a kind accepts, value ranges) with messages naming the key.
type: object
additionalProperties: false
required: [kind]
$defs:
  real:
    description: a number; strings such as "1e5" (YAML 1.1 reads 1e5 as a string) are accepted
    type: [number, string]
    pattern: '^\s*[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?\s*$'
  values:
    description: a list of numbers, or a range {start, stop, num, spacing}
    if: {type: array}
    then:
      type: array
      minItems: 1
      items: {$ref: "#/$defs/real"}
    else:
      type: object
      additionalProperties: false
      required: [start, stop, num]
      properties:
        start: {$ref: "#/$defs/real"}
        stop: {$ref: "#/$defs/real"}
        num: {type: integer, minimum: 1}
        spacing: {enum: [linear, log]}
  names:
    description: one name or a list of names
    if: {type: array}
    then: {type: array, minItems: 1, uniqueItems: true, items: {type: string}}
    else: {type: string}
  inflation_parameter:
    enum: [Ri, Ro, Rbar_i, mu1, mu2, sigma0, A, B, power, T]
properties:
  kind:
    description: what each point computes
    enum: [temporary_radius, alpha_profile, pressure_path, origami_cycle]
  description: {type: string}
  geometry:
    description: inflated bodies (inflation kinds)
    $ref: "#/$defs/names"
    if: {type: array}
    then: {items: {enum: [cylinder, ball]}}
    else: {enum: [cylinder, ball]}
  model:
    description: named scenes of the thesis (general = alpha from (2.23)/(2.47), simple = alpha 1)
    $ref: "#/$defs/names"
    if: {type: array}
    then: {items: {enum: [general, simple]}}
    else: {enum: [general, simple]}
  scene:
    description: scene names (general, simple, or names defined under `scenes`); a dimension `scene`
    $ref: "#/$defs/names"
  scenes:
    description: scene name -> options mapping for lasmp.scene.Scene
    type: object
    additionalProperties: {type: object}
  patterns:
    description: origami patterns (origami_cycle)
    $ref: "#/$defs/names"
    if: {type: array}
    then: {items: {enum: [bird, beelze, beelze_n, kresling]}}
    else: {enum: [bird, beelze, beelze_n, kresling]}
  sweep:
    description: parameter -> values; the study's grid is their outer product
    type: object
    propertyNames:
      enum: [Ri, Ro, Rbar_i, mu1, mu2, sigma0, A, B, power, T, depth, ri, Kstar]
    additionalProperties: {$ref: "#/$defs/values"}
  fixed:
    description: inflation parameters held at a value other than the thesis default
    type: object
    propertyNames: {$ref: "#/$defs/inflation_parameter"}
    additionalProperties: {$ref: "#/$defs/real"}
  rtol:
    description: relative tolerance of the inflation solver
    $ref: "#/$defs/real"
  chunk_size:
    description: parameter points per inflation job (overrides the config's chunk_size)
    type: integer
    minimum: 1
