"""Shared fixtures of the strip's tests."""

import numpy as np
import pytest

#: the strip of lasmp's defaults (SI units)
DEFAULT_STRIP = dict(stretch=1.5, H=1e-3, I0=1000.0, sigma0=5000.0, A=2e-5, T=600.0, mu1=1e6, mu2=5e6)


@pytest.fixture
def default_rule():
    """The solver's rule (layer panels, rtol 1e-10) for the default strip, and its flat start e."""
    from lasmp.strip import quadrature
    from lasmp.strip.newton import Rule
    from lasmp.strip.problem import set_up

    prob = set_up(DEFAULT_STRIP)
    idx = np.arange(1)
    rule = Rule.build(prob, idx, prob.breakpoints(idx, 1e-10), quadrature.nodes_for_rtol(1e-10))
    return rule, rule.flat(mean=True)
