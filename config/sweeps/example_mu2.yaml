# An example of adding a study: drop a file like this into config/sweeps/ and rerun
# `snakemake` (or `make run`); only this study's jobs are computed, into
# results/example_mu2.h5 and results/figures/example_mu2_<geometry>.png|svg.
# The file's stem names the study. Schema: `python -m lasmp.config_schema` prints it (generated from lasmp's registries).
#
# kind:      temporary_radius | alpha_profile (needs sweep.depth) |
#            pressure_path (needs sweep.ri) | pressure_map (sweep.ri and one more) |
#            shape_memory_cycle (T_recovery: recovery by cleaving light) |
#            strip_shape | strip_cycle (geometry strip) | origami_cycle (with patterns, sweep.Kstar) |
#            work_precision (README, "Adding a study"; docs/architecture.md, "Study kinds")
# geometry:  cylinder and/or ball
# model:     general and/or simple (the thesis's two solutions), a dimension `model`
# scene:     instead of model: scene names, a dimension `scene`; a name is `general`,
#            `simple` or one defined under `scenes` as options of lasmp.scene.Scene
# sweep:     parameter -> a list [v1, v2, ...] or a range {start, stop, num, spacing:
#            linear|log}; the study's grid is the outer product of all swept parameters
# fixed:     parameters held at a value other than the thesis default (SI units)
# rtol:      the solver's relative tolerance (default 1e-10); temporary_radius and
#            shape_memory_cycle also take nodes (per panel) and time_rtol
description: Temporary radius against the second network's modulus, with and without attenuation
kind: temporary_radius
geometry: [cylinder, ball]
scene: [general, transparent]
scenes:
  transparent: {attenuation: none}     # Beer-Lambert attenuation switched off
sweep:
  mu2: {start: 1.0e+5, stop: 1.0e+8, num: 40, spacing: log}
fixed:
  T: 3600.0
