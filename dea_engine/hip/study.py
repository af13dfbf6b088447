"""The ``"hip_study"`` analysis: one request, a grid of variants of a ``hip_contact``
request, and the best of them under bounds (CONTRACT.md, "Planning additions").

request -> every variant built and checked (none solved before all are) -> each
solved as a hip_contact request -> summaries, indices, feasibility -> the best (and,
with ``objective.refine``, a bounded local search from it) -> the baseline's and the
best's complete results.

A study is built on the hip_contact analysis (``hip.analysis``), never the other way.
Variants that differ only in their ``geometry.correction`` share one meshing: the
correction turns the meshed socket (``hip.correction``), so a study over corrections
meshes once.

Refinement. The BGS searches a continuum, not a grid. With ``refine``, the axes of two
or more values are searched by Nelder–Mead (scipy.optimize, derivative-free: the peak
pressure is piecewise smooth in the correction, as the contact set changes), within the
grid's bounds, from the best variant, its first simplex one grid step along each axis.
An infeasible or unconverged point counts as +inf. It stops after
``objective.refine_evaluations`` solves at most (24 by default), and its point replaces
nothing: ``best`` stays the grid's, and ``refined`` says what the search found and whether it improved on it.
"""

from __future__ import annotations

import copy
import itertools
import json
import math
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import minimize

from .. import constants, cost
from ..errors import FieldProblem, InputError
from ..foundations import foundation_of
from ..schemas import INDEX_NAMES, Correction, HipRequest, HipStudyRequest, Objective, parse
from ..version import __version__
from . import analysis, femur
from .analysis import frames_for
from .correction import corrected
from .geometry import Articulation
from .results import as_lists

#: A study whose axes reach outside ``geometry.correction`` copies and parses its base per
#: variant, and the API does so for every variant at submission: the copies' JSON size
#: together at most. Measured: 60 MB of copies (238 variants of a 250 kB CT mesh) took
#: 12 s and 251 MB; 4 MB takes under 1 s. 400 variants of a radiograph (~4 kB) fit.
MAX_COPIED_BYTES = 4_000_000
#: Summary metrics that need a whole activity cycle, and those that need a threshold.
CYCLE_METRICS = ("peak_exposure_mpa_s", "mean_exposure_mpa_s", "peak_overload_mpa_s", "lesion_exposure_mpa_s")
THRESHOLD_METRICS = ("peak_overload_mpa_s", "overload_area_mm2")
LESION_METRICS = ("lesion_peak_pressure_mpa", "lesion_exposure_mpa_s", "intact_ratio_percent")

Progress = Callable[[int, int], None]


# ---------------------------------------------------------------- variants


def set_path(document: dict, path: str, value: float, where: str) -> None:
    """Put ``value`` at the dotted ``path`` of ``document`` (list positions as numbers).
    Missing objects on the way are made (``geometry.correction`` need not be in the
    base); a missing list position, or a path through a number, is an ``InputError``
    at ``where``."""
    parts = path.split(".")
    node: object = document
    for k, part in enumerate(parts):
        last = k == len(parts) - 1
        here = ".".join(parts[: k + 1])
        if isinstance(node, list):
            if not part.isdigit() or int(part) >= len(node):
                raise InputError.at(where, f"{here}: the list has {len(node)} items; {part!r} is not a position in it")
            if last:
                node[int(part)] = value
            else:
                node = node[int(part)]
        elif isinstance(node, dict):
            if last:
                if isinstance(node.get(part), (dict, list)):
                    raise InputError.at(where, f"{here} is an object or a list, not a number")
                node[part] = value
            else:
                node = node.setdefault(part, {})
        else:
            raise InputError.at(where, f"{here}: {'.'.join(parts[:k])} is a number, not an object or a list")


def _with_values(base: dict, study: HipStudyRequest, values: tuple[float, ...]) -> dict:
    """A copy of the base document with a variant's values put at their axes' paths."""
    document = copy.deepcopy(base)
    for i, (axis, value) in enumerate(zip(study.vary, values, strict=True)):
        set_path(document, axis.path, value, f"vary[{i}].path")
    return document


def variant_request(base: dict, study: HipStudyRequest, values: tuple[float, ...], where: str) -> HipRequest:
    """The checked hip_contact request of one variant (``InputError`` naming the axis,
    its path and the value): the base with the values put at their paths, parsed whole."""
    document = _with_values(base, study, values)
    try:
        req = parse(HipRequest, document)
    except InputError as error:
        raise InputError([_blame(study, values, problem, where) for problem in error.problems]) from None
    assert isinstance(req, HipRequest)
    return req


def variant_document(request: dict, index: int) -> dict:
    """The hip_contact request (a JSON document, as a client would send it) of a study's
    variant ``index`` (grid order, as ``variants[]``): the base with that variant's values
    put at their paths. ``InputError`` for a bad study, or at ``variant`` for an index
    outside the grid. The document solves to that variant's complete result."""
    study = parse(HipStudyRequest, request)
    assert isinstance(study, HipStudyRequest)
    values = grid(study)
    if not 0 <= index < len(values):
        raise InputError.at("variant", f"the study has variants 0 to {len(values) - 1}, not {index}")
    variant_request(request["base"], study, values[index], "variant")  # refused, naming the axis, if it is bad
    return _with_values(request["base"], study, values[index])


class Variants:
    """Builds a study's variants. When every axis is an angle of ``geometry.correction``
    (a plan), a variant is the parsed base with only its correction parsed anew and
    replaced: it shares the base's geometry (a CT mesh is not copied 400 times) and its
    meshing. Otherwise each variant is the base copied, changed and parsed whole; those
    copies together are bounded by ``MAX_COPIED_BYTES``."""

    CORRECTION = "geometry.correction."

    def __init__(self, study: HipStudyRequest, base: dict) -> None:
        self.study, self.base = study, base
        self.only_correction = self.varies_only_the_correction(study)
        if not self.only_correction:
            size = len(json.dumps(base))
            count = int(np.prod([len(a.values) for a in study.vary]))
            if size * count > MAX_COPIED_BYTES:
                raise InputError.at(
                    "vary",
                    f"{count} variants of a {size / 1e6:.2g} MB base: each is a copy when an axis is outside "
                    f"geometry.correction, {size * count / 1e6:.0f} MB in all; at most {MAX_COPIED_BYTES / 1e6:.0f} "
                    "MB: fewer variants, or a smaller base",
                )

    def build(self, values: tuple[float, ...], where: str) -> HipRequest:
        if not self.only_correction:
            return variant_request(self.base, self.study, values, where)
        base = self.study.base
        current = base.geometry.correction
        angles = {} if current is None else current.model_dump()
        for i, (axis, value) in enumerate(zip(self.study.vary, values, strict=True)):
            name = axis.path.removeprefix(self.CORRECTION)
            if "." in name:
                raise InputError.at(f"vary[{i}].path", f"{axis.path}: the correction's angles are numbers")
            angles[name] = value
        try:
            correction = parse(Correction, angles)
        except InputError as error:
            problems = [FieldProblem(f"geometry.correction.{p.field}", p.message) for p in error.problems]
            raise InputError([_blame(self.study, values, p, where) for p in problems]) from None
        geometry = base.geometry.model_copy(update={"correction": correction})
        return base.model_copy(update={"geometry": geometry})

    @classmethod
    def varies_only_the_correction(cls, study: HipStudyRequest) -> bool:
        """Every axis turns the socket (a correction): one articulation serves all variants."""
        return all(a.path.startswith(cls.CORRECTION) for a in study.vary)

    def geometry_key(self, req: HipRequest) -> str:
        """Requests with the same key have the same uncorrected articulation."""
        return "base" if self.only_correction else Articulations.key(req)

    def result_key(self, req: HipRequest) -> str:
        """Requests with the same key have the same result (no correction = all zeros)."""
        if not self.only_correction:
            return _key(req)
        c = req.geometry.correction
        return json.dumps([0.0, 0.0, 0.0] if c is None else [c.lateral_deg, c.anterior_deg, c.anteversion_deg])


def _blame(study: HipStudyRequest, values: tuple[float, ...], problem: FieldProblem, where: str) -> FieldProblem:
    """A problem of a variant, at the axis whose path it is under (else at ``where``)."""
    for i, (axis, value) in enumerate(zip(study.vary, values, strict=True)):
        if (
            problem.field == axis.path
            or problem.field.startswith(axis.path + ".")
            or axis.path.startswith(problem.field + ".")
        ):
            if problem.message.startswith("unknown field"):  # the path, not its value, is wrong
                return FieldProblem(f"vary[{i}].path", f"{axis.path}: {problem.message}")
            j = study.vary[i].values.index(value) if value in study.vary[i].values else None
            at = f"vary[{i}].values" + ("" if j is None else f"[{j}]")
            return FieldProblem(at, f"{axis.path} = {value:g}: {problem.message}")
    setting = ", ".join(f"{a.path} = {v:g}" for a, v in zip(study.vary, values, strict=True))
    return FieldProblem(where, f"with {setting}: base.{problem.field}: {problem.message}")


def grid(study: HipStudyRequest) -> list[tuple[float, ...]]:
    """The variants' values, the Cartesian product of the axes (first axis slowest). An
    axis whose path another axis has, or that repeats a value, is refused: its variants
    would be the same request under different values, or the same row twice."""
    problems = []
    for i, axis in enumerate(study.vary):
        first = next(j for j, other in enumerate(study.vary) if other.path == axis.path)
        if first < i:
            problems.append(FieldProblem(f"vary[{i}].path", f"{axis.path} is already varied by vary[{first}]"))
        repeated = sorted(v for v, n in Counter(axis.values).items() if n > 1)
        if repeated:
            listed = ", ".join(f"{v:g}" for v in repeated)
            problems.append(
                FieldProblem(f"vary[{i}].values", f"{listed} given more than once: the variants would repeat")
            )
    if problems:
        raise InputError(problems)
    count = int(np.prod([len(a.values) for a in study.vary]))
    if count > constants.MAX_VARIANTS:
        raise InputError.at("vary", f"{count} variants; a study has at most {constants.MAX_VARIANTS}")
    return list(itertools.product(*(a.values for a in study.vary)))


def index_changes(index: str, path: str) -> bool:
    """Whether varying ``path`` (a study axis) can change the index ``index``: the head's
    asphericity only with the head; the head's coverage and the sourcil's roundness not
    with a correction (it turns the socket about the head's centre, which keeps both);
    the range of motion with the socket or the femur (not its lesion); the coverage
    indices with the socket's geometry."""
    if index == "head_sphericity_mm":
        return path.startswith("geometry.head")
    if index == "sourcil_roundness_index_percent":
        return path.startswith("geometry.sourcil_mm")
    if index == "head_coverage_percent":
        return path.startswith("geometry.") and not path.startswith("geometry.correction")
    if index in femur.MOTIONS:
        return path.startswith(("geometry.", "femur.")) and not path.startswith("femur.lesion")
    return path.startswith("geometry.")


def _unchangeable(study: HipStudyRequest, objective: Objective) -> list[FieldProblem]:
    """The bounds on an index that no axis of the study can change (``index_changes``):
    such a bound leaves every variant feasible, or none, and says nothing about which."""
    paths = [axis.path for axis in study.vary]
    return [
        FieldProblem(
            f"objective.subject_to[{k}].metric",
            f"no axis of this study can change {bound.metric} (axes: {', '.join(paths)}): a bound on it "
            "leaves every variant feasible, or none; bound it in the base request's own terms, or vary what "
            "changes it",
        )
        for k, bound in enumerate(objective.subject_to)
        if bound.metric in INDEX_NAMES and not any(index_changes(bound.metric, path) for path in paths)
    ]


def check_objective(study: HipStudyRequest) -> None:
    """Refuse metrics the base request cannot have (exposure needs a cycle, overload a
    threshold, a lesion's figures a lesion) and bounds on an index no axis can change."""
    objective = study.objective
    if objective is None:
        return
    base = study.base
    cycle = getattr(base.loads, "frames", None) == "cycle"
    named = [("objective." + ("minimise" if objective.minimise else "maximise"), objective.metric)]
    named += [(f"objective.subject_to[{k}].metric", b.metric) for k, b in enumerate(objective.subject_to)]
    problems = []
    for path, metric in named:
        if metric in CYCLE_METRICS and not cycle:
            problems.append(FieldProblem(path, f'{metric} needs a whole cycle: base.loads.frames = "cycle"'))
        if metric in THRESHOLD_METRICS and base.metrics.threshold_mpa is None:
            problems.append(FieldProblem(path, f"{metric} needs base.metrics.threshold_mpa"))
        if metric in LESION_METRICS and (base.femur is None or base.femur.lesion is None):
            problems.append(FieldProblem(path, f"{metric} needs base.femur.lesion"))
    problems += _unchangeable(study, objective)
    if problems:
        raise InputError(problems)


def _key(req: HipRequest) -> str:
    """Requests with the same key have the same result (no correction = all zeros)."""
    dumped = req.model_dump()
    correction = dumped["geometry"].get("correction") or {}
    dumped["geometry"]["correction"] = {
        k: correction.get(k, 0.0) for k in ("lateral_deg", "anterior_deg", "anteversion_deg")
    }
    return json.dumps(dumped, sort_keys=True)


class Articulations:
    """Meshes each distinct uncorrected geometry once (the last few kept), turns it per
    variant."""

    def __init__(self, variants: Variants, keep: int = 4) -> None:
        self.variants, self.keep = variants, keep
        self.meshed: dict[str, Articulation] = {}

    @staticmethod
    def key(req: HipRequest) -> str:
        """Requests with the same key have the same uncorrected articulation."""
        geometry = req.geometry.model_dump(exclude={"correction"})
        return json.dumps([geometry, req.mesh.element_area_mm2], sort_keys=True)

    def uncorrected(self, req: HipRequest) -> Articulation:
        key = self.variants.geometry_key(req)
        if key not in self.meshed:
            if len(self.meshed) >= self.keep:
                self.meshed.pop(next(iter(self.meshed)))
            self.meshed[key] = analysis.uncorrected_articulation(req.geometry, req.mesh.element_area_mm2)
        return self.meshed[key]

    def __call__(self, req: HipRequest) -> Articulation:
        return corrected(self.uncorrected(req), req.geometry.correction)


@dataclass(frozen=True, eq=False)
class Checked:
    """A study with every variant built, checked and meshed where they differ."""

    study: HipStudyRequest
    builder: Variants
    variants: list[tuple[tuple[float, ...], HipRequest]]
    meshes: Articulations
    elements: int  # the most of one variant (or the base)
    frames: int  # the most of one variant (or the base)
    in_grid: bool  # the base is one of the variants (its result is a row's)

    @property
    def units(self) -> int:
        """Progress units: the variants, the base when it is not one, the refinement's
        solves at most."""
        objective = self.study.objective
        refine = objective.refine_evaluations if objective is not None and objective.refine else 0
        return len(self.variants) + (0 if self.in_grid else 1) + refine


def checked_variants(request: dict, max_elements: int | None = None) -> Checked:
    """Every variant built, checked and meshed where they differ (``InputError`` on the
    first bad variant, naming it), nothing solved."""
    study = parse(HipStudyRequest, request)
    assert isinstance(study, HipStudyRequest)
    if study.base.cross_check is not None:
        raise InputError.at(
            "base.cross_check",
            "a study does not cross-check its variants with finite elements (each would cost seconds): "
            "send the variant you choose as a hip_contact request with cross_check",
        )
    check_objective(study)
    values_of = grid(study)
    builder = Variants(study, request["base"])
    variants = [(values, builder.build(values, f"vary (variant {k})")) for k, values in enumerate(values_of)]
    distinct = {builder.geometry_key(req): req for req in [study.base, *(r for _, r in variants)]}
    if max_elements is not None:
        check_meshing(list(distinct.values()), max_elements)
    for req in [study.base, *(r for _, r in variants)]:
        _named(study, variants, req, analysis.check_foundation)
        _named(study, variants, req, lambda r: femur.femur_of(r.femur, r.geometry))
    counts = [
        _named(study, variants, req, lambda r: len(frames_for(r).labels))
        for req in [study.base, *(r for _, r in variants)]
    ]
    if sum(counts[1:]) > constants.MAX_STUDY_FRAMES:
        raise InputError.at(
            "vary",
            f"{len(variants)} variants make {sum(counts[1:])} frames to solve; a study has at most "
            f'{constants.MAX_STUDY_FRAMES}: fewer variants, or base.loads.frames = "peak"',
        )
    meshes = Articulations(builder)

    def meshed(req: HipRequest) -> int:
        if max_elements is not None:
            analysis.check_elements(req.geometry, req.mesh.element_area_mm2, max_elements)
        return len(meshes.uncorrected(req).areas_mm2)

    elements = max(_named(study, variants, req, meshed) for req in distinct.values())
    _check_heads(study, variants, meshes)
    base_key = builder.result_key(study.base)
    in_grid = any(builder.result_key(req) == base_key for _, req in variants)
    return Checked(study, builder, variants, meshes, elements, max(counts), in_grid)


def _named(study: HipStudyRequest, variants, req: HipRequest, check):
    """``check(req)``, its ``InputError`` naming the base or the variant it is about."""
    try:
        return check(req)
    except InputError as error:
        where = "the base" if req is study.base else f"variant {_index(study, variants, req)}"
        raise InputError([FieldProblem(f"base.{p.field}", f"{where}: {p.message}") for p in error.problems]) from None


def _index(study: HipStudyRequest, variants, req: HipRequest) -> str:
    k = next(k for k, (_, r) in enumerate(variants) if r is req)
    return f"{k} ({_setting(study, variants[k][0])})"


def meshing_estimate(request: dict) -> int:
    """Elements that checking this study meshes, from its numbers alone: the base's
    estimate once if only the correction varies (one articulation), else once for the
    base and once a variant (an upper bound). ``InputError`` if the study does not parse."""
    study = parse(HipStudyRequest, request)
    assert isinstance(study, HipStudyRequest)
    base = analysis.estimate_elements(study.base.geometry, study.base.mesh.element_area_mm2)
    if Variants.varies_only_the_correction(study):
        return base
    return base * (1 + math.prod(len(axis.values) for axis in study.vary))


def _check_heads(study: HipStudyRequest, variants: list, meshes: Articulations) -> None:
    """Each variant's lesion on its head, and its own head not through its turned socket."""
    for req in [study.base, *(r for _, r in variants)]:
        if req.femur is not None and req.femur.lesion is not None:
            _named(study, variants, req, lambda r: femur.femur_of(r.femur, r.geometry, meshes.uncorrected(r).radius_mm))
        if req.geometry.head is not None:
            _named(study, variants, req, lambda r: analysis.head_gaps(r, meshes(r), frames_for(r), check_only=True))


def check_meshing(distinct: list[HipRequest], max_elements: int) -> None:
    """A service's bound: checking a study meshes each distinct geometry once (a
    correction does not make one), so their estimated elements together (no meshing)
    may not exceed what one request may have."""
    total = sum(analysis.estimate_elements(r.geometry, r.mesh.element_area_mm2) for r in distinct)
    if total > max_elements:
        raise InputError.at(
            "vary",
            f"the variants have {len(distinct)} distinct geometries (a correction does not make one), about "
            f"{total} elements to mesh in all; at most {max_elements} are allowed here: vary fewer geometry "
            "values, or the correction instead",
        )


def _setting(study: HipStudyRequest, values) -> str:
    return ", ".join(f"{a.path} = {v:g}" for a, v in zip(study.vary, values, strict=True))


# ---------------------------------------------------------------- objective


def _figure(result: dict, name: str) -> float | None:
    value = result["summary"].get(name, result["geometry"]["indices"].get(name))
    return None if value is None else float(value)


def judge(result: dict, objective: Objective | None) -> tuple[str, bool, list[str]]:
    """(status, feasible, violations) of a variant's result."""
    summary = result["summary"]
    status = "converged" if summary["cases_converged"] == summary["cases"] else "not_converged"
    violations = [] if status == "converged" else [_unconverged(result)]
    if objective is not None:
        if _figure(result, objective.metric) is None:
            violations.append(f"{objective.metric} is null")
        for bound in objective.subject_to:
            value = _figure(result, bound.metric)
            if value is None:
                violations.append(f"{bound.metric} is null")
            elif bound.min is not None and value < bound.min:
                violations.append(f"{bound.metric} = {value:.4g} < {bound.min:g}")
            elif bound.max is not None and value > bound.max:
                violations.append(f"{bound.metric} = {value:.4g} > {bound.max:g}")
    return status, not violations, violations


def _unconverged(result: dict) -> str:
    failed = [c for c in result["cases"] if c["status"] != "converged"]
    first = failed[0]
    return (
        f"{len(failed)} of {len(result['cases'])} cases have no equilibrium; the first, {first['label']!r}: "
        f"{first['status']}: {first['message']}"
    )


def entry(values, result: dict, objective: Objective | None) -> dict:
    status, feasible, violations = judge(result, objective)
    return {
        "values": list(values),
        "status": status,
        "summary": result["summary"],
        "indices": result["geometry"]["indices"],
        "feasible": feasible,
        "violations": violations,
        "message": None if status == "converged" else violations[0],
        "warnings": result["geometry"]["warnings"],
    }


def _better(a: float, b: float | None, objective: Objective) -> bool:
    return b is None or (a < b if objective.minimise else a > b)


# ---------------------------------------------------------------- run


def validate(request: dict, max_elements: int | None = None) -> dict:
    """Check a study without solving: every variant built, checked and meshed. Its
    ``cases`` are the progress units (variants, the baseline if it is not one of them, the
    refinement's solves at most); ``result_values`` bounds the pressures its result holds
    (the baseline's, the best's and the refined's complete results)."""
    checked = checked_variants(request, max_elements)
    refine = checked.study.objective is not None and checked.study.objective.refine
    return {
        "analysis": "hip_study",
        "variants": len(checked.variants),
        "elements": checked.elements,
        "cases": checked.units,
        "result_values": checked.elements * checked.frames * (3 if refine else 2),
        "estimate": estimate(checked, refine).as_dict(),
    }


def estimate(checked: Checked, refine: bool) -> cost.Estimate:
    """A study's seconds: each of its solves (``units``: the variants, the base when it
    is not one, the refinement's) as one request of its largest variant; its memory: the
    complete results it keeps (the baseline's, the best's and the refined's)."""
    foundation = foundation_of(checked.study.base.cartilage)
    one = foundation.estimate(checked.elements, checked.frames)
    kept = foundation.estimate(checked.elements, checked.frames * (3 if refine else 2))
    return cost.Estimate(one.solver_seconds * checked.units, kept.memory_mb)


class SolvedFrames:
    """Variants that differ in their femur alone (an osteotomy, a lesion) share their
    frames' solution: the femur only reads it (``analysis.Solved``). Called with a
    variant and its articulation: the frames solved for its request without the femur
    (the last two kept, so the grid's inner axis reuses them), or None when no axis is
    the femur's (each variant then solves its own, as before)."""

    def __init__(self, study: HipStudyRequest) -> None:
        self.femoral = any(axis.path.startswith("femur.") for axis in study.vary)
        self.kept: dict[str, analysis.Solved] = {}

    def __call__(self, req: HipRequest, articulation: Articulation) -> analysis.Solved | None:
        if not self.femoral:
            return None
        key = _key(req.model_copy(update={"femur": None}))
        if key not in self.kept:
            if len(self.kept) == 2:
                self.kept.pop(next(iter(self.kept)))
            self.kept[key] = analysis.solved_frames(req, articulation)
        return self.kept[key]


def run(
    request: dict,
    progress: Progress | None = None,
    resume: list[dict] | None = None,
    checkpoint: Callable[[list[dict]], None] | None = None,
    arrays: bool = False,
) -> dict:
    """Solve a hip_study request; the result per the contract (its complete results'
    per-element fields numpy arrays with ``arrays``). ``progress(done, total)``
    counts variants solved (the baseline and the refinement's solves included).

    ``checkpoint(rows)``, when given, is called after each variant of the grid with the
    rows (``variants`` entries) solved so far; ``resume``, such rows from an earlier run
    of the same request, are taken as they are instead of solved again (rows that do not
    match the grid's values are ignored: the run starts afresh). The result is the same
    as a run from the start: the baseline's and the best's complete results, which rows
    do not hold, are solved again when their variant was resumed, and the refinement
    runs again."""
    checked = checked_variants(request)
    kept = (lambda result: result) if arrays else as_lists  # the complete results, as the caller asked
    study, builder, variants, meshes = checked.study, checked.builder, checked.variants, checked.meshes
    base, objective = study.base, study.objective
    refine = objective is not None and objective.refine
    total = checked.units
    resumed = resumable(resume, variants)
    done = len(resumed)

    frames_of = SolvedFrames(study)

    def solve(req: HipRequest) -> dict:
        nonlocal done
        articulation = meshes(req)
        # arrays: a variant's result is read for its figures, and most are then dropped
        result = analysis.solve_request(req, articulation, solved=frames_of(req, articulation), arrays=True)
        done += 1
        if progress is not None:
            progress(min(done, total), total)
        return result

    grid = _solve_grid(checked, resumed, solve, checkpoint)
    entries, baseline = grid.entries, grid.baseline
    best_index, best_value, best_result = grid.best_index, grid.best_value, grid.best_result
    if baseline is None:
        baseline = solve(base if grid.baseline_variant is None else variants[grid.baseline_variant][1])
    if best_index is not None and best_result is None:  # the best's row was resumed
        best_result = baseline if best_index == grid.baseline_variant else solve(variants[best_index][1])

    refined = refined_result = None
    if refine and best_index is not None:
        assert objective is not None and best_value is not None
        start = (entries[best_index], best_result)
        refined, refined_result = refinement(study, builder, start, solve)
    if progress is not None:
        progress(total, total)
    feasible = sum(e["feasible"] for e in entries)
    return {
        "analysis": "hip_study",
        "engine_version": __version__,
        "axes": [a.model_dump() for a in study.vary],
        "objective": None if objective is None else objective.model_dump(),
        "variants": entries,
        "best": None if best_index is None else {"variant": best_index, "values": entries[best_index]["values"]},
        "summary": {
            "variants": len(entries),
            "converged": sum(e["status"] == "converged" for e in entries),
            "feasible": feasible,
            "best_value": best_value,
            "baseline_value": None if objective is None else _figure(baseline, objective.metric),
        },
        "refined": refined,
        "baseline": kept(baseline),
        "best_result": kept(best_result),
        "refined_result": kept(refined_result),
    }


@dataclass
class _Grid:
    """A study's grid solved: its rows, the baseline's result (None when its row was
    resumed) and the first variant that is the baseline, and the feasible best by the
    objective (its variant, value and result; the result None when resumed)."""

    entries: list[dict] = field(default_factory=list)
    baseline: dict | None = None
    baseline_variant: int | None = None
    best_index: int | None = None
    best_value: float | None = None
    best_result: dict | None = None


def _solve_grid(checked: Checked, resumed: list[dict], solve, checkpoint) -> _Grid:
    """Each variant solved in order (or its row taken from ``resumed``), the rows passed
    to ``checkpoint`` after each solve, the baseline and the best kept as they come."""
    objective = checked.study.objective
    base_key = checked.builder.result_key(checked.study.base)
    grid = _Grid()
    for k, (values, req) in enumerate(checked.variants):
        result = None if k < len(resumed) else solve(req)
        grid.entries.append(resumed[k] if result is None else entry(values, result, objective))
        if checkpoint is not None and result is not None:
            checkpoint(grid.entries)
        if checked.builder.result_key(req) == base_key and grid.baseline_variant is None:
            grid.baseline, grid.baseline_variant = result, k  # None when resumed: solved again
        if objective is not None and grid.entries[-1]["feasible"]:
            value = _row_figure(grid.entries[-1], objective.metric)
            assert value is not None
            if _better(value, grid.best_value, objective):
                grid.best_index, grid.best_value, grid.best_result = k, value, result
    return grid


def resumable(rows: list[dict] | None, variants: list[tuple[tuple[float, ...], HipRequest]]) -> list[dict]:
    """The rows of an earlier run that match this grid, in order: all of them, or none if
    any row's values are not its variant's (a checkpoint of another grid)."""
    rows = rows or []
    if len(rows) > len(variants):
        return []
    for row, (values, _) in zip(rows, variants, strict=False):
        if [float(v) for v in row.get("values", ())] != [float(v) for v in values]:
            return []
    return list(rows)


def _row_figure(row: dict, name: str) -> float | None:
    """A metric of a variant's row (``entry``): its summary's or its indices', as
    ``_figure`` reads them from the complete result."""
    value = row["summary"].get(name, row["indices"].get(name))
    return None if value is None else float(value)


def refinement(study: HipStudyRequest, builder: Variants, best: tuple[dict, dict], solve):
    """Nelder–Mead within the grid's bounds from the best variant (``best``: its entry
    and result), module docstring. Returns (``refined``, its result, or None when the
    search found nothing better than the grid's best)."""
    objective = study.objective
    assert objective is not None
    best_entry, best_result = best
    start = tuple(best_entry["values"])
    free = [i for i, a in enumerate(study.vary) if len(set(a.values)) > 1]
    if not free:
        return None, None
    low = np.array([min(study.vary[i].values) for i in free])
    high = np.array([max(study.vary[i].values) for i in free])
    x0 = np.array([start[i] for i in free], dtype=np.float64)
    sign = 1.0 if objective.minimise else -1.0
    budget = objective.refine_evaluations
    seen: dict[tuple[float, ...], tuple[float, dict | None, dict | None]] = {}

    def values_at(x) -> tuple[float, ...]:
        values = list(start)
        for i, v in zip(free, np.clip(x, low, high), strict=True):
            values[i] = float(v)
        return tuple(values)

    def cost(x) -> float:
        values = values_at(x)
        key = tuple(round(v, 9) for v in values)
        if key not in seen:
            if len(seen) > budget:  # the start is in it
                return np.inf
            try:
                req = builder.build(values, "vary")
            except InputError:
                seen[key] = (np.inf, None, None)
            else:
                result = solve(req)
                item = entry(values, result, objective)
                value = _figure(result, objective.metric)
                seen[key] = (sign * value if item["feasible"] and value is not None else np.inf, item, result)
        return seen[key][0]

    simplex = [x0]
    for j, i in enumerate(free):
        steps = sorted({abs(b - a) for a, b in itertools.pairwise(sorted(set(study.vary[i].values)))})
        step = np.zeros(len(free))
        step[j] = steps[0] if x0[j] + steps[0] <= high[j] else -steps[0]
        simplex.append(np.clip(x0 + step, low, high))
    start_value = _figure(best_result, objective.metric)
    assert start_value is not None
    seen[tuple(round(v, 9) for v in start)] = (sign * start_value, best_entry, best_result)
    fit = minimize(
        cost,
        x0,
        method="Nelder-Mead",
        bounds=list(zip(low, high, strict=True)),
        options={"initial_simplex": np.array(simplex), "maxfev": 4 * budget, "xatol": 0.05, "fatol": 1e-4},
    )
    best_key = min(seen, key=lambda k: seen[k][0])
    value, item, result = seen[best_key]
    improved = bool(value < sign * start_value)
    refined = {
        "values": list(best_key) if item is None else item["values"],
        "improved": improved,
        "value": None if not np.isfinite(value) else sign * value,
        "evaluations": len(seen) - 1,
        "search_message": f"stopped at the cap of {budget} solves (objective.refine_evaluations)"
        if len(seen) > budget
        else str(fit.message),
    }
    if item is not None:
        refined |= {k: item[k] for k in ("status", "summary", "indices", "feasible")}
    return refined, result if improved else None
