"""The status table (lasmp.status) against what it must agree with: scipy's root-search codes, the
README's table, and the warnings of :func:`lasmp.status.usable` (index, count and caller of each)."""

import dataclasses
import re
import types
import warnings
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize.elementwise import find_root

from lasmp import status
from lasmp.inflation import temporary_radius

README = Path(__file__).resolve().parents[1] / "README.md"


def test_inflation_codes_are_scipy_find_roots():
    """−1, −2, −3 are "as scipy.optimize.elementwise.find_root": scipy's own statuses for an invalid
    bracket (x² + 1 has no sign change on [0, 1]), one iteration only, and a NaN inside the bracket."""
    assert find_root(lambda x: x * x + 1.0, (0.0, 1.0)).status == status.code("inflation", "invalid_bracket")
    assert find_root(lambda x: x - 0.3, (0.0, 1.0), maxiter=1).status == status.code("inflation", "max_iterations")
    assert (find_root(lambda x: np.where(x > 0.2, np.nan, x - 0.5), (0.0, 1.0)).status
            == status.code("inflation", "non_finite_value"))


def test_the_table_has_the_readmes_codes():
    """The codes of the README's table (its rows "| −1, −2, −3 | … |", with U+2212 minus signs) are
    the table's, each once; the work-precision ones by their meaning there."""
    text = README.read_text(encoding="utf-8")
    table = text[text.index("Status codes (one table"):].split("\n\n")[1]
    rows = [line.split("|")[1:4] for line in table.splitlines()[2:]]
    codes = {int(c.replace("−", "-")) for cell, _, _ in rows for c in re.split(r",\s*", cell.strip())}
    assert codes == {0, -1, -2, -3, -5, 1, 2, 3, 4, -100, -200}  # (what the README lists, read by eye)
    assert set(status.STATUS) == codes and len(status.STATUS) == len(status._TABLE)
    meaning = {cell.strip(): what.strip() for cell, _, what in rows}
    assert meaning["−100"] == status.describe(status.code("work_precision", "exception"))
    assert meaning["−200"].startswith(status.describe(status.code("work_precision", "not_measured")))
    assert status.code("inflation", "quadrature_error") == status.INACCURATE == -5
    with pytest.raises(dataclasses.FrozenInstanceError):  # one table for every store: not to be altered
        status.STATUS[0].code = 1


def test_describe_gives_the_tables_message_or_says_unknown():
    assert status.describe(-1) == "invalid bracket: ΔP does not change sign on [Ri, R̄i]"
    assert status.describe(np.int64(2)) == "tangent stiffness singular (factorisation failed)"
    assert status.describe(7) == "unknown status 7" and status.describe(-4) == "unknown status -4"


def _api(res):  # a caller's function, as temporary_radius → converged_or_nan → usable
    return _converged_or_nan(res)


def _converged_or_nan(res):
    return status.usable(res, "api", "api_result", status.messages("inflation"))


def test_usable_names_the_first_point_and_counts_each_kind():
    """Statuses 0, −5, −2, −5, −3: points 0, 1, 3 kept; two less accurate (first at 1), two failed
    (first at 2, status −2); both warnings are the caller's of the caller's function (stacklevel)."""
    codes = np.array([0, -5, -2, -5, -3])
    res = types.SimpleNamespace(status=codes, success=codes == 0)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        ok = _api(res)
    assert ok.tolist() == [True, True, False, True, False]
    rough, failed = (str(w.message) for w in caught)
    assert rough.startswith("api: 2 point(s) are less accurate than rtol asks (first at index (1,), status -5:")
    assert failed.startswith("api: 2 point(s) did not converge and are NaN (first at index (2,), status -2: "
                             "maximum number of iterations reached)")
    assert [w.filename for w in caught] == [__file__, __file__]


def test_the_warning_of_a_failed_point_is_the_users_line():
    with pytest.warns(RuntimeWarning, match=r"temporary_radius: 1 point\(s\) did not converge") as caught:
        r = temporary_radius("cylinder", T=[600.0], maxiter=1)
    assert np.isnan(r).all() and caught[0].filename == __file__
