# The temporary shape of each origami pattern against the irradiation time T: K* (and the
# bars' second network where the scene makes them light-reactive) from the light's dose,
# K* = K2 * alpha_b with alpha from the closed form (2.5) attenuated through the hinge
# thickness t_hinge (Beer-Lambert, sigma0); K2 = the pattern's K* of Table 4.1, the value
# of a fully formed network.  Parameters not named here take their defaults (lasmp.params.
# vocabulary: I0 = 1000 W/m^2, t_hinge = 0.5 mm, sigma0 = 5000 1/m, A = 2e-5 m^2/(W s)).
description: Temporary shape against the irradiation time, K* made by the light
kind: origami_cycle
patterns: [bird, beelze, beelze_n, kresling]
sweep:
  T: {start: 1.0, stop: 1.0e+5, num: 11, spacing: log}
