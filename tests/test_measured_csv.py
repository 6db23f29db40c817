"""The measured-data CSV's rules (issue 31, item 8): a generated family of malformed files, each refused by
MeasuredDataError in one line that names the line and the column or metadata key, and by the CLI with exit 2
and no traceback; and the values just inside each range, which must be read, with finite G and V."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pytest

from warpcrack import measured
from warpcrack.inspect import main as inspect_main
from warpcrack.measured import KNOWN_META, META_RANGES, MeasuredDataError, analyze, load_csv

HEADER = "time,crack_length,grip_displacement"
COLUMNS = ("column 1 (time)", "column 2 (crack_length)", "column 3 (grip_displacement)")
META = ("height: 10", "modulus: 100")
ROWS = 12
VALID_FOR = {"height": "10", "modulus": "100", "speed": "0.01", "velocity_scale": "1.25", "energy_scale": "51.2"}


def rows(n: int = ROWS) -> list[list[str]]:
    """A valid series: times 0..n-1, a growing crack, the grip pulled at 0.1 a time unit."""
    return [[repr(float(k)), repr(100 + k * k / 2), repr(0.1 * k)] for k in range(n)]


@dataclass
class Case:
    id: str
    meta: tuple = META
    body: list = field(default_factory=rows)  # rows (lists of cells) or raw lines (str)
    header: str = HEADER
    line: int | None = None  # the line the message must name
    text: tuple = ()  # and what else it must say
    patch: dict = field(default_factory=dict)  # module limits to lower for this case
    raw: bytes | None = None  # the file's bytes, instead of the above

    def content(self) -> bytes:
        if self.raw is not None:
            return self.raw
        body = [r if isinstance(r, str) else ",".join(r) for r in self.body]
        return "".join(f"{x}\n" for x in [*(f"# {m}" for m in self.meta), self.header, *body]).encode("utf-8")


def row_line(k: int, meta=META) -> int:
    return len(meta) + 2 + k  # metadata lines, the header, then row k (from 0)


def cell(column: int, text: str, at: int = 4, n: int = ROWS) -> list[list[str]]:
    body = rows(n)
    body[at][column] = text
    return body


def with_meta(key: str, text: str) -> tuple[tuple, int]:
    """The metadata with ``key`` given as ``text`` (in place of its value, or added): (lines, its line)."""
    meta = [m for m in META]
    for i, m in enumerate(meta):
        if m.startswith(f"{key}:"):
            meta[i] = f"{key}: {text}"
            return tuple(meta), i + 1
    return (*meta, f"{key}: {text}"), len(meta) + 1


NOT_NUMBERS = ["1_0", "10_1.5", "1_000.5e1_0", "nan", "NaN", "-nan", "inf", "-inf", "+Infinity", "infinity",
               "0x10", "0x1p3", "0b11", "0o7", "", " ", "abc", "1e", "e5", "1.2.3", "--1", "+-1", ".", "+", "1e+",
               "1d5", "1 2", "1.5f", "\u0661\u0662", "\uff11\uff12", "1\u00a0000", "(1)", "1e5\x00", "'1'"]
NOT_FINITE = ["1e999", "-1e999", "1e400", "-2e308"]


def malformed_cases() -> list[Case]:
    cases = []
    # the number grammar and float64's range, in every column and every metadata key
    for j, name in enumerate(COLUMNS):
        short = HEADER.split(",")[j]
        for k, text in enumerate(NOT_NUMBERS):
            cases.append(Case(f"{short}-not-number-{k}", body=cell(j, text), line=row_line(4),
                              text=(name, "is not a number")))
        for text in NOT_FINITE:
            cases.append(Case(f"{short}-{text}", body=cell(j, text), line=row_line(4), text=(name, "out of range")))
    for key in KNOWN_META:
        for k, text in enumerate(NOT_NUMBERS + NOT_FINITE):
            meta, line = with_meta(key, text)
            what = "out of range" if text in NOT_FINITE else "is not a number"
            cases.append(Case(f"meta-{key}-{k}", meta=meta, line=line, text=(f"metadata '{key}'", what)))
    # bounded cells, lines, rows and files
    long_number = "0." + "0" * 62 + "1"  # 65 characters, a valid decimal
    for j, name in enumerate(COLUMNS):
        short = HEADER.split(",")[j]
        cases.append(Case(f"{short}-65-characters", body=cell(j, long_number), line=row_line(4),
                          text=(name, "a cell of 65 characters", "at most 64")))
        cases.append(Case(f"{short}-1MB-cell", body=cell(j, "1" * 2**20), line=row_line(4),
                          text=(name, "a cell of more than 64 characters")))
        cases.append(Case(f"{short}-1MB-of-spaces", body=cell(j, " " * 2**20 + "1"), line=row_line(4),
                          text=("a line of more than 1024 characters",)))
    for key in KNOWN_META:
        meta, line = with_meta(key, long_number)
        cases.append(Case(f"meta-{key}-65-characters", meta=meta, line=line,
                          text=(f"metadata '{key}'", "a cell of 65 characters")))
        meta, line = with_meta(key, "1" * 2**20)
        cases.append(Case(f"meta-{key}-1MB", meta=meta, line=line, text=("a line of more than 1024 characters",)))
    body = rows()
    body[3] = ",".join(["1"] * 600)
    cases.append(Case("line-of-600-cells", body=body, line=row_line(3), text=("a line of more than 1024",)))
    body = rows()
    body[3] = ",".join(body[3]) + " " * (1025 - len(",".join(body[3])))
    cases.append(Case("line-of-1025", body=body, line=row_line(3), text=("a line of more than 1024",)))
    cases.append(Case("header-1MB", header=HEADER + " " * 2**20, line=len(META) + 1, text=("more than 1024",)))
    for cap in (3, 5, 11):
        cases.append(Case(f"rows-over-{cap}", patch={"MAX_ROWS": cap}, line=row_line(cap),
                          text=(f"more than {cap} data rows",)))
    cases.append(Case("file-over-cap", patch={"MAX_FILE_BYTES": 100}, text=("bytes; allowed at most 100",)))
    for n in (0, 1, 2):
        cases.append(Case(f"{n}-rows", body=rows(n), line=len(META) + 1,
                          text=(f"{n} data row", "at least 3 are needed")))
    cases.append(Case("no-header", body=[], header="", text=("no header line",)))
    cases.append(Case("bad-header", header="time,length,grip", line=3, text=("header must be",)))
    body = rows()
    body[2] = body[2][:2]
    cases.append(Case("short-row", body=body, line=row_line(2), text=("2 columns, expected 3",)))
    body = rows()
    body[2] = [*body[2], "7"]
    cases.append(Case("long-row", body=body, line=row_line(2), text=("4 columns, expected 3",)))
    bad_utf8 = Case("x").content().replace(b"100.5", b"100.\xff")
    cases.append(Case("not-utf8", raw=bad_utf8, line=row_line(1), text=("not UTF-8",)))
    # each metadata key once, even with the same value
    for key in KNOWN_META:
        value = VALID_FOR[key]
        for again, how in ((value, "same"), (repr(2 * float(value)), "other")):
            given, first = with_meta(key, value)
            meta = (*given, f"{key}: {again}")
            cases.append(Case(f"meta-{key}-twice-{how}", meta=meta, line=len(meta),
                              text=(f"metadata '{key}' given twice", f"(lines {first} and {len(meta)})",
                                    "each key once")))
    cases.append(Case("meta-unknown-key", meta=(*META, "heigth: 10"), line=3, text=("metadata line must be",)))
    cases.append(Case("meta-missing", meta=("height: 10",), text=("'# modulus: ...' is missing",)))
    # metadata ranges: just beyond each end, zero and negative
    for key, (lo, hi) in META_RANGES.items():
        for k, value in enumerate((lo * (1 - 1e-9), hi * (1 + 1e-9), lo / 10, hi * 10, 0.0, -lo, -1.0)):
            meta, line = with_meta(key, repr(value))
            cases.append(Case(f"meta-{key}-range-{k}", meta=meta, line=line,
                              text=(f"metadata '{key}'", "out of range", f"allowed >= {lo:g}".replace("e+", "e"))))
    # the grip displacement: >= 0, strictly increasing, its strain 0 or within 1e-12 to 1e3
    grip = COLUMNS[2]
    for at in (0, 4, ROWS - 1):
        cases.append(Case(f"grip-negative-{at}", body=cell(2, "-0.05", at) if at else cell(2, "-1e-3", 0),
                          line=row_line(at), text=(grip, "out of range")))
    for at in (1, 4, ROWS - 1):
        body = rows()
        body[at][2] = body[at - 1][2]
        cases.append(Case(f"grip-constant-{at}", body=body, line=row_line(at), text=(grip, "must increase strictly")))
        body = rows()
        body[at][2] = repr(float(body[at - 1][2]) - 0.05)
        cases.append(Case(f"grip-decreasing-{at}", body=body, line=row_line(at),  # at 1: below 0
                          text=(grip, "out of range" if at == 1 else "must increase strictly")))
    cases.append(Case("grip-all-constant", body=[[r[0], r[1], "0.5"] for r in rows()], line=row_line(1),
                      text=(grip, "must increase strictly")))
    cases.append(Case("grip-strain-over-1e3", body=cell(2, "1.0000001e4", ROWS - 1), line=row_line(ROWS - 1),
                      text=(grip, "out of range", "<= 10000 (a strain grip / height of at most 1000)")))
    body = rows()
    body[0][2], body[1][2] = "0", "9e-12"  # strain 9e-13 with L = 10
    cases.append(Case("grip-strain-below-1e-12", body=body, line=row_line(1), text=(grip, "out of range")))
    # with '# speed: U' instead of a grip column: the grip is U * time
    speed_meta = (*META, "speed: 0.01")
    two = [r[:2] for r in rows()]
    cases.append(Case("speed-negative-time", meta=speed_meta, header="time,crack_length",
                      body=[[repr(float(r[0]) - 1), r[1]] for r in two], line=row_line(0, speed_meta),
                      text=(COLUMNS[0], "out of range", "U * time")))
    cases.append(Case("speed-strain-over-1e3", meta=speed_meta, header="time,crack_length",
                      body=[[repr(2e6 * (k + 1)), r[1]] for k, r in enumerate(two)], line=row_line(0, speed_meta),
                      text=(COLUMNS[0], "out of range")))
    cases.append(Case("speed-missing", header="time,crack_length", body=two, line=3, text=("'# speed: U' is needed",)))
    # times: within +-1e15, strictly increasing, spanning >= 1e-15, steps resolvable
    time = COLUMNS[0]
    tiny = [[repr(k * 1e-300), r[1], r[2]] for k, r in enumerate(rows())]
    cases.append(Case("time-steps-1e-300", body=tiny, line=row_line(ROWS - 1), text=(time, "span", "at least 1e-15")))
    same = [[repr(1 + k * 1e-300), r[1], r[2]] for k, r in enumerate(rows())]
    cases.append(Case("time-1-plus-1e-300", body=same, line=row_line(1), text=(time, "must increase strictly")))
    offset = [[repr(1e12 + k * 1e-2), r[1], r[2]] for k, r in enumerate(rows())]
    cases.append(Case("time-step-1e-16-of-time", body=offset, line=row_line(1), text=(time, "the time itself")))
    fine = rows()
    fine[1][0] = "1e-13"  # of a span of 11
    cases.append(Case("time-step-1e-14-of-span", body=fine, line=row_line(1), text=(time, "span")))
    for at in (1, 6, ROWS - 1):
        body = rows()
        body[at][0] = body[at - 1][0]
        cases.append(Case(f"time-repeated-{at}", body=body, line=row_line(at), text=(time, "must increase")))
        body = rows()
        body[at][0] = repr(float(body[at - 1][0]) - 0.5)
        cases.append(Case(f"time-decreasing-{at}", body=body, line=row_line(at), text=(time, "must increase")))
    for k, value in enumerate(("1.0000001e15", "-1.0000001e15", "1e300")):
        body = cell(0, value, 0) if value.startswith("-") else cell(0, value, ROWS - 1)
        cases.append(Case(f"time-range-{k}", body=body, line=row_line(0 if value.startswith("-") else ROWS - 1),
                          text=(time, "out of range", "allowed >= -1e15 and <= 1e15")))
    # crack lengths: within 0 to 1e12, never decreasing
    crack = COLUMNS[1]
    for k, value in enumerate(("-1", "-1e-300", "1.0000001e12", "1e300")):
        at = 0 if value.startswith("-") else ROWS - 1
        cases.append(Case(f"crack-range-{k}", body=cell(1, value, at), line=row_line(at),
                          text=(crack, "out of range", "allowed >= 0 and <= 1e12")))
    body = rows()
    body[5][1] = "100"
    cases.append(Case("crack-decreasing", body=body, line=row_line(5), text=(crack, "never decreases")))
    return cases


CASES = malformed_cases()
CASE_COUNT = 418  # the malformed files above (the closing note of issue 31, item 8, quotes it)


def test_the_family_is_as_large_as_reported():
    assert len(CASES) == CASE_COUNT and len({c.id for c in CASES}) == CASE_COUNT


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_a_malformed_file_is_refused_in_one_line_naming_where(case, tmp_path, monkeypatch, capsys):
    for name, value in case.patch.items():
        monkeypatch.setattr(measured, name, value)
    path = tmp_path / "bad.csv"
    path.write_bytes(case.content())
    with pytest.raises(MeasuredDataError) as err:
        load_csv(path)
    message = str(err.value)
    assert "\n" not in message and len(message) < 400, message
    where = f"{path}:{case.line}: " if case.line is not None else f"{path}: "
    assert message.startswith(where), message
    for text in case.text:
        assert text in message, message
    assert inspect_main([str(path)]) == 2
    err = capsys.readouterr().err
    assert err == f"warpcrack.inspect: error: {message}\n" and "Traceback" not in err


def write(tmp_path, meta, body, header=HEADER, name="ok.csv"):
    path = tmp_path / name
    lines = [*(f"# {m}" for m in meta), header, *(r if isinstance(r, str) else ",".join(r) for r in body)]
    path.write_text("".join(f"{x}\n" for x in lines), encoding="utf-8")
    return path


VALID_NUMBERS = ["12", "-0.5", "+0.5", ".5", "5.", "1.5e-3", "1.5E+2", "  7  ", "\t7", "0007", "1e0", "-0", "0.0",
                 "-1.5e+2", "0." + "0" * 61 + "1"]


@pytest.mark.parametrize("text", VALID_NUMBERS)
def test_every_form_of_the_grammar_is_read(text, tmp_path):
    body = [[repr(1000.0 + k), r[1], r[2]] for k, r in enumerate(rows())]
    body[0][0] = text  # the first time: below the next, 1001
    assert load_csv(write(tmp_path, META, body)).time[0] == float(text)
    if 1e-20 <= float(text) <= 1e20:  # velocity_scale's range
        meta, _ = with_meta("velocity_scale", text)
        assert load_csv(write(tmp_path, meta, rows(), name="meta.csv")).velocity_scale == float(text)


@pytest.mark.parametrize("key", list(META_RANGES))
def test_each_metadata_range_end_is_allowed(key, tmp_path):
    lo, hi = META_RANGES[key]
    for value in (lo, hi, lo * (1 + 1e-9), hi * (1 - 1e-9)):
        meta, _ = with_meta(key, repr(value))
        body = rows()
        if key == "height":  # the strain is grip / height: scale the grips with it
            body = [[r[0], r[1], repr(float(r[2]) * value / 10)] for r in body]
        test = load_csv(write(tmp_path, meta, body))
        if key != "speed":
            assert getattr(test, key) == value


def test_the_other_bounds_are_inclusive(tmp_path, monkeypatch):
    """The guards refuse nothing valid: the longest crack, the largest strain, a 64-character cell, a
    1024-character line, as many rows and bytes as allowed."""
    body = rows()
    body[ROWS - 1][1] = "1e12"
    body[ROWS - 1][2] = "1e4"  # strain 1e3 (L = 10)
    body[2][1] = "0" * 61 + "102"  # 100 + 2 ** 2 / 2, in 64 characters
    body[3] = ",".join(body[3]).ljust(1024)
    assert len(body[2][1]) == measured.MAX_CELL and len(body[3]) == measured.MAX_LINE
    test = load_csv(write(tmp_path, META, body))
    assert test.crack_length[-1] == 1e12 and test.strain[-1] == 1e3 and test.crack_length[2] == 102
    monkeypatch.setattr(measured, "MAX_ROWS", ROWS)
    assert load_csv(write(tmp_path, META, rows(), name="rows.csv")).time.size == ROWS
    path = write(tmp_path, META, rows(), name="size.csv")
    monkeypatch.setattr(measured, "MAX_FILE_BYTES", path.stat().st_size)
    assert load_csv(path).time.size == ROWS


def test_the_smallest_strain_time_step_and_span_are_read(tmp_path):
    body = rows()
    body[1][2] = "1e-12"  # L = 1: strain 1e-12 exactly
    assert load_csv(write(tmp_path, ("height: 1", "modulus: 100"), body)).strain[1] == 1e-12
    offset = [[repr(1e12 + 2 * k), r[1], r[2]] for k, r in enumerate(rows())]  # steps 2e-12 of the time
    assert load_csv(write(tmp_path, META, offset, name="offset.csv")).time.size == ROWS
    span = [[repr(k * 1e-15 / (ROWS - 1)), r[1], r[2]] for k, r in enumerate(rows())]
    span[-1][0] = "1e-15"  # the shortest span
    assert load_csv(write(tmp_path, META, span, name="span.csv")).time.size == ROWS
    speed = [[repr(2e-9 * (k + 1)), r[1]] for k, r in enumerate(rows())]  # U t / L = 2e-12 at the first
    test = load_csv(write(tmp_path, ("height: 10", "modulus: 100", "speed: 0.01"), speed, header="time,crack_length",
                          name="speed.csv"))
    assert test.strain[0] >= 1e-12 and np.isfinite(analyze(test)["velocity"]).all()


EXTREMES = {  # valid files at the ends of every range: G and V must stay finite, G > 0 where the strain is
    "smallest": dict(height=1e-12, modulus=1e-12, velocity_scale=1e20, energy_scale=1e20,
                     times=np.linspace(0, 1e-15, ROWS), cracks=np.linspace(0, 1e12, ROWS),
                     strains=np.geomspace(2e-12, 5e2, ROWS)),
    "largest": dict(height=1e12, modulus=1e15, velocity_scale=1e-20, energy_scale=1e-20,
                    times=np.linspace(-1e15, 1e15, ROWS), cracks=np.linspace(0, 1e12, ROWS),
                    strains=np.geomspace(2e-12, 5e2, ROWS)),
    "late": dict(height=1e-12, modulus=1e15, velocity_scale=1e-20, energy_scale=1e20,
                 times=1e15 - 2e3 * np.arange(ROWS)[::-1], cracks=np.zeros(ROWS),
                 strains=np.r_[0.0, np.geomspace(2e-12, 5e2, ROWS - 1)]),
}


@pytest.mark.parametrize("name", list(EXTREMES))
def test_extreme_but_valid_files_give_finite_g_and_v(name, tmp_path, capsys):
    x = EXTREMES[name]
    meta = tuple(f"{k}: {x[k]!r}" for k in ("height", "modulus", "velocity_scale", "energy_scale"))
    body = [[repr(float(t)), repr(float(a)), repr(float(e * x["height"]))]
            for t, a, e in zip(x["times"], x["cracks"], x["strains"])]
    path = write(tmp_path, meta, body)
    result = analyze(load_csv(path), half_window=1)
    for key, values in result.items():
        assert np.isfinite(values).all(), key
    g = result["energy_release_rate"]
    assert (g[result["strain"] > 0] > 0).all() and (result["G_over_Gc"][g > 0] > 0).all()
    assert inspect_main([str(path), "--window", "1"]) == 0
    assert "inf" not in capsys.readouterr().out


def test_fractional_crack_lengths_keep_their_fractions(tmp_path):
    """local_velocity_curve casts lengths to int64 columns; a measured 0.1 mm a time unit is V = 0.1, not 0..0.3."""
    body = [[repr(float(k)), repr(0.1 * k), repr(0.1 * k)] for k in range(ROWS)]
    np.testing.assert_allclose(analyze(load_csv(write(tmp_path, META, body)), half_window=2)["velocity"], 0.1)
