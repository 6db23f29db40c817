"""The command line end to end, in subprocesses, as a user runs it."""

import os
import subprocess
import sys

import pytest
import warp as wp

SMALL = ["lattice.width=220", "lattice.crack_length=50", "run.progress=false"]


def cli(*args, cwd, timeout=300):
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    return subprocess.run([sys.executable, "-m", "warpcrack", *args], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=timeout)


@pytest.mark.parametrize("model", ["multi", "single"])
def test_static_experiment_end_to_end(tmp_path, model):
    out = tmp_path / "run"
    p = cli("+experiment=static", f"model={model}", "load.strain=[0.2,0.25]", *SMALL, f"hydra.run.dir={out}",
            cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert "G/G_c" in p.stdout and "reached_edge" in p.stdout and "results:" in p.stdout
    for name in ("results.zarr", "crack_length.png", "velocity_strain.png", "master_curve.png",
                 ".hydra/config.yaml", "warpcrack.log"):
        assert (out / name).exists(), name


@pytest.mark.parametrize("override, key", [("model.E=-1", "model.E"), ("lattice.crack_length=2000", "lattice.crack_length"),
                                           ("load.strain=[0.1,-0.2]", "load.strain[1]")])
def test_bad_value_gives_one_line_and_no_traceback(tmp_path, override, key):
    p = cli(*SMALL, override, f"hydra.run.dir={tmp_path / 'r'}", cwd=tmp_path)
    assert p.returncode == 2
    lines = [ln for ln in p.stderr.splitlines() if ln.startswith("warpcrack: error:")]
    assert len(lines) == 1 and key in lines[0] and "allowed" in lines[0]
    assert "Traceback" not in p.stderr
    assert not (tmp_path / "r" / "results.zarr").exists()  # stopped before any compute


@pytest.mark.skipif(bool(wp.get_cuda_device_count()), reason="a GPU is present")
def test_missing_gpu_is_a_one_line_error(tmp_path):
    p = cli("run.device=cuda", *SMALL, f"hydra.run.dir={tmp_path / 'r'}", cwd=tmp_path)
    assert p.returncode == 2 and "run.device = 'cuda' is not available" in p.stderr and "Traceback" not in p.stderr


def test_unknown_key_fails_at_compose_time_without_traceback(tmp_path):
    p = cli("model.Ee=3", *SMALL, f"hydra.run.dir={tmp_path / 'r'}", cwd=tmp_path)
    assert p.returncode != 0 and "Ee" in p.stderr and "Traceback" not in p.stderr


def test_a_second_run_into_the_same_directory_reuses_or_is_refused(tmp_path):
    """A finished run relaunched (the same config) reuses its complete store, unchanged, and
    prints its table; another config into that directory is refused in one line."""
    args = (*SMALL, "load.strain=[0.2]", "output.plots=false", f"hydra.run.dir={tmp_path / 'r'}")
    first = cli(*args, cwd=tmp_path)
    assert first.returncode == 0
    header = (tmp_path / "r" / "results.zarr" / "zarr.json").read_bytes()
    p = cli(*args, cwd=tmp_path)
    assert p.returncode == 0 and "reused" in p.stdout and "Traceback" not in p.stderr
    table = [line for line in first.stdout.splitlines() if line.strip().startswith("0.2")]
    assert table and all(line in p.stdout for line in table)  # the same numbers
    assert (tmp_path / "r" / "results.zarr" / "zarr.json").read_bytes() == header
    p = cli(*args, "model.eta=81", cwd=tmp_path)
    assert p.returncode == 2 and "different config" in p.stderr and "Traceback" not in p.stderr
