"""The figure child (warpcrack.figure_process): the same figures as drawn in-process, errors that name
the store, and a dead child replaced by drawing in-process."""

import pytest

from warpcrack import figure_process, plots
from warpcrack.store import open_results
from warpcrack.tasks.curve import run

from test_config import composed

SMALL = ["lattice.width=220", "lattice.crack_length=50", "run.progress=false", "output.plots=false"]


@pytest.fixture(scope="module")
def stores(tmp_path_factory):
    """A complete static store, one that asks for vector figures, and a dynamic one (with its static
    reference), figures not drawn."""
    root = tmp_path_factory.mktemp("stores")
    run(composed(*SMALL, "load.strain=[0.2,0.3]"), root / "static")
    run(composed(*SMALL, "load.strain=[0.2,0.3]", "output.figure_format=pdf"), root / "static_pdf")
    run(composed(*SMALL, "+experiment=dynamic", "load.U=[0.05]", "analysis.static_points=3"), root / "dynamic")
    return {name: root / name / "results.zarr" for name in ("static", "static_pdf", "dynamic")}


@pytest.mark.parametrize("protocol", ["static", "static_pdf", "dynamic"])
def test_the_child_draws_the_same_files_as_this_process(stores, protocol, tmp_path):
    store = stores[protocol]
    child = figure_process.FigureProcess()
    (tmp_path / "child").mkdir()
    try:
        drawn = child.standard_figures(store, tmp_path / "child")
    finally:
        child.close()
    (tmp_path / "here").mkdir()
    here = plots.standard_figures(open_results(store), tmp_path / "here")
    assert [p.name for p in drawn] == [p.name for p in here] and len(here) >= 2
    assert {p.suffix for p in drawn} == {".pdf" if protocol == "static_pdf" else ".png"}  # output.figure_format
    for a, b in zip(drawn, here):
        assert a.read_bytes() == b.read_bytes(), a.name


def test_a_drawing_error_names_the_store(tmp_path):
    child = figure_process.FigureProcess()
    try:
        with pytest.raises(RuntimeError, match="no_such.zarr"):
            child.standard_figures(tmp_path / "no_such.zarr", tmp_path)
        # the child answers the next request after an error
        with pytest.raises(RuntimeError, match="other.zarr"):
            child.standard_figures(tmp_path / "other.zarr", tmp_path)
    finally:
        child.close()


def test_a_dead_child_is_replaced_by_drawing_here(stores, tmp_path):
    figure_process.prestart()
    try:
        figure_process._child._process.kill()
        figure_process._child._process.wait()
        drawn = figure_process.standard_figures(stores["static"], tmp_path)
        assert [p.name for p in drawn] == ["crack_length.png", "velocity_strain.png", "master_curve.png"]
        assert all(p.stat().st_size > 0 for p in drawn) and figure_process._child is None
    finally:
        figure_process.shutdown()
