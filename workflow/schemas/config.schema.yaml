$schema: "https://json-schema.org/draft/2020-12/schema"
title: the pipeline's config (config/config.yaml, merged with any --configfile)
type: object
additionalProperties: false
properties:
  chunk_size:
    description: parameter points per job for every study (default - sized by cost, see job_seconds)
    type: integer
    minimum: 1
  job_seconds:
    description: seconds of work per job when no chunk_size is given (jobs sized by each kind's cost per point)
    type: number
    exclusiveMinimum: 0
  max_points:
    description: largest grid a study may have (a study's own max_points wins); default 5,000,000
    type: integer
    minimum: 1
  threads:
    description: threads per solver job (OMP/OPENBLAS/MKL_NUM_THREADS are set from it)
    type: integer
    minimum: 1
    default: 1
  sweeps:
    description: glob of extra study files, one study per file, named by the file's stem
    type: string
    default: config/sweeps/*.yaml
  studies:
    description: >
      study name -> study; each study is checked against the schema lasmp generates from its
      registries (`python -m lasmp.config_schema` prints it). A name is letters, digits, '_', '-'
      and '.', starting with a letter or digit, and distinct from every other study's (the sweep
      files' too) when '-' and '.' are read as '_' and upper and lower case alike: lasmp checks the
      names of the config and the sweep files together (lasmp.studies.check_names), with a message
      naming both studies and their files, so this schema leaves them to it.
    type: object
    additionalProperties: {type: object}
    default: {}
