"""Size guards (issue 31, item 2): every key that sets how much a task allocates is refused before compute, in one
line that names the key and its limit, where the bytes it implies exceed this machine's memory, its beads int32
indices, or a stated cap (1e12 had raised a MemoryError; analysis.static_points only after the whole dynamic run).

Cases are generated: per size key, 1e12; and per bound (memory, with ``physical_memory`` patched small; int32 or the
cap, with it patched huge) the largest value, from the guard's formula, which is accepted, and one more, refused.
"""

from __future__ import annotations

import subprocess
import sys
from dataclasses import dataclass
from functools import lru_cache

import pytest

from warpcrack import config
from warpcrack.config import BYTES_PER_BEAD, INDEX_LIMIT, ConfigError
from warpcrack.tasks import rheology, validate

from test_input_fuzz import composed, with_override

MiB, GiB, UNBOUNDED = 2**20, 2**30, 2**50
N = 10  # lattice.height of every task's composed config
HUGE = 10**12


def widest(replicas: int, memory: int) -> int:
    """The largest W for a run of ``replicas`` lattices of N + 1 rows: W < int32 / (N + 1), replicas x (N + 1) x
    (W + 1) beads within int32 and, at BYTES_PER_BEAD each, within ``memory``."""
    beads = min(INDEX_LIMIT, memory // BYTES_PER_BEAD)
    return min(INDEX_LIMIT // (N + 1) - 1, beads // (replicas * (N + 1)) - 1)


def most_replicas(width: int, memory: int) -> int:
    """The most replicas of an N x ``width`` lattice within int32 beads and ``memory``."""
    return min(INDEX_LIMIT, memory // BYTES_PER_BEAD) // ((N + 1) * (width + 1))


DYNAMIC, THRESHOLD, RHEOLOGY = ("+experiment=dynamic",), ("+experiment=threshold",), ("+experiment=rheology",)
JUMP, ZENER_JUMP, CONFIRM = ("+experiment=jump",), ("+experiment=zener_jump",), ("+experiment=advise",
                                                                                 "advise.confirm=true")
# the default rheology: max(plot_N) = 40, six curves of plot_N and three Zener ratios
FREQUENCY_BYTES, TIME_BYTES = rheology.frequency_bytes(40, 9), rheology.time_bytes(40, 9)
LATTICE_CHECK_ROW = 21  # the default lattice_check.W = 20, plus one
JUMP_STATIC_REPLICAS = 5 + 2  # the multi model's five strains, eps_J and its left limit
ZENER_STATIC_REPLICAS = 12 + 2  # the twelve strains, and the vitrified tip's eps_J and its left limit


@lru_cache(maxsize=None)
def base_config(overrides: tuple):
    return composed(overrides)


DEFAULT_REPLICAS = len(base_config(()).load.strain)  # the default static test's strains


@dataclass(frozen=True)
class Bound:
    key: str
    base: tuple  # the overrides that compose the task that reads the key
    memory: int  # physical_memory() while probing
    largest: int  # the largest value accepted: from the guard's formula
    limit: str  # what the refusal names: "GiB" (memory), "int32", or "cap"


BOUNDS = [
    Bound("lattice.width", (), GiB, widest(DEFAULT_REPLICAS, GiB), "GiB"),
    Bound("lattice.width", (), UNBOUNDED, widest(DEFAULT_REPLICAS, UNBOUNDED), "int32"),
    Bound("analysis.static_points", DYNAMIC, GiB, most_replicas(400, GiB), "GiB"),
    Bound("analysis.static_points", DYNAMIC, UNBOUNDED, most_replicas(400, UNBOUNDED), "int32"),
    Bound("analysis.static_width", DYNAMIC, UNBOUNDED, INDEX_LIMIT // (N + 1) - 1, "int32"),
    Bound("threshold.points", THRESHOLD, GiB, most_replicas(400, GiB), "GiB"),
    Bound("threshold.points", THRESHOLD, UNBOUNDED, most_replicas(400, UNBOUNDED), "int32"),
    Bound("rheology.frequencies", RHEOLOGY, GiB, GiB // FREQUENCY_BYTES, "GiB"),
    Bound("rheology.frequencies", RHEOLOGY, UNBOUNDED, rheology.MAX_GRID_POINTS, "cap"),
    Bound("rheology.times", RHEOLOGY, 256 * MiB, 256 * MiB // TIME_BYTES, "GiB"),
    Bound("rheology.times", RHEOLOGY, UNBOUNDED, rheology.MAX_GRID_POINTS, "cap"),
    Bound("rheology.lattice_check.N", RHEOLOGY, 64 * MiB,
          64 * MiB // (rheology.LATTICE_CHECK_BYTES_PER_BEAD * LATTICE_CHECK_ROW), "GiB"),
    Bound("rheology.lattice_check.N", RHEOLOGY, UNBOUNDED, rheology.LATTICE_CHECK_MAX_BEADS // LATTICE_CHECK_ROW,
          "cap"),
    Bound("rheology.lattice_check.W", RHEOLOGY, UNBOUNDED, rheology.LATTICE_CHECK_MAX_WIDTH, "cap"),
    *(Bound(f"jump.{model}.width", JUMP, memory, widest(1, memory), limit)
      for model in ("single", "multi") for memory, limit in ((GiB, "GiB"), (UNBOUNDED, "int32"))),
    # (its int32 bound, 27.9 million columns, is refused in the over case only: accepted, jump.validate would
    # solve the equilibrium of that lattice for eps_0)
    Bound("jump.static_width", JUMP, 64 * MiB, widest(JUMP_STATIC_REPLICAS, 64 * MiB), "GiB"),
    Bound("zener_jump.static_width", ZENER_JUMP, GiB, widest(ZENER_STATIC_REPLICAS, GiB), "GiB"),
    Bound("zener_jump.static_width", ZENER_JUMP, UNBOUNDED, widest(ZENER_STATIC_REPLICAS, UNBOUNDED), "int32"),
    Bound("zener_jump.dynamic_width", ZENER_JUMP, GiB, widest(1, GiB), "GiB"),
    Bound("zener_jump.dynamic_width", ZENER_JUMP, UNBOUNDED, widest(1, UNBOUNDED), "int32"),
    Bound("advise.confirm_width", CONFIRM, GiB, widest(1, GiB), "GiB"),
    Bound("advise.confirm_width", CONFIRM, UNBOUNDED, widest(1, UNBOUNDED), "int32"),
]
REFUSED_ONLY = [Bound("jump.static_width", JUMP, UNBOUNDED, widest(JUMP_STATIC_REPLICAS, UNBOUNDED), "int32")]
KEYS = {b.key: b.base for b in BOUNDS}


def probe(bound: Bound, value: int, monkeypatch):
    monkeypatch.setattr(config, "physical_memory", lambda: bound.memory)
    validate(with_override(base_config(bound.base), f"{bound.key}={value}"))


def refusal(key: str, value: int, run) -> str:
    with pytest.raises(ConfigError) as err:
        run()
    message = str(err.value)
    assert "\n" not in message and message.startswith(f"{key} = {value} is out of range: allowed "), message
    return message


@pytest.mark.parametrize("key", KEYS)
def test_a_huge_size_is_refused_in_one_line(key):
    cfg = with_override(base_config(KEYS[key]), f"{key}={HUGE}")
    refusal(key, HUGE, lambda: validate(cfg))


def case_id(bound: Bound) -> str:
    return f"{bound.key}-{bound.limit}"


@pytest.mark.parametrize("bound", BOUNDS + REFUSED_ONLY, ids=case_id)
def test_one_over_the_bound_is_refused_naming_the_limit(bound, monkeypatch):
    message = refusal(bound.key, bound.largest + 1, lambda: probe(bound, bound.largest + 1, monkeypatch))
    # "<= largest (...)", or a width's range "2 <= W < largest + 1 (int32 bead indices)"
    assert f"<= {bound.largest} " in message or f"W < {bound.largest + 1} " in message, message
    named = {"GiB": f"this machine's {bound.memory / GiB:.3g} GiB", "int32": "int32", "cap": ""}[bound.limit]
    assert named in message, message


@pytest.mark.parametrize("bound", BOUNDS, ids=case_id)
def test_the_bound_itself_is_accepted(bound, monkeypatch):
    probe(bound, bound.largest, monkeypatch)


def test_the_formulas_read_the_composed_defaults():
    """The bounds above are computed from these settings of the composed tasks."""
    dynamic, threshold, rheo = base_config(DYNAMIC), base_config(THRESHOLD), base_config(RHEOLOGY).rheology
    assert {base_config(b).lattice.height for b in KEYS.values()} == {N}
    assert min(dynamic.lattice.width, dynamic.analysis.static_width) == 400 == threshold.lattice.width
    assert (max(rheo.plot_N), len(rheo.plot_N) + len(rheo.zener_ratios), rheo.lattice_check.W + 1) == \
        (40, 9, LATTICE_CHECK_ROW)
    jump, zener = base_config(JUMP).jump, base_config(ZENER_JUMP).zener_jump
    assert max(len(jump[m].static_strains) for m in jump.models) + 2 == JUMP_STATIC_REPLICAS
    assert max(len(zener.static_strains) + 2, zener.bisection_points) == ZENER_STATIC_REPLICAS


def test_a_bool_is_not_a_size():
    with pytest.raises(ConfigError, match=r"^jump.single.width = True is out of range"):
        config._check_lattice_width("jump.single.width", True, N, 1, "the pull")


@pytest.mark.parametrize("overrides, key", [
    (["task=rheology", "rheology.frequencies=1000000000000"], "rheology.frequencies"),
    # had failed its store after the whole dynamic run
    (["+experiment=dynamic", "analysis.static_points=1000000000000"], "analysis.static_points"),
])
def test_the_command_line_refuses_a_huge_size_before_compute(overrides, key, tmp_path):
    run_dir = tmp_path / "run"
    p = subprocess.run([sys.executable, "-m", "warpcrack", *overrides, f"hydra.run.dir={run_dir}",
                        "output.plots=false", "run.progress=false", "run.device=cpu"],
                       capture_output=True, text=True, cwd=tmp_path, timeout=3600)
    errors = [line for line in p.stderr.splitlines() if line.startswith("warpcrack: error:")]
    assert p.returncode == 2 and "Traceback" not in p.stderr, p.stderr[-600:]
    assert len(errors) == 1 and errors[0].startswith(f"warpcrack: error: {key} = 1000000000000 is out of range"), \
        p.stderr[-600:]
    assert not list(run_dir.glob("*.zarr")), "a store was created before the refusal"
