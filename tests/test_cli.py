"""The command line end to end, in subprocesses, as a user runs it."""

import os
import subprocess
import sys

import pytest
import warp as wp

SMALL = ["lattice.width=220", "lattice.crack_length=50", "run.progress=false"]


def cli(*args, cwd, timeout=3600):  # a hang guard, not a speed test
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
    assert p.returncode == 2 and "Traceback" not in p.stderr
    assert p.stderr.splitlines() == ["warpcrack: error: model.Ee is not a setting of warpcrack: did you mean model.E?"]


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


HEAVY = ("warp", "scipy", "matplotlib", "xarray")


def imported_by(module, *args, cwd):
    """The heavy packages that ``python -m module args`` imports (in its own process), and its stdout.

    ``python -m warpcrack`` leaves through os._exit (warpcrack.cli.run_and_exit): its main() is
    called instead, which is the same but for the exit."""
    run = ("from warpcrack.cli import main; main()" if module == "warpcrack"
           else f"runpy.run_module({module!r}, run_name='__main__')")
    code = (f"import runpy, sys; sys.argv = [{module!r}, *{list(args)!r}]\n"
            f"try:\n    {run}\nexcept SystemExit:\n    pass\n"
            f"print('IMPORTED', sorted(m for m in {HEAVY!r} if m in sys.modules))")
    p = subprocess.run([sys.executable, "-c", code], cwd=cwd, capture_output=True, text=True, timeout=3600)
    assert "IMPORTED" in p.stdout, p.stderr[-2000:]
    return p.stdout.rsplit("IMPORTED", 1)[1].strip(), p.stdout


def test_help_lists_the_experiments_groups_and_keys_without_loading_warp(tmp_path):
    from pathlib import Path

    from warpcrack.config import CONFIG_DIR
    from warpcrack.help import EXPERIMENTS

    heavy, page = imported_by("warpcrack", "--help", cwd=tmp_path)
    assert heavy == "[]"
    files = sorted(p.stem for p in (Path(CONFIG_DIR) / "experiment").glob("*.yaml"))
    assert sorted(EXPERIMENTS) == files  # every experiment described, none stale
    for name in files:
        assert f"  {name}  " in page and EXPERIMENTS[name] in page
    assert "model: multi, single" in page and "load: dynamic, static" in page and "schema" not in page
    for key in ("model.E", "lattice.width", "load.U", "run.device", "run.verbose", "hydra.run.dir"):
        assert key in page


def test_cfg_and_inspect_answer_without_loading_warp(tmp_path):
    heavy, shown = imported_by("warpcrack", "--cfg", "job", "model=single", cwd=tmp_path)
    assert heavy == "[]" and "search_step" in shown and "far_field_tolerance" not in shown  # the model's own keys
    p = cli(*SMALL, "load.strain=[0.25]", "output.plots=false", f"hydra.run.dir={tmp_path / 'r'}", cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    heavy, listing = imported_by("warpcrack.inspect", str(tmp_path / "r"), cwd=tmp_path)
    assert heavy == "[]" and "status=complete" in listing and "eps = 0.25" in listing


def test_a_small_static_run_draws_its_figures_without_importing_the_plotting_stack(tmp_path):
    """Start-up: a multi-model static run imports no scipy, and its figures come from the child
    that imported matplotlib and xarray beside it (warpcrack.figure_process)."""
    heavy, shown = imported_by("warpcrack", *SMALL, "load.strain=[0.25]", f"hydra.run.dir={tmp_path / 'r'}",
                               cwd=tmp_path)
    assert heavy == "['warp']", heavy
    figures = sorted(p.name for p in (tmp_path / "r").glob("*.png"))
    assert figures == ["crack_length.png", "master_curve.png", "velocity_strain.png"]
    assert all(f"figure:  {tmp_path / 'r' / name}" in shown for name in figures)


def test_warp_is_quiet_unless_asked(tmp_path):
    quiet = cli(*SMALL, "load.strain=[0.25]", "output.plots=false", f"hydra.run.dir={tmp_path / 'q'}", cwd=tmp_path)
    loud = cli(*SMALL, "load.strain=[0.25]", "output.plots=false", "run.verbose=true",
               f"hydra.run.dir={tmp_path / 'v'}", cwd=tmp_path)
    assert quiet.returncode == loud.returncode == 0
    for text in ("Warp 1.", "initialized", "CUDA warning", "Module "):
        assert text not in quiet.stdout + quiet.stderr, text
    assert "initialized" in loud.stdout + loud.stderr
