"""The light selection of a FOLD pattern in a study: only the selected folds are irradiated.

Three panels in a row with two folds (tests/data/fold/two_folds_strip.fold), the first panel
held, the free end pushed up.  Unloaded, nothing holds the chain, so every hinge's moment
vanishes: a fold that was not irradiated springs back to its rest angle θ0 (flat), and an
irradiated fold inside its linear zone keeps θ = (KF θ0 + K* θ*)/(KF + K*) (3.22).
"""

import shutil
from pathlib import Path

import numpy as np
import pytest

from lasmp.studies.origami_cycle import OrigamiCycle
from lasmp import studies
from lasmp.origami import fold, shape_memory_cycle

STRIP = Path(__file__).resolve().parents[1] / "data" / "fold" / "two_folds_strip.fold"

ENTRY = {
    "fold": "strip.fold",
    "materials": {"mu": 2.5e8, "KF": 1.0, "Kstar": 1.0},
    "KB": 10.0,
    "supports": [{"nodes": {"x": 0.0}, "fix": "xyz"}, {"nodes": {"nearest": [0.01, 0.0, 0.0]}, "fix": "z"}],
    "loads": [{"nodes": {"x": "max"}, "force": [0.0, 0.0, 0.1]}],
    "response": {"fold_angle": {"kind": "fold", "nearest": [0.01, 0.005, 0.0]}},
    "light": {"edges": {"kind": "fold", "x": 0.01}},  # the first fold only
    "options": {"initial_step": 0.2},
}


@pytest.fixture
def strip_dir(tmp_path, monkeypatch):
    shutil.copy(STRIP, tmp_path / "strip.fold")
    monkeypatch.chdir(tmp_path)  # a relative FOLD path is relative to the working directory
    return tmp_path


def _study(entry, **extra):
    return studies.plan_study("strip", {"kind": "origami_cycle", "pattern": entry, **extra})


def test_only_the_selected_fold_is_irradiated_and_the_other_springs_back(strip_dir):
    study = _study(ENTRY)
    (job,) = study.jobs
    assert study.dims == {"pattern": ["strip"]}
    ds = studies.run_job(job.spec).isel(cycle=0)
    assert int(ds["status"]) == 0
    setup = fold.from_config(ENTRY, base_dir=strip_dir)
    lit = int(setup.light_folds[0])
    (dark,) = {0, 1} - {lit}
    assert setup.pattern.edges[fold.select_edges(setup.pattern, {"kind": "fold", "x": 0.01})[0]].tolist() == [1, 5]
    np.testing.assert_array_equal(ds["fold_Kstar"].values, np.where(np.arange(2) == lit, 1.0, 0.0))

    theta0 = setup.problem.structure.hinge_rest_angle[:2]
    loaded = ds["fold_angle"].values[ds["phase"].values == 0][-1]
    temporary = ds["fold_angle"].values[-1]
    theta_star = ds["fold_angle_irradiated"].values
    assert np.all(np.abs(loaded - theta0) > 0.1)  # both folds were folded by the load
    assert temporary[dark] == pytest.approx(theta0[dark], abs=1e-6)  # back to its rest angle
    KF, Kstar = 1.0, 1.0
    assert temporary[lit] == pytest.approx((KF * theta0[lit] + Kstar * theta_star[lit]) / (KF + Kstar), abs=1e-6)

    # the job's cycle is the cycle run directly with the one fold lit
    direct = shape_memory_cycle(setup.problem, stages=[{"load_factor": 1.0, "mask": {"folds": [lit]}}])
    np.testing.assert_allclose(ds["nodes_temporary"].values, direct.nodes_temporary, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(ds["response"].values, direct.history["response"].values, rtol=1e-12)


def test_every_fold_lit_by_default_and_stages_take_the_selection(strip_dir):
    entry = {k: v for k, v in ENTRY.items() if k != "light"}
    ds = studies.run_job(_study(entry).jobs[0].spec).isel(cycle=0)
    theta0 = fold.from_config(entry).problem.structure.hinge_rest_angle[:2]
    assert np.all(np.abs(ds["fold_angle"].values[-1] - theta0) > 0.05)  # both keep part of their fold
    np.testing.assert_array_equal(ds["fold_Kstar"].values, [1.0, 1.0])
    # a study's stages without a mask get the selection; a K* sweep applies as for a named pattern
    study = _study(ENTRY, stages=[{"load_factor": 0.5}, {"load_factor": 1.0}], sweep={"Kstar": [0.5, 2.0]})
    assert [c["Kstar"] for c in OrigamiCycle.cycles(study)] == [0.5, 2.0]
    ds = studies.run_job(study.jobs[0].spec).isel(cycle=1)  # one job: the two cycles of one pattern
    lit = int(fold.from_config(ENTRY).light_folds[0])
    # (K* given directly is the saturated network: formed at the first stage, not again at the second)
    assert int(ds["status"]) == 0 and ds["fold_Kstar"].values.tolist() == [2.0 if f == lit else 0.0 for f in (0, 1)]
    assert (ds["phase"].values == 3).any()  # loading between the stages
