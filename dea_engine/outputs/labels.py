"""Names people read: the one table of labels and units for the API's names (activities,
regions, metrics, indices, study axes), used by the pictures, the PDF report, the
command line's summary and the viewer (``viewer/src/labels.js`` is generated from
``TABLE`` by ``python -m dea_engine.outputs.labels``, and a test holds the two equal).

``label(name)`` is the text; ``unit(name)`` the unit (empty for none); ``titled(name)``
"text (unit)". A name not in the table reads as itself with its underscores as spaces
and its unit from its suffix (``_deg`` °, ``_mm`` mm, ``_mpa`` MPa, ...), so that a new
field is readable before it has an entry.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from ..hip.loads import ACTIVITIES as PRESETS

#: Activities (``loads.activity``): each preset's description up to its first comma
#: ("normal walking, 3.9 km/h" reads "normal walking").
ACTIVITIES = {name: description.split(",")[0] for name, (_, description) in PRESETS.items()}
REGIONS = {
    "lateral_roof": "lateral roof",
    "anterior_horn": "anterior horn",
    "medial_roof": "medial roof",
    "posterior_horn": "posterior horn",
}
#: Figures and indices: (label, unit).
FIGURES = {
    "peak_pressure_mpa": ("peak pressure", "MPa"),
    "mean_pressure_mpa": ("mean pressure", "MPa"),
    "contact_area_mm2": ("contact area", "mm²"),
    "contact_area_percent": ("contact area", "%"),
    "peak_exposure_mpa_s": ("peak exposure", "MPa·s"),
    "mean_exposure_mpa_s": ("mean exposure", "MPa·s"),
    "peak_overload_mpa_s": ("peak overload", "MPa·s"),
    "overload_area_mm2": ("overloaded area", "mm²"),
    "edge_force_percent": ("force at the rim", "%"),
    "lesion_peak_pressure_mpa": ("lesion's peak pressure", "MPa"),
    "lesion_exposure_mpa_s": ("lesion's exposure", "MPa·s"),
    "intact_ratio_percent": ("intact ratio", "%"),
    "contact_force_percent_bw": ("contact force", "% BW"),
    "lateral_ce_deg": ("lateral CE angle", "°"),
    "anterior_coverage_deg": ("anterior coverage", "°"),
    "posterior_coverage_deg": ("posterior coverage", "°"),
    "anterior_sector_deg": ("anterior sector angle (AASA)", "°"),
    "posterior_sector_deg": ("posterior sector angle (PASA)", "°"),
    "inclination_deg": ("inclination", "°"),
    "anteversion_deg": ("anteversion", "°"),
    "head_coverage_percent": ("head coverage", "%"),
    "extrusion_index_percent": ("extrusion index", "%"),
    "tonnis_angle_deg": ("Tönnis angle", "°"),
    "sourcil_roundness_index_percent": ("sourcil roundness index", "%"),
    "head_sphericity_mm": ("head asphericity", "mm"),
    "flexion_deg": ("flexion", "°"),
    "extension_deg": ("extension", "°"),
    "abduction_deg": ("abduction", "°"),
    "adduction_deg": ("adduction", "°"),
    "internal_rotation_90_flexion_deg": ("internal rotation at 90° flexion", "°"),
    "external_rotation_deg": ("external rotation", "°"),
    "impinging_frames": ("frames impinging", ""),
}
#: Study axes (``vary[].path``): (label, unit).
AXES = {
    "geometry.correction.lateral_deg": ("lateral correction", "°"),
    "geometry.correction.anterior_deg": ("anterior correction", "°"),
    "geometry.correction.anteversion_deg": ("anteversion correction", "°"),
    "femur.osteotomy.rotation_deg": ("rotational osteotomy (TRO)", "°"),
    "femur.osteotomy.varus_deg": ("varus osteotomy", "°"),
    "cartilage.thickness_mm": ("cartilage thickness", "mm"),
    "youngs_modulus_mpa": ("Young's modulus", "MPa"),
    "poisson_ratio": ("Poisson's ratio", ""),
    "thickness_mm": ("thickness", "mm"),
    "aggregate_modulus_mpa": ("aggregate modulus", "MPa"),
    "beta": ("β", ""),
    "cartilage.youngs_modulus_mpa": ("cartilage modulus", "MPa"),
    "loads.body_weight_n": ("body weight", "N"),
}
#: Units read from a name's suffix, longest first.
SUFFIXES = (
    ("_mpa_s", "MPa·s"),
    ("_mm2", "mm²"),
    ("_percent", "%"),
    ("_mpa", "MPa"),
    ("_deg", "°"),
    ("_mm", "mm"),
    ("_n", "N"),
    ("_s", "s"),
)
TABLE = {
    "activities": ACTIVITIES,
    "regions": REGIONS,
    "figures": {k: list(v) for k, v in FIGURES.items()},
    "axes": {k: list(v) for k, v in AXES.items()},
    "suffixes": [list(s) for s in SUFFIXES],
}


def _parts(name: str) -> tuple[str, str]:
    if name in FIGURES:
        return FIGURES[name]
    if name in AXES:
        return AXES[name]
    if name in ACTIVITIES:
        return ACTIVITIES[name], ""
    if name in REGIONS:
        return REGIONS[name], ""
    last = name.rsplit(".", 1)[-1]
    for suffix, unit in SUFFIXES:
        if last.endswith(suffix):
            return last[: -len(suffix)].replace("_", " "), unit
    return last.replace("_", " "), ""


def label(name: str) -> str:
    """The text a person reads for an API name (module docstring)."""
    return _parts(name)[0]


def unit(name: str) -> str:
    """The name's unit ("" for none)."""
    return _parts(name)[1]


def titled(name: str) -> str:
    """ "label (unit)", or the label alone for a name without a unit."""
    text, of = _parts(name)
    return f"{text} ({of})" if of else text


def case_label(case_label_text: str) -> str:
    """A cycle frame's label ("normal_walking 19%") with its activity named ("normal walking 19%")."""
    activity, _, rest = case_label_text.partition(" ")
    return f"{ACTIVITIES[activity]} {rest}".strip() if activity in ACTIVITIES else case_label_text


def javascript() -> str:
    """``viewer/src/labels.js``: the table, and the same three functions."""
    return (
        "// Generated by `python -m dea_engine.outputs.labels` from dea_engine/outputs/labels.py: do not edit.\n"
        f"export const TABLE = {json.dumps(TABLE, ensure_ascii=False, indent=1)};\n\n"
        "function parts(name) {\n"
        "  const f = TABLE.figures[name] || TABLE.axes[name];\n"
        "  if (f) return f;\n"
        '  if (TABLE.activities[name]) return [TABLE.activities[name], ""];\n'
        '  if (TABLE.regions[name]) return [TABLE.regions[name], ""];\n'
        '  const last = name.split(".").pop();\n'
        "  for (const [suffix, unit] of TABLE.suffixes) {\n"
        '    if (last.endsWith(suffix)) return [last.slice(0, -suffix.length).replaceAll("_", " "), unit];\n'
        "  }\n"
        '  return [last.replaceAll("_", " "), ""];\n'
        "}\n\n"
        "export const label = (name) => parts(name)[0];\n"
        "export const unit = (name) => parts(name)[1];\n"
        "export function titled(name) {\n"
        "  const [text, of] = parts(name);\n"
        "  return of ? `${text} (${of})` : text;\n"
        "}\n"
        "export function caseLabel(text) {\n"
        '  const [activity, ...rest] = text.split(" ");\n'
        '  return TABLE.activities[activity] ? [TABLE.activities[activity], ...rest].join(" ") : text;\n'
        "}\n"
    )


if __name__ == "__main__":
    target = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[2] / "viewer/src/labels.js"
    target.write_text(javascript())
    print(f"wrote {target}")
