"""Names people read (issue 26): one label table for the pictures, the report, the command
line and the viewer, which gets it as a generated module that must match."""

from __future__ import annotations

from pathlib import Path

from dea_engine.hip.loads import ACTIVITIES
from dea_engine.outputs import labels
from dea_engine.schemas import INDEX_NAMES, SUMMARY_METRICS

ROOT = Path(__file__).resolve().parents[1]


def test_the_viewer_s_labels_are_the_table_s():
    """``viewer/src/labels.js`` is generated (``python -m dea_engine.outputs.labels``): a
    change to the table that was not regenerated fails here."""
    assert (ROOT / "viewer" / "src" / "labels.js").read_text() == labels.javascript()


def test_every_metric_index_activity_and_region_has_a_label_and_a_unit():
    for name in SUMMARY_METRICS + INDEX_NAMES:
        assert name in labels.FIGURES, name
        assert "_" not in labels.label(name), name
    for name in ACTIVITIES:
        assert labels.label(name) == labels.ACTIVITIES[name] and "_" not in labels.label(name)
    assert labels.titled("peak_pressure_mpa") == "peak pressure (MPa)"
    assert labels.titled("lateral_ce_deg") == "lateral CE angle (°)"
    assert labels.titled("geometry.correction.lateral_deg") == "lateral correction (°)"
    assert labels.label("lateral_roof") == "lateral roof"
    assert labels.case_label("normal_walking 19%") == "normal walking 19%"
    assert labels.case_label("my own case") == "my own case"


def test_a_name_without_an_entry_reads_by_its_suffix():
    assert labels.titled("cartilage.some_new_length_mm") == "some new length (mm)"
    assert labels.titled("some_exposure_mpa_s") == "some exposure (MPa·s)"
    assert labels.titled("a_share_percent") == "a share (%)"
    assert labels.titled("count") == "count"
