# The default study: every figure of the thesis's chapters 2 and 4, for the cylinder and
# the ball and both models, plus a K* sweep per origami pattern and a T x sigma0 map.
# Parameters not named here take the thesis defaults (Tables 2.1-2.3, 4.1); SI units.
# Each entry of `studies` becomes results/<name>.h5; config/sweeps/*.yaml add more.
# Schema: workflow/schemas/config.schema.yaml (this file's keys) and, for each study, the one
# lasmp generates from its registries (`python -m lasmp.config_schema` prints it).

job_seconds: 3       # seconds of work per job: jobs are sized by the cost of their points
                     # (a study's chunk_size fixes the points per job instead)
threads: 1           # threads per solver job (OMP/OPENBLAS/MKL_NUM_THREADS follow it)
sweeps: config/sweeps/*.yaml

studies:
  alpha:             # Figs 2.2 (cylinder), 2.7 (ball): alpha against normalised depth
    kind: alpha_profile
    geometry: [cylinder, ball]
    model: [general, simple]
    sweep:
      depth: {start: 0.0, stop: 1.0, num: 201}

  path_cylinder:     # Fig 2.3: Delta P - ri path, points a) b) c) d)
    kind: pressure_path
    geometry: cylinder
    model: [general, simple]
    sweep:
      ri: {start: 0.03, stop: 0.09, num: 151}     # Ri .. Rbar_i = 3 Ri

  path_ball:         # Fig 2.8
    kind: pressure_path
    geometry: ball
    model: [general, simple]
    sweep:
      ri: {start: 0.03, stop: 0.06, num: 151}     # Ri .. Rbar_i = 2 Ri

  ri_vs_Rbar_i:      # Figs 2.4, 2.9: temporary radius against the irradiation radius
    kind: temporary_radius
    geometry: [cylinder, ball]
    model: [general, simple]
    sweep:
      Rbar_i: {start: 0.03, stop: 0.09, num: 121}

  ri_vs_T:           # Figs 2.5, 2.10: against the irradiation time
    kind: temporary_radius
    geometry: [cylinder, ball]
    model: [general, simple]
    sweep:
      T: {start: 1.0, stop: 1.0e+6, num: 121, spacing: log}

  ri_vs_sigma0:      # Figs 2.6, 2.11: against the extinction coefficient
    kind: temporary_radius
    geometry: [cylinder, ball]
    model: [general, simple]
    sweep:
      sigma0: {start: 0.0, stop: 20000.0, num: 121}

  ri_map_T_sigma0:   # beyond the thesis: the temporary radius over T x sigma0
    kind: temporary_radius
    geometry: [cylinder, ball]
    model: general
    sweep:
      T: {start: 1.0, stop: 1.0e+6, num: 40, spacing: log}
      sigma0: {start: 100.0, stop: 1.0e+5, num: 40, spacing: log}

  shape_memory_cycle:  # beyond the thesis: the whole cycle, recovery by cleaving light (temporary light)
    kind: shape_memory_cycle
    geometry: [cylinder, ball]
    model: general
    sweep:
      T: {start: 1.0, stop: 1.0e+4, num: 21, spacing: log}
      T_recovery: {start: 1.0, stop: 1.0e+5, num: 26, spacing: log}

  origami:           # Figs 4.2, 4.4, 4.6, 4.8: shape-memory cycle with Table 4.1's K*
    kind: origami_cycle
    patterns: [bird, beelze, beelze_n, kresling]

  origami_Kstar:     # beyond the thesis: the temporary shape against K*
    kind: origami_cycle
    patterns: [bird, beelze, beelze_n, kresling]
    sweep:
      Kstar: {start: 0.25, stop: 16.0, num: 7, spacing: log}   # 0.25, 0.5, ..., 16 N

  accuracy:          # the work-precision study: `snakemake --cores 2 accuracy` (a few minutes;
    kind: work_precision   # it times things, so the default run leaves it out)
