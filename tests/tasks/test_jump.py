"""The velocity jump (paper Sec. III.C, Fig. 4): the jump locators on known histories, and
``python -m warpcrack +experiment=jump`` end to end, as the paper states it."""

from pathlib import Path

import numpy as np
import pytest
import zarr
from omegaconf import OmegaConf

from warpcrack.results import JumpResult
from warpcrack.tasks.jump import dynamic_jump, format_jump, locate_jump, static_jump

from test_cli import cli
from test_datasets import opened_by_xarray


def two_speed_history(v_fast=200.0, switch=60, total=300, acceleration=0.01):
    """Tip advance times of a crack accelerating as V = 1 + acceleration t up to column
    ``switch`` (a = t + acceleration t^2 / 2), then running at v_fast."""
    lengths = np.arange(1, total + 1)
    slow = (np.sqrt(1 + 2 * acceleration * lengths) - 1) / acceleration
    t_switch = (np.sqrt(1 + 2 * acceleration * switch) - 1) / acceleration
    times = np.where(lengths <= switch, slow, t_switch + (lengths - switch) / v_fast)
    return times, lengths, t_switch


def test_locate_jump_finds_the_speed_change():
    times, lengths, _ = two_speed_history()
    i = locate_jump(times, lengths, 10)
    assert lengths[i] == 60
    assert locate_jump(times[:15], lengths[:15], 10) == -1  # too short to tell


def test_dynamic_jump_measures_both_speeds_and_the_strain():
    """V_b is the left limit at the jump (the accelerating crack's V there), not a window mean."""
    times, lengths, t_switch = two_speed_history()
    U, L = 0.01, 10.0
    r = dynamic_jump(times, lengths, U, 100.0, L, 10, stop=280, min_points=20)
    assert abs(r["V_b"] - (1 + 0.01 * t_switch)) < 1e-9 and abs(r["V_a"] - 200.0) < 1e-6
    assert abs(r["strain_J"] - U * t_switch / L) < 1e-12
    assert abs(r["G_J"] - 0.5 * 100.0 * (U * t_switch / L) ** 2 * L) < 1e-9


def test_static_jump_is_the_largest_ratio_of_the_grid():
    strain = np.array([0.16, 0.18, 0.2 * (1 - 1e-9), 0.2, 0.25])
    velocity = np.array([0.5, 1.0, 2.0, 150.0, 300.0])
    r = static_jump(strain, velocity, 100.0, 10.0)
    assert (r["V_b"], r["V_a"], r["strain_J"]) == (2.0, 150.0, 0.2)


def test_a_jump_no_run_measured_is_reported_as_such_not_as_a_disagreement():
    nan = float("nan")
    test = {"G_J_over_Gc": nan, "V_b": nan, "V_a": nan, "V_a_over_V_b": nan}
    res = {"tests": {"static": test, "dynamic": test}, "expected_G_J_over_Gc": 0.39, "agree": False,
           "deviation": {"V_b": nan, "V_a": nan, "G_J": nan}, "speed": 0.01,
           "unmeasured": {"static": ["time_limit"], "dynamic": ["time_limit"]}}
    text = format_jump(jump_result({"single": res}))
    assert "no jump measured (static: runs stopped by time_limit; dynamic: runs stopped by time_limit)" in text
    assert "DISAGREE" not in text and "nan%" not in text
    res["unmeasured"] = {}
    assert "DISAGREE" in format_jump(jump_result({"single": res}))


def jump_result(models: dict) -> JumpResult:
    return JumpResult(config=OmegaConf.create({"task": "jump"}), output_dir=Path("."), models=models, agreement=0.05,
                      store=Path("jump.zarr"))


def assert_jump_claims(out):
    """The paper's Fig. 4 claims, measured from a jump folder ``out`` (jump.zarr and its runs):
    the jump sits at G_J/G_c = (eps_J/eps_c)^2 in both tests and both models (0.39 single,
    0.47 multi), V_a/V_b >> 1, and at U/U_c = 0.008 (single) and U/U_c,m = 0.007 (multi) static
    and dynamic agree on V_b, V_a and G_J within 5%."""
    ds = opened_by_xarray(out / "jump.zarr")  # as xarray opens it: consolidated, described
    assert ds.attrs["status"] == "complete"
    expected = {"single": (0.2 / 0.32) ** 2, "multi": (0.22 / 0.32) ** 2}
    for model, g in expected.items():
        row = ds.sel(model=model)
        np.testing.assert_allclose(row["G_J_over_Gc"].values, g, rtol=0.01)
        assert (row["V_a_over_V_b"].values > 50).all()
        for q in ("V_b", "V_a", "G_J_over_Gc"):
            static, dynamic = row[q].sel(test="static").item(), row[q].sel(test="dynamic").item()
            assert abs(dynamic / static - 1) <= 0.05, (model, q, static, dynamic)
        assert bool(row["agree"])
        for test in ("static", "dynamic"):
            run = zarr.open_group(str(out / ds.attrs["stores"][model][test]), mode="r")
            assert run.attrs["status"] == "complete" and run.attrs["config"]["vitrification"]["enabled"]
    assert (out / "fig4_jump.png").exists()


@pytest.mark.slow
def test_jump_experiment_end_to_end(tmp_path):
    """``+experiment=jump`` from the command line. The default suite checks the same claims on
    the same runs (the jump defaults are the schema's) inside ``+experiment=paper
    paper.quick=true`` (tests/tasks/test_paper.py), and the composition of conf/experiment/jump.yaml
    in tests/test_config.py; this runs the jump twice over otherwise (~100 s on 2 CPU cores)."""
    out = tmp_path / "jump"
    p = cli("+experiment=jump", "run.progress=false", f"hydra.run.dir={out}", cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert "G_J/G_c" in p.stdout and p.stdout.count("static and dynamic agree") == 2
    assert_jump_claims(out)
