"""The Miura-ori pattern: rigid-foldable geometry, its closed form, and a full cycle."""

import numpy as np
import pytest

from lasmp.origami import check_supports, check_tangent, patterns, shape_memory_cycle
from lasmp.origami.patterns import PATTERNS
from lasmp.origami.patterns.miura import miura_cell


def corner_angle(x, p, q, r):
    """Angle at node q between q→p and q→r (rad)."""
    u, v = x[p] - x[q], x[r] - x[q]
    return np.arctan2(np.linalg.norm(np.cross(u, v)), np.dot(u, v))


@pytest.mark.parametrize("m, n, a, b, alpha, theta", [(3, 3, 0.02, 0.02, 60.0, 30.0), (2, 4, 0.03, 0.015, 45.0, 70.0),
                                                     (1, 1, 0.01, 0.02, 75.0, 5.0)])
def test_the_sheet_is_rigid_folded_miura_ori(m, n, a, b, alpha, theta):
    p = patterns.miura(m, n, a=a, b=b, sector_angle=alpha, fold_angle=theta)
    x = p.nodes
    al, th = np.radians(alpha), np.radians(theta)
    assert x.shape == ((2 * m + 1) * (2 * n + 1), 3) and len(p.panels) == 4 * m * n
    for panel in p.panels:
        q = x[list(panel)]
        # planar parallelogram with sides b (along i) and a (along j) ...
        assert abs(np.dot(np.cross(q[1] - q[0], q[3] - q[0]), q[2] - q[0])) <= 1e-15 * a * b * max(a, b)
        np.testing.assert_allclose(q[1] - q[0], q[2] - q[3], atol=1e-16)
        assert np.linalg.norm(q[1] - q[0]) == pytest.approx(b, rel=1e-14, abs=0)
        assert np.linalg.norm(q[3] - q[0]) == pytest.approx(a, rel=1e-14, abs=0)
        # ... with the sector angle α at two corners, and the fold angle θ to the xy-plane
        angles = sorted(corner_angle(q, (k - 1) % 4, k, (k + 1) % 4) for k in range(4))
        np.testing.assert_allclose(angles, [al, al, np.pi - al, np.pi - al], rtol=1e-12)
        normal = np.cross(q[1] - q[0], q[3] - q[0])
        assert np.arccos(abs(normal[2]) / np.linalg.norm(normal)) == pytest.approx(th, rel=1e-12, abs=0)
    # the closed form: projected dimensions from (a, b, α, θ)
    S, L, H, V = miura_cell(a, b, al, th)
    assert np.ptp(x[:, 0]) == pytest.approx(2 * m * S, rel=1e-14, abs=0)
    assert np.ptp(x[:, 1]) == pytest.approx(2 * n * L + V, rel=1e-14, abs=0)
    assert np.ptp(x[:, 2]) == pytest.approx(H, rel=1e-14, abs=0)
    assert S**2 + V**2 == pytest.approx(b**2, rel=1e-14, abs=0) and L**2 + H**2 == pytest.approx(a**2, rel=1e-14, abs=0)
    assert S / V == pytest.approx(np.cos(th) * np.tan(al), rel=1e-14, abs=0)  # S/V = cos θ tan α
    assert H == pytest.approx(a * np.sin(th) * np.sin(al), rel=1e-14, abs=0)
    flat = miura_cell(a, b, al, 0.0)
    assert flat[0] == pytest.approx(b * np.sin(al), rel=1e-14, abs=0) and flat[2] == 0.0 and flat[1] == a
    assert miura_cell(a, b, al, np.pi / 2)[0] == pytest.approx(0.0, abs=1e-17)  # folded flat
    # response: the projected length relative to the flat sheet
    assert p.response(x, None) == pytest.approx(S / flat[0], rel=1e-14, abs=0)


def test_the_sheet_is_stress_free_supported_and_discretised_as_expected():
    m, n = 3, 2
    p = patterns.miura(m, n)
    s = p.structure
    assert s.n_nodes == (2 * m + 1) * (2 * n + 1)  # N4B5 adds no nodes
    assert s.n_folds == 2 * m * (2 * n - 1) + (2 * m - 1) * 2 * n and len(s.bends) == 4 * m * n
    assert np.all(s.hinge_modulus[s.n_folds :] == 10.0 * p.KF)
    check_supports(s)
    model = p.model()
    check_tangent(model)  # the folding mechanism is restrained by the creases, no zero-stiffness mode
    assert np.abs(model.internal_force(np.zeros(model.n_dofs))).max() <= 1e-12
    assert PATTERNS["miura"].materials.KF == p.KF and getattr(patterns, "miura") is PATTERNS["miura"].build
    with pytest.raises(ValueError, match=r"parameter 'fold_angle' = 0 deg is out of range"):
        patterns.miura(fold_angle=0.0)
    with pytest.raises(ValueError, match=r"parameter 'm' = 0 is out of range"):
        patterns.miura(0, 2)


def test_a_shape_memory_cycle_of_the_sheet():
    p = patterns.miura()
    r = shape_memory_cycle(p)
    assert r.ok and r.status == 0, r.message
    h = r.history
    load = h.phase.values == 0
    ratio = h.response.values
    original, loaded, temporary = ratio[0], ratio[load][-1], ratio[-1]
    assert original == pytest.approx(p.response(p.nodes, None), rel=1e-14, abs=0)
    # compressed along x, the sheet folds further; the temporary shape lies between
    assert loaded < temporary < original and original - loaded > 0.03
    assert np.all(np.diff(ratio[load]) < 0)
    # the Miura's negative Poisson ratio: shorter along y too, and taller
    y = [np.ptp(x[:, 1]) for x in (p.nodes, r.nodes_loaded, r.nodes_temporary)]
    z = [np.ptp(x[:, 2]) for x in (p.nodes, r.nodes_loaded, r.nodes_temporary)]
    assert y[1] < y[2] < y[0] and z[0] < z[2] < z[1]
    # the valleys stay on the table
    assert np.all(h.displacement.values[:, :, 2].reshape(len(ratio), 7, 7)[:, :, ::2] == 0.0)
