"""Text summaries of a contract result, a few lines for a person (``dea solve --summary``),
and of the activity presets (``dea activities``)."""

from __future__ import annotations

from . import labels


def summary_lines(result: dict) -> list[str]:
    """A short human summary of a result."""
    lines = [f"{result['analysis']} (engine {result['engine_version']})"]
    if result["analysis"] == "hip_contact":
        return lines + hip_summary_lines(result)
    if result["analysis"] == "hip_study":
        return lines + study_summary_lines(result)
    if result["analysis"] == "hip_cohort":
        return lines + cohort_summary_lines(result)
    for case in result["cases"]:
        lines.append(f"case {case['label']!r}: {case['status']} after {case['iterations']} iterations")
        if case["status"] != "converged":
            lines.append(f"  {case['message']}")
            continue
        lines.append(
            f"  force balance error {case['force_balance_error_n']:.3g} N, "
            f"moment balance error {case['moment_balance_error_nmm']:.3g} N·mm"
        )
        for name, body in (case.get("bodies") or {}).items():
            disp = ", ".join(f"{v:.4g}" for v in body["displacement_mm"])
            lines.append(f"  body {name}: displacement [{disp}] mm, rotation {body['rotation_rad']} rad")
        zones = case.get("zones") or {}
        if zones:
            lines.append("  zone   mean σn (MPa)   sum σn (MPa)   max slip (mm)")
            for name, zone in zones.items():
                lines.append(
                    f"  {name:>5}  {zone['mean_normal_stress_mpa']:13.3f}  {zone['sum_normal_stress_mpa']:13.2f}"
                    f"  {zone['max_slip_mm']:14.3e}"
                )
        for warning in case.get("warnings", []):
            lines.append(f"  warning: {warning}")
    return lines


def hip_summary_lines(result: dict) -> list[str]:
    g = result["geometry"]
    lines = [
        f"head radius {g['head_radius_mm']:.2f} mm, articular area {g['articular_area_mm2']:.0f} mm², "
        f"{g['elements']} elements" + (f", CE angle {g['ce_angle_deg']:.1f}°" if g["ce_angle_deg"] is not None else "")
    ]
    lines += [f"warning: {w}" for w in g["warnings"]]
    shown = result["cases"] if len(result["cases"]) <= 12 else []
    for case in shown:
        if case["status"] != "converged":
            lines.append(f"case {case['label']!r}: {case['status']}: {case['message']}")
            continue
        lines.append(
            f"case {case['label']!r}: peak {case['peak_pressure_mpa']:.3f} MPa ({labels.label(case['peak_region'])}), "
            f"contact {case['contact_area_percent']:.1f} %, mean {case['mean_pressure_mpa']:.3f} MPa, "
            f"balance error {case['force_balance_error_n']:.2g} N, {case['iterations']} iterations"
        )
    s = result["summary"]
    if s["peak_pressure_mpa"] is not None:
        cycle = f" at {s['cycle_percent']:g} % of the cycle" if s["cycle_percent"] is not None else ""
        force = f", contact force {s['contact_force_percent_bw']:.0f} %BW" if s["contact_force_percent_bw"] else ""
        lines.append(
            f"summary: peak {s['peak_pressure_mpa']:.3f} MPa ({labels.label(s['peak_region'])}) "
            f"in {labels.case_label(s['peak_case'])!r}"
            f"{cycle}, contact area {s['contact_area_percent']:.1f} %{force}; "
            f"{s['cases_converged']} of {s['cases']} cases converged"
        )
    else:
        lines.append(f"summary: no case converged ({s['cases']} cases)")
    if s.get("peak_exposure_mpa_s") is not None:
        lines.append(
            f"exposure over the {result['loads']['cycle_duration_s']:g} s cycle: peak {s['peak_exposure_mpa_s']:.3f}, "
            f"mean {s['mean_exposure_mpa_s']:.3f} MPa·s"
            + (" (the duration is ASSUMED)" if result["loads"].get("cycle_duration_assumed") else "")
        )
    if s.get("threshold_mpa") is not None:
        overload = "" if s["peak_overload_mpa_s"] is None else f"peak overload {s['peak_overload_mpa_s']:.3f} MPa·s, "
        lines.append(f"above {s['threshold_mpa']:g} MPa: {overload}{s['overload_area_mm2']:.0f} mm² ever above")
    indices = g.get("indices") or {}
    if indices:
        shown_indices = [
            ("CE", "lateral_ce_deg"),
            ("anterior coverage", "anterior_coverage_deg"),
            ("AASA", "anterior_sector_deg"),
            ("PASA", "posterior_sector_deg"),
            ("inclination", "inclination_deg"),
            ("anteversion", "anteversion_deg"),
        ]
        text = ", ".join(f"{name} {_deg(indices[key])}" for name, key in shown_indices)
        lines.append(f"indices: {text}, head coverage {indices['head_coverage_percent']:.1f} %")
    if g.get("correction"):
        c = g["correction"]
        lines.append(
            f"correction: lateral {c['lateral_deg']:g}°, anterior {c['anterior_deg']:g}°, "
            f"anteversion {c['anteversion_deg']:g}°"
        )
    if result["loads"]["posture_assumed"]:
        lines.append("note: the hip posture is the engine's ASSUMED typical posture (see `dea activities`)")
    return lines + cross_check_lines(result.get("cross_check"))


def cross_check_lines(fe: dict | None) -> list[str]:
    """The finite-element twin, against the DEA."""
    if fe is None:
        return []
    if fe["status"] != "converged":
        return [f"FE twin on {fe['case']!r}: {fe['status']}: {fe['message']} (the DEA result stands)"]
    refinement = fe["refinement"]
    moved = refinement["peak_change_percent"]
    return [
        f"FE twin on {fe['case']!r}: peak {fe['peak_pressure_mpa']:.3f} MPa, "
        f"contact {fe['contact_area_percent']:.1f} %; "
        f"DEA − FE: peak {fe['peak_difference_percent']:+.1f} %, area {fe['area_difference_percent']:+.1f} %",
        f"FE twin: {fe['dofs']} unknowns, {fe['seconds']:.1f} s"
        + ("" if moved is None else f"; its peak moved {moved:+.1f} % on the last of {refinement['levels']} levels"),
        *(f"warning: {w}" for w in fe["warnings"]),
    ]


def _deg(value: float | None) -> str:
    return "n/a" if value is None else f"{value:.1f}°"


def _figure(entry: dict, name: str) -> float | None:
    return entry["summary"].get(name, entry["indices"].get(name))


def study_summary_lines(result: dict) -> list[str]:
    """The variants as a table (values, status, the objective and the bounded figures,
    feasible), then the best, the baseline and the refinement."""
    objective = result["objective"]
    metric = (objective["minimise"] or objective["maximise"]) if objective else "peak_pressure_mpa"
    bounded = [b["metric"] for b in objective["subject_to"]] if objective else []
    columns = [metric, *(m for m in dict.fromkeys(bounded) if m != metric)]
    names = [labels.titled(a["path"]) for a in result["axes"]]
    widths = [max(14, len(n)) for n in names] + [max(22, len(labels.titled(c))) for c in columns]
    header = [*names, *(labels.titled(c) for c in columns)]
    lines = ["  ".join(f"{h:>{w}}" for h, w in zip(header, widths, strict=True)) + "  feasible"]
    best = result["best"]["variant"] if result["best"] else None
    lines += [_variant_line(v, columns, k == best, widths) for k, v in enumerate(result["variants"])]
    s = result["summary"]
    lines.append(f"{s['variants']} variants, {s['converged']} converged, {s['feasible']} feasible")
    if result["best"] is not None:
        values = ", ".join(f"{n} = {x:g}" for n, x in zip(names, result["best"]["values"], strict=True))
        lines.append(
            f"best: {values}: {labels.titled(metric)} {s['best_value']:.4g} (baseline {s['baseline_value']:.4g})"
        )
    elif objective is not None:
        lines.append("best: none (no variant is feasible)")
    if result["refined"] is not None:
        lines.append(_refined_line(result["refined"], names, metric))
    return lines


def _variant_line(variant: dict, columns: list[str], best: bool, widths: list[int]) -> str:
    """One row of the table: the values, each column's figure, feasible, best, status;
    each in its column's width (``widths``: the axes', then the columns')."""
    figures = [_figure(variant, column) for column in columns]
    cells = [format(x, "g") for x in variant["values"]] + ["n/a" if f is None else format(f, ".4g") for f in figures]
    return (
        "  ".join(f"{cell:>{width}}" for cell, width in zip(cells, widths, strict=True))
        + f"  {'yes' if variant['feasible'] else 'no'}"
        + ("  <- best" if best else "")
        + ("" if variant["status"] == "converged" else f"  ({variant['status']})")
    )


def _refined_line(refined: dict, names: list[str], metric: str) -> str:
    values = ", ".join(f"{n} = {x:.3g}" for n, x in zip(names, refined["values"], strict=True))
    found = f"{labels.titled(metric)} {refined['value']:.4g}" if refined["value"] is not None else "nothing feasible"
    verdict = "better than the grid's best" if refined["improved"] else "no better than the grid's best"
    return f"refined ({refined['evaluations']} solves): {values}: {found}, {verdict}"


def activities_lines() -> list[str]:
    from ..hip.loads import SOURCE, describe_activities

    lines = [
        f"Forces MEASURED: {SOURCE}.",
        "Postures ASSUMED: typical adult kinematics written for this engine, not measured on that patient;",
        "send your patient's posture as loads.posture or loads.posture_curve.",
        "",
    ]
    lines.append(
        f"{'name':<15} {'peak force':>10} {'at':>5}  assumed posture at the peak (flexion, adduction, rotation)"
    )
    for a in describe_activities():
        p = a["posture_at_peak_deg"]
        lines.append(
            f"{a['name']:<15} {a['peak_force_percent_bw']:>7.1f}%BW {a['peak_cycle_percent']:>4.0f}%  "
            f"{p['flexion_deg']:5.1f}°, {p['adduction_deg']:4.1f}°, {p['rotation_deg']:4.1f}°  "
            f"({a['description']})"
        )
    return lines


def cohort_summary_lines(result: dict) -> list[str]:
    """A cohort's counts, each statistic's n, mean ± sd, median and p5-p95, and each
    failed member with its message."""
    counts = result["summary"]
    lines = [f"{counts['members']} members: {counts['succeeded']} succeeded, {counts['failed']} failed"]
    for name, s in result["statistics"].items():
        if s["n"] == 0:
            lines.append(f"{labels.titled(name)}: no member has it")
            continue
        spread = "" if s["sd"] is None else f" ± {s['sd']:.3g}"
        lines.append(
            f"{labels.titled(name)}: n {s['n']}, mean {s['mean']:.3g}{spread}, median {s['median']:.3g}, "
            f"p5-p95 {s['p5']:.3g}-{s['p95']:.3g}, range {s['min']:.3g}-{s['max']:.3g}"
        )
    lines += [f"member {m['id']!r} failed: {m['message']}" for m in result["members"] if m["status"] == "failed"]
    return lines
