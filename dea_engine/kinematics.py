"""Rigid-body kinematics of the spring points (seed eq. 1–5 and 20–22).

A body's degrees of freedom sit at its centroid ``c``: ``(u_x, u_y, θ)`` in 2D and
``(u_x, u_y, u_z, θ_x, θ_y, θ_z)`` in 3D (mm, rad). A point ``p`` of the body moves by
``u + θ × (p − c)`` (eq. 1), so the displacement along a direction ``e`` is the row

    e · (u + θ × r) = [e, r × e] · [u, θ],    r = p − c

which is the row ``n_iᵀ B_i`` of eq. 22 for one body; the relative displacement of a
spring (eq. 3, second body minus first) is the second body's row minus the first's.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]


def dofs_per_body(dimension: int) -> int:
    """3 in 2D (two translations, one rotation), 6 in 3D."""
    return 3 if dimension == 2 else 6


def cross(a: FloatArray, b: FloatArray) -> FloatArray:
    """Row-wise cross product; in 2D the scalar ``a_x b_y − a_y b_x`` as an (n, 1) array."""
    if a.shape[-1] == 2:
        return (a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0])[..., None]
    return np.cross(a, b)


def displacement_rows(points: FloatArray, directions: FloatArray, centroid: FloatArray) -> FloatArray:
    """Rows mapping one body's DOFs to the displacement of ``points`` along ``directions``.

    Parameters
    ----------
    points : (n, d) float, mm
    directions : (n, d) float, unit vectors
    centroid : (d,) float, mm

    Returns
    -------
    (n, 3) in 2D or (n, 6) in 3D float: ``[e, (p − c) × e]`` (eq. 21–22 for one body).
    """
    return np.concatenate([directions, cross(points - centroid, directions)], axis=1)


def tangent_basis(normals: FloatArray) -> FloatArray:
    """Unit tangents orthogonal to each normal.

    Parameters
    ----------
    normals : (n, d) float, unit vectors

    Returns
    -------
    (n, 1, 2) in 2D: ``t = (−n_y, n_x)``; (n, 2, 3) in 3D: ``t1, t2 = n × t1`` with ``t1``
    built from the coordinate axis least aligned with ``n`` (so it is never degenerate).
    """
    if normals.shape[1] == 2:
        return np.stack([-normals[:, 1], normals[:, 0]], axis=1)[:, None, :]
    least = np.argmin(np.abs(normals), axis=1)
    axis = np.zeros_like(normals)
    axis[np.arange(len(normals)), least] = 1.0
    t1 = np.cross(normals, axis)
    t1 /= np.linalg.norm(t1, axis=1, keepdims=True)
    t2 = np.cross(normals, t1)
    return np.stack([t1, t2], axis=1)


def point_displacements(body_dofs: FloatArray, points: FloatArray, centroid: FloatArray) -> FloatArray:
    """Displacement of ``points`` of one body, eq. 1: ``u + θ × (p − c)``.

    Parameters
    ----------
    body_dofs : (3,) in 2D or (6,) in 3D float, mm and rad
    points : (n, d) float, mm
    centroid : (d,) float, mm

    Returns
    -------
    (n, d) float, mm
    """
    dim = points.shape[1]
    r = points - centroid
    if dim == 2:
        theta = body_dofs[2]
        return body_dofs[:2] + theta * np.stack([-r[:, 1], r[:, 0]], axis=1)
    return body_dofs[:3] + np.cross(body_dofs[3:], r)
