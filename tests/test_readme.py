"""The README's examples are checked: every ``python -m warpcrack ...`` command shown in the README,
docs/ and the experiment configs composes and validates as written (a multirun's sweeps expanded),
and the measured-data CSV is read exactly as printed. An example that drifts from the code fails here."""

import itertools
import re
import shlex
from pathlib import Path

import pytest
from hydra.core.override_parser.overrides_parser import OverridesParser

from warpcrack.config import ConfigError
from warpcrack.tasks import validate
from warpcrack.measured import analyze, load_csv

from test_config import composed

ROOT = Path(__file__).resolve().parent.parent
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md")), *sorted((ROOT / "conf").rglob("*.yaml"))]
COMMAND = re.compile(r"python -m warpcrack(?![\w.])((?:[ \t]+[^\s`#|]+)*)")  # not warpcrack.inspect etc.
SHOWN_AS_ERRORS = {("model.E=-1",)}  # examples of a refused value
PLACEHOLDER = re.compile(r"=(?:[A-Z][A-Za-z_]*|d|L)$")  # advise.tau_max=TAU advise.height=L advise.spacing=d


def commands():
    found = []
    for page in PAGES:
        for number, line in enumerate(page.read_text(encoding="utf-8").splitlines(), 1):
            for match in COMMAND.finditer(line):
                args = shlex.split(match.group(1))
                if "…" in match.group(1) or "..." in args or "[overrides]" in args or \
                        any(PLACEHOLDER.search(a) for a in args):  # elided
                    continue
                found.append(pytest.param(args, id=f"{page.name}:{number}:{' '.join(args) or '(default)'}"))
    return found


def compositions(args):
    """The configs one command composes: a multirun (-m) gives one per sweep combination; Hydra's
    own settings (hydra.*, hydra/...) are the launcher's, not the job's."""
    parser = OverridesParser.create()
    args = list(args)
    if "--cfg" in args:  # --cfg job|hydra|all: print the composed config instead of running it
        del args[args.index("--cfg"):args.index("--cfg") + 2]
    flags = ("-m", "--help", "-h", "--hydra-help")
    job = [a for a in args if a not in flags and not a.startswith(("hydra.", "hydra/"))]
    choices = []
    for override in parser.parse_overrides(job):
        text = override.input_line
        if override.is_sweep_override():
            key = text.split("=", 1)[0]
            choices.append([f"{key}={v}" for v in override.sweep_string_iterator()])
        else:
            choices.append([text])
    return [list(c) for c in itertools.product(*choices)] or [[]]


ALL = commands()


def test_the_pages_show_commands():
    assert len(ALL) > 20


@pytest.mark.parametrize("args", ALL)
def test_every_shown_command_composes_and_validates(args):
    for overrides in compositions(args):
        if tuple(overrides) in SHOWN_AS_ERRORS:
            with pytest.raises(ConfigError):
                validate(composed(*overrides))
        else:
            validate(composed(*overrides))


def test_the_measured_csv_example_is_read_as_printed(tmp_path):
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    section = readme[readme.index("## Measured data beside simulations"):]
    block = section[section.index("```\n") + 4:]
    block = block[:block.index("```")]
    path = tmp_path / "measured.csv"
    path.write_text(block, encoding="utf-8")
    test = load_csv(path)
    assert test.time.size == 12 and test.strain.min() == pytest.approx(0.15) and test.strain.max() == pytest.approx(0.26)
    # the scales it prints are the standard set's: V_c = E d / eta, G_c = E eps_c^2 L / 2
    assert test.velocity_scale == pytest.approx(100.0 * 1.0 / 80.0)
    assert test.energy_scale == pytest.approx(0.5 * 100.0 * 0.32 ** 2 * 10.0)
    result = analyze(test)
    assert result  # the default window (5) fits the 12 rows


def test_the_pages_read_without_scrolling_sideways():
    """No line of the README or docs/ is over 120 characters, outside tables."""
    for page in (ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))):
        for number, line in enumerate(page.read_text(encoding="utf-8").splitlines(), 1):
            assert line.startswith("|") or len(line) <= 120, f"{page.name}:{number} has {len(line)} characters"
