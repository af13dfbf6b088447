"""How a hip_contact result is built (dea_engine/hip/results.py), beyond its numbers."""

import gc

from dea_engine import run


def _request() -> dict:
    return {
        "analysis": "hip_contact",
        "geometry": {"kind": "spherical_cap", "radius_mm": 25.0, "axis": [0, 1, 0], "half_angle_deg": 80},
        "mesh": {"element_area_mm2": 4.0},
        "loads": {"cases": [{"label": "a", "force_n": [100, 1500, -300]}, {"label": "b", "force_n": [0, 900, 0]}]},
    }


def test_a_result_goes_to_the_oldest_generation_and_the_collector_is_left_as_it_was():
    result = run(_request())
    oldest = {id(o) for o in gc.get_objects(generation=2)}
    assert id(result) in oldest
    assert id(result["cases"][1]["pressure_mpa"]) in oldest and id(result["mesh"]["faces"][0]) in oldest
    assert gc.isenabled()
    gc.disable()
    try:
        run(_request())
        assert not gc.isenabled()
    finally:
        gc.enable()


def test_a_program_that_froze_objects_keeps_them_frozen():
    held = [[k] for k in range(100)]
    gc.freeze()
    try:
        result = run(_request())
        # Frozen objects are in no generation; unfreeze would have put them in the oldest.
        tracked = {id(o) for o in gc.get_objects()}
        assert not any(id(h) in tracked for h in held)
        assert gc.get_freeze_count() >= len(held)
        assert result["summary"]["cases_converged"] == 2
    finally:
        gc.unfreeze()
