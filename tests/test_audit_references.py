"""benchmarks/audit_references.py: how a point's outcome against its reference is counted (the audit itself runs by hand)."""

import importlib.util
from pathlib import Path
from types import SimpleNamespace

import pytest

SCRIPT = Path(__file__).resolve().parents[1] / "benchmarks" / "audit_references.py"


@pytest.fixture(scope="module")
def audit_module():
    spec = importlib.util.spec_from_file_location("audit_references", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _refuse():
    raise ValueError("lasmp.reference: the quadrature did not converge")


# (status, the fast value, its estimate, the reference's value or a refusal) → the count it lands in
CASES = [
    ((0, 1.0, 1e-9, lambda: 1.0 + 1e-12), "fine"),
    ((0, 1.0, 1e-12, lambda: 1.0 + 1e-9), "bad"),  # the estimate misses the difference
    ((-5, 1.0, 1e-9, lambda: 1.0 + 1e-10), "status -5, within its estimate"),
    ((-5, 1.0, 1e-12, lambda: 1.0 + 1e-9), "bad"),  # −5 says "could not", but its estimate must still hold
    ((0, 2e-21, 1e-17, lambda: 1e-21), "above rtol, within its estimate"),  # a near-total recovery
    ((0, 1.0, 1e-9, _refuse), "reference refused"),
    ((-2, 1.0, 1e-9, lambda: 1.0), "bad"),  # not converged
]


@pytest.mark.parametrize("outcome, count", CASES)
def test_a_point_is_counted_by_its_status_estimate_and_reference(audit_module, monkeypatch, outcome, count):
    status, value, estimate, exact = outcome

    def make(draw, geometry, rtol):
        return SimpleNamespace(status=status, displacement=value, error=estimate), exact

    monkeypatch.setitem(audit_module.AUDITS, "temporary", (make, ("cylinder",), "displacement"))
    tally, notes = audit_module.audit("temporary", "cylinder", 1, 0, 1e-10)
    assert dict(tally) == {count: 1}
    assert bool(notes) == (count not in ("fine", "status -5, within its estimate"))
