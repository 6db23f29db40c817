"""The engine's layering (issue 19): no import cycles, a driver that knows no stepper, a model
that chooses its own, and one registry of tasks. Before the re-layering the import graph had
three cycles (active_region <-> chebyshev, config <-> jump <-> threshold, the package <-> its
store) and the driver probed its model with hasattr/getattr."""

import ast
from pathlib import Path

import numpy as np
import pytest

import warpcrack
from warpcrack import config
from warpcrack.lattice import Lattice
from warpcrack.loading import CreepLoading, Drive, DynamicLoading, StaticLoading
from warpcrack.models import EveryColumnStepper, MultiRelaxationModel, SingleRelaxationModel
from warpcrack.vitrification import TipVitrification
from warpcrack.window import WindowStepper

PACKAGE = Path(warpcrack.__file__).parent


def import_graph() -> dict:
    """module -> the warpcrack modules it imports, at module level or inside functions alike
    (TYPE_CHECKING blocks excepted)."""
    modules = {}
    for path in PACKAGE.rglob("*.py"):
        parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
        modules[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path
    graph = {}
    for name, path in modules.items():
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        deps = set()
        tree = ast.parse(path.read_text())
        skipped = {id(n) for If in ast.walk(tree) if isinstance(If, ast.If) and "TYPE_CHECKING" in ast.unparse(If.test)
                   for n in ast.walk(If) if n is not If}
        for node in ast.walk(tree):
            if id(node) in skipped:
                continue
            targets = []
            if isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    anchor = package.split(".")[: len(package.split(".")) - (node.level - 1)]
                    base = ".".join(anchor + ([node.module] if node.module else []))
                targets = [f"{base}.{a.name}" if f"{base}.{a.name}" in modules else base for a in node.names]
            elif isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            deps |= {t for t in targets if t in modules and t != name}
        graph[name] = deps
    return graph


def cycles(graph: dict) -> list:
    """The strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on, found = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in graph:
        if v not in index:
            visit(v)
    return found


def test_cycle_finder_finds_a_planted_cycle():
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]


def test_the_package_has_no_import_cycle_not_even_through_lazy_imports():
    graph = import_graph()
    assert "warpcrack.window.chebyshev" in graph and "warpcrack.tasks.jump" in graph
    assert cycles(graph) == []


def test_the_driver_knows_no_stepper_and_no_window():
    deps = import_graph()["warpcrack.simulation"]
    assert not any(d.startswith(("warpcrack.window", "warpcrack.models")) for d in deps), deps
    source = (PACKAGE / "simulation.py").read_text()
    assert "hasattr(" not in source and "getattr(self.model" not in source


def test_every_task_has_its_validate_run_and_report():
    from pathlib import Path

    import warpcrack.tasks
    from warpcrack.tasks import task_module

    modules = sorted(p.stem for p in Path(warpcrack.tasks.__file__).parent.glob("*.py") if p.stem != "__init__")
    assert sorted(config.TASKS) == modules  # the schema's names are the task modules, none stale
    for name in config.TASKS:
        task = task_module(name)
        assert task.NAME == name and all(callable(getattr(task, f)) for f in ("validate", "run", "report"))
    with pytest.raises(KeyError, match="no task 'nope'"):
        task_module("nope")


LATTICE = Lattice(10, 200, 1.0, 50, 5)


def stepper_of(model, loading):
    return model.stepper(LATTICE, Drive.of(loading, LATTICE, 1e5), "cpu")


@pytest.mark.parametrize("integrator", ["rk4", "chebyshev"])
def test_the_multi_model_chooses_its_stepper(integrator):
    static = StaticLoading(np.array([0.2]))
    window = stepper_of(MultiRelaxationModel(100.0, 80.0, 0.32, window_integrator=integrator), static)
    assert isinstance(window, WindowStepper) and window.integrator == integrator
    every = [MultiRelaxationModel(100.0, 80.0, 0.32, far_field_tolerance=None),
             MultiRelaxationModel(100.0, 80.0, 0.32, vitrification=TipVitrification(0.2, 100.0))]
    for model in every:  # asked for, or a split flow the window kernels do not carry
        assert isinstance(stepper_of(model, static), EveryColumnStepper)
    creep = CreepLoading(np.array([20.0]), 100.0, 5.0)  # a force-loaded top: not the far field's driven one
    assert isinstance(stepper_of(MultiRelaxationModel(100.0, 80.0, 0.32), creep), EveryColumnStepper)
    single = SingleRelaxationModel(100.0, 80.0, 0.32)
    assert isinstance(stepper_of(single, DynamicLoading(np.array([0.1]), 0.4)), EveryColumnStepper)


def test_the_model_defaults_are_the_schemas():
    model, schema = MultiRelaxationModel(100.0, 80.0, 0.32), config.MultiModelConfig()
    for key in ("dt_safety", "break_scope", "far_field_tolerance", "window_integrator", "series_tolerance",
                "steps_per_advance"):
        assert getattr(model, key) == getattr(schema, key), key
