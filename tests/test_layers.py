"""The layers run one way (CONTRIBUTING.md, *Layers*; as scikit-fem keeps its own): the engine never
imports the service, no module imports one that imports it back (through any chain, with
function-level imports counted: a cycle deferred into a function is still a cycle), and
no analysis borrows from a sibling analysis. Imports under ``if TYPE_CHECKING:`` count
too (issue 23: two knots hid there, ``results`` <-> ``rbsm`` and ``hip.results`` <->
``hip.analysis``; the types now live below both). The graph is read with ``ast``."""

import ast
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("dea_engine", "service")
#: The analyses: each depends on shared lower modules, never on another analysis.
ANALYSES = ("dea_engine.rbsm", "dea_engine.hip.analysis")
#: A study is built on one analysis (hip_study varies hip_contact requests): it may
#: import that analysis, never the others, and nothing below it imports the study.
STUDIES = {"dea_engine.hip.study": "dea_engine.hip.analysis"}


def _modules() -> dict[str, Path]:
    found = {}
    for package in PACKAGES:
        for path in (ROOT / package).rglob("*.py"):
            name = ".".join(path.relative_to(ROOT).with_suffix("").parts)
            found[name.removesuffix(".__init__")] = path
    return found


def import_graph() -> dict[str, set[str]]:
    """module -> the project modules it imports (at any depth of its code)."""
    modules = _modules()
    graph: dict[str, set[str]] = {name: set() for name in modules}
    for name, path in modules.items():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                graph[name] |= {a.name for a in node.names if a.name in modules}
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    parts = package.split(".")[: len(package.split(".")) - node.level + 1]
                    target = ".".join(parts + ([node.module] if node.module else []))
                else:
                    target = node.module or ""
                submodules = {f"{target}.{a.name}" for a in node.names} & modules.keys()
                if submodules and len(submodules) == len(node.names):
                    graph[name] |= submodules  # `from . import constants`: the submodule only
                elif target in modules:
                    graph[name].add(target)
    return graph


def _cycle_from(graph: dict[str, set[str]], start: str) -> list[str] | None:
    stack = [(start, [start])]
    seen = set()
    while stack:
        node, path = stack.pop()
        for nxt in sorted(graph[node]):
            if nxt == start:
                return [*path, start]
            if nxt not in seen:
                seen.add(nxt)
                stack.append((nxt, [*path, nxt]))
    return None


def _reachable(graph: dict[str, set[str]], start: str) -> set[str]:
    seen, todo = set(), [start]
    while todo:
        for nxt in graph[todo.pop()]:
            if nxt not in seen:
                seen.add(nxt)
                todo.append(nxt)
    return seen


def test_the_engine_never_imports_the_service():
    graph = import_graph()
    wrong = sorted(
        (m, t)
        for m, targets in graph.items()
        for t in targets
        if m.startswith("dea_engine") and t.startswith("service")
    )
    assert wrong == [], wrong


def test_no_module_imports_itself_back():
    graph = import_graph()
    cycles = [cycle for m in sorted(graph) if (cycle := _cycle_from(graph, m))]
    assert cycles == [], " ; ".join(" -> ".join(c) for c in cycles[:5])


def test_no_analysis_depends_on_another():
    graph = import_graph()
    for analysis in ANALYSES:
        others = set(ANALYSES) - {analysis}
        assert not (_reachable(graph, analysis) & others), f"{analysis} reaches {others}"


def test_the_walker_sees_a_cycle_and_a_wrong_way_import():
    """The checks above can fail: on a graph with a cycle and an upward import, they do."""
    graph = {"dea_engine.a": {"dea_engine.b"}, "dea_engine.b": {"dea_engine.a", "service.x"}, "service.x": set()}
    assert _cycle_from(graph, "dea_engine.a") == ["dea_engine.a", "dea_engine.b", "dea_engine.a"]
    assert "service.x" in _reachable(graph, "dea_engine.a")


def test_a_study_stands_on_its_analysis_alone():
    graph = import_graph()
    for study, analysis in STUDIES.items():
        assert analysis in _reachable(graph, study)
        assert not (_reachable(graph, study) & (set(ANALYSES) - {analysis})), f"{study} reaches another analysis"
        users = {m for m in graph if study in graph[m]}
        assert users <= {"dea_engine.api"}, f"{study} is imported from below: {users}"


def _reaches(graph: dict[str, set[str]], start: str, goal: str) -> bool:
    seen, todo = set(), [start]
    while todo:
        node = todo.pop()
        if node == goal:
            return True
        if node not in seen:
            seen.add(node)
            todo.extend(graph.get(node, ()))
    return False


def test_the_architecture_s_arrows_are_the_import_graph_s():
    """docs/architecture.md draws the house; each arrow it names is a dependency the
    code has (direct or through other modules), so the drawing cannot drift unseen."""
    text = (ROOT / "docs" / "architecture.md").read_text()
    (block,) = re.findall(r"```arrows\n(.*?)```", text, re.S)
    arrows = [tuple(part.strip() for part in line.split("->")) for line in block.splitlines() if line.strip()]
    assert len(arrows) >= 10
    graph = import_graph()
    missing = [f"{a} -> {b}" for a, b in arrows if a not in graph or b not in graph or not _reaches(graph, a, b)]
    assert missing == [], missing


def test_the_service_imports_only_the_engine_s_public_modules():
    """Issue 23: the service reached into ``hip.analysis``, ``hip.loads``, ``hip.pictures``
    and ``hip.exports``. It may import only ``dea_engine.PUBLIC_MODULES``, so that the
    engine's inside can change without the service noticing."""
    from dea_engine import PUBLIC_MODULES

    graph = import_graph()
    reached = sorted(
        f"{name} -> {target}"
        for name, targets in graph.items()
        if name.startswith("service")
        for target in targets
        if target.startswith("dea_engine") and target not in PUBLIC_MODULES
    )
    assert reached == [], reached


#: The service's kinds (issue 23, item 3) and the kinds each may import: ``core`` is what
#: the API and the queue share, so it imports neither; the API and the queue meet only
#: in the database (a job row), so neither imports the other; ``serve`` and ``cli``, the
#: entry points, may import all three.
SERVICE_KINDS = {
    "service.core": {"service.core"},
    "service.api": {"service.api", "service.core"},
    "service.queue": {"service.queue", "service.core"},
}


def _kind(module: str) -> str | None:
    return next((k for k in SERVICE_KINDS if module == k or module.startswith(k + ".")), None)


def _wrong_kinds(graph: dict[str, set[str]]) -> list[str]:
    return sorted(
        f"{name} -> {target}"
        for name, targets in graph.items()
        if (kind := _kind(name)) is not None
        for target in targets
        if _kind(target) is not None and _kind(target) not in SERVICE_KINDS[kind]
    )


def test_the_service_s_kinds_import_one_way():
    assert _wrong_kinds(import_graph()) == []
    flat = {m for m in import_graph() if m.startswith("service.") and _kind(m) is None}
    # what is outside the three kinds: the entry points, the migrations and the viewer's assets
    assert {m.split(".")[1] for m in flat} <= {"cli", "serve", "migrations", "viewer"}, flat


def test_the_kinds_check_sees_an_upward_import():
    graph = {"service.core.db": {"service.api.app"}, "service.api.app": {"service.queue.worker"}}
    assert _wrong_kinds(graph) == ["service.api.app -> service.queue.worker", "service.core.db -> service.api.app"]
