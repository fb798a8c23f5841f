"""The default study's stores are what they were before the plug-in redesign.

tests/data/default_study_v0/ holds the combined stores of `make run` at commit 1c70d75 (before
effects, study kinds and patterns became plug-ins). Each study of the default config is computed
here in-process — planned, its jobs run and written, combined — and compared with its file:
same dimensions, coordinates and attributes (apart from provenance: version, commit, scene
options), and every stored variable to 1e-12 relative (integers exactly; origami paths to their Newton
tolerance, PATH_RTOL, and their Newton iteration counts to 1 %). Variables added since
are allowed; none may be lost.
"""

import json
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

REPO = Path(__file__).resolve().parents[2]
REFERENCE = REPO / "tests" / "data" / "default_study_v0"
PROVENANCE = {"lasmp_version", "git_commit", "scene"}


def _default_studies():
    config = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    sweeps = {p.stem: yaml.safe_load(p.read_text()) for p in sorted((REPO / "config" / "sweeps").glob("*.yaml"))}
    return config, sweeps


def _compute(name: str, tmp_path: Path) -> xr.Dataset:
    """One study of the default config, as the pipeline computes it (plan, jobs, combine)."""
    import lasmp
    from lasmp import studies

    config, sweeps = _default_studies()
    study = studies.plan(config, sweeps)[name]
    return lasmp.open_study(studies.compute(study, tmp_path), lazy=False)  # (checked as a study store)


def _plain(attrs):
    """Attrs with arrays as lists (a file returns [0, 1] as an array)."""
    return {k: np.asarray(v).tolist() for k, v in attrs.items()}


def _expected_attrs(var, attrs):
    """The reference's attrs; where v0 had only a placeholder (``long_name`` = the bare name, as
    ``B_used`` had: B was missing from the old table), the vocabulary's declaration instead."""
    from lasmp.params.vocabulary import attrs_for

    base = var.removesuffix("_used")
    return attrs_for(base) if _plain(attrs) == {"long_name": base} else _plain(attrs)


#: the inflation solver's error estimate (m) is ~1e-16 m at the defaults and its last digits depend on
#: how the points are batched into jobs (the summation order of the quadrature's rows), which the
#: jobs' sizing may change: it is compared to 1e-13 of the radii (3e-15 m), not of itself.  Since
#: Newton's predicted error is reported with a margin (lasmp.inflation.root_search.PREDICTION_MARGIN,
#: its prediction having been 1 % low against the reference) the estimate may be larger than v0's,
#: by at most that factor: it is checked to lie between v0's and the margin times v0's
ESTIMATES = {"error": 1e-13 * 0.03}


#: a sum that cancels where it crosses zero (ΔP = ΔP1 + ΔP2 of a path through the root): its rounding
#: is that of its terms, so it is compared to RTOL of them (the terms themselves to RTOL of
#: their own values).  Near the root ΔP is ~1e-4 of ΔP1: a last-digit change of the quadrature's
#: nodes or of its summation order (a point's sums summed node by node, independent of its batch,
#: since 9ec982e) moved ΔP there by 2e-16 of ΔP1, which is 4e-13 of ΔP.
CANCELLING = {"dP_total": ("dP_original", "dP_second")}


#: relative tolerance of a stored value (against v0's): the last digits of a sum depend on the host — numpy's
#: SIMD loops and OpenBLAS's kernel are chosen for the CPU at run time — and a cancelling integral carries
#: them: on an AMD EPYC host the path's ΔP2 near its zero (−610 Pa among terms of 1e6) moved by 1.01e-13 of
#: itself from v0's, written on another host
RTOL = 1e-12

#: origami paths: each state is Newton's to rtol_force = rtol_displacement = 1e-9 (the study's defaults),
#: so a change in the last digits of the arithmetic (the host, as above) moves it by up to that tolerance —
#: 7e-10 of the largest displacement measured on the EPYC host; compared to 10 times it of each
#: variable's largest magnitude over the path (the increments and statuses exactly, the iterations to 1 %)
PATH_RTOL = 1e-8
PATH_STUDIES = ("origami", "origami_Kstar")


def _equal_values(name, new, old, ref=None):
    a, b = np.asarray(new.values), np.asarray(old.values)
    assert a.shape == b.shape, name
    if b.dtype.kind == "f":
        study, var = name.split(": ")[0], name.split(": ")[-1]
        if study in PATH_STUDIES:
            scale = np.nanmax(np.abs(b), initial=0.0)
            np.testing.assert_allclose(a, b, rtol=0.0, atol=PATH_RTOL * scale, equal_nan=True, err_msg=name)
            return
        atol = ESTIMATES.get(var, 0.0)
        if var in CANCELLING and ref is not None:
            scale = sum(np.abs(np.asarray(ref[t].values)) for t in CANCELLING[var])
            worst = np.max(np.abs(a - b) / np.maximum(scale, np.abs(b)))
            assert worst <= RTOL, f"{name}: {worst:.2e} of its terms"
            return
        if var in ESTIMATES:
            from lasmp.inflation.root_search import PREDICTION_MARGIN

            assert np.array_equal(np.isnan(a), np.isnan(b)), name
            a, b = a[~np.isnan(b)], b[~np.isnan(b)]
            assert np.all(a >= b * (1 - RTOL) - atol), f"{name}: smaller than v0's"
            assert np.all(a <= PREDICTION_MARGIN * b * (1 + RTOL) + atol), f"{name}: more than the margin above v0's"
            return
        np.testing.assert_allclose(a, b, rtol=RTOL, atol=atol, equal_nan=True, err_msg=name)
    elif name.split(": ")[0] in PATH_STUDIES and "iterations" in name.split(": ")[-1]:
        # a residual that lands on the other side of the tolerance in its last digits takes one Newton
        # iteration more or less (one of a cycle's 199 on the EPYC host): to 1 % of the count
        np.testing.assert_allclose(a, b, rtol=0.01, atol=1, err_msg=name)
    else:
        np.testing.assert_array_equal(a, b, err_msg=name)


@pytest.mark.parametrize("name", sorted(p.stem for p in REFERENCE.glob("*.h5")))
def test_store_is_unchanged(name, tmp_path):
    with xr.open_dataset(REFERENCE / f"{name}.h5", engine="h5netcdf") as ref:
        ref = ref.load()
    new = _compute(name, tmp_path)
    assert dict(new.sizes) == dict(ref.sizes)
    for var in ref.variables:
        assert var in new.variables, f"{name}: {var!r} is missing"
        assert new[var].dims == ref[var].dims, f"{name}: dims of {var!r}"
        _equal_values(f"{name}: {var}", new[var], ref[var], ref)
        assert _plain(new[var].attrs) == _expected_attrs(var, ref[var].attrs), f"{name}: attrs of {var!r}"
    assert set(ref.coords) <= set(new.coords)
    kept = {k: v for k, v in ref.attrs.items() if k not in PROVENANCE}
    assert {k: new.attrs[k] for k in kept} == kept
    assert json.loads(new.attrs["config"]) == json.loads(ref.attrs["config"])
