# The strip's shape-memory cycle (lasmp.strip, issue 11): a strip stretched by 1.5, irradiated
# from its front face for T = 600 s and released (temporary shape), then irradiated through the
# same face with cleaving light for T_recovery (B = A, sigma0_recovery = sigma0, I0_recovery = I0):
# it uncurls, curls the other way (the light takes the lit face's network first) and tends to the
# original flat strip. Curvature and stretch over the cycle, fixity and recovery against
# T_recovery, and the strip drawn before and after recovery, to scale (general: the light's
# boundary layer; simple: alpha = 1 through the thickness, released flat). Other parameters take
# the strip's defaults (lasmp.params.vocabulary).
description: The strip's shape-memory cycle, recovered by cleaving light through the lit face
kind: strip_cycle
model: [general, simple]
face: front
shapes:
  length: 0.01                       # original length of the strip drawn [m]
  at: [10.0, 100.0, 1000.0, 10000.0]  # T_recovery of the shapes drawn (nearest in the sweep)
sweep:
  T_recovery: {start: 1.0, stop: 1.0e+5, num: 41, spacing: log}
