"""Sweeps and the data workflow: Hydra launchers (joblib, submitit_local), one dataset per sweep,
inspection without simulating, partial and foreign stores, measured crack-length series."""

import numpy as np
import pytest
import zarr

import warpcrack
from warpcrack.analysis import local_velocity_curve, tip_history
from warpcrack.inspect import main as inspect_main
from warpcrack.measured import MeasuredDataError, analyze, load_csv
from warpcrack.store import ZarrWriter, open_results

from test_cli import cli

SMALL = ["lattice.width=300", "lattice.crack_length=50", "run.progress=false", "output.plots=false",
         "analysis.compare_static=false"]


@pytest.mark.parametrize("launcher", ["local", "submitit_local"])
def test_multirun_over_both_models_with_a_launcher(tmp_path, launcher, capsys):
    sweep = tmp_path / "sweep"
    extra = ["hydra.launcher.timeout_min=60"] if launcher == "submitit_local" else []
    quiet = [o for o in SMALL if o != "run.progress=false"]  # progress on: each job's own lines, never a bar
    p = cli("-m", f"hydra/launcher={launcher}", *extra, "+experiment=dynamic", "model=single,multi",
            "load.U=[0.01,0.03]", *quiet, f"hydra.sweep.dir={sweep}", cwd=tmp_path)
    assert p.returncode == 0, p.stderr[-2000:]
    assert "\r" not in p.stderr and "col/s" not in p.stderr  # no bar redrawn over another job's lines
    if launcher == "local":  # joblib's workers write to this console: each line says whose it is
        assert "[job 0] single/dynamic: started" in p.stderr and "[job 1] multi/dynamic: ended" in p.stderr
    # each job's whole table in its own folder, and the parent's one summary, a line per job, at the end
    for job, model in (("0", "single"), ("1", "multi")):
        table = (sweep / job / "table.txt").read_text()
        assert table.split()[:2] == ["U", "U/U_c,m" if model == "multi" else "U/U_c"]
    summary = p.stdout[p.stdout.index("sweep summary of"):].splitlines()
    assert summary[1].startswith("#0 model=single: complete; dynamic, single model, U = 0.01, 0.03")
    assert summary[2].startswith("#1 model=multi: complete; dynamic, multi model, U = 0.01, 0.03")
    assert "against U/U_c" in summary[1] and "against U/U_c,m" in summary[2]
    assert (sweep / "sweep_summary.txt").read_text().splitlines() == summary[:3]
    ds = warpcrack.open(sweep)  # a multirun folder: the grid of its sweep
    assert dict(ds.sizes) == {"model": 2, "speed": 2}  # 2 jobs x their own 2-speed replica batch
    assert sorted(ds["model"].values) == ["multi", "single"]
    assert set(ds["status"].values.ravel()) == {"complete"}
    np.testing.assert_array_equal(ds["speed"].values, [0.01, 0.03])
    runs = warpcrack.open(sweep, concat=False)
    assert len(runs) == 2 and all(r.attrs["status"] == "complete" for r in runs.values())
    assert inspect_main([str(sweep)]) == 0
    out = capsys.readouterr().out
    assert out.count("status=complete") == 2 and "protocol=dynamic" in out and "eps_min..eps_max=" in out


def test_inspect_never_reports_a_partial_store_as_complete(tmp_path, capsys):
    run = tmp_path / "run"
    p = cli("load.strain=[0.2]", *SMALL, f"hydra.run.dir={run}", cwd=tmp_path)
    assert p.returncode == 0
    partial = tmp_path / "partial" / "results.zarr"
    writer = ZarrWriter(partial, 1, (11, 301), {"model": "multi", "protocol": "static", "config": {}},
                        {"strain": np.array([0.2])})
    writer.flush()  # killed here: running, never finished
    assert inspect_main([str(tmp_path), "--plot"]) == 0
    out = capsys.readouterr().out
    assert "status=complete" in out and "status=running" in out and "V=(partial)" in out
    assert "partial: not plotted (status running)" in out
    assert (run / "crack_length.png").exists() and not (partial.parent / "crack_length.png").exists()


def test_a_store_of_an_unknown_schema_gives_a_clear_error(tmp_path, capsys):
    run = tmp_path / "run"
    assert cli("load.strain=[0.2]", *SMALL, f"hydra.run.dir={run}", cwd=tmp_path).returncode == 0
    zarr.open_group(str(run / "results.zarr"), mode="r+").attrs["schema_version"] = 99
    with pytest.raises(Exception, match="schema_version 99 is not supported"):
        open_results(run / "results.zarr")
    assert inspect_main([str(run)]) == 3  # listed, and not counted as a readable run
    assert "unreadable: " in capsys.readouterr().out
    p = cli("load.strain=[0.2]", *SMALL, f"hydra.run.dir={run}", cwd=tmp_path)
    assert p.returncode == 2 and "schema_version 99" in p.stderr and "Traceback" not in p.stderr


def write_csv(path, rows, meta="# height: 10\n# modulus: 100\n", header="time,crack_length,grip_displacement"):
    path.write_text(meta + header + "\n" + "\n".join(",".join(repr(float(x)) for x in r) for r in rows) + "\n")
    return path


def test_measured_series_gets_the_simulations_analysis(tmp_path):
    """A dynamic simulation's own tip history, written as a measured CSV, gives back the
    simulation's V(eps) curve exactly (same stencil)."""
    run = tmp_path / "run"
    p = cli("+experiment=dynamic", "load.U=[0.01]", "analysis.local_window=5", *SMALL, f"hydra.run.dir={run}",
            cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    ds = open_results(run / "results.zarr")
    sel = (ds["event_row"].values == 5) & (ds["event_kind"].values == 0)
    t, a = tip_history(ds["event_time"].values[sel], ds["event_column"].values[sel], 50)
    csv = write_csv(tmp_path / "measured.csv", zip(t, a.astype(float), 0.01 * t))
    result = analyze(load_csv(csv), half_window=5)
    _, _, v = local_velocity_curve(t, a, 5, (-np.inf, np.inf))
    np.testing.assert_allclose(result["velocity"], v, rtol=1e-12)
    np.testing.assert_allclose(result["energy_release_rate"], 0.5 * 100 * (0.01 * result["time"] / 10) ** 2 * 10,
                               rtol=1e-12)
    # beside the simulated run, on V/V_c and G/G_c
    scaled = write_csv(tmp_path / "scaled.csv", zip(t, a.astype(float), 0.01 * t),
                       meta="# height: 10\n# modulus: 100\n# velocity_scale: 1.25\n# energy_scale: 512\n")
    out = tmp_path / "compare.png"
    assert inspect_main([str(scaled), "--compare", str(run), "--out", str(out)]) == 0 and out.exists()


@pytest.mark.parametrize("body, meta, message", [
    ("time,crack_length,grip_displacement\n0,1,0\n1,abc,0.1\n2,3,0.2\n", None, ":6: column 2 (crack_length): 'abc'"),
    ("time,crack_length,grip_displacement\n0,1,0\n1,2\n2,3,0.2\n", None, ":6: 2 columns, expected 3"),
    ("time,crack_length,grip_displacement\n0,1,0\n0,2,0.1\n2,3,0.2\n", None, ":6: column 1 (time) must increase"),
    ("time,length\n0,1\n1,2\n2,3\n", None, ":4: header must be"),
    ("time,crack_length\n0,1\n1,2\n2,3\n", "# height: 10\n# modulus: 100\n", "'# speed: U' is needed"),
    ("time,crack_length,grip_displacement\n0,1,0\n1,2,0.1\n2,3,0.2\n", "# height: 10\n", "'# modulus: ...' is missing"),
    ("time,crack_length,grip_displacement\n0,1,0\n1,2,0.1\n2,3,0.2\n", "# height: -1\n# modulus: 1\n",
     ":1: metadata 'height': -1.0 is out of range"),
    ("time,crack_length,grip_displacement\n0,5,0\n1,4,0.1\n2,6,0.2\n", None,
     ":6: column 2 (crack_length): 4.0 follows 5.0; a crack length never decreases"),
    ("time,crack_length,grip_displacement\n0,-1,0\n1,2,0.1\n2,3,0.2\n", None,
     ":5: column 2 (crack_length): -1.0 is out of range: allowed >= 0"),
    ("time,crack_length,grip_displacement\n0,1,0\n1,2,0.1\n2,3,0.2\n", "# height: 10\n# modulus: 100\n# height: 11\n",
     ":3: metadata 'height' given twice, as 10.0 and 11.0"),
])
def test_malformed_measured_files_name_the_line_and_column(tmp_path, body, meta, message, capsys):
    path = tmp_path / "bad.csv"
    path.write_text((meta if meta is not None else "# height: 10\n# modulus: 100\n# speed: 0.01\n") + body)
    with pytest.raises(MeasuredDataError) as err:
        load_csv(path)
    assert message in str(err.value) and "\n" not in str(err.value)
    assert inspect_main([str(path)]) == 2
    assert capsys.readouterr().err.startswith("warpcrack.inspect: error:")


def test_a_bom_and_crlf_are_read_and_windows_are_checked_against_the_data(tmp_path, capsys):
    rows = "".join(f"{t},{1 + t},{0.01 * t}\r\n" for t in range(8))
    path = tmp_path / "excel.csv"
    path.write_bytes(("\ufeff# height: 10\r\n# modulus: 100\r\ntime,crack_length,grip_displacement\r\n"
                      + rows).encode("utf-8"))
    test = load_csv(path)
    assert test.time.size == 8 and test.crack_length[-1] == 8.0
    np.testing.assert_allclose(analyze(test, half_window=3)["velocity"], 1.0)  # one full stencil at most
    for window in (0, -3, 4, 1000):
        with pytest.raises(MeasuredDataError, match="--window = .* out of range: allowed 1 <= window <= 3"):
            analyze(test, half_window=window)
        assert inspect_main([str(path), "--window", str(window)]) == 2
        err = capsys.readouterr().err
        assert err.startswith("warpcrack.inspect: error:") and "Traceback" not in err
