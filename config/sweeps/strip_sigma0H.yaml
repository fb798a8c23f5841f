# The strip (lasmp.strip, issue 11) against the optical thickness sigma0 H: extinction swept for
# three thicknesses. The shape depends on sigma0 H alone (curvature x H and the stretch of the
# three thicknesses fall on one curve): flat and uniformly fixed where the light passes through
# (sigma0 H << 1), curled most where the boundary layer spans the thickness, nearly flat and
# hardly fixed where it is a thin skin (sigma0 H >> 1).
description: Curvature and photo-fixed stretch of the released strip against the optical thickness
kind: strip_shape
model: general
sweep:
  sigma0: {start: 10.0, stop: 1.0e+6, num: 121, spacing: log}
  H: [5.0e-4, 1.0e-3, 2.0e-3]
