"""The README's library examples (its ``>>>`` blocks) run and print what they say."""

import contextlib
import doctest
import io
import re
from pathlib import Path

import pytest

README = Path(__file__).resolve().parents[1] / "README.md"
CONFIG = README.parent / "config" / "config.yaml"


def test_readme_examples():
    result = doctest.testfile(str(README), module_relative=False, optionflags=doctest.ELLIPSIS,
                              verbose=False, report=True)
    assert result.attempted >= 15  # the examples were found
    assert result.failed == 0


def test_querying_results_example(tmp_path, monkeypatch):
    """The "Querying results" block runs on a store of the default study's ``ri_vs_T`` (its T sweep cut
    to 5 values) and prints what it reads: the units (m, s), Ri's default 0.03 m, the study's config and
    the T nearest 600 s (1000 s of 1, 31.6, 1000, … s); the one-call ``.sel`` its comment warns of raises
    the TypeError it names."""
    import yaml

    from lasmp import open_study, studies

    block = re.search(r"## Querying results.*?```python\n(.*?)```", README.read_text(), re.S).group(1)
    cfg = yaml.safe_load(CONFIG.read_text())["studies"]["ri_vs_T"]
    cfg["sweep"]["T"]["num"] = 5
    studies.compute(studies.plan_study("ri_vs_T", cfg), tmp_path)  # tmp_path/results/ri_vs_T.h5
    monkeypatch.chdir(tmp_path)
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(block, "README.md: Querying results", "exec"), {})
    lines = out.getvalue().splitlines()
    assert "m s 0.03" in lines
    assert any(line.startswith("{'geometry': ['cylinder', 'ball'], 'kind': 'temporary_radius'") for line in lines)
    ri, T = lines[-1].split()
    assert float(T) == 1000.0 and 0.03 < float(ri) < 0.06  # between Ri and R̄i = 2 Ri of the ball
    ri_T = open_study("ri_vs_T")["ri_temp"]
    with pytest.raises(TypeError):
        ri_T.sel(geometry="ball", model="general", T=600.0, method="nearest")
