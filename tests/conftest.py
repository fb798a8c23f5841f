"""Shared test set-up: every figure a test draws is closed after it (pyplot keeps them open, and
more than 20 open figures in one process is a warning and a memory cost); ``heavy_imports``, which
modules a piece of code imports in a fresh interpreter."""

import ast
import subprocess
import sys

import pytest

#: what planning and a job's start must not import unless they need it
HEAVY = ("scipy", "xarray", "matplotlib", "mpmath")


@pytest.fixture
def heavy_imports():
    """``run(code, modules=HEAVY, cwd=None, args=())``: run ``code`` in a fresh interpreter and return the
    sorted list of ``modules`` it left in ``sys.modules`` (the code must succeed)."""
    def run(code, modules=HEAVY, cwd=None, args=()):
        probe = f"{code}\nimport sys\nprint(sorted(m for m in {tuple(modules)!r} if m in sys.modules))"
        out = subprocess.run([sys.executable, "-c", probe, *map(str, args)], cwd=cwd, capture_output=True, text=True,
                             timeout=120)
        assert out.returncode == 0, out.stderr[-2000:]
        return ast.literal_eval(out.stdout.strip().splitlines()[-1])  # (the list the probe printed)

    return run


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    import sys

    if "matplotlib.pyplot" in sys.modules:  # (a test that drew nothing imports no matplotlib)
        sys.modules["matplotlib.pyplot"].close("all")


def pytest_collection_modifyitems(items):
    """The end-to-end workflow modules (tests/workflow/) first. `make test` gives each pytest-xdist worker a
    module at a time in collection order (--dist loadscope); collected last, as pytest would, the longest
    modules (whole pipeline runs, 1-4 min each on a slow host) ran last and one worker finished a minute or
    more after the other. The order within a module is kept (its tests may build on one another)."""
    items.sort(key=lambda item: item.path.parent.name != "workflow")  # (a stable sort)
