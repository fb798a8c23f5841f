"""lasmp.bench: the work-precision bookkeeping (timing and error are data)."""

import numpy as np
import pytest

from lasmp import bench


def test_relative_error_scalar_and_array():
    assert bench.relative_error(1.0 + 1e-6, 1.0) == pytest.approx(1e-6, rel=1e-9, abs=0)
    ref = np.array([[0.0, 2.0], [4.0, -1.0]])
    val = ref + np.array([[0.0, 0.0], [0.0, 0.04]])
    assert bench.relative_error(val, ref) == pytest.approx(0.01)
    assert bench.relative_error(0.5, 0.0) == 0.5  # zero reference: absolute error


def test_time_call_counts_warmup_and_repeats():
    calls = []
    out, t = bench.time_call(lambda: calls.append(1) or len(calls), repeats=3, warmup=2)
    assert len(calls) == 5 and out == 5 and t >= 0.0
    with pytest.raises(ValueError, match="repeats"):
        bench.time_call(lambda: None, repeats=0)


def test_work_precision_keeps_failures_as_nan_with_status():
    # a method whose error is exactly its tolerance, one that fails to converge
    # at loose tolerances, and one that raises
    methods = {
        "exact_tol": lambda tol: (np.pi * (1 + tol), 0),
        "nonconverged": lambda tol: (np.pi, 0 if tol < 1e-3 else 3),
        "raises": lambda tol: (_ for _ in ()).throw(RuntimeError("boom")),
    }
    tols = [1e-2, 1e-4, 1e-6]
    # `method` and `tolerance` are also keywords of .sel(), so select them with a dict
    ds = bench.work_precision("pi", methods, tols, np.pi, repeats=2, warmup=0)
    assert ds.sizes == {"problem": 1, "method": 3, "tolerance": 3}
    assert ds["time"].attrs["units"] == "s"
    np.testing.assert_allclose(ds["error"].sel({"problem": "pi", "method": "exact_tol"}), tols, rtol=1e-9)
    nc = ds.sel({"problem": "pi", "method": "nonconverged"})
    assert int(nc["status"].sel({"tolerance": 1e-2})) == 3 and np.isnan(float(nc["error"].sel({"tolerance": 1e-2})))
    assert float(nc["error"].sel({"tolerance": 1e-4})) == 0.0
    r = ds.sel({"problem": "pi", "method": "raises"})
    assert np.all(r["status"] == bench.STATUS_EXCEPTION) and np.all(np.isnan(r["error"]))
    assert "boom" in str(r["message"].values[0])


def test_quick_option_reads_the_command_line_only_when_run(monkeypatch, capsys):
    """``bench_pipeline.py --help`` started a full pipeline run: the scripts looked for '--quick' in sys.argv and
    took anything else for nothing."""
    import sys

    from lasmp.bench import quick_option

    monkeypatch.setattr(sys, "argv", ["bench_x.py", "--quick"])
    assert quick_option("doc", "__main__") is True
    assert quick_option("doc", "bench_x") is False  # imported, not run: no command line
    monkeypatch.setattr(sys, "argv", ["bench_x.py", "--quik"])
    with pytest.raises(SystemExit):
        quick_option("doc", "__main__")
    monkeypatch.setattr(sys, "argv", ["bench_x.py", "--help"])
    with pytest.raises(SystemExit) as info:
        quick_option("The benchmark's docstring.", "__main__")
    assert info.value.code == 0 and "The benchmark's docstring." in capsys.readouterr().out
