# The strip (lasmp.strip, issue 11): a strip stretched by 1.5, irradiated from one face for a
# time T, released. Curvature of the mid-surface and photo-fixed stretch against T (general: the
# light's boundary layer, alpha by (2.5); simple: alpha = 1 through the thickness, a flat strip),
# and the temporary shapes, to scale, of a strip 10 mm long at a few T (Lendlein et al., Nature
# 2005). Parameters not named take the strip's defaults (lasmp.params.vocabulary): H = 1 mm,
# I0 = 1000 W/m^2, sigma0 = 5000 1/m, A = 2e-5 m^2/(W s), mu1 = 1 MPa, mu2 = 5 MPa.
description: Curvature and photo-fixed stretch of the released strip against the irradiation time
kind: strip_shape
model: [general, simple]
shapes:
  length: 0.01                       # original length of the strip drawn [m]
  at: [1.0, 10.0, 50.0, 200.0, 1000.0, 10000.0]   # T of the shapes drawn (nearest in the sweep)
sweep:
  T: {start: 1.0, stop: 1.0e+6, num: 121, spacing: log}
