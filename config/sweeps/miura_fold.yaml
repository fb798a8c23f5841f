# Bring your own crease pattern: a Miura-ori sheet read from a FOLD file (made by
# tools/miura_fold.py, independently of lasmp's pattern code), its supports, loads, response
# and light chosen by selectors. The path is relative to the working directory (the folder
# with config/, where snakemake runs). Editing the file reruns its cycles (the jobs carry
# its SHA-256). Results: results/miura_fold.h5, the figure results/figures/miura_fold.png|svg,
# its animation results/figures/miura_fold.gif and the cycle as FOLD with one frame per
# step, results/miura_fold/fold/miura-default.fold (opens in Origami Simulator, Rabbit Ear).
description: A Miura-ori sheet from a FOLD file, only its mountain folds lit
kind: origami_cycle
pattern:
  fold: config/patterns/miura.fold       # frame_unit mm: coordinates below in metres
  name: miura
  scheme: N5B8
  KB: 10.0                               # N: panels ten times stiffer in bending than the folds
  materials: {mu: 2.5e+8, KF: 1.0, Kstar: 1.0}
  supports:
    - {nodes: {z: min}, fix: z}          # the sheet lies on a table (the valley rows)
    - {nodes: {nearest: [0, 0, 0]}, fix: xy}
    - {nodes: {x: max, z: min, nearest: [1, 0, 0]}, fix: y}
  loads:                                 # in-plane compression along x, N on each node
    - {nodes: {x: min}, force: [3.0, 0, 0]}
    - {nodes: {x: max}, force: [-3.0, 0, 0]}
  response:
    relative_height: {top: {z: max}, bottom: {z: min}}
  light: {edges: {assignment: M}}        # only the mountain folds are light-reactive
  options: {initial_step: 0.1}
