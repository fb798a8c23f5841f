"""Shared test set-up: every figure a test draws is closed after it (pyplot keeps them open, and
more than 20 open figures in one process is a warning and a memory cost)."""

import pytest


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    import sys

    if "matplotlib.pyplot" in sys.modules:  # (a test that drew nothing imports no matplotlib)
        sys.modules["matplotlib.pyplot"].close("all")
