"""docs/tutorial.ipynb runs from top to bottom in a fresh kernel, so that it cannot rot."""

from __future__ import annotations

from pathlib import Path

NOTEBOOK = Path(__file__).resolve().parents[1] / "docs" / "tutorial.ipynb"


def test_tutorial_notebook_runs(tmp_path, monkeypatch):
    import nbformat
    from nbclient import NotebookClient

    monkeypatch.chdir(tmp_path)  # its outputs/ and kernel files land here, not in the repository
    notebook = nbformat.read(NOTEBOOK, as_version=4)
    # no cell timeout: a loaded machine may be slow, and a failing cell raises at once
    NotebookClient(notebook, timeout=None, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}
                   ).execute()
    outputs = [o for cell in notebook.cells if cell.cell_type == "code" for o in cell.get("outputs", [])]
    assert not [o for o in outputs if o.get("output_type") == "error"]
    text = "\n".join(str(o.get("text", "")) + str(o.get("data", {}).get("text/plain", "")) for o in outputs)
    assert "model.eta" in text  # the refused typo's suggestion
    assert "eps_min" in text and "V/V_c" in text
