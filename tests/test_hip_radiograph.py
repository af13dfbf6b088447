"""The radiograph geometry: circle fit, back-projection, rim, and a known cap rebuilt."""

import copy
import json
from pathlib import Path

import numpy as np
import pytest

from dea_engine import InputError, run, validate
from dea_engine.hip.geometry import fit_circle

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
CENTRE = np.array([100.0, 60.0])  # head centre on the image (lateral, superior), mm


def cap_radiograph(axis, half_angle_deg, radius=25.0, notch_gap_deg=0.0, points=40):
    """Digitise the rim of a cap (axis from the centre to the pole, joint frame) as a
    clinician would: the lateral edge where the rim crosses the silhouette superiorly,
    then the anterior (x > 0) and posterior halves of the rim, lateral to inferior."""
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    alpha = np.radians(half_angle_deg)
    # Rim points r with r·a = cos α and x = 0: solve in the y-z plane.
    helper = np.cross(axis, [1.0, 0.0, 0.0])
    helper /= np.linalg.norm(helper)
    base = np.cos(alpha) * axis
    # Points of the rim circle: base + sin α (cos t u + sin t v)
    u = helper
    v = np.cross(axis, u)
    t = np.linspace(0, 2 * np.pi, 3600, endpoint=False)
    rim = base + np.sin(alpha) * (np.cos(t)[:, None] * u + np.sin(t)[:, None] * v)
    top = int(np.argmax(np.where(np.abs(rim[:, 0]) < 2e-3, rim[:, 1], -np.inf)))  # superior silhouette crossing
    lateral = rim[top]
    rolled = np.roll(rim, -top, axis=0)[1:]
    # Walking round the rim from the lateral edge, one way stays in front (x > 0) until
    # the inferior crossing, the other way behind.
    forward = rolled[: int(np.argmax(np.sign(rolled[:, 0]) != np.sign(rolled[5, 0])))]
    backward = rolled[::-1][: int(np.argmax(np.sign(rolled[::-1, 0]) != np.sign(rolled[-5, 0])))]
    front, back = (forward, backward) if forward[5, 0] > 0 else (backward, forward)

    def crop(half):
        stop = max(2, len(half) - int(notch_gap_deg * 10))  # 3600 samples: 10 per degree
        return half[np.linspace(0, stop - 1, points).astype(int)]

    def image(d):
        return (CENTRE + radius * d[..., [2, 1]]).tolist()

    angles = np.radians(np.linspace(-160, 120, 30))
    contour = CENTRE + radius * np.stack([np.sin(angles), -np.cos(angles)], axis=1)
    return {
        "kind": "radiograph",
        "side": "right",
        "femoral_head": {"contour_mm": contour.tolist()},
        "lateral_edge_mm": image(lateral),
        "anterior_edge_mm": image(crop(front)),
        "posterior_edge_mm": image(crop(back)),
    }


AXIS = np.array([-0.25, 0.62, -0.74])


def _request(geometry, force=(0.0, 2000.0, 0.0), area=1.0):
    return {
        "analysis": "hip_contact",
        "geometry": geometry,
        "mesh": {"element_area_mm2": area},
        "loads": {"cases": [{"label": "load", "force_n": list(force)}]},
    }


def test_circle_fit_recovers_the_head_and_reports_its_residual():
    rng = np.random.default_rng(0)
    angles = rng.uniform(0, 2 * np.pi, 40)
    points = np.array([10.0, -4.0]) + 23.0 * np.stack([np.cos(angles), np.sin(angles)], 1)
    centre, radius, rms = fit_circle(points + rng.normal(scale=0.2, size=points.shape), "c")
    assert np.allclose(centre, [10, -4], atol=0.1) and radius == pytest.approx(23.0, abs=0.1)
    assert rms == pytest.approx(0.2, rel=0.35)
    exact = fit_circle(points, "c")
    assert exact[2] < 1e-9


def test_a_radiograph_of_a_known_cap_rebuilds_that_cap():
    half_angle = 80.0
    cap = {
        "kind": "spherical_cap",
        "center_mm": [0, 0, 0],
        "radius_mm": 25.0,
        "axis": AXIS.tolist(),
        "half_angle_deg": half_angle,
    }
    from_cap = run(_request(cap))
    from_xray = run(_request(cap_radiograph(AXIS, half_angle)))
    g = from_xray["geometry"]
    assert g["head_radius_mm"] == pytest.approx(25.0, rel=1e-9) and g["fit_rms_mm"] < 1e-9
    exact_area = 2 * np.pi * 25.0**2 * (1 - np.cos(np.radians(half_angle)))
    assert g["articular_area_mm2"] == pytest.approx(exact_area, rel=2e-3)
    assert from_cap["geometry"]["articular_area_mm2"] == pytest.approx(exact_area, rel=2e-3)
    assert np.degrees(np.arccos(np.clip(np.dot(g["pole"], AXIS / np.linalg.norm(AXIS)), -1, 1))) < 1.0
    a, b = from_cap["cases"][0], from_xray["cases"][0]
    assert b["peak_pressure_mpa"] == pytest.approx(a["peak_pressure_mpa"], rel=5e-3)
    assert b["contact_area_percent"] == pytest.approx(a["contact_area_percent"], abs=0.5)
    assert b["force_balance_error_n"] < 1e-6 * 2000


def test_ce_angle_and_head_centre_and_pixels_and_left_side():
    geometry = cap_radiograph(AXIS, 80.0)
    lateral = np.array(geometry["lateral_edge_mm"]) - CENTRE
    expected_ce = np.degrees(np.arctan2(lateral[0], lateral[1]))
    result = run(_request(geometry))
    assert result["geometry"]["ce_angle_deg"] == pytest.approx(expected_ce, abs=1e-6)
    assert result["geometry"]["head_center_mm"] == pytest.approx([0.0, CENTRE[1], CENTRE[0]])
    spacing = 0.25
    in_pixels = {
        "kind": "radiograph",
        "side": "left",
        "pixel_spacing_mm": spacing,
        "femoral_head": {"contour_px": (np.array(geometry["femoral_head"]["contour_mm"]) / spacing).tolist()},
        "lateral_edge_px": (np.array(geometry["lateral_edge_mm"]) / spacing).tolist(),
        "anterior_edge_px": (np.array(geometry["anterior_edge_mm"]) / spacing).tolist(),
        "posterior_edge_px": (np.array(geometry["posterior_edge_mm"]) / spacing).tolist(),
    }
    again = run(_request(in_pixels))
    assert again["geometry"]["side"] == "left"
    assert again["geometry"]["articular_area_mm2"] == pytest.approx(result["geometry"]["articular_area_mm2"], rel=1e-9)
    assert again["cases"][0]["peak_pressure_mpa"] == pytest.approx(result["cases"][0]["peak_pressure_mpa"], rel=1e-9)


def test_fossa_outline_is_excluded():
    geometry = cap_radiograph(AXIS, 80.0)
    # A fossa outline around the medial-superior part of the socket, in the image plane.
    ring = np.radians(np.linspace(0, 360, 24, endpoint=False))
    fossa_centre = CENTRE + 25.0 * np.array([AXIS[2], AXIS[1]]) / np.linalg.norm(AXIS)
    geometry["fossa_outline_mm"] = (fossa_centre + 6.0 * np.stack([np.cos(ring), np.sin(ring)], 1)).tolist()
    with_fossa = run(_request(geometry))
    without = run(_request(cap_radiograph(AXIS, 80.0)))
    lost = without["geometry"]["articular_area_mm2"] - with_fossa["geometry"]["articular_area_mm2"]
    assert lost > 50.0  # the fossa's two back-projections, front and back, each about π 6² / cos
    centroids = np.array(with_fossa["mesh"]["centroids_mm"])
    image = centroids[:, [2, 1]]
    assert np.all(np.linalg.norm(image - (fossa_centre - CENTRE), axis=1) > 6.0 - 1.5)


def _bad(geometry_change, field_words):
    geometry = cap_radiograph(AXIS, 80.0)
    geometry_change(geometry)
    with pytest.raises(InputError) as info:
        validate(_request(geometry))
    messages = " | ".join(str(p) for p in info.value.problems)
    for words in field_words:
        assert words in messages, messages


def test_degenerate_contours_are_refused():
    _bad(
        lambda g: g["femoral_head"].update(contour_mm=[[0, 0], [1, 1], [2, 2], [3, 3], [4, 4]]),
        ["geometry.femoral_head.contour_mm", "collinear"],
    )
    _bad(
        lambda g: g["femoral_head"].update(contour_mm=[[0, 0], [1, 1], [2, 0], [3, 1]]),
        ["geometry.femoral_head.contour_mm", "at least 5"],
    )


def test_edges_outside_the_head_are_refused():
    _bad(
        lambda g: g["anterior_edge_mm"].__setitem__(3, [CENTRE[0] - 40.0, CENTRE[1]]),
        ["geometry.anterior_edge_mm[3]", "outside the head's circle"],
    )


def test_a_rim_that_crosses_itself_is_refused():
    _bad(lambda g: g.update(anterior_edge_mm=g["anterior_edge_mm"][::-1]), ["crosses itself"])


def test_units_must_not_mix_and_pixels_need_a_spacing():
    _bad(lambda g: g.update(lateral_edge_px=g.pop("lateral_edge_mm")), ["mix mm"])

    def all_px(g):
        for name in ("lateral_edge", "anterior_edge", "posterior_edge"):
            g[f"{name}_px"] = g.pop(f"{name}_mm")
        g["femoral_head"] = {"contour_px": g["femoral_head"]["contour_mm"]}

    _bad(all_px, ["need pixel_spacing_mm"])


def test_bundled_typical_hip_is_what_its_script_writes():
    import importlib.util

    spec = importlib.util.spec_from_file_location("typical", EXAMPLES / "typical_hip_radiograph.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    assert json.loads(module.REQUEST_FILE.read_text()) == json.loads(json.dumps(module.typical_hip_request()))
    result = run(copy.deepcopy(module.typical_hip_request({"cases": [{"label": "up", "force_n": [0, 1, 0]}]})))
    geometry = result["geometry"]
    assert geometry["head_radius_mm"] == pytest.approx(25.0, abs=0.1)
    assert geometry["ce_angle_deg"] == pytest.approx(35.0, abs=0.5)
    # The sector angles of the rebuilt rim at the level of the head centre (Anda et al.).
    rim = module.rim_points()
    assert np.degrees(np.arccos(-rim["anterior"][2])) == pytest.approx(63.0)
    assert np.degrees(np.arccos(-rim["posterior"][2])) == pytest.approx(105.0)
