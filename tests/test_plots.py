"""Figures from stored data: crack length from the break events, every replica visible,
unobserved bounds apart from the data, decimal ticks on short log axes, and the sweep overlay; a glassy
cascade as its own category; mathtext labels with units; titles from the swept values; each figure format."""

import os
import re
import subprocess
import sys

import matplotlib.pyplot as plt
import matplotlib.text
import numpy as np
import pytest

from warpcrack.config import ConfigError
from warpcrack.tasks import validate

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
    filled = [line for line in ax.get_lines() if line.get_label() == plots.DELTA_MAX]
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
    labels, title = plots.differing_settings({"0": {"model.eta": "40", "load.U": "[0.01]", "output.plots": "False"},
                                              "1": {"model.eta": "80", "load.U": "[0.01]", "output.plots": "True"}})
    eta = "(modulus unit × time unit)"
    assert labels == {"0": rf"$\eta$ = 40 {eta}", "1": rf"$\eta$ = 80 {eta}"}
    # the swept values, then what the runs share; output keys change no result: never a title
    assert title == rf"$\eta$ = 40, 80 {eta}" "\n" "$U$ = 0.01 ($d$ per time unit)"
    labels, _ = plots.differing_settings({"0": {"a": 1}, "1": {"a": 1}})
    assert labels == {"0": "0", "1": "1"}
    # replica lists that differ: one list apart from the next
    _, title = plots.differing_settings({"0": {"load.strain": "[0.2]"}, "1": {"load.strain": "[0.25,0.3]"}})
    assert title == r"$\varepsilon$ = 0.2; 0.25, 0.3"


def test_the_sweep_overlay_has_one_curve_per_complete_run(sweep, capsys):
    runs, _ = sweep_runs(sweep)
    labels = [label for label, _ in runs]
    assert len(runs) == 3  # not the static reference of "2", not the running "3"
    assert any(r"$\eta$ = 40" in label for label in labels) and any(r"$\eta$ = 80" in label for label in labels)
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


# -- a glassy cascade, labels, titles, formats ----------------------------------------------------

def captured(monkeypatch) -> list:
    """The figures handed to plots._save, kept open instead of written."""
    figures = []
    monkeypatch.setattr(plots, "_save", lambda fig, path: figures.append(fig) or path)
    return figures


def legend_texts(ax) -> list[str]:
    return ax.get_legend_handles_labels()[1]


def test_a_glassy_cascade_is_one_category_in_every_figure_of_v(sweep, monkeypatch):
    """V = +inf (the crack crossed the sample at one instant) is a triangle on the top edge with its own legend
    entry, in V(eps), in the master curve and in the sweep overlay: never "not measured", never dropped."""
    ds = open_results(sweep / "0" / "results.zarr").copy()
    assert ds["strain"].values.tolist() == [0.2, 0.3]
    velocity = ds["velocity"].values.copy()
    velocity[1] = np.inf  # how the store holds a cascade
    ds["velocity"] = ds["velocity"].copy(data=velocity)
    figures = captured(monkeypatch)
    plots.velocity_vs_strain(ds, None)
    plots.master_curve(ds, None)
    plots.sweep_figure([("a", ds), ("b", open_results(sweep / "1" / "results.zarr"))], None)
    g_over_gc = (0.3 / 0.32) ** 2
    for fig, x in zip(figures, (0.3, g_over_gc, g_over_gc)):
        ax = fig.axes[0]
        cascades = [line for line in ax.get_lines() if line.get_marker() == "^" and np.size(line.get_xdata())]
        assert len(cascades) == 1, fig.axes[0].get_title()
        np.testing.assert_allclose(cascades[0].get_xdata(), [x])
        np.testing.assert_array_equal(cascades[0].get_ydata(), [1.0])  # axes fraction: the top edge
        assert cascades[0].get_transform() == ax.get_xaxis_transform() and not cascades[0].get_clip_on()
        labels = legend_texts(ax)
        assert labels.count(plots.CASCADE_LABEL) == 1 and not any("not measured" in t for t in labels)
        # the run's measured replica is still drawn, and nothing of the run at the cascade's abscissa on the V axis
        data = [line for line in ax.get_lines() if line.get_marker() in "osD" and np.size(line.get_xdata())
                and line.get_color() == cascades[0].get_color()]
        assert all(not np.isclose(line.get_xdata(), x).any() for line in data) and data
    plt.close("all")


def test_a_replica_that_ran_without_a_steady_v_stays_unmeasured(sweep, monkeypatch):
    ds = open_results(sweep / "0" / "results.zarr").copy()
    velocity = ds["velocity"].values.copy()
    velocity[0] = np.nan  # ran (propagated), no steady V
    ds["velocity"] = ds["velocity"].copy(data=velocity)
    figures = captured(monkeypatch)
    plots.velocity_vs_strain(ds, None)
    plots.master_curve(ds, None)
    for fig in figures:
        labels = legend_texts(fig.axes[0])
        assert plots.UNMEASURED_LABEL in labels and plots.CASCADE_LABEL not in labels
    plt.close("all")


def figure_texts(fig) -> list[str]:
    """Titles, axis labels and legend entries of ``fig``."""
    texts = [fig._suptitle.get_text()] if fig._suptitle is not None else []
    for ax in fig.axes:
        texts += [ax.get_title(), ax.get_xlabel(), ax.get_ylabel(), *legend_texts(ax)]
    return [t for t in texts if t]


def test_labels_are_mathtext_and_dimensional_axes_have_units(sweep, monkeypatch):
    figures = captured(monkeypatch)
    for job in ("0", "2"):
        plots.standard_figures(open_results(sweep / job / "results.zarr"), sweep)
    plot_sweep(sweep)
    assert len(figures) == 3 + 4 + 1
    for fig in figures:
        for text in figure_texts(fig):
            plain = re.sub(r"\$[^$]*\$", "", text)  # outside mathtext, no subscript or superscript written as text
            assert "_" not in plain and "^" not in plain and "$" not in plain, text
    static, dynamic, sweep_fig = figures[0:3], figures[3:7], figures[7]
    assert static[0].axes[0].get_ylabel() == "crack length $a$ ($d$)"
    assert static[1].axes[0].get_ylabel() == "crack velocity $V$ ($d$ per time unit)"
    assert all(t.endswith("($d$ per time unit)") for t in legend_texts(dynamic[0].axes[0]) if t.startswith("$U$"))
    assert sweep_fig.axes[1].get_xlabel() == "pulling speed $U$ ($d$ per time unit)"
    plt.close("all")


def test_the_sweep_title_and_the_compare_legend_name_values_not_folders(sweep, monkeypatch):
    figures = captured(monkeypatch)
    plot_sweep(sweep)
    title = figures[0]._suptitle.get_text()
    assert sweep.name not in title and r"$\eta$ = 40, 80" in title and "output" not in title
    runs = [(name, open_results(sweep / name / "results.zarr")) for name in ("0", "1")]
    measured = {"G_over_Gc": np.array([0.4, 0.8]), "V_over_Vc": np.array([0.5, 3.0])}
    plots.compare_figure(measured, runs, None)
    labels = legend_texts(figures[1].axes[0])
    eta = "(modulus unit × time unit)"
    assert labels[:3] == ["measured", rf"multi model, static test, $\eta$ = 40 {eta}",
                          rf"multi model, static test, $\eta$ = 80 {eta}"]
    plt.close("all")


def test_every_figure_has_the_shared_style(sweep, tmp_path):
    plots.standard_figures(open_results(sweep / "0" / "results.zarr"), tmp_path)
    image = plt.imread(tmp_path / "velocity_strain.png")
    width, height = plots.PANEL
    assert image.shape[:2] == (round(height * plots.PNG_DPI), round(width * plots.PNG_DPI))
    assert plt.rcParams["mathtext.fontset"] == plots.STYLE["mathtext.fontset"]


MAGIC = {"png": b"\x89PNG", "pdf": b"%PDF", "svg": b"<?xml"}


@pytest.mark.parametrize("fmt", ["png", "pdf", "svg"])
def test_each_figure_format_is_written(fmt, tmp_path):
    """output.figure_format: every standard figure in that format, and the same bytes when drawn again."""
    run(composed("load.strain=[0.25]", *SMALL[:3], f"output.figure_format={fmt}"), tmp_path / "run")
    drawn = sorted(p.name for p in (tmp_path / "run").iterdir() if p.suffix in (".png", ".pdf", ".svg"))
    assert drawn == sorted(f"{name}.{fmt}" for name in ("crack_length", "velocity_strain", "master_curve"))
    again = plots.standard_figures(open_results(tmp_path / "run" / "results.zarr"), tmp_path)
    for path in again:
        assert path.read_bytes().startswith(MAGIC[fmt]), path
        assert path.read_bytes() == (tmp_path / "run" / path.name).read_bytes(), path.name


def test_a_bad_figure_format_is_refused_in_one_line_before_any_compute(tmp_path):
    with pytest.raises(ConfigError, match=r"^output.figure_format = 'jpg' is out of range: allowed png \| pdf \| svg$"):
        validate(composed("output.figure_format=jpg"))
    p = subprocess.run([sys.executable, "-m", "warpcrack", *SMALL[:3], "output.figure_format=eps",
                        f"hydra.run.dir={tmp_path / 'r'}"], cwd=tmp_path, capture_output=True, text=True,
                       env={**os.environ, "PYTHONUNBUFFERED": "1"}, timeout=600)
    assert p.returncode == 2 and "Traceback" not in p.stderr
    lines = [line for line in p.stderr.splitlines() if line.startswith("warpcrack: error:")]
    assert lines == ["warpcrack: error: output.figure_format = 'eps' is out of range: allowed png | pdf | svg"]
    assert not (tmp_path / "r" / "results.zarr").exists()
    with pytest.raises(ValueError, match="format 'jpg' is out of range"):
        plots.compare_figure({"G_over_Gc": [0.5], "V_over_Vc": [1.0]}, [], tmp_path / "compare.jpg")
