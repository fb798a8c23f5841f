"""Dihedral angle of a rotational spring, its gradient and Hessian (Liu & Paulino 2017).

A spring is four nodes ``(i, j, k, l)``: the hinge is the edge ``j–k``, the two
triangles are ``(i, j, k)`` and ``(j, k, l)``.  With the distance vectors

    r_ij = x_i − x_j,   r_kj = x_k − x_j,   r_kl = x_k − x_l,
    m = r_ij × r_kj,    n = r_kj × r_kl,

the angle θ ∈ [0, 2π) is the angle from the half-plane of i to that of l,
right-handed about the hinge direction r_kj (π when the triangles are flat), and

    ∂θ/∂x_i =  |r_kj| m / |m|²,      ∂θ/∂x_l = −|r_kj| n / |n|²,
    ∂θ/∂x_j = (p − 1) ∂θ/∂x_i − q ∂θ/∂x_l,
    ∂θ/∂x_k = (q − 1) ∂θ/∂x_l − p ∂θ/∂x_i,
    p = r_ij·r_kj / |r_kj|²,  q = r_kl·r_kj / |r_kj|²

(Liu & Paulino 2017, eqs. 22–27).  None of these divides by sin θ: they are
regular at flat (θ = π) and near-closed (θ → 0, 2π) states as long as the two
triangles are not degenerate (|m|, |n| > 0).  The Hessian is the exact derivative
of this gradient, formed by the chain rule in the distance vectors (equivalent to
Liu & Paulino's eqs. 28–33, written in a form that vectorises over springs).

The angle itself is ``atan2`` of the sine and cosine of the same two normals, not
``arccos`` of the cosine: ``arccos`` loses half the digits (error ~ √eps) next to
flat and closed states, ``atan2`` is accurate everywhere.  To follow an angle past
the 0/2π seam during a path, pass the previous value as ``reference``: the result
is the representative of θ within π of it (unwrapping).
"""

from __future__ import annotations

import numpy as np



def _cross(a, b):
    """a × b over the last axis (faster than numpy.cross for many short vectors)."""
    return np.stack(
        [
            a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1],
            a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2],
            a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0],
        ],
        axis=-1,
    )


def _dot(a, b):
    return (a * b).sum(axis=-1)


def _distance_vectors(x):
    x = np.asarray(x, dtype=float)
    r_ij = x[..., 0, :] - x[..., 1, :]
    r_kj = x[..., 2, :] - x[..., 1, :]
    r_kl = x[..., 2, :] - x[..., 3, :]
    return r_ij, r_kj, r_kl


def unwrap(theta, reference):
    """Representative of ``theta`` (mod 2π) closest to ``reference`` (rad)."""
    return reference + np.remainder(theta - reference + np.pi, 2.0 * np.pi) - np.pi


def dihedral_angle(x, reference=None):
    """Dihedral angle θ of springs with node coordinates ``x``.

    Parameters
    ----------
    x : array_like, shape (..., 4, 3)
        Coordinates of nodes i, j, k, l (m); the hinge is j–k.
    reference : array_like, shape (...), optional
        Previous angle (rad); if given, θ is unwrapped to lie within π of it, so it
        may leave [0, 2π) when a path crosses the seam.

    Returns
    -------
    numpy.ndarray, shape (...)
        θ in rad; π is flat, θ ∈ [0, 2π) unless ``reference`` is given.
    """
    r_ij, r_kj, r_kl = _distance_vectors(x)
    m = _cross(r_ij, r_kj)
    n = _cross(r_kj, r_kl)
    cos_part = _dot(m, n)
    # m × n is parallel to r_kj; its signed length along r_kj is |m||n| sin(angle m→n)
    sin_part = _dot(_cross(m, n), r_kj) / np.linalg.norm(r_kj, axis=-1)
    # flat: m = −n, the angle between the normals is ±π and θ = π
    theta = np.remainder(np.arctan2(sin_part, cos_part), 2.0 * np.pi)
    if reference is not None:
        theta = unwrap(theta, np.asarray(reference, dtype=float))
    return theta


def _skew(a):
    """[a]× such that [a]× b = a × b, shape (..., 3, 3)."""
    out = np.zeros(a.shape + (3,))
    out[..., 0, 1], out[..., 0, 2] = -a[..., 2], a[..., 1]
    out[..., 1, 0], out[..., 1, 2] = a[..., 2], -a[..., 0]
    out[..., 2, 0], out[..., 2, 1] = -a[..., 1], a[..., 0]
    return out


def _to_nodes(g, axis):
    """Map an axis over the distance vectors (r_ij, r_kj, r_kl) to the nodes
    (i, j, k, l): ∂/∂x_i = ∂/∂r_ij, ∂/∂x_j = −∂/∂r_ij − ∂/∂r_kj,
    ∂/∂x_k = ∂/∂r_kj + ∂/∂r_kl, ∂/∂x_l = −∂/∂r_kl."""
    g_ij, g_kj, g_kl = (np.take(g, q, axis=axis) for q in range(3))
    return np.stack([g_ij, -g_ij - g_kj, g_kj + g_kl, -g_kl], axis=axis)


def _outer(a, b):
    return a[..., :, None] * b[..., None, :]


def dihedral_gradient(x):
    """Gradient ∂θ/∂x of the dihedral angle, shape (..., 4, 3) (rad/m)."""
    r_ij, r_kj, r_kl = _distance_vectors(x)
    m = _cross(r_ij, r_kj)
    n = _cross(r_kj, r_kl)
    s = np.linalg.norm(r_kj, axis=-1)[..., None]
    a = s * m / _dot(m, m)[..., None]
    b = -s * n / _dot(n, n)[..., None]
    p = (_dot(r_ij, r_kj)[..., None]) / s**2
    q = (_dot(r_kl, r_kj)[..., None]) / s**2
    return np.stack([a, (p - 1.0) * a - q * b, (q - 1.0) * b - p * a, b], axis=-2)


def dihedral_angle_derivatives(x, reference=None):
    """θ, ∂θ/∂x and ∂²θ/∂x² of springs, vectorised over the leading axes.

    Parameters
    ----------
    x : array_like, shape (n, 4, 3)
        Node coordinates (m) of the springs' nodes i, j, k, l.
    reference : array_like, shape (n,), optional
        Previous angles for unwrapping (see :func:`dihedral_angle`).

    Returns
    -------
    theta : ndarray, shape (n,)
        Angles (rad).
    gradient : ndarray, shape (n, 12)
        ∂θ/∂x (rad/m), node-major (x_i, y_i, z_i, x_j, …).
    hessian : ndarray, shape (n, 12, 12)
        ∂²θ/∂x² (rad/m²), symmetric.
    """
    x = np.asarray(x, dtype=float)
    n_springs = x.shape[0]
    if n_springs <= _CHUNK:
        return _derivatives(x, reference)
    # in blocks that stay in cache (and below malloc's mmap threshold): the work
    # per spring stays constant, so the cost grows linearly with the model
    theta = np.empty(n_springs)
    gradient = np.empty((n_springs, 12))
    hessian = np.empty((n_springs, 12, 12))
    for a in range(0, n_springs, _CHUNK):
        b = min(a + _CHUNK, n_springs)
        ref = None if reference is None else np.asarray(reference, dtype=float)[a:b]
        theta[a:b], gradient[a:b], hessian[a:b] = _derivatives(x[a:b], ref)
    return theta, gradient, hessian


_CHUNK = 512


def _derivatives(x, reference):
    # a hinge whose triangle has collapsed (|m| or |n| = 0, as a Newton trial state under a load of 1e12 N may
    # have it) gets NaN derivatives, which the Newton step refuses as non-finite and cuts back
    # (lasmp.origami.equilibrium, NON_FINITE): no division warning on the way
    with np.errstate(invalid="ignore", divide="ignore"):
        return _derivatives_of(x, reference)


def _derivatives_of(x, reference):
    x = np.asarray(x, dtype=float)
    r_ij, r_kj, r_kl = _distance_vectors(x)
    m = _cross(r_ij, r_kj)
    n = _cross(r_kj, r_kl)
    mm = _dot(m, m)[..., None]
    nn = _dot(n, n)[..., None]
    s2 = _dot(r_kj, r_kj)[..., None]
    s = np.sqrt(s2)
    # the angle, as in dihedral_angle (shares m, n)
    theta = np.remainder(np.arctan2(_dot(_cross(m, n), r_kj) / s[..., 0], _dot(m, n)), 2.0 * np.pi)
    if reference is not None:
        theta = unwrap(theta, np.asarray(reference, dtype=float))
    a = s * m / mm  # ∂θ/∂x_i
    b = -s * n / nn  # ∂θ/∂x_l
    p = _dot(r_ij, r_kj)[..., None] / s2
    q = _dot(r_kl, r_kj)[..., None] / s2
    # gradient with respect to the distance vectors (r_ij, r_kj, r_kl)
    g_mid = q * b - p * a
    grad_r = np.concatenate([a, g_mid, -b], axis=-1)

    # derivatives of a and b with respect to the distance vectors; with
    # P_m = (I − 2 m̂m̂ᵀ)/|m|², P_m [v]× = ([v]× − 2 m̂ ⊗ (m̂ × v))/|m|²
    m_hat = m / np.sqrt(mm)
    n_hat = n / np.sqrt(nn)
    mm3, nn3, s3 = mm[..., None], nn[..., None], s[..., None]

    def proj_skew(hat, v, norm2):
        return (_skew(v) - 2.0 * _outer(hat, _cross(hat, v))) / norm2

    r_hat = r_kj / s
    da_ij = -s3 * proj_skew(m_hat, r_kj, mm3)
    da_kj = _outer(m, r_hat) / mm3 + s3 * proj_skew(m_hat, r_ij, mm3)
    db_kj = -_outer(n, r_hat) / nn3 + s3 * proj_skew(n_hat, r_kl, nn3)
    db_kl = -s3 * proj_skew(n_hat, r_kj, nn3)
    dp_ij = r_kj / s2
    dp_kj = (r_ij - 2.0 * p * r_kj) / s2
    dq_kj = (r_kl - 2.0 * q * r_kj) / s2
    dq_kl = r_kj / s2
    p3, q3 = p[..., None], q[..., None]
    dmid_ij = -p3 * da_ij - _outer(a, dp_ij)
    dmid_kj = q3 * db_kj + _outer(b, dq_kj) - p3 * da_kj - _outer(a, dp_kj)
    dmid_kl = q3 * db_kl + _outer(b, dq_kl)
    zero = np.zeros_like(da_ij)
    hess_r = np.concatenate(
        [
            np.concatenate([da_ij, da_kj, zero], axis=-1),
            np.concatenate([dmid_ij, dmid_kj, dmid_kl], axis=-1),
            np.concatenate([zero, -db_kj, -db_kl], axis=-1),
        ],
        axis=-2,
    )  # (..., 9, 9)
    # chain rule to node coordinates, r = D x, done as block sums (D holds only
    # 0 and ±1; tiny-matrix products through BLAS are slower and oversubscribe
    # threads when several processes share the cores)
    shape = x.shape[:-2]
    gradient = _to_nodes(grad_r.reshape(shape + (3, 3)), -2).reshape(shape + (12,))
    h = hess_r.reshape(shape + (3, 3, 3, 3))
    hessian = _to_nodes(_to_nodes(h, -4), -2).reshape(shape + (12, 12))
    hessian = 0.5 * (hessian + np.swapaxes(hessian, -1, -2))
    return theta, gradient, hessian
