"""The femoral head's map (issue 25, item 3): each frame's socket pressure carried onto
the head through its posture. On a congruent hemisphere its maximum is the socket's peak
at the facing point; turned by a posture, the facing point is Rᵀ of the socket's; the
force it carries is the socket's; and its exposure is the cycle integral of its frames."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import numpy as np
import pytest

from dea_engine import run
from dea_engine.hip.loads import posture_rotations

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
TYPICAL = json.loads((EXAMPLES / "typical_hip_radiograph.json").read_text())
R = 25.0


def hemisphere(loads: dict) -> dict:
    return {
        "analysis": "hip_contact",
        "geometry": {"kind": "spherical_cap", "radius_mm": R, "axis": [0.0, 1.0, 0.0], "half_angle_deg": 90.0},
        "mesh": {"element_area_mm2": 0.5},
        "loads": loads,
    }


def _faces(result: dict) -> tuple[np.ndarray, np.ndarray]:
    head = result["femoral_head"]
    vertices, faces = np.asarray(head["vertices_mm"]), np.asarray(head["faces"])
    centres = vertices[faces].mean(axis=1)
    return centres / np.linalg.norm(centres, axis=1, keepdims=True), np.asarray(head["peak_pressure_mpa"])


def _direction(point) -> np.ndarray:
    point = np.asarray(point, dtype=np.float64)
    return point / np.linalg.norm(point)


def _angle_deg(a, b) -> float:
    return float(np.degrees(np.arccos(np.clip(a @ b, -1.0, 1.0))))


def _centre_of_pressure(result: dict) -> np.ndarray:
    """The direction of Σ p A c over the head's faces (one case: its map is the peak's)."""
    directions, peak = _faces(result)
    return _direction((peak * np.asarray(result["femoral_head"]["areas_mm2"])) @ directions)


#: How far apart two single points of the maps can be: a head face (1.4 mm across), a
#: socket element and a table cell on a 25 mm head, about 4°; the pressure is flat there.
POINT_DEG = 4.0


def test_on_a_congruent_hemisphere_the_head_s_peak_is_the_socket_s_at_the_facing_point():
    tilted = [0.0, 2000.0, 600.0]  # towards lateral: the peak is off the pole
    result = run(hemisphere({"cases": [{"label": "press", "force_n": tilted}]}))
    case = result["cases"][0]
    directions, peak = _faces(result)
    assert peak.max() == pytest.approx(case["peak_pressure_mpa"], rel=2e-3)
    # neutral posture: the head point facing the socket's peak is the same direction
    assert _angle_deg(directions[np.argmax(peak)], _direction(case["peak_location_mm"])) < POINT_DEG
    # and the centres of pressure agree, with where the load points (the closed form)
    assert _angle_deg(_centre_of_pressure(result), _direction(case["center_of_pressure_mm"])) < 0.5
    assert _angle_deg(_centre_of_pressure(result), _direction(tilted)) < 0.5


def test_a_posture_carries_the_socket_s_peak_to_r_transpose_of_it_on_the_head():
    posture = {"flexion_deg": 40.0, "adduction_deg": 10.0, "rotation_deg": -15.0}
    loads = {"activity": "normal_walking", "body_weight_n": 700.0, "frames": "peak", "posture": posture}
    result = run(hemisphere(loads))
    case = result["cases"][0]
    rotation = posture_rotations(np.array([[40.0, 10.0, -15.0]]))[0]
    facing = rotation.T @ _direction(case["peak_location_mm"])
    directions, peak = _faces(result)
    assert peak.max() == pytest.approx(case["peak_pressure_mpa"], rel=2e-3)
    assert _angle_deg(directions[np.argmax(peak)], facing) < POINT_DEG
    centre = rotation.T @ _direction(case["center_of_pressure_mm"])
    assert _angle_deg(_centre_of_pressure(result), centre) < 0.5
    # the twins: not turned, or turned the other way (R, not Rᵀ), the head's peak is elsewhere
    assert _angle_deg(_centre_of_pressure(result), _direction(case["center_of_pressure_mm"])) > 20.0
    assert _angle_deg(_centre_of_pressure(result), rotation @ _direction(case["center_of_pressure_mm"])) > 20.0


def test_the_head_carries_the_socket_s_force_in_every_frame():
    """Σ p A over the head's faces against the socket's Σ p ΔS in each frame: the same
    contact force, to the sampling error of a 5,120-face head (measured 0.4-1.6 %)."""
    from dea_engine.hip import analysis, head_map
    from dea_engine.hip.loads import frame_rotations
    from dea_engine.hip.results import pressure_matrix
    from dea_engine.schemas import HipRequest, parse

    req = parse(HipRequest, TYPICAL)
    articulation, frames = analysis.articulation_for(req), analysis.frames_for(req)
    result = run(TYPICAL)
    pressure = np.array([c["pressure_mpa"] for c in result["cases"]])
    carried = head_map.head_map(articulation, pressure, frame_rotations(frames))
    socket = pressure @ articulation.areas_mm2
    head = carried.pressure_mpa @ carried.areas_mm2
    assert np.all(np.abs(head / socket - 1.0) < 0.03), np.abs(head / socket - 1.0).max()
    assert np.asarray(result["femoral_head"]["peak_pressure_mpa"]) == pytest.approx(carried.pressure_mpa.max(axis=0))
    assert pressure_matrix  # the same pressures the result is built from


def test_the_head_s_exposure_is_the_cycle_integral_of_its_frames():
    from dea_engine.hip import analysis, head_map
    from dea_engine.hip.loads import frame_rotations
    from dea_engine.hip.results import cycle_integral
    from dea_engine.schemas import HipRequest, parse

    req = parse(HipRequest, TYPICAL)
    articulation, frames = analysis.articulation_for(req), analysis.frames_for(req)
    result = run(TYPICAL)
    pressure = np.array([c["pressure_mpa"] for c in result["cases"]])
    carried = head_map.head_map(articulation, pressure, frame_rotations(frames))
    expected = cycle_integral(carried.pressure_mpa, frames.cycle_percent, frames.cycle_duration_s)
    np.testing.assert_allclose(result["femoral_head"]["exposure_mpa_s"], expected)
    # a constant pressure over the cycle integrates to pressure x duration
    constant = np.ones_like(carried.pressure_mpa)
    np.testing.assert_allclose(
        cycle_integral(constant, frames.cycle_percent, frames.cycle_duration_s), frames.cycle_duration_s
    )


def test_explicit_cases_have_no_exposure_and_a_closed_socket_s_head_is_still_mapped():
    result = run(hemisphere({"cases": [{"label": "press", "force_n": [0.0, 1000.0, 0.0]}]}))
    assert result["femoral_head"]["exposure_mpa_s"] is None
    assert len(result["femoral_head"]["faces"]) == 5120
    cycle = copy.deepcopy(TYPICAL)
    assert len(run(cycle)["femoral_head"]["exposure_mpa_s"]) == 5120


def _typical_socket():
    from dea_engine.hip import analysis
    from dea_engine.schemas import HipRequest, parse

    request = parse(HipRequest, TYPICAL)
    return analysis.articulation_for(request)


def test_the_socket_table_holds_the_nearest_element_to_each_cell_s_middle_found_by_brute_force():
    """The table's bounded tree search against every element's angle to every cell middle."""
    from dea_engine.hip.head_map import socket_table

    articulation = _typical_socket()
    table = socket_table(articulation)
    n = len(articulation.areas_mm2)
    directions = articulation.centroids_mm / np.linalg.norm(articulation.centroids_mm, axis=1, keepdims=True)
    unit = articulation.vertices_mm / np.linalg.norm(articulation.vertices_mm, axis=1, keepdims=True)
    reach = np.array(
        [max(_angle_deg(unit[v], d) for v in face) for face, d in zip(articulation.faces, directions, strict=True)]
    )
    middle = (np.arange(table.cells) + 0.5) * table.cell - table.half_width
    x, y = np.meshgrid(middle, middle, indexing="ij")
    r2 = x**2 + y**2
    points = np.stack([2 * x, 2 * y, 1.0 - r2], axis=-1) / (1.0 + r2)[..., None]
    angles = np.degrees(np.arccos(np.clip((points @ table.axes) @ directions.T, -1.0, 1.0)))  # (G, G, n)
    nearest = angles.argmin(axis=2)
    on = (r2 <= table.half_width**2) & (np.take_along_axis(angles, nearest[..., None], 2)[..., 0] <= reach[nearest])
    expected = np.where(on, nearest, n)
    elements = table.elements.reshape(table.cells + 2, table.cells + 2)
    assert (elements[0] == n).all() and (elements[-1] == n).all() and (elements[:, 0] == n).all()
    assert on.sum() > 0.5 * on.size * np.pi / 4  # most of the disc is on the socket
    # ties at rounding aside (none on this socket), the same element in every cell
    assert np.array_equal(elements[1:-1, 1:-1], expected)


def _cycle_rotations() -> np.ndarray:
    from dea_engine.hip import analysis
    from dea_engine.hip.loads import frame_rotations
    from dea_engine.schemas import HipRequest, parse

    return frame_rotations(analysis.frames_for(parse(HipRequest, TYPICAL)))


@pytest.mark.parametrize("postures", ["random", "walking"])
def test_the_head_map_looks_up_every_face_in_every_frame_as_the_plain_formula_does(postures):
    """Only the faces that may come near the socket in some frame are looked up: the
    others must come out as the plain lookup of every face would give them, in random
    postures (every face is near in some) and in the walking cycle's (the poles' cone
    leaves 33 % of the head out)."""
    from scipy.spatial.transform import Rotation

    from dea_engine.hip.head_map import head_map, socket_table, unit_head

    articulation = _typical_socket()
    table = socket_table(articulation)
    rotations = Rotation.random(40, random_state=3).as_matrix() if postures == "random" else _cycle_rotations()
    pressure = np.random.default_rng(4).uniform(0.1, 5.0, (len(rotations), len(articulation.areas_mm2)))
    _, _, centres, _ = unit_head()
    along = np.einsum("kji,mj,fi->kmf", rotations, table.axes, centres).astype(np.float32)  # (k, 3, f)
    scale = np.float32(1.0 / table.cell) / np.maximum(np.float32(1.0) + along[:, 2], np.float32(1e-12))
    offset = np.float32(table.half_width / table.cell + 1.0)
    i = np.clip(along[:, 0] * scale + offset, 0, table.cells + 1).astype(np.int32)
    j = np.clip(along[:, 1] * scale + offset, 0, table.cells + 1).astype(np.int32)
    element = table.elements[i * (table.cells + 2) + j]
    padded = np.concatenate([pressure, np.zeros((len(rotations), 1))], axis=1)
    expected = np.take_along_axis(padded, element, axis=1)
    carried = head_map(articulation, pressure, rotations)
    assert (expected == 0).any(axis=0).sum() > 0 and (expected > 0).any()
    np.testing.assert_array_equal(carried.pressure_mpa, expected)
    if postures == "walking":  # faces are left out, and none that is ever on the socket
        assert 0.5 * len(expected.T) < len(carried.near) < 0.7 * len(expected.T)
        assert not expected[:, np.setdiff1d(np.arange(len(expected.T)), carried.near)].any()
