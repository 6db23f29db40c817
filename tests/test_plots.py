"""Figures from stored data: crack length from the break events, every replica visible,
unobserved bounds apart from the data, decimal ticks on short log axes, and the sweep overlay."""

import matplotlib.pyplot as plt
import numpy as np
import pytest

from warpcrack import plots
from warpcrack.analysis import tip_history
from warpcrack.tasks.curve import run
from warpcrack.inspect import main as inspect_main, plot_sweep, sweep_runs
from warpcrack.store import ZarrWriter, open_results

from test_config import composed

A0 = 50
SMALL = ["lattice.width=220", f"lattice.crack_length={A0}", "run.progress=false", "output.plots=false"]


@pytest.fixture(scope="module")
def sweep(tmp_path_factory):
    """A sweep folder: two static runs (eta = 40, 80), a dynamic run (with its static reference;
    U = 0.003 reaches the edge with no bulk failure, U = 0.03 fails in the bulk), and a partial store."""
    root = tmp_path_factory.mktemp("sweep")
    for job, eta in (("0", 40), ("1", 80)):
        run(composed(f"model.eta={eta}", "load.strain=[0.2,0.3]", *SMALL), root / job)
    run(composed("+experiment=dynamic", "load.U=[0.003,0.03]", *SMALL), root / "2")
    writer = ZarrWriter(root / "3" / "results.zarr", 1, (11, 221), {"model": "multi", "protocol": "static",
                                                                    "config": {}}, {"strain": np.array([0.2])})
    writer.flush()  # killed here: status running
    return root


def crack_row_breaks(ds, r):
    sel = ((ds["event_replica"].values == r) & (ds["event_row"].values == 5) & (ds["event_kind"].values == 0))
    return ds["event_time"].values[sel], ds["event_column"].values[sel]


@pytest.mark.parametrize("job", ["0", "2"])
def test_crack_length_starts_at_a0_and_steps_with_every_tip_advance(sweep, job):
    ds = open_results(sweep / job / "results.zarr")
    histories = plots.crack_length_from_events(ds)
    assert len(histories) == ds.sizes["replica"]
    for r, (t, a) in enumerate(histories):
        assert (t[0], a[0]) == (0.0, A0)
        assert a[-1] == ds["final_crack_length"].values[r] and t[-1] == ds["final_time"].values[r]
        t_tip, a_tip = tip_history(*crack_row_breaks(ds, r), A0)
        np.testing.assert_array_equal(t[1:-1], t_tip)
        np.testing.assert_array_equal(a[1:-1], a_tip)
        # the sparse host samples lie on the step curve
        sample_t, sample_a = ds["time"].values[r], ds["crack_length"].values[r]
        kept = np.isfinite(sample_t)
        np.testing.assert_array_equal(a[np.searchsorted(t, sample_t[kept], side="right") - 1], sample_a[kept])


@pytest.mark.parametrize("job", ["0", "2"])
def test_every_replica_has_a_line_from_a0(sweep, job):
    ds = open_results(sweep / job / "results.zarr")
    fig, ax = plt.subplots()
    plots.draw_crack_length(ax, ds)
    labels = [plots.replica_label(ds, r) for r in range(ds.sizes["replica"])]
    lines = [line for line in ax.get_lines() if line.get_label() in labels]
    assert len(lines) == ds.sizes["replica"]
    for line in lines:
        assert line.get_ydata()[0] == A0 and line.get_xdata()[0] == 0.0 and line.get_ydata().size >= 3
    plt.close(fig)


def test_unobserved_eps_max_is_no_filled_point(sweep):
    ds = open_results(sweep / "2" / "results.zarr")
    seen = ds["epsilon_max_observed"].values
    assert seen.tolist() == [False, True]  # the fixture has one of each
    fig, ax = plt.subplots()
    plots.draw_bound_shifts(ax, ds)
    x = ds["U_over_Ucm"].values
    filled = [line for line in ax.get_lines() if line.get_label().startswith("Δ_max = (")]
    assert len(filled) == 1 and filled[0].get_markerfacecolor() != "none"
    np.testing.assert_array_equal(filled[0].get_xdata(), x[seen])
    open_ones = [line for line in ax.get_lines() if line.get_markerfacecolor() == "none"]
    assert len(open_ones) == 1 and "unobserved" in open_ones[0].get_label()
    np.testing.assert_array_equal(open_ones[0].get_xdata(), x[~seen])
    plt.close(fig)


def test_a_replica_without_a_curve_stays_in_the_legend(sweep, monkeypatch):
    ds = open_results(sweep / "2" / "results.zarr")
    assert set(ds["curve_replica"].values) == {0}  # U = 0.03 fails in the bulk before the window
    monkeypatch.setattr(plots, "_save", lambda fig, path: fig)
    for draw in (plots.dynamic_velocity_curves, plots.dynamic_deviation):
        fig = draw(ds, None)
        legend = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
        assert all(any(text.startswith(plots.replica_label(ds, r)) for text in legend) for r in range(2))
        plt.close(fig)


def tick_labels(ax, axis):
    ax.figure.canvas.draw()
    ticks = ax.get_xticklabels() if axis == "x" else ax.get_yticklabels()
    minor = ax.get_xticklabels(minor=True) if axis == "x" else ax.get_yticklabels(minor=True)
    return [t.get_text() for t in ticks if t.get_text()], [t.get_text() for t in minor if t.get_text()]


def test_log_axes_under_two_decades_get_decimal_labels():
    fig, ax = plt.subplots()
    ax.loglog([0.1, 0.5], [1e-4, 1.0])
    ax.set_xlim(0.1, 0.5)
    ax.set_ylim(1e-4, 1.0)
    plots.plain_log_ticks(ax)
    major, minor = tick_labels(ax, "x")
    assert major == ["0.1", "0.2", "0.5"] and minor == []
    major, _ = tick_labels(ax, "y")
    assert "$\\mathdefault{10^{-4}}$" in major and all("10^{" in text for text in major)  # four decades: powers of ten
    ax.set_xlim(0.3, 0.9)  # under half a decade: still three labels or more, all decimal
    plots.plain_log_ticks(ax)
    major, minor = tick_labels(ax, "x")
    assert major == ["0.3", "0.5", "0.7"] and minor == []
    plt.close(fig)


def test_differing_settings_name_what_differs():
    labels, shared = plots.differing_settings({"0": {"model.eta": "40", "load.U": "[0.01]"},
                                               "1": {"model.eta": "80", "load.U": "[0.01]"}})
    assert labels == {"0": "model.eta=40", "1": "model.eta=80"} and shared == "load.U=[0.01]"
    labels, _ = plots.differing_settings({"0": {"a": 1}, "1": {"a": 1}})
    assert labels == {"0": "0", "1": "1"}


def test_the_sweep_overlay_has_one_curve_per_complete_run(sweep, capsys):
    runs, _ = sweep_runs(sweep)
    labels = [label for label, _ in runs]
    assert len(runs) == 3  # not the static reference of "2", not the running "3"
    assert any("model.eta=40" in label for label in labels) and any("model.eta=80" in label for label in labels)
    fig, axes = plt.subplots(1, 2)
    plots.draw_sweep(axes, runs)
    assert sorted(line.get_label() for line in axes[0].get_lines() if line.get_label() in labels) == sorted(labels)
    assert [line.get_label() for line in axes[0].get_lines()].count("_static reference") == 1
    open_eps_max = [line for line in axes[1].get_lines() if line.get_markerfacecolor() == "none"
                    and np.size(line.get_xdata())]
    assert len(open_eps_max) == 1 and np.array_equal(open_eps_max[0].get_xdata(), [0.003])
    plt.close(fig)
    assert inspect_main([str(sweep), "--plot"]) == 0
    out = capsys.readouterr().out
    assert f"figure:  {sweep / 'sweep.png'}" in out and "3: not plotted (status running)" in out
    assert (sweep / "sweep.png").stat().st_size > 10_000
    assert plot_sweep(sweep / "0") is None  # one run: no overlay
