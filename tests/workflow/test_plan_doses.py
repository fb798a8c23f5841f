"""Planning checks the photo-doses of each study's grid, as its jobs would check them.

A study with ``T`` or ``T_recovery`` = 1e300 planned, and every job then failed on its dose
(lasmp.photochem.check_doses: at most MAX_DOSE = 1e100).  Now planning runs the solvers' own
pre-solve checks at the corners of the swept grid (the doses are monotonic in each parameter),
naming the study file, the study, the corner and the parameters.
"""

import glob
from pathlib import Path

import pytest
import yaml

from lasmp.photochem import MAX_DOSE
from lasmp.pipeline import load_run

ROOT = Path(__file__).resolve().parents[2]
LIMIT = r"at most 1e\+100 is allowed"


def plan(study, name="x"):
    return load_run({"studies": {}}, {name: (f"config/sweeps/{name}.yaml", study)})


@pytest.mark.parametrize("study, match", [
    ({"kind": "temporary_radius", "geometry": "ball", "sweep": {"T": [10.0, 1e300]}},
     r"study 'x', ball, model 'general': at the swept grid's corner T = 1e\+300: the photo-dose .* of the "
     rf"closed_form law is 8.84e\+297 \(A = 2e-05, T = 1e\+300, power = 20, Rbar_i = 0.06\): {LIMIT}"),
    ({"kind": "temporary_radius", "geometry": "cylinder", "sweep": {"power": [10.0, 1e300]}},
     rf"study 'x', cylinder, model 'general': at the swept grid's corner power = 1e\+300: .*power = 1e\+300.*{LIMIT}"),
    ({"kind": "pressure_map", "geometry": "ball", "sweep": {"ri": [0.03, 0.05], "T": [10.0, 1e300]}},
     rf"study 'x', ball, model 'general': at the swept grid's corner T = 1e\+300: .*T = 1e\+300.*{LIMIT}"),
    ({"kind": "alpha_profile", "geometry": "ball", "sweep": {"depth": [0.0, 0.5]}, "fixed": {"T": 1e300}},
     rf"study 'x', ball, model 'general': the photo-dose .*T = 1e\+300.*{LIMIT}"),
    ({"kind": "shape_memory_cycle", "geometry": "ball", "sweep": {"T_recovery": [10.0, 1e300]}},
     r"study 'x', ball, model 'general': at the swept grid's corner T_recovery = 1e\+300: the photo-dose .* of the "
     rf"recovery light is 3.54e\+298 \(B = 2e-05, T_recovery = 1e\+300, power_recovery = 20, Ri = 0.03\): {LIMIT}"),
    ({"kind": "shape_memory_cycle", "geometry": "cylinder", "sweep": {"T": [10.0, 1e300]},
      "program": [{"Rbar_i": 0.09, "T": 600.0}, {"Rbar_i": 0.06, "T": "T"}]},
     rf"study 'x', cylinder, model 'general': at the swept grid's corner T = 1e\+300: .*T = 1e\+300.*{LIMIT}"),
    ({"kind": "strip_shape", "sweep": {"T": [10.0, 1e300]}},
     r"study 'x', strip, model 'general': at the swept grid's corner T = 1e\+300: the photo-dose .* of the "
     rf"closed_form law is 2e\+298 \(A = 2e-05, T = 1e\+300, I0 = 1000\): {LIMIT}"),
    ({"kind": "strip_cycle", "sweep": {"T_recovery": [10.0, 1e300]}},
     r"study 'x', strip, model 'general': at the swept grid's corner T_recovery = 1e\+300: the photo-dose .* of "
     rf"the recovery light is 2e\+298 \(B = 2e-05, T_recovery = 1e\+300, I0_recovery = 1000\): {LIMIT}"),
    ({"kind": "strip_cycle", "sweep": {"I0": [10.0, 1e300]}, "program": [{"stretch": 1.5, "T": 600.0}]},
     rf"study 'x', strip, model 'general': at the swept grid's corner I0 = 1e\+300: .*I0 = 1e\+300.*{LIMIT}"),
    ({"kind": "origami_cycle", "patterns": ["bird"], "sweep": {"T": [10.0, 1e300]}},
     r"study 'x': at the swept grid's corner T = 1e\+300: the photo-dose .* of the light \(closed_form law\) is "
     rf"2e\+298 \(A = 2e-05, T = 1e\+300, I0 = 1000\): {LIMIT}"),
    ({"kind": "origami_cycle", "patterns": ["bird"], "sweep": {"I0": [1.0, 1e300]}, "fixed": {"T": 1e10}},
     rf"study 'x': at the swept grid's corner I0 = 1e\+300: .*I0 = 1e\+300.*{LIMIT}"),
])
def test_a_study_whose_grid_has_an_absurd_dose_is_refused_when_planned(study, match):
    with pytest.raises(ValueError, match=r"^config/sweeps/x.yaml: " + match):
        plan(study)


def test_the_corner_named_is_the_one_that_fails():
    # two swept parameters: the corners (T, sigma0) in grid order, the first with T = 1e300 named
    study = {"kind": "temporary_radius", "geometry": "ball",
             "sweep": {"T": [1.0, 10.0, 1e300], "sigma0": [100.0, 1000.0]}}
    with pytest.raises(ValueError, match=r"at the swept grid's corner T = 1e\+300, sigma0 = 100: the photo-dose"):
        plan(study)


def test_a_dose_at_the_limit_itself_plans():
    # A T I0 = 1 · 1e100 · 1 = MAX_DOSE exactly on the strip's lit face: allowed, as the solver allows it
    assert 1.0 * 1e100 * 1.0 == MAX_DOSE
    study = {"kind": "strip_shape", "fixed": {"A": 1.0, "I0": 1.0}, "sweep": {"T": [1.0, 1e100]}}
    assert len(plan(study).studies["x"].jobs) == 1
    origami = {"kind": "origami_cycle", "patterns": ["bird"], "fixed": {"A": 1.0, "I0": 1.0}, "sweep": {"T": [1e100]}}
    assert len(plan(origami).studies["x"].jobs) == 1


def test_the_recovery_of_origami_may_cleave_for_ever():
    # the cycle takes T_recovery up to inf (complete cleavage, no dose check there): planning refuses nothing either
    study = {"kind": "origami_cycle", "patterns": ["bird"], "sweep": {"T_recovery": [10.0, 1e300]}}
    assert len(plan(study).studies["x"].jobs) == 1


def test_the_default_config_and_every_sweep_file_still_plan(monkeypatch):
    monkeypatch.chdir(ROOT)
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    run = load_run(cfg)
    for path in sorted(glob.glob(str(ROOT / "config" / "sweeps" / "*.yaml"))):
        assert Path(path).stem in run.studies, path
    assert all(study.jobs for study in run.studies.values())


def test_planning_with_the_dose_checks_imports_no_solver_or_plotting(heavy_imports):
    studies = {
        "t": {"kind": "temporary_radius", "geometry": ["cylinder", "ball"], "sweep": {"T": [1.0, 1e4]}},
        "c": {"kind": "shape_memory_cycle", "geometry": "ball", "sweep": {"T_recovery": [1.0, 1e4]}},
        "s": {"kind": "strip_cycle", "sweep": {"T": [1.0, 1e4]}},
        "o": {"kind": "origami_cycle", "patterns": ["bird"], "sweep": {"T": [1.0, 1e4]}},
    }
    code = ("from lasmp.pipeline import load_run\n"
            f"run = load_run({{'studies': {studies!r}}}); assert set('tcso') <= set(run.studies)")
    assert heavy_imports(code, cwd=ROOT) == []
