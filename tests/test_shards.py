"""Sharded runs (warpcrack/shards.py): bitwise the store of one process, for every model and protocol, in
worker processes and in this one; crash-safe when a worker or the parent is killed at any point; one
progress bar; a shard as a job of its own (submitit_local) joined by python -m warpcrack.merge."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import zarr

from warpcrack import shards
from warpcrack.config import ConfigError
from warpcrack.progress import Progress, ShardBars
from warpcrack.tasks import validate
from warpcrack.tasks.curve import run

from conftest import DEVICES
from test_config import composed
from test_crash_safety import Killed, kill_points, writes_fail_from

QUIET = ["run.progress=false", "output.plots=false"]
CASES = {
    "multi_static": ["lattice.width=220", "lattice.crack_length=40", "load.strain=[0.14,0.17,0.2,0.25,0.3,0.31]"],
    "multi_dynamic": ["lattice.width=250", "lattice.crack_length=40", "load=dynamic", "load.U=[0.004,0.02,0.06]",
                      "analysis.static_points=3", "analysis.static_width=200"],
    "single_static": ["model=single", "lattice.width=200", "lattice.crack_length=30", "load.strain=[0.17,0.22,0.3]"],
    "single_dynamic": ["model=single", "lattice.width=200", "lattice.crack_length=30", "load=dynamic",
                       "load.U=[0.01,0.1]", "analysis.compare_static=false"],
    "zener_static": ["model=zener", "model.modulus_ratio=10", "lattice.width=200", "lattice.crack_length=30",
                     "load.strain=[0.2,0.26,0.3]"],
    "vitrified_multi": ["vitrification=tip_column", "vitrification.strain=0.22", "lattice.width=200",
                        "lattice.crack_length=30", "load.strain=[0.2,0.25]"],
}


def stores_of(folder: Path) -> dict:
    """name -> {array name -> values} of every results store under ``folder`` (the run's, a static reference)."""
    out = {}
    for path in sorted(folder.rglob("results.zarr")):
        group = zarr.open_group(str(path), mode="r")
        out[str(path.relative_to(folder))] = {name: arr[...] for name, arr in group.arrays()}
    return out


def assert_bitwise(ours: dict, reference: dict, where: str) -> None:
    assert set(ours) == set(reference), where
    for store, arrays in reference.items():
        assert set(ours[store]) == set(arrays), (where, store)
        for name, values in arrays.items():
            got = ours[store][name]
            assert got.dtype == values.dtype and got.shape == values.shape, (where, store, name)
            assert got.tobytes() == values.tobytes(), f"{where}: {store}/{name} differs"


def config(case: str, workers, *more):
    return composed(*QUIET, *CASES[case], f"run.workers={workers}", *more)


@pytest.fixture(scope="module")
def one_process(tmp_path_factory):
    """reference(case): the stores of the case run in one process (computed once)."""
    done = {}

    def reference(case):
        if case not in done:
            folder = tmp_path_factory.mktemp(f"one_{case}")
            run(config(case, 1), folder)
            done[case] = stores_of(folder)
        return done[case]

    return reference


@pytest.mark.parametrize("case", list(CASES))
def test_a_sharded_run_is_bitwise_the_run_of_one_process(case, one_process, tmp_path, monkeypatch):
    """Two shards and three (one of them a single replica, for three-replica cases), run one after
    another in this process: the same arrays, bit for bit, the static reference's too."""
    monkeypatch.setattr(shards, "EXECUTOR", "serial")
    for workers in (2, 3):
        folder = tmp_path / f"w{workers}"
        summary = run(config(case, workers), folder)
        assert summary.phases["merge"] >= 0 and not (folder / shards.FOLDER).exists()  # merged, cleaned up
        assert_bitwise(stores_of(folder), one_process(case), f"{case}, {workers} shards")


def test_worker_processes_give_the_same_bits_and_report_their_phases(one_process, tmp_path):
    summary = run(config("multi_static", 2), tmp_path)
    assert_bitwise(stores_of(tmp_path), one_process("multi_static"), "multi_static, 2 worker processes")
    assert {"shards", "merge", "shard stepping", "shard compile"} <= set(summary.phases)
    attrs = dict(zarr.open_group(str(tmp_path / "results.zarr"), mode="r").attrs)
    assert attrs["status"] == "complete" and attrs["config"]["run"]["workers"] == 2


@pytest.mark.parametrize("device", DEVICES)
def test_shards_on_a_list_of_devices_give_the_bits_of_one_device(device, tmp_path):
    """run.device=[D,D]: a worker process and a Warp context for each listed device (run.workers=auto), the path
    of one shard per card on a multi-GPU host (on a one-GPU host both share its card), merged into bitwise the
    store that one process on D writes: the same kernels, the same replica order."""
    one = tmp_path / "one"
    run(config("multi_static", 1, f"run.device={device}"), one)
    listed = tmp_path / "listed"
    summary = run(composed(*QUIET, *CASES["multi_static"], f"run.device=[{device},{device}]"), listed)
    assert "shards" in summary.phases and not (listed / shards.FOLDER).exists()
    assert_bitwise(stores_of(listed), stores_of(one), f"run.device=[{device},{device}]")


@pytest.mark.skipif(len(DEVICES) < 2, reason="needs a CUDA device")
def test_a_killed_shard_on_a_gpu_resumes_bitwise(tmp_path):
    """SIGKILL one of two shards sharing a card: the same command resumes it from its checkpoint, and the
    merged store is bitwise the one-process run on that card."""
    device = DEVICES[1]
    reference = tmp_path / "one"
    run(composed(*SLOW_RUN, f"run.device={device}", "run.workers=1"), reference)
    folder = tmp_path / "run"
    args = [*SLOW_RUN, f"run.device=[{device},{device}]", f"hydra.run.dir={folder}"]
    process = cli(*args, cwd=tmp_path)
    pids = wait_for_checkpoints(folder, process)
    os.kill(pids[1], signal.SIGKILL)
    _, err = process.communicate(timeout=3600)
    assert process.returncode == 1 and "shard 1 of 2 failed: killed by SIGKILL" in err
    again = cli(*args, cwd=tmp_path)
    _, err = again.communicate(timeout=3600)
    assert again.returncode == 0, err[-2000:]
    assert_bitwise(stores_of(folder), stores_of(reference), f"a shard on {device} killed, then resumed")


def test_a_relaunch_keeps_the_plan_it_started_with(tmp_path, monkeypatch):
    """run.workers changes no result (a volatile key), so a relaunch with another value (auto on another
    machine) resumes the shards the run started with, from the plan it wrote first."""
    monkeypatch.setattr(shards, "EXECUTOR", "serial")
    plan = shards.Plan.dealt(6, 3, ["cpu"])
    shards.save_plan(tmp_path, plan)
    assert shards.saved_plan(tmp_path).to_json() == plan.to_json()
    counts, real = [], shards.run_shard
    monkeypatch.setattr(shards, "run_shard", lambda resolved, k, p, *a: counts.append(p.count) or real(resolved, k,
                                                                                                       p, *a))
    run(config("multi_static", 2), tmp_path)  # asks for 2, resumes the 3 it started with
    assert counts == [3, 3, 3]
    assert dict(zarr.open_group(str(tmp_path / "results.zarr"), mode="r").attrs)["status"] == "complete"


def test_shards_are_dealt_round_robin_and_auto_fills_the_cores_a_large_run_pays_for():
    plan = shards.Plan.dealt(7, 3, ["cuda:0", "cuda:1"])
    assert [r.tolist() for r in plan.replicas] == [[0, 3, 6], [1, 4], [2, 5]]
    assert plan.devices == ("cuda:0", "cuda:1", "cuda:0")
    assert shards.Plan.from_json(plan.to_json()).to_json() == plan.to_json()
    cores = shards.usable_cores()
    assert shards.shard_count("auto", 5, 11 * 1001, ["cpu"]) == 1  # the default run stays in this process
    assert shards.shard_count("auto", 4096, 11 * 301, ["cpu"]) == min(cores, 4096, 4096 * 11 * 301 // 2**20)
    assert shards.shard_count(8, 3, 100, ["cpu"]) == 3  # never more shards than replicas
    assert shards.shard_count("auto", 100, 100, ["cpu", "cpu"]) == 2  # one per listed device


@pytest.mark.parametrize("override, key", [("run.workers=0", "run.workers"), ("run.workers=many", "run.workers"),
                                           ("run.workers=2 run.shard=2", "run.shard"),
                                           ("run.shard=0", "run.workers"),
                                           ("run.device=[cpu,gpu]", "run.device")])
def test_bad_sharding_settings_name_their_key(override, key):
    with pytest.raises(ConfigError) as err:
        validate(composed(*override.split()))
    assert str(err.value).startswith(key) and "\n" not in str(err.value)


def test_a_shard_is_a_part_of_a_curve_run_only():
    with pytest.raises(ConfigError, match="^run.shard"):
        validate(composed("+experiment=threshold", "run.workers=2", "run.shard=0"))


class Recorded(Progress):
    def __init__(self):
        self.calls = []

    def start(self, total, label):
        self.calls.append(("start", total, label))

    def note(self, text):
        self.calls.append(("note", text))

    def update(self, done, running, earliest_time):
        self.calls.append(("update", done, running, earliest_time))


def test_one_bar_covers_every_shard():
    bar = Recorded()
    bars = ShardBars(bar, 2, total=1000, label="multi/static")
    bars.handle(("note", 1, "compiling kernels (first run on this machine)"))
    bars.handle(("update", 0, 100, 3, 5.0))
    bars.handle(("update", 1, 250, 2, 4.0))
    bars.handle(("update", 0, 500, 0, 0.0))
    assert bar.calls[0] == ("start", 1000, "multi/static [2 shards]")
    assert ("note", "compiling kernels (first run on this machine) (shard 1)") in bar.calls
    assert bar.calls[-2] == ("update", 350, 5, 4.0) and bar.calls[-1] == ("update", 750, 2, 4.0)


# -- crash safety -------------------------------------------------------------------------------------------

@pytest.mark.parametrize("kills", [3, pytest.param(9, marks=pytest.mark.slow)])
def test_a_kill_at_a_spread_of_write_points_of_the_shards_and_the_merge_resumes_bitwise(kills, tmp_path, monkeypatch):
    """The shards run in this process, so that the kill can fall on any file write of any shard's store,
    of the layout or of the merge (tests/test_crash_safety.py's simulated death); the relaunch ends
    bitwise equal to one process's run. The default tier kills at the first write, the middle one and the
    merge's last; the slow tier at 9."""
    monkeypatch.setattr(shards, "EXECUTOR", "serial")
    more = ("output.flush_seconds=0", "run.sync_steps=25")
    run(config("multi_static", 1, *more), tmp_path / "one")
    reference = stores_of(tmp_path / "one")
    cfg = config("multi_static", 2, *more)
    counter = {"n": 0}
    with writes_fail_from(None, counter):
        run(cfg, tmp_path / "count")
    total = counter["n"]
    assert total > 60
    for k in kill_points(total, kills):
        folder = tmp_path / f"k{k}"
        with pytest.raises(Killed), writes_fail_from(k, {"n": 0}):
            run(cfg, folder)
        run(cfg, folder)
        assert_bitwise(stores_of(folder), reference, f"killed at write {k} of {total}")


SLOW_RUN = [*QUIET, "lattice.width=400", "lattice.crack_length=60", "load.strain=[0.17,0.2,0.25,0.3]",
            "output.flush_seconds=0", "run.sync_steps=4"]


def cli(*args, cwd):
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    return subprocess.Popen([sys.executable, "-m", "warpcrack", *args], cwd=cwd, env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


def wait_for_checkpoints(folder: Path, process, shard_count: int = 2, limit: float = 3600.0) -> list[int]:
    """The worker pids, once every shard store has written a checkpoint (read from the stores' locks)."""
    deadline = time.monotonic() + limit
    while time.monotonic() < deadline:
        assert process.poll() is None, process.communicate()
        stores = sorted((folder / shards.FOLDER).glob("shard-*-of-*.zarr"))
        if len(stores) == shard_count and all("checkpoint" in json.loads((s / "zarr.json").read_text())
                                              .get("attributes", {}) for s in stores):
            return [json.loads(Path(f"{s}.lock").read_text())["pid"] for s in stores]
        time.sleep(0.05)
    raise AssertionError("no checkpoint in time")


def alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as stat:
            return stat.read().rsplit(")", 1)[1].split()[0] != "Z"
    except FileNotFoundError:
        return False


@pytest.fixture(scope="module")
def slow_reference(tmp_path_factory):
    folder = tmp_path_factory.mktemp("slow_one")
    run(composed(*SLOW_RUN, "run.workers=1"), folder)
    return stores_of(folder)


@pytest.mark.parametrize("victim", ["worker", "parent"])
def test_a_killed_worker_or_parent_leaves_shards_that_resume_bitwise(victim, slow_reference, tmp_path):
    """SIGKILL a worker mid-run: the parent stops the other one, says which shard died in one line and
    exits 1. SIGKILL the parent: its workers die with it (no orphan keeps a shard's lock). Either way the
    same command resumes every shard from its checkpoint, and the store is bitwise one process's."""
    folder = tmp_path / "run"
    args = [*SLOW_RUN, "run.workers=2", f"hydra.run.dir={folder}"]
    process = cli(*args, cwd=tmp_path)
    pids = wait_for_checkpoints(folder, process)
    if victim == "worker":
        os.kill(pids[1], signal.SIGKILL)
        _, err = process.communicate(timeout=3600)
        errors = [ln for ln in err.splitlines() if ln.startswith("warpcrack: error:")]
        assert process.returncode == 1 and len(errors) == 1 and "Traceback" not in err
        assert "shard 1 of 2 failed: killed by SIGKILL" in errors[0] and "run the same command again" in errors[0]
    else:
        os.kill(process.pid, signal.SIGKILL)
        process.wait(timeout=3600)
        deadline = time.monotonic() + 3600  # polled: a loaded machine may be slow
        while any(alive(p) for p in pids) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert not any(alive(p) for p in pids), "a worker outlived its parent"
    assert not (folder / "results.zarr").exists()
    again = cli(*args, cwd=tmp_path)
    out, err = again.communicate(timeout=3600)
    assert again.returncode == 0, err[-2000:]
    assert_bitwise(stores_of(folder), slow_reference, f"{victim} killed, then resumed")


def test_a_stop_signal_stops_every_shard_at_a_checkpoint_and_the_run_resumes(slow_reference, tmp_path):
    folder = tmp_path / "run"
    args = [*SLOW_RUN, "run.workers=2", f"hydra.run.dir={folder}"]
    process = cli(*args, cwd=tmp_path)
    wait_for_checkpoints(folder, process)
    process.send_signal(signal.SIGTERM)
    _, err = process.communicate(timeout=3600)
    assert process.returncode == 143 and "stopped by SIGTERM" in err and "Traceback" not in err
    statuses = {json.loads((s / "zarr.json").read_text())["attributes"]["status"]
                for s in (folder / shards.FOLDER).glob("shard-*-of-*.zarr")}
    assert statuses <= {"interrupted", "complete"} and "interrupted" in statuses
    again = cli(*args, cwd=tmp_path)
    _, err = again.communicate(timeout=3600)
    assert again.returncode == 0, err[-2000:]
    assert_bitwise(stores_of(folder), slow_reference, "SIGTERM, then resumed")


# -- a shard per job, and the merge ---------------------------------------------------------------------------

def test_shards_as_submitit_jobs_merge_into_the_store_of_one_process(one_process, tmp_path):
    sweep = tmp_path / "sweep"
    p = subprocess.run([sys.executable, "-m", "warpcrack", "-m", "hydra/launcher=submitit_local",
                        "hydra.launcher.timeout_min=60", *QUIET, *CASES["multi_dynamic"], "run.workers=3",
                        "run.shard=0,1,2", f"hydra.sweep.dir={sweep}"], cwd=tmp_path, capture_output=True, text=True,
                       timeout=3600)
    assert p.returncode == 0, p.stderr[-2000:]
    assert len(shards.shard_stores(sweep)) == 3
    merged = subprocess.run([sys.executable, "-m", "warpcrack.merge", str(sweep)], cwd=tmp_path, capture_output=True,
                            text=True, timeout=3600)
    assert merged.returncode == 0, merged.stderr[-2000:]
    assert "results:" in merged.stdout and "eps_0" in merged.stdout
    assert_bitwise(stores_of(sweep / "merged"), one_process("multi_dynamic"), "3 submitit jobs, merged")
    again = subprocess.run([sys.executable, "-m", "warpcrack.merge", str(sweep)], cwd=tmp_path, capture_output=True,
                           text=True, timeout=3600)
    assert again.returncode == 2 and "merged" in again.stderr and "Traceback" not in again.stderr


def test_a_merge_with_a_missing_or_partial_shard_says_which_in_one_line(tmp_path, capsys):
    for k in (0, 2):
        run(config("multi_static", 3, f"run.shard={k}"), tmp_path / str(k))
    from warpcrack.inspect import main as inspect_main
    from warpcrack.merge import main

    assert main([str(tmp_path)]) == 2
    assert "every shard 0..2 once is needed" in capsys.readouterr().err
    assert not (tmp_path / "merged" / "results.zarr").exists()
    assert inspect_main([str(tmp_path)]) == 0  # the shards are listed, each with its status
    out = capsys.readouterr().out
    assert "shard 0 of 3: 2" in out and "shard 2 of 3: 2" in out and out.count("status=complete") == 2
