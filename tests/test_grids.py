"""Sweep grids in the config (warpcrack/grids.py) and the linear list parser (warpcrack/overrides.py)."""

import numpy as np
import pytest
from antlr4 import ParserRuleContext
from hydra.core.override_parser.overrides_parser import OverridesParser
from hydra.core.override_parser.overrides_visitor import HydraOverrideVisitor

from warpcrack import overrides
from warpcrack.config import ConfigError
from warpcrack.tasks import validate

from test_cli import SMALL, cli
from test_config import composed


def literal(values) -> str:
    return "[" + ",".join(repr(float(v)) for v in values) + "]"


@pytest.mark.parametrize("key, grid, values", [
    ("load.strain", "${wc.linspace:0.16,0.31,4096}", np.linspace(0.16, 0.31, 4096)),
    ("load.U", "${wc.geomspace:1e-3,0.25,4096}", np.geomspace(1e-3, 0.25, 4096)),
    ("load.strain", "${wc.linspace:0.2,0.2,1}", np.linspace(0.2, 0.2, 1)),
])
def test_a_grid_is_bitwise_the_literal_list_of_its_values(key, grid, values):
    load = ["load=dynamic"] if key == "load.U" else []
    by_grid = composed(*load, f"{key}={grid}")
    by_list = composed(*load, f"{key}={literal(values)}")
    validate(by_grid)
    a = np.asarray(list(by_grid.load[key.split(".")[1]]), dtype=np.float64)
    b = np.asarray(list(by_list.load[key.split(".")[1]]), dtype=np.float64)
    assert a.size == values.size and a.tobytes() == b.tobytes() == values.tobytes()


@pytest.mark.parametrize("grid, says", [
    ("${wc.linspace:0.16,0.31}", "takes 3 arguments, got 2"),
    ("${wc.linspace:0.16,0.31,0}", "count 0 is not an integer in [1,"),
    ("${wc.linspace:0.16,0.31,2.5}", "count 2.5 is not an integer"),
    ("${wc.linspace:abc,0.31,4}", "start 'abc' is not a finite number"),
    ("${wc.geomspace:0,0.3,4}", "must be non-zero and of one sign"),
    ("${wc.geomspace:-0.1,0.3,4}", "must be non-zero and of one sign"),
])
def test_a_malformed_grid_is_refused_in_one_line_naming_the_key_and_the_form(grid, says):
    with pytest.raises(ConfigError) as err:
        validate(composed(f"load.strain={grid}"))
    message = str(err.value)
    assert "\n" not in message and message.startswith(f"load.strain = {grid} is malformed")
    assert says in message and "allowed ${wc." in message


def test_a_grid_of_bad_values_is_refused_by_the_range_check():
    with pytest.raises(ConfigError, match=r"load.strain\[2\] = 0.32 is out of range"):  # the first bad one
        validate(composed("load.strain=${wc.linspace:0.3,0.33,4}"))  # 0.3, 0.31, 0.32, 0.33: eps_c = 0.32


def test_a_grid_runs_from_the_command_line_and_a_malformed_one_stops_before_compute(tmp_path):
    p = cli(*SMALL, "output.plots=false", "load.strain=${wc.linspace:0.22,0.3,3}", f"hydra.run.dir={tmp_path / 'a'}",
            cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert all(f"{e:.4f}" in p.stdout for e in (0.22, 0.26, 0.30))
    p = cli(*SMALL, "load.strain=${wc.linspace:0.22,0.3}", f"hydra.run.dir={tmp_path / 'b'}", cwd=tmp_path)
    errors = [ln for ln in p.stderr.splitlines() if ln.startswith("warpcrack: error:")]
    assert p.returncode == 2 and len(errors) == 1 and "load.strain = ${wc.linspace:0.22,0.3} is malformed" in errors[0]
    assert "Traceback" not in p.stderr and not (tmp_path / "b" / "results.zarr").exists()


def test_a_grid_in_a_multirun_override_is_one_value_not_a_sweep():
    parsed = OverridesParser.create().parse_overrides(["load.strain=${wc.linspace:0.2,0.3,3}"])
    assert len(parsed) == 1 and not parsed[0].is_sweep_override()
    assert parsed[0].value() == "${wc.linspace:0.2,0.3,3}"


def _parse(values, visit_list) -> tuple[list, int]:
    """(the parsed list, parse-tree children scanned) with ``visit_list`` as Hydra's list visitor."""
    scanned = {"n": 0}
    real_children, real_visit = ParserRuleContext.getChildren, HydraOverrideVisitor.visitListContainer

    def counted(self, *args, **kwargs):
        for child in real_children(self, *args, **kwargs):
            scanned["n"] += 1
            yield child

    ParserRuleContext.getChildren, HydraOverrideVisitor.visitListContainer = counted, visit_list
    try:
        parsed = OverridesParser.create().parse_overrides([f"load.strain={literal(values)}"])[0].value()
    finally:
        ParserRuleContext.getChildren, HydraOverrideVisitor.visitListContainer = real_children, real_visit
    return parsed, scanned["n"]


def hydra_visit_list_container(self, ctx):
    """Hydra 1.3's own visitor, as shipped: the i-th element by ``ctx.element(i)``."""
    ret, idx = [], 0
    while (element := ctx.element(idx)) is not None:
        idx += 1
        ret.append(self.visitElement(element))
    return ret


def test_the_list_parser_returns_what_hydras_own_returns_and_scans_in_linear_time():
    values = np.linspace(0.16, 0.31, 300)
    ours, _ = _parse(values, overrides._visit_list_container)
    hydras, hydra_scans = _parse(values, hydra_visit_list_container)
    assert ours == hydras == values.tolist()
    small, large = (_parse(np.linspace(0.1, 0.2, n), overrides._visit_list_container)[1] for n in (250, 2000))
    assert large <= 8 * small * 1.05 + 50  # 8 times the values, 8 times the scans
    assert hydra_scans > 50 * _parse(values, overrides._visit_list_container)[1]  # what the patch removes
