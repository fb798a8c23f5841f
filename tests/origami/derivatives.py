"""Shared helpers of the origami tests: a central-difference derivative and a rotation (a module of its own
name, not conftest: tests/workflow has a conftest too, and `from conftest import` took whichever loaded first)."""

import numpy as np


def central_difference(fun, x, h):
    """Central-difference derivative of ``fun`` (array-valued) at ``x`` (flat array)."""
    x = np.asarray(x, dtype=float)
    f0 = np.asarray(fun(x))
    out = np.zeros(f0.shape + x.shape)
    for a in range(x.size):
        e = np.zeros_like(x)
        e[a] = h
        out[..., a] = (np.asarray(fun(x + e)) - np.asarray(fun(x - e))) / (2 * h)
    return out


def rotation(axis, angle):
    """Rotation matrix (Rodrigues)."""
    k = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K
