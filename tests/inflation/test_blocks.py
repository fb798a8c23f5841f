"""Blocked calls give the unblocked results bit for bit, and a point's result does not depend on its batch.

The public functions work through a large call BLOCK points at a time (lasmp.inflation.blocks);
here BLOCK is set small so that a few hundred points make many blocks (of uneven composition),
and compared with one batch of every point (BLOCK larger than the call).  Independence of the
batch is checked directly too: a random subset, a permutation and single points, each solved in a
call of its own, against the same points of the whole call — every per-point array exactly.
"""

import numpy as np
import pytest

from lasmp.inflation import (
    alpha_profile,
    blocks,
    pressure_difference,
    recovered_radius_result,
    root_search,
    temporary_radius_result,
)
from lasmp.params.inflation import defaults

FIELDS = ("x", "displacement", "status", "error", "nfev", "neval", "nit")


def box(geometry, size=240, seed=7):
    """Points over the issue's box (10 % without attenuation), as flat parameter arrays."""
    rng = np.random.default_rng(seed)
    Ri = defaults(geometry)["Ri"]
    return dict(
        T=10 ** rng.uniform(-3, 8, size),
        sigma0=np.where(rng.uniform(size=size) < 0.1, 0.0, 10 ** rng.uniform(0, 7, size)),
        Rbar_i=Ri * (1 + rng.uniform(0, 1, size) * (9 if geometry == "cylinder" else 4)),
        Ro=Ri * rng.uniform(1.001, 5, size),
        mu2=10 ** rng.uniform(3, 9, size),
    )


def assert_same(a, b, index=slice(None)):
    for name in FIELDS:
        np.testing.assert_array_equal(getattr(a, name), np.asarray(getattr(b, name))[index], err_msg=name)


def blocked_and_not(monkeypatch, fn, *args, block=23, **kw):
    monkeypatch.setattr(blocks, "BLOCK", 10**9)
    whole = fn(*args, **kw)
    monkeypatch.setattr(blocks, "BLOCK", block)
    return fn(*args, **kw), whole


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
@pytest.mark.parametrize("newton", [12, 1])  # 1: every point is finished by find_root
def test_blocked_temporary_radius_is_bit_identical(geometry, newton, monkeypatch):
    monkeypatch.setattr(root_search, "NEWTON_MAXITER", newton)
    blocked, whole = blocked_and_not(monkeypatch, temporary_radius_result, geometry, **box(geometry))
    assert np.all(whole.status == 0)
    assert_same(blocked, whole)


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
@pytest.mark.parametrize("newton", [12, 1])
def test_a_points_result_does_not_depend_on_its_batch(geometry, newton, monkeypatch):
    monkeypatch.setattr(root_search, "NEWTON_MAXITER", newton)
    p = box(geometry)
    whole = temporary_radius_result(geometry, **p)
    rng = np.random.default_rng(11)
    for index in (rng.choice(p["T"].size, 37, replace=False), rng.permutation(p["T"].size)):
        assert_same(temporary_radius_result(geometry, **{n: v[index] for n, v in p.items()}), whole, index)
    for i in rng.choice(p["T"].size, 4, replace=False):  # alone
        assert_same(temporary_radius_result(geometry, **{n: v[i] for n, v in p.items()}), whole, i)


def test_blocked_sweep_keeps_its_shape(monkeypatch):
    """A 2-d sweep (T down, σ0 across) split into blocks that cut through its rows."""
    kw = dict(T=np.logspace(-2, 6, 9)[:, None], sigma0=np.logspace(2, 6, 13)[None, :])
    blocked, whole = blocked_and_not(monkeypatch, temporary_radius_result, "ball", block=10, **kw)
    assert blocked.x.shape == (9, 13) and blocked.scene == whole.scene
    assert_same(blocked, whole)
    np.testing.assert_array_equal(blocked.success, whole.success)


def test_blocked_programs_and_nodes(monkeypatch):
    program = [{"Rbar_i": 0.06, "T": np.logspace(0, 4, 7)[:, None]}, {"Rbar_i": np.linspace(0.07, 0.09, 5)}]
    blocked, whole = blocked_and_not(monkeypatch, temporary_radius_result, "cylinder", block=6, program=program)
    assert blocked.x.shape == (7, 5)
    assert_same(blocked, whole)
    blocked, whole = blocked_and_not(monkeypatch, temporary_radius_result, "ball", block=6, nodes=9,
                                     T=np.logspace(0, 4, 20))
    assert_same(blocked, whole)


def test_blocked_pressure_and_alpha(monkeypatch):
    ri = np.linspace(0.031, 0.089, 30)[:, None]
    T = np.logspace(0, 5, 4)
    for network in ("total", "second"):
        blocked, whole = blocked_and_not(monkeypatch, pressure_difference, "cylinder", ri, network=network, T=T)
        assert blocked.shape == (30, 4)
        np.testing.assert_array_equal(blocked, whole)
    depth = np.linspace(0, 1, 50)[:, None]
    blocked, whole = blocked_and_not(monkeypatch, alpha_profile, "ball", depth, T=T)
    np.testing.assert_array_equal(blocked, whole)


def test_blocked_recovery(monkeypatch):
    kw = dict(T_recovery=np.logspace(0, 5, 11)[:, None], T=np.logspace(1, 4, 5)[None, :])
    blocked, whole = blocked_and_not(monkeypatch, recovered_radius_result, "cylinder", block=9, **kw)
    assert blocked.x.shape == (11, 5)
    assert_same(blocked, whole)
    assert_same(blocked.temporary, whole.temporary)
    np.testing.assert_array_equal(blocked.fixity, whole.fixity)
    np.testing.assert_array_equal(blocked.recovery, whole.recovery)


def test_blocked_call_reports_a_bad_value_as_the_unblocked_one(monkeypatch):
    T = np.logspace(0, 4, 50)
    T[37] = -1.0
    messages = []
    for block in (10**9, 7):
        monkeypatch.setattr(blocks, "BLOCK", block)
        with pytest.raises(ValueError) as error:
            temporary_radius_result("ball", T=T, sigma0=np.full(50, 1e4))
        messages.append(str(error.value))
    assert messages[0] == messages[1] and "'T'" in messages[0]


@pytest.mark.parametrize("function", ["temporary", "recovered"])
@pytest.mark.parametrize("program", [
    lambda T: [{"T": T}, {"T": 1.0}],
    lambda T: [{"T": T}],  # (one stage: solved as the plain call, still named as a stage)
])
def test_a_blocked_call_names_a_bad_stage_value_with_the_users_index(monkeypatch, function, program):
    """The stages are checked before the first block, on the arrays as given: the index is the user's
    (a block's own index, 37 − 35 = 2, was reported, after solving the blocks before it)."""
    T = np.full(50, 600.0)
    T[37] = -1.0
    call = (lambda **k: temporary_radius_result("ball", **k)) if function == "temporary" else \
        (lambda **k: recovered_radius_result("ball", T_recovery=1.0, **k))
    messages = []
    for block in (10**9, 7):
        monkeypatch.setattr(blocks, "BLOCK", block)
        with pytest.raises(ValueError) as error:
            call(program=program(T))
        messages.append(str(error.value))
    assert messages[0] == messages[1]
    assert messages[0].startswith("program stage 1: parameter 'T' = -1 s (at index (37,))")


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
@pytest.mark.parametrize("maxiter", [None, 2])  # 2: Newton stops early, many points are left unconverged
def test_blocks_of_seven_broadcast_and_unconverged(geometry, maxiter, monkeypatch):
    """Block size 7 against one block, on broadcasting inputs (T down, σ0 and R̄i across)."""
    kw = dict(T=np.logspace(-2, 6, 9)[:, None], sigma0=np.logspace(2, 6, 13)[None, :],
              Rbar_i=defaults(geometry)["Ri"] * np.linspace(1.1, 3.0, 13)[None, :], maxiter=maxiter)
    blocked, whole = blocked_and_not(monkeypatch, temporary_radius_result, geometry, block=7, **kw)
    assert blocked.x.shape == (9, 13)
    if maxiter is not None:
        assert np.any(whole.status != 0)
    assert_same(blocked, whole)
