"""A femoral head given as a mesh, ``geometry.head`` ``"shape": "mesh"`` (issue 24, item 1).

Checked against the every-face ray test it must agree with, against the sphere an
icosphere head converges to as it is refined, against the closed-form ellipsoid a fine
ellipsoidal mesh approaches in every posture of a cycle, and for the meshes it refuses.
"""

from __future__ import annotations

import copy
import json
from pathlib import Path

import numpy as np
import pytest
import trimesh

from dea_engine import run, validate
from dea_engine.errors import InputError
from dea_engine.hip import analysis, head, head_mesh
from dea_engine.hip.loads import posture_rotations
from dea_engine.schemas import EllipsoidHead, HipRequest, MeshHead, parse
from tests.helpers import refused_before_running

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
TYPICAL = json.loads((EXAMPLES / "typical_hip_radiograph.json").read_text())


def _typical():
    req = parse(HipRequest, TYPICAL)
    return req, analysis.articulation_for(req)


def _icosphere(subdivisions: int, centre, radius: float, scale=(1.0, 1.0, 1.0)) -> trimesh.Trimesh:
    sphere = trimesh.creation.icosphere(subdivisions=subdivisions, radius=1.0)
    return trimesh.Trimesh(sphere.vertices * radius * np.asarray(scale) + centre, sphere.faces, process=False)


def _sagitta(mesh: trimesh.Trimesh, radius: float) -> float:
    """How far inside its sphere (mm) a face of a mesh with vertices on it lies at most:
    R − √(R² − ρ²), ρ the face's circumradius abc / (4 area)."""
    corners = mesh.triangles
    a, b, c = (np.linalg.norm(corners[:, i] - corners[:, j], axis=1) for i, j in ((0, 1), (1, 2), (2, 0)))
    rho = a * b * c / (4 * mesh.area_faces)
    return float(np.max(radius - np.sqrt(radius**2 - rho**2)))


def _mesh_head(mesh: trimesh.Trimesh) -> dict:
    return {"shape": "mesh", "vertices_mm": mesh.vertices.tolist(), "faces": mesh.faces.tolist()}


def _with_head(request: dict, shape: dict) -> dict:
    out = copy.deepcopy(request)
    out["geometry"]["head"] = shape
    return out


def test_the_walk_finds_what_testing_every_face_finds(monkeypatch):
    """On a bumpy head (an icosphere with 0.3 mm of radial bumps), the typical socket's
    springs turned by six postures: the walk's distances equal the every-face test's, and
    the walk decides nearly every ray by itself (the every-face test is counted)."""
    _, articulation = _typical()
    sphere = trimesh.creation.icosphere(subdivisions=4, radius=1.0)
    u = sphere.vertices
    bumps = 0.3 * np.sin(5 * u[:, 0]) * np.cos(4 * u[:, 1]) * np.sin(3 * u[:, 2] + 1)
    vertices = u * (articulation.radius_mm - 0.4 + bumps)[:, None]
    surface = head_mesh.head_surface(
        MeshHead(shape="mesh", vertices_mm=vertices.tolist(), faces=sphere.faces.tolist()), np.zeros(3)
    )
    rotations = posture_rotations(np.array([[0, 0, 0], [30, 5, -10], [-20, 0, 0], [60, -10, 20], [10, 10, 30.0]]))
    origins = np.einsum("ni,kij->knj", articulation.centroids_mm, rotations).reshape(-1, 3)  # Qᵀ c, frame by frame
    directions = np.einsum("ni,kij->knj", articulation.normals, rotations).reshape(-1, 3)
    slow = head_mesh.every_face_distances(surface, origins, directions)
    counted = []
    every_face = head_mesh.every_face_distances
    monkeypatch.setattr(
        head_mesh, "every_face_distances", lambda s, o, d: counted.append(len(o)) or every_face(s, o, d)
    )
    fast = head_mesh.mesh_distances(
        surface, articulation.centroids_mm, articulation.normals, rotations, articulation.radius_mm
    ).ravel()
    assert np.all(np.isfinite(slow))
    np.testing.assert_allclose(fast, slow, rtol=0, atol=1e-9)
    assert sum(counted) <= 0.01 * len(origins), sum(counted)


@pytest.mark.slow
def test_an_icosphere_head_converges_to_the_sphere_as_it_is_refined():
    """The icosphere's vertices lie on the sphere and its faces inside it by at most the
    sagitta, so each spring's gap grows by about that at most (1 % allowed for springs
    not quite radial); the walking cycle's peak approaches the sphere's as the faces
    shrink (about 4x each subdivision: the sagitta goes with the edge squared), and the
    springs balance the load on every frame."""
    req, articulation = _typical()
    sphere = run(TYPICAL)
    errors = []
    for subdivisions in (3, 4, 5):
        mesh = _icosphere(subdivisions, articulation.head_center_mm, articulation.radius_mm)
        result = run(_with_head(TYPICAL, _mesh_head(mesh)))
        assert result["summary"]["cases_converged"] == 101
        for case in result["cases"]:
            assert case["force_balance_error_n"] <= 1e-8 * np.linalg.norm(case["force_n"])
        sagitta = _sagitta(mesh, articulation.radius_mm)
        ready = head.prepared(MeshHead(**_mesh_head(mesh)), articulation, req.cartilage.thickness_mm)
        gaps = head.frame_gaps(articulation, ready, np.eye(3)[None], ("neutral",))[0]
        assert 0 <= gaps.min() and gaps.max() <= sagitta * 1.01, (gaps.max(), sagitta)
        peak = sphere["summary"]["peak_pressure_mpa"]
        errors.append(abs(result["summary"]["peak_pressure_mpa"] - peak) / peak)
    # Measured: 81 %, 16 %, 3.5 % for 1,280, 5,120 and 20,480 faces (edges 3.8, 1.9, 0.95 mm).
    assert errors[0] / errors[1] > 3 and errors[1] / errors[2] > 3 and errors[2] < 0.05, errors


def test_a_fine_ellipsoidal_mesh_turns_as_the_ellipsoid_does():
    """An icosphere scaled to semi-axes (a, b, c) against the closed-form ellipsoid over
    every posture of the walking cycle: the gaps agree within the mesh's faceting (its
    vertices lie on the ellipsoid, its faces inside by the sagitta), frame by frame."""
    req, articulation = _typical()
    r = articulation.radius_mm
    scale = np.array([r - 0.4, r, r - 0.15]) / r
    mesh = _icosphere(5, articulation.head_center_mm, r, scale)
    frames = analysis.frames_for(req)
    rotations = posture_rotations(frames.posture_deg)
    ready_mesh = head.prepared(MeshHead(**_mesh_head(mesh)), articulation, 2.66)
    ready_ellipsoid = head.prepared(
        EllipsoidHead(shape="ellipsoid", semi_axes_mm=(r * scale).tolist()), articulation, 2.66
    )
    of_mesh = head.frame_gaps(articulation, ready_mesh, rotations, frames.labels)
    closed_form = head.frame_gaps(articulation, ready_ellipsoid, rotations, frames.labels)
    sagitta = 1.01 * _sagitta(_icosphere(5, np.zeros(3), r - 0.4), r - 0.4) * r / (r - 0.4)  # over the flattest part
    difference = of_mesh - closed_form
    assert difference.min() >= -1e-9 and difference.max() <= sagitta, (difference.min(), difference.max(), sagitta)
    assert np.ptp(closed_form, axis=0).max() > 0.1  # the postures do move the short axis about


def _bad(edit) -> dict:
    _, articulation = _typical()
    mesh = _icosphere(3, articulation.head_center_mm, articulation.radius_mm - 0.2)
    shape = _mesh_head(mesh)
    edit(shape, articulation)
    return _with_head(TYPICAL, shape)


def _flip_one(shape, _):
    shape["faces"][7] = shape["faces"][7][::-1]


def _flip_all(shape, _):
    shape["faces"] = [f[::-1] for f in shape["faces"]]


def _fin(shape, _):  # a third face on the edge of faces[0]: not a manifold
    a, b, _c = shape["faces"][0]
    shape["vertices_mm"].append([0.0, 0.0, 0.0])
    shape["faces"].append([a, b, len(shape["vertices_mm"]) - 1])


def _open_under_the_roof(shape, articulation):  # the faces over the socket's pole taken away
    v = np.asarray(shape["vertices_mm"]) - articulation.head_center_mm
    faces = np.asarray(shape["faces"])
    up = (v[faces].mean(axis=1) @ articulation.pole) / np.linalg.norm(v[faces].mean(axis=1), axis=1)
    shape["faces"] = faces[up < 0.9].tolist()


def _too_big(shape, articulation):
    v = np.asarray(shape["vertices_mm"]) - articulation.head_center_mm
    shape["vertices_mm"] = (v * (articulation.radius_mm + 0.4) / np.linalg.norm(v, axis=1, keepdims=True)).tolist()
    shape["vertices_mm"] = (np.asarray(shape["vertices_mm"]) + articulation.head_center_mm).tolist()


def _folded(shape, articulation):  # vertices swapped in pairs: faces across the head, folding it
    vertices = np.asarray(shape["vertices_mm"])
    swapped = np.random.default_rng(1).choice(len(vertices), 40, replace=False)
    vertices[swapped] = vertices[swapped[::-1]]
    shape["vertices_mm"] = vertices.tolist()


def _missing_vertex(shape, _):
    shape["faces"][3] = [0, 1, 10_000]


def _square(shape, _):
    shape["faces"][3] = [0, 1, 2, 3]


def _zero_area(shape, _):
    shape["faces"][5] = [0, 0, 1]


@pytest.mark.parametrize(
    "edit, field, words",
    [
        (_flip_one, "geometry.head.faces[", "not wound consistently"),
        (_flip_all, "geometry.head.faces", "point into the head"),
        (_fin, "geometry.head.faces", "not a manifold"),
        (_open_under_the_roof, "geometry.head", "open where the socket needs it"),
        (_too_big, "geometry.head", "through the socket before any load"),
        (_folded, "geometry.head", "must be star-shaped about the head centre"),
        (_missing_vertex, "geometry.head.faces[3]", "does not exist"),
        (_square, "geometry.head.faces[3]", "must be triangles"),
        (_zero_area, "geometry.head.faces[", "zero area"),
    ],
)
def test_a_mesh_that_cannot_be_a_head_is_refused_naming_its_field(edit, field, words):
    request = _bad(edit)
    problem = refused_before_running(request)
    assert problem.field.startswith(field), problem
    assert words in problem.message, problem.message


def test_an_open_head_is_fine_where_the_socket_does_not_need_it():
    """A hemisphere's worth of head, open towards the neck (below the centre): the walking
    cycle runs, as the closed icosphere does, to the same pressures."""
    _, articulation = _typical()
    mesh = _icosphere(4, articulation.head_center_mm, articulation.radius_mm)
    closed = run(_with_head(TYPICAL, _mesh_head(mesh)))
    down = (mesh.triangles_center - articulation.head_center_mm) @ articulation.pole
    kept = mesh.faces[down > -0.3 * articulation.radius_mm]
    assert len(kept) < 0.7 * len(mesh.faces)
    opened = run(_with_head(TYPICAL, {**_mesh_head(mesh), "faces": kept.tolist()}))
    for a, b in zip(closed["cases"], opened["cases"], strict=True):
        assert a["pressure_mpa"] == b["pressure_mpa"]


def test_a_head_mesh_over_the_face_limit_is_refused(monkeypatch):
    monkeypatch.setattr(head_mesh, "MAX_HEAD_FACES", 1000)
    with pytest.raises(InputError) as caught:
        validate(_bad(lambda shape, _: None))  # 1,280 faces
    assert caught.value.problems[0].field == "geometry.head.faces"
    assert "at most 1000 are allowed" in caught.value.problems[0].message


@pytest.mark.slow
def test_the_finite_element_twin_presses_a_mesh_head():
    """A cap against an ellipsoidal mesh head (an icosphere scaled, 20,480 faces): the FE
    twin takes each element's gap to the mesh, so it presses the ellipsoid and not the
    sphere (whose FE peak, 1.66 MPa, is half). Measured: DEA ``layer`` 3.26 MPa (the
    closed-form ellipsoid's 3.23), FE 3.58 MPa unrefined and 3.96 refined (the closed-form
    ellipsoid's 3.25 and 3.23): the facets' 0-0.007 mm of gap roughness from element to
    element raises the FE's peak by 10-22 %, as 0.007 mm of random gap noise on the
    closed-form ellipsoid does (3.61 and 4.06), where the DEA layer moves 1 %. The FE
    resolves roughness the DEA's kernel smooths: a mesh head for a cross-check wants its
    faces much finer than the DEA's elements."""
    sphere = trimesh.creation.icosphere(subdivisions=5, radius=1.0)
    vertices = sphere.vertices * np.array([24.7, 24.85, 24.6])
    request = {
        "analysis": "hip_contact",
        "geometry": {
            "kind": "spherical_cap",
            "radius_mm": 25.0,
            "half_angle_deg": 70.0,
            "head": {"shape": "mesh", "vertices_mm": vertices.tolist(), "faces": sphere.faces.tolist()},
        },
        "mesh": {"element_area_mm2": 2.0},
        "cartilage": {"model": "linear", "foundation": "layer"},
        "loads": {"cases": [{"label": "load", "force_n": [200.0, 1800.0, -300.0]}]},
        "cross_check": {"method": "fe"},
    }
    result = run(request)
    twin = result["cross_check"]
    assert twin["status"] == "converged"
    assert result["cases"][0]["peak_pressure_mpa"] == pytest.approx(3.23, rel=0.02)  # the ellipsoid's, to its faceting
    unrefined, refined = twin["refinement"]["peak_pressure_mpa"]
    assert 3.25 <= unrefined <= 1.15 * 3.25 and refined <= 1.3 * 3.23  # the ellipsoid's FE, roughened


def test_the_every_face_test_counts_only_where_a_ray_goes_into_the_head():
    """An open hemisphere (the top half of an icosphere, normals out): a ray from above
    goes in through the surface at R; a ray from below passes the opening and meets only
    the inside of the far side, where it would leave the head: no surface, inf."""
    ball = trimesh.creation.icosphere(subdivisions=3, radius=25.0)
    top = ball.faces[ball.triangles_center[:, 1] > 0]
    surface = head_mesh.head_surface(
        MeshHead(shape="mesh", vertices_mm=ball.vertices.tolist(), faces=top.tolist()), np.zeros(3)
    )
    origins = np.array([[0.0, 40.0, 0.0], [0.0, -40.0, 0.0]])
    down, up = np.array([0.0, -1.0, 0.0]), np.array([0.0, 1.0, 0.0])
    t = head_mesh.every_face_distances(surface, origins, np.stack([down, up]))
    assert t[0] == pytest.approx(40.0 - 25.0, abs=1e-9)  # the icosphere's pole vertex lies on the sphere
    assert t[1] == np.inf
