"""Damaged stores, generated from a store's own listing: every way of breaking a complete results store that
the listing offers is read as damage, in one line, by every reader, and never as data or a raw error.

What the families prove (a *case* is one damage applied to a fresh copy of a complete store):

1. **Corrupt complete stores** (static; dynamic too with ``-m slow``). For every array folder removed, every
   chunk file with a byte flipped, every chunk swapped for another valid chunk (another array's of the same
   dtype and chunk shape, or the same array's from another run: its CRC is valid, only the manifest's digest
   tells), every zarr.json truncated / emptied / made invalid UTF-8, every bad root attribute and an unlisted
   array added: ``open_results`` raises a one-line StoreError; ``python -m warpcrack.inspect`` lists the store
   as ``damaged: ...`` and exits 3, with no traceback; and ``warpcrack.open(folder, concat=True)`` of the
   damaged store beside an intact copy leaves the damaged one out with exactly one SkippedRunWarning and
   returns the intact run's replicas only. The checkpoint slots of a complete store are outside its manifest
   (a complete store is never resumed), so damage there must be refused in one line or change nothing read.
   The default run takes every STRIDE-th case of each subfamily (deterministic; sparser for the checkpoint
   files); ``-m slow`` takes every case.
2. **Readers on bad paths** (a missing path, an empty folder, a file or a folder named results.zarr that is
   no store, another program's zarr group, a schema-99 store, a plain file, symlink loops): every reader
   raises a one-line StoreError (a warpcrack class: StoreError or its UnsupportedSchema), inspect exits 2
   (no store) or 3 (listed unreadable, or damaged), also with --plot, never with a traceback.
3. **The concat policy**: partial, interrupted and failed runs are left out with one warning each naming run
   and status; static and dynamic runs are refused together; no complete run at all is refused, in one line.
4. **Orphans** (zarr's ``*.<hex>.partial`` temporary files, a ``results.zarr.creating`` folder): readers
   ignore them with no warning at all and read exactly what they read without them.

Each family test prints and records (``record_property("cases", n)``) how many cases it ran. (They found two
bugs, since fixed: a damaged zarr.json below the root escaped as a raw JSONDecodeError, and a root zarr.json of
``{}`` was labelled a newer schema instead of damage.)
Copies are hard-linked from the source store and reset between cases (every damage here replaces a file,
never writes into one): a copy per case would spend most of the time deleting small files.
"""

from __future__ import annotations

import contextlib
import copy
import hashlib
import io
import itertools
import json
import os
import shutil
import subprocess
import sys
import uuid
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np
import pytest
import zarr

import warpcrack
from warpcrack.datasets import SkippedRunWarning
from warpcrack.inspect import DAMAGED, EXIT_DAMAGED, UNREADABLE
from warpcrack.inspect import main as inspect_main
from warpcrack.simulation import Snapshot
from warpcrack.store import CHECKPOINT_SLOTS, StoreError, UnsupportedSchema, ZarrWriter, open_results
from warpcrack.tasks.curve import run

from test_config import composed

STORE = "results.zarr"
BASE = ["run.progress=false", "output.plots=false", "output.flush_seconds=0"]
RUNS = {
    "static": ["lattice.width=160", "lattice.crack_length=40", "load.strain=[0.22,0.3]", "run.sync_steps=20"],
    "dynamic": ["lattice.width=200", "lattice.crack_length=40", "load=dynamic", "load.U=[0.05]",
                "analysis.static_points=3", "analysis.static_width=200", "run.sync_steps=5"],
}
# the other run of each kind: same lattice (so the same chunk shapes), other inputs (so other chunk bytes)
OTHER_INPUTS = {"static": ("load.strain=", "load.strain=[0.24,0.28]"), "dynamic": ("load.U=", "load.U=[0.06]")}
GOOD, BAD = "intact_run", "damaged_run"  # run names in a concatenation folder
# the default run's sample of each generated subfamily: every STRIDE-th case (-m slow: every case)
STRIDE = 4
ZARR_JSON_DAMAGE = {"truncated": lambda b: b[: len(b) // 2], "emptied": lambda b: b"{}",
                    "invalid utf-8": lambda b: b"\xff\xfe\x80 not utf-8 \xc3\x28"}


# -- the source stores --------------------------------------------------------------------------------------
def files_of(store: Path) -> dict[str, bytes]:
    return {p.relative_to(store).as_posix(): p.read_bytes() for p in sorted(store.rglob("*")) if p.is_file()}


def fingerprint(store: Path) -> dict[str, str]:
    return {rel: hashlib.blake2b(data, digest_size=16).hexdigest() for rel, data in files_of(store).items()}


@dataclass
class Source:
    """A complete store, built once per module; its copies are hard links, so it is checked unchanged."""
    store: Path
    kind: str
    prints: dict = field(default_factory=dict)

    def __post_init__(self):
        self.prints = fingerprint(self.store)
        self.dataset = open_results(self.store)
        self.replicas = self.dataset.sizes["replica"]

    def assert_untouched(self):
        assert fingerprint(self.store) == self.prints, f"{self.store}: a damage helper wrote into a shared file"


@pytest.fixture(scope="module")
def sources(tmp_path_factory):
    """sources(kind, other=False): the complete store of ``kind`` (static or dynamic), or of its other run."""
    built = {}

    def source(kind: str, other: bool = False) -> Source:
        if (kind, other) not in built:
            overrides = list(RUNS[kind])
            if other:
                prefix, replacement = OTHER_INPUTS[kind]
                overrides = [replacement if o.startswith(prefix) else o for o in overrides]
            folder = tmp_path_factory.mktemp(f"{kind}_other" if other else kind)
            run(composed(*BASE, *overrides), folder)
            assert not (folder / "static_reference").exists()  # one store per run folder: the copies are whole
            built[kind, other] = Source(folder / STORE, kind)
            assert built[kind, other].dataset.attrs["status"] == "complete"
        return built[kind, other]

    return source


def link_copy(source: Path, target: Path) -> Path:
    shutil.copytree(source, target, copy_function=os.link)
    return target


class Bench:
    """A concatenation folder: GOOD (an intact copy of the source) beside BAD (the copy each case damages).

    ``fresh()`` resets BAD to the source in milliseconds: a file a damage replaced, removed or added (a new
    inode, since damage never writes into a shared file) is unlinked or linked again, a new folder removed."""

    def __init__(self, root: Path, source: Source):
        self.root, self.source = root, source
        link_copy(source.store, root / GOOD / STORE)
        self.store = link_copy(source.store, root / BAD / STORE)
        self.inodes = {rel: (source.store / rel).stat().st_ino for rel in source.prints}
        self.folders = {p.relative_to(source.store).as_posix() for p in source.store.rglob("*") if p.is_dir()}

    def fresh(self) -> Path:
        if not self.store.exists():
            self.store.mkdir(parents=True)
        for top, dirs, names in os.walk(self.store):
            here = Path(top)
            for d in list(dirs):
                if (here / d).relative_to(self.store).as_posix() not in self.folders:
                    shutil.rmtree(here / d)
                    dirs.remove(d)
            for n in names:
                rel = (here / n).relative_to(self.store).as_posix()
                if self.inodes.get(rel) != (here / n).lstat().st_ino:
                    (here / n).unlink()
        for rel in sorted(self.folders):
            (self.store / rel).mkdir(parents=True, exist_ok=True)
        for rel in self.inodes:
            if not (self.store / rel).exists():
                os.link(self.source.store / rel, self.store / rel)
        return self.store


@pytest.fixture
def bench(tmp_path, monkeypatch):
    """bench(source): a Bench in tmp_path. The concatenation's read of the intact copy, the same every case, is
    served from the source's Dataset (already read once, verified); the damaged store is read for real."""
    import warpcrack.datasets

    made = []
    real = warpcrack.datasets.open_results

    def open_results_once(path):
        path = Path(path)
        if made and path == made[0].root / GOOD / STORE:
            return made[0].source.dataset.copy()
        return real(path)

    monkeypatch.setattr(warpcrack.datasets, "open_results", open_results_once)

    def make(source: Source) -> Bench:
        made.append(Bench(tmp_path / "concat", source))
        return made[0]

    return make


# -- damage helpers: each replaces a file (unlink, then write), never writes into one -------------------------
def replace(file: Path, data: bytes) -> None:
    file.unlink()
    file.write_bytes(data)


def flip_middle_byte(file: Path) -> None:
    data = bytearray(file.read_bytes())
    data[len(data) // 2] ^= 0xFF
    replace(file, bytes(data))


def set_root_attributes(store: Path, change: Callable[[dict], dict]) -> None:
    """The root attributes through zarr (its writes are a temporary file renamed into place: a new inode)."""
    group = zarr.open_group(str(store), mode="r+")
    group.attrs.put(change(copy.deepcopy(dict(group.attrs))))


def updated(**values) -> Callable[[dict], dict]:
    return lambda attrs: {**attrs, **values}


def without(key: str) -> Callable[[dict], dict]:
    return lambda attrs: {k: v for k, v in attrs.items() if k != key}


@dataclass(frozen=True)
class Case:
    name: str
    damage: Callable[[Path], None]
    listed: tuple = (DAMAGED,)  # what inspect's listing may call it
    unsupported: bool = False  # open_results must raise UnsupportedSchema


# -- what a store's own listing offers -----------------------------------------------------------------------
def root_attributes(store: Path) -> dict:
    return json.loads((store / "zarr.json").read_bytes())["attributes"]


def array_metadata(store: Path, name: str) -> dict:
    return json.loads((store / name / "zarr.json").read_bytes())


def listed_arrays(store: Path) -> list[str]:
    """The arrays at the store's root, as its folders say."""
    return sorted(p.parent.name for p in store.glob("*/zarr.json")
                  if json.loads(p.read_bytes())["node_type"] == "array")


def chunk_files(store: Path, name: str) -> list[str]:
    """Every chunk file of the root array ``name``, relative to the store (zarr's key: name/c/0/0)."""
    folder = store / name / "c"
    if folder.is_file():
        return [f"{name}/c"]
    return sorted(p.relative_to(store).as_posix() for p in folder.rglob("*") if p.is_file()) if folder.is_dir() else []


def slot_files(store: Path, slot: str) -> tuple[list[str], list[str]]:
    """(array zarr.json, chunk files) of a checkpoint slot."""
    files = sorted(p.relative_to(store).as_posix() for p in (store / slot).rglob("*") if p.is_file())
    meta = [f for f in files if f.endswith("/zarr.json") and f.count("/") == 2]
    return meta, [f for f in files if not f.endswith("zarr.json")]


def removed_arrays(store: Path) -> list[Case]:
    return [Case(f"remove array folder {name}/", lambda s, n=name: shutil.rmtree(s / n))
            for name in listed_arrays(store)]


def flipped_chunks(store: Path) -> list[Case]:
    return [Case(f"flip the middle byte of {rel}", lambda s, r=rel: flip_middle_byte(s / r))
            for name in listed_arrays(store) for rel in chunk_files(store, name)]


def chunk_layout(store: Path, name: str) -> tuple:
    meta = array_metadata(store, name)
    return meta["data_type"], tuple(meta["chunk_grid"]["configuration"]["chunk_shape"])


def swapped_chunks(store: Path) -> list[Case]:
    """Every pair of valid chunks (of one array, or of two of the same dtype and chunk shape) whose bytes
    differ, exchanged: each decodes, its CRC is right, only the manifest's digests tell."""
    by_layout: dict[tuple, list[str]] = {}
    for name in listed_arrays(store):
        by_layout.setdefault(chunk_layout(store, name), []).extend(chunk_files(store, name))

    def swap(s: Path, a: str, b: str) -> None:
        data_a, data_b = (s / a).read_bytes(), (s / b).read_bytes()
        replace(s / a, data_b)
        replace(s / b, data_a)

    return [Case(f"swap {a} <-> {b}", lambda s, a=a, b=b: swap(s, a, b))
            for files in by_layout.values() for a, b in itertools.combinations(files, 2)
            if (store / a).read_bytes() != (store / b).read_bytes()]


def foreign_chunks(store: Path, other: Path) -> list[Case]:
    """Every chunk replaced by the same array's chunk of another run (same layout, other bytes)."""
    return [Case(f"{rel} from another run", lambda s, r=rel: replace(s / r, (other / r).read_bytes()))
            for name in listed_arrays(store) if (other / name).is_dir() and chunk_layout(store, name) ==
            chunk_layout(other, name) for rel in chunk_files(store, name)
            if (other / rel).is_file() and (other / rel).read_bytes() != (store / rel).read_bytes()]


def damaged_zarr_json(rels: list[str], variants=tuple(ZARR_JSON_DAMAGE)) -> list[Case]:
    def damage(s: Path, rel: str, variant: str) -> None:
        replace(s / rel, ZARR_JSON_DAMAGE[variant]((s / rel).read_bytes()))

    return [Case(f"{rel} {variant}", lambda s, r=rel, v=variant: damage(s, r, v))
            for variant in variants for rel in rels]


def bad_root_attributes(store: Path) -> list[Case]:
    manifest = root_attributes(store)["manifest"]
    scalar = [("config", "x"), ("config", 5), ("config", None), ("protocol", 5), ("protocol", "sideways"),
              ("model", 3), ("status", "done"), ("status", 7), ("record_arrays", "time"), ("units", "SI"),
              ("committed_events", -1), ("committed_events", 1.5), ("committed_events", True),
              ("committed_events", 10**9), ("committed_samples", -1), ("committed_samples", 10**9),
              ("manifest", []), ("error", 5)]
    cases = [Case(f"root attribute {key} = {json.dumps(value)}", lambda s, k=key, v=value:
                  set_root_attributes(s, updated(**{k: v}))) for key, value in scalar]
    cases += [Case("status failed with no error", lambda s: set_root_attributes(
                  s, lambda a: {**without("error")(a), "status": "failed"})),
              Case("status failed with error = 5", lambda s: set_root_attributes(s, updated(status="failed", error=5))),
              Case("manifest removed", lambda s: set_root_attributes(s, without("manifest"))),
              Case("schema_version = 99", lambda s: set_root_attributes(s, updated(schema_version=99)),
                   listed=(UNREADABLE,), unsupported=True),
              # a string where a number belongs: damage, or a schema not read here; either way refused in one line
              Case('schema_version = "4"', lambda s: set_root_attributes(s, updated(schema_version="4")),
                   listed=(DAMAGED, UNREADABLE))]

    def drop_entry(attrs, name):
        del attrs["manifest"][name]
        return attrs

    def reshape_entry(attrs, name):
        shape = attrs["manifest"][name]["shape"]
        attrs["manifest"][name]["shape"] = [shape[0] + 1, *shape[1:]] if shape else [1]
        return attrs

    for name in sorted(manifest):
        cases.append(Case(f"manifest entry of {name} removed",
                          lambda s, n=name: set_root_attributes(s, lambda a: drop_entry(a, n))))
        cases.append(Case(f"manifest shape of {name} changed",
                          lambda s, n=name: set_root_attributes(s, lambda a: reshape_entry(a, n))))
    return cases


def extra_arrays(store: Path) -> list[Case]:
    def written(s: Path) -> None:
        group = zarr.open_group(str(s), mode="r+", use_consolidated=False)
        group.create_array("extra", shape=(3,), dtype="f8")[:] = [1.0, 2.0, 3.0]

    def unwritten(s: Path) -> None:
        zarr.open_group(str(s), mode="r+", use_consolidated=False).create_array("extra", shape=(0,), dtype="i4")

    first = listed_arrays(store)[0]
    return [Case("an extra array with data", written), Case("an extra empty array", unwritten),
            Case(f"a valid copy of {first} under another name",
                 lambda s: link_copy(s / first, s / f"{first}_copy"))]


# -- the checks ----------------------------------------------------------------------------------------------
def one_line(exc: BaseException) -> bool:
    return "\n" not in str(exc) and bool(str(exc))


def run_inspect(*argv) -> tuple[object, str, str]:
    """(exit code, stdout, stderr) of ``python -m warpcrack.inspect ARGV`` in-process; a raw exception is the
    code's place, as ``raised <type>`` (the command would end in a traceback there)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = inspect_main([str(a) for a in argv])
        except (Exception, SystemExit) as exc:
            code = f"raised {exc.__class__.__name__}: {str(exc)[:100]}"
    return code, out.getvalue(), err.getvalue()


def refusal_problems(call: Callable, what: str, unsupported: bool = False) -> list[str]:
    try:
        call()
    except StoreError as exc:
        problems = [] if one_line(exc) else [f"{what}: a message of several lines"]
        if unsupported and not isinstance(exc, UnsupportedSchema):
            problems.append(f"{what}: {exc.__class__.__name__}, not UnsupportedSchema")
        return problems
    except Exception as exc:
        return [f"{what} raised {exc.__class__.__name__}: {str(exc).splitlines()[0][:100] if str(exc) else ''}"]
    return [f"{what} read the damaged store"]


def damage_problems(case: Case, bench: Bench) -> list[str]:
    """What is wrong with the readers' answer to ``case`` (empty: all of it holds)."""
    store = bench.fresh()
    case.damage(store)
    problems = refusal_problems(lambda: open_results(store), "open_results", case.unsupported)
    code, out, err = run_inspect(store.parent)
    if code != EXIT_DAMAGED:
        problems.append(f"inspect exited {code}")
    if not any(f"status={label}" in out for label in case.listed):
        problems.append(f"inspect listed {out.strip().splitlines()[-1:]}, not as {' or '.join(case.listed)}")
    if "Traceback" in out + err:
        problems.append("inspect printed a traceback")
    if code == EXIT_DAMAGED and "warpcrack.inspect: 1 of 1 stores damaged or unreadable" not in err:
        problems.append(f"inspect said {err.strip()!r}")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            ds = warpcrack.open(bench.root, concat=True)
        except Exception as exc:
            ds = None
            problems.append(f"concat raised {exc.__class__.__name__}: {str(exc)[:100]}")
    skipped = [str(w.message) for w in caught if issubclass(w.category, SkippedRunWarning)]
    if len(skipped) != 1 or not skipped[0].startswith(f"{BAD}: left out"):
        problems.append(f"concat warned {skipped}")
    if ds is not None and (set(ds["run"].values) != {GOOD} or ds.sizes["replica"] != bench.source.replicas):
        problems.append(f"concat returned runs {sorted(set(ds['run'].values))}, {ds.sizes['replica']} replicas")
    return problems


def same_data(ds, reference) -> list[str]:
    problems = [] if set(ds.variables) == set(reference.variables) else ["other variables"]
    for name in sorted(set(ds.variables) & set(reference.variables)):
        try:
            np.testing.assert_array_equal(ds[name].values, reference[name].values)
        except AssertionError:
            problems.append(f"{name} differs")
    return problems


def harmless_or_refused_problems(case: Case, bench: Bench) -> list[str]:
    """Damage outside what a complete store's readers use: refused in one line, or read as the intact data."""
    store = bench.fresh()
    case.damage(store)
    try:
        problems, refused = same_data(open_results(store), bench.source.dataset), False
    except StoreError as exc:
        problems, refused = [] if one_line(exc) else ["open_results: a message of several lines"], True
    except Exception as exc:
        return [f"open_results raised {exc.__class__.__name__}: {str(exc)[:100]}"]
    code, out, err = run_inspect(store.parent)
    if code != (EXIT_DAMAGED if refused else 0) or "Traceback" in out + err:
        problems.append(f"inspect exited {code} after open_results {'refused' if refused else 'read'} it")
    return problems


def run_cases(cases: list[Case], check: Callable[[Case], list[str]], label: str, record_property,
              full: bool = True, stride: int = STRIDE) -> None:
    """Every case through ``check`` (or, unless ``full``, every ``stride``-th from the first: deterministic, the
    listing is sorted); one failure listing every case that failed, and why."""
    assert cases, f"{label}: the store's listing gave no case"
    generated, cases = len(cases), cases if full else cases[::stride]
    failures = {case.name: problems for case in cases if (problems := check(case))}
    record_property("cases", len(cases))
    record_property("generated", generated)
    print(f"\n{label}: {len(cases)} cases run of {generated} generated, {len(cases) - len(failures)} passed")
    assert not failures, f"{label}: {len(failures)} of {len(cases)} cases failed:\n" + "\n".join(
        f"  {name}: {'; '.join(problems)}" for name, problems in failures.items())


# (store kind, every case?): the default run samples the static store; -m slow runs every case of both
SCOPES = [pytest.param("static", False, id="static-sampled"),
          pytest.param("static", True, id="static-all", marks=pytest.mark.slow),
          pytest.param("dynamic", True, id="dynamic-all", marks=pytest.mark.slow)]


# -- family 1: corrupt complete stores ------------------------------------------------------------------------
@pytest.mark.parametrize("kind", ["static", pytest.param("dynamic", marks=pytest.mark.slow)])
def test_the_generators_cover_the_whole_store_listing(kind, sources, record_property):
    """The cases come from the store itself: its array folders are the manifest's arrays, its chunk files the
    manifest's chunks, so 'every array' and 'every chunk' below mean every one the store holds."""
    store = sources(kind).store
    manifest = root_attributes(store)["manifest"]
    assert listed_arrays(store) == sorted(manifest)
    for name, entry in manifest.items():
        assert chunk_files(store, name) == sorted(f"{name}/c/{key}" for key in entry["chunks"]), name
    assert sum(len(chunk_files(store, n)) for n in manifest) >= 20
    assert len(swapped_chunks(store)) >= 3  # the event arrays at least: one layout, other bytes
    sizes = {"arrays": len(manifest), "chunks": sum(len(e["chunks"]) for e in manifest.values()),
             "zarr.json": len(list(store.rglob("zarr.json")))}
    record_property("listing", sizes)
    print(f"\n{kind} store listing: {sizes}")


@pytest.mark.parametrize("kind, full", SCOPES)
def test_removing_any_array_folder_is_reported_as_damage(kind, full, sources, bench, record_property):
    source = sources(kind)
    b = bench(source)
    run_cases(removed_arrays(source.store), lambda c: damage_problems(c, b),
              f"1a removed array folders [{kind}]", record_property, full)
    source.assert_untouched()


@pytest.mark.parametrize("kind, full", SCOPES)
def test_a_flipped_byte_in_any_chunk_is_reported_as_damage(kind, full, sources, bench, record_property):
    source = sources(kind)
    b = bench(source)
    run_cases(flipped_chunks(source.store), lambda c: damage_problems(c, b),
              f"1b flipped chunk bytes [{kind}]", record_property, full)
    source.assert_untouched()


@pytest.mark.parametrize("kind, full", SCOPES)
def test_a_chunk_swapped_for_another_valid_chunk_is_reported_as_damage(kind, full, sources, bench,
                                                                        record_property):
    source = sources(kind)
    b = bench(source)
    run_cases(swapped_chunks(source.store), lambda c: damage_problems(c, b),
              f"1c swapped chunks [{kind}]", record_property, full)
    source.assert_untouched()


@pytest.mark.parametrize("kind, full", SCOPES)
def test_a_chunk_taken_from_another_run_is_reported_as_damage(kind, full, sources, bench, record_property):
    source, other = sources(kind), sources(kind, other=True)
    b = bench(source)
    run_cases(foreign_chunks(source.store, other.store), lambda c: damage_problems(c, b),
              f"1c chunks of another run [{kind}]", record_property, full)
    source.assert_untouched()


@pytest.mark.parametrize("kind", ["static", pytest.param("dynamic", marks=pytest.mark.slow)])
def test_a_truncated_or_undecodable_root_zarr_json_is_reported_as_damage(kind, sources, bench, record_property):
    source = sources(kind)
    b = bench(source)
    run_cases(damaged_zarr_json(["zarr.json"], ("truncated", "invalid utf-8")), lambda c: damage_problems(c, b),
              f"1d root zarr.json [{kind}]", record_property)
    source.assert_untouched()


@pytest.mark.parametrize("kind", ["static", pytest.param("dynamic", marks=pytest.mark.slow)])
def test_a_root_zarr_json_emptied_to_an_empty_object_is_reported_as_damage(kind, sources, bench, record_property):
    source = sources(kind)
    b = bench(source)
    run_cases(damaged_zarr_json(["zarr.json"], ("emptied",)), lambda c: damage_problems(c, b),
              f"1d root zarr.json emptied [{kind}]", record_property)


@pytest.mark.parametrize("variant", list(ZARR_JSON_DAMAGE))
@pytest.mark.parametrize("kind, full", SCOPES)
def test_a_damaged_array_zarr_json_is_reported_as_damage(kind, full, variant, sources, bench, record_property):
    source = sources(kind)
    b = bench(source)
    rels = [f"{name}/zarr.json" for name in listed_arrays(source.store)]
    run_cases(damaged_zarr_json(rels, (variant,)), lambda c: damage_problems(c, b),
              f"1d array zarr.json {variant} [{kind}]", record_property, full, 2 * STRIDE)


def checkpoint_cases(store: Path) -> tuple[list[Case], list[Case]]:
    """(cases the readers open: the slot groups' zarr.json and the current slot's arrays' zarr.json; cases they
    never read in a complete store: the other slot's arrays' zarr.json, and every checkpoint chunk)."""
    current = root_attributes(store)["checkpoint"]["group"]
    opened, unread = damaged_zarr_json([f"{slot}/zarr.json" for slot in CHECKPOINT_SLOTS]), []
    for slot in CHECKPOINT_SLOTS:
        meta, chunks = slot_files(store, slot)
        (opened if slot == current else unread).extend(damaged_zarr_json(meta))
        unread.extend(Case(f"flip the middle byte of {rel}", lambda s, r=rel: flip_middle_byte(s / r))
                      for rel in chunks)
    return opened, unread


@pytest.mark.parametrize("kind, full", SCOPES)
def test_damage_to_a_complete_stores_unread_checkpoint_files_is_refused_or_harmless(kind, full, sources, bench,
                                                                                  record_property):
    """A complete store's checkpoint slots are outside its manifest (never resumed), so a flipped checkpoint chunk
    or a damaged array zarr.json of the previous slot may go unnoticed, but then what is read is the intact data."""
    source = sources(kind)
    b = bench(source)
    # a sparser sample by default: each case reads the whole store twice (nothing fails early)
    run_cases(checkpoint_cases(source.store)[1], lambda c: harmless_or_refused_problems(c, b),
              f"1d/1b unread checkpoint files [{kind}]", record_property, full, 6 * STRIDE)
    source.assert_untouched()


@pytest.mark.parametrize("kind, full", SCOPES)
def test_damaged_checkpoint_metadata_that_readers_open_is_refused_in_one_line(kind, full, sources, bench,
                                                                             record_property):
    source = sources(kind)
    b = bench(source)
    run_cases(checkpoint_cases(source.store)[0], lambda c: harmless_or_refused_problems(c, b),
              f"1d opened checkpoint zarr.json [{kind}]", record_property, full, 2 * STRIDE)


@pytest.mark.parametrize("kind, full", SCOPES)
def test_bad_root_attributes_are_reported_as_damage(kind, full, sources, bench, record_property):
    source = sources(kind)
    b = bench(source)
    run_cases(bad_root_attributes(source.store), lambda c: damage_problems(c, b),
              f"1e bad root attributes [{kind}]", record_property, full)
    source.assert_untouched()


@pytest.mark.parametrize("kind", ["static", pytest.param("dynamic", marks=pytest.mark.slow)])
def test_an_unlisted_extra_array_is_reported_as_damage(kind, sources, bench, record_property):
    source = sources(kind)
    b = bench(source)
    run_cases(extra_arrays(source.store), lambda c: damage_problems(c, b), f"1f extra arrays [{kind}]",
              record_property)
    source.assert_untouched()


def one_per_subfamily(source: Source, other: Source) -> list[Case]:
    store = source.store
    attrs = bad_root_attributes(store)
    return [removed_arrays(store)[0], flipped_chunks(store)[-1], swapped_chunks(store)[0],
            foreign_chunks(store, other.store)[0], damaged_zarr_json(["zarr.json"], ("truncated",))[0],
            next(c for c in attrs if "config" in c.name), next(c for c in attrs if c.name.startswith("manifest shape")),
            extra_arrays(store)[0]]


def damaged_folder(root: Path, source: Source, cases: list[Case]) -> list[str]:
    """``root`` holding an intact copy of ``source`` and one damaged copy per case (run names d0, d1, ...)."""
    link_copy(source.store, root / GOOD / STORE)
    names = []
    for k, case in enumerate(cases):
        store = root / f"d{k}" / STORE
        shutil.copytree(source.store, store)
        case.damage(store)
        names.append(f"d{k}")
    return names


def test_inspect_plot_names_every_damaged_store_not_plotted_and_exits_3(sources, tmp_path, record_property):
    """--plot draws the intact run and says of each damaged one that it is not plotted, and why."""
    source = sources("static")
    cases = one_per_subfamily(source, sources("static", other=True))[::3]  # a few: each is listed, then refused
    names = damaged_folder(tmp_path, source, cases)
    code, out, err = run_inspect(tmp_path, "--plot")
    assert code == EXIT_DAMAGED, (out, err)
    for name in names:
        assert f"\n{name}: not plotted (damaged: " in out, name
    assert f"{len(names)} of {len(names) + 1} stores damaged or unreadable" in err
    assert "Traceback" not in out + err
    assert (tmp_path / GOOD / "crack_length.png").exists()  # the intact run is still plotted
    record_property("cases", len(names))


def inspect_command(path: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "warpcrack.inspect", str(path)], capture_output=True, text=True,
                          timeout=3600)


def test_the_inspect_command_lists_damaged_stores_with_exit_3_and_no_traceback(sources, tmp_path, record_property):
    source = sources("static")
    names = damaged_folder(tmp_path, source, one_per_subfamily(source, sources("static", other=True)))
    p = inspect_command(tmp_path)
    assert p.returncode == EXIT_DAMAGED and "Traceback" not in p.stdout + p.stderr, p.stderr
    assert p.stdout.count("status=damaged: ") == len(names) and p.stdout.count("status=complete") == 1
    assert p.stderr.strip() == (f"warpcrack.inspect: {len(names)} of {len(names) + 1} stores damaged or unreadable: "
                                f"{', '.join(sorted(names)[:5])} ...")
    record_property("cases", len(names))


def test_the_inspect_command_lists_a_store_with_a_damaged_array_zarr_json_without_a_traceback(sources, tmp_path):
    source = sources("static")
    damaged_folder(tmp_path, source, damaged_zarr_json(["time/zarr.json"], ("truncated",)))
    p = inspect_command(tmp_path)
    assert p.returncode == EXIT_DAMAGED and "Traceback" not in p.stdout + p.stderr, p.stderr[-300:]


# -- family 2: readers on paths that hold no usable store ---------------------------------------------------
def foreign_group(path: Path) -> Path:
    zarr.open_group(str(path), mode="w")  # another program's zarr group: no warpcrack attributes at all
    return path


def schema_99(tmp: Path, source: Source) -> Path:
    store = shutil.copytree(source.store, tmp / "run" / STORE)
    set_root_attributes(store, updated(schema_version=99))
    return tmp / "run"


def store_file(tmp: Path) -> Path:
    (tmp / "run").mkdir()
    (tmp / "run" / STORE).write_text("not a store\n")
    return tmp / "run" / STORE


def store_without_zarr_json(tmp: Path) -> Path:
    (tmp / "run" / STORE / "time").mkdir(parents=True)
    return tmp / "run" / STORE


def plain_file(tmp: Path) -> Path:
    (tmp / "notes.txt").write_text("time,crack_length\n")
    return tmp / "notes.txt"


def self_loop(tmp: Path) -> Path:
    (tmp / "run").mkdir()
    os.symlink(STORE, tmp / "run" / STORE)  # results.zarr -> results.zarr
    return tmp / "run" / STORE


def folder_loop(tmp: Path) -> Path:
    (tmp / "sweep" / "0").mkdir(parents=True)
    os.symlink(tmp / "sweep", tmp / "sweep" / "0" / "back")  # a folder that holds itself
    os.symlink("back", tmp / "sweep" / "0" / STORE)
    return tmp / "sweep"


BAD_PATHS = {  # name -> (make(tmp, source) -> path, inspect's exit code)
    "a missing path": (lambda tmp, s: tmp / "nowhere", 2),
    "an empty folder": (lambda tmp, s: tmp, 2),
    "a plain file named results.zarr": (lambda tmp, s: store_file(tmp), 2),
    "the folder of a plain file named results.zarr": (lambda tmp, s: store_file(tmp).parent, 2),
    "a results.zarr folder without zarr.json": (lambda tmp, s: store_without_zarr_json(tmp), 2),
    "the folder of a results.zarr without zarr.json": (lambda tmp, s: store_without_zarr_json(tmp).parent, 2),
    "another program's zarr group named results.zarr": (lambda tmp, s: foreign_group(tmp / "run" / STORE), 3),
    "the folder of another program's zarr group": (lambda tmp, s: foreign_group(tmp / "run" / STORE).parent, 3),
    "the folder of a store of schema 99": (lambda tmp, s: schema_99(tmp, s), 3),
    "a store of schema 99": (lambda tmp, s: schema_99(tmp, s) / STORE, 3),
    "a regular file that is not a csv": (lambda tmp, s: plain_file(tmp), 2),
    "a results.zarr symlink to itself": (lambda tmp, s: self_loop(tmp), 2),
    "the folder of a results.zarr symlink to itself": (lambda tmp, s: self_loop(tmp).parent, 2),
    "a folder tree with a symlink loop": (lambda tmp, s: folder_loop(tmp), 2),
}


@pytest.mark.parametrize("case", list(BAD_PATHS))
def test_readers_refuse_a_path_without_a_usable_store_in_one_line(case, sources, tmp_path, record_property):
    make, exit_code = BAD_PATHS[case]
    path = make(tmp_path, sources("static"))
    readers = {"warpcrack.open": lambda: warpcrack.open(path), "open concat": lambda: warpcrack.open(path, concat=True),
               "open_results": lambda: open_results(path)}
    raised = set()
    for what, call in readers.items():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", SkippedRunWarning)  # a listed store left out: the refusal is the point
            with pytest.raises(StoreError) as info:  # any other type fails the test: warpcrack's classes only
                call()
        assert one_line(info.value), (what, str(info.value))
        raised.add(info.type.__name__)
    for argv in ([path], [path, "--plot"]):
        code, out, err = run_inspect(*argv)
        assert code == exit_code and "Traceback" not in out + err, (argv, code, out, err)
        assert err.startswith("warpcrack.inspect: ") and len(err.strip().splitlines()) == 1, err
        if exit_code == 2:
            assert err.startswith("warpcrack.inspect: error: ") and out == "", (out, err)
        else:
            # a newer schema is unreadable here; a group with no schema_version (another program's, or a root
            # zarr.json emptied to {}: the two look alike) is not a warpcrack store, or damaged
            label = "unreadable" if "schema 99" in case else "damaged"
            assert f"status={label}: " in out and (f"not plotted ({label}: " in out) == (argv[-1] == "--plot")
    record_property("raised", sorted(raised))
    print(f"\n2 {case}: readers raised {sorted(raised)}; inspect exited {exit_code}")


# -- family 3: what concat leaves out, and what it refuses ----------------------------------------------------
def snapshot(t, a, running, n_events=0):
    events = {"replica": np.zeros(n_events, np.int32), "row": np.full(n_events, 5, np.int32),
              "column": np.arange(n_events, dtype=np.int32), "kind": np.zeros(n_events, np.int32),
              "time": np.linspace(0, 1, n_events)}
    return Snapshot(time=np.asarray(t, float), crack_length=np.asarray(a, np.int32),
                    running=np.asarray(running, bool), events=events)


def partial_store(store: Path, status: str = "running") -> Path:
    """A store of a run killed (running), stopped by a signal (interrupted) or ended by an error (failed)."""
    writer = ZarrWriter(store, 2, (3, 4), {"model": "multi", "protocol": "static", "config": {}},
                        {"strain": [0.1, 0.2]}, flush_seconds=0.0)
    writer.on_sync(snapshot([1.0, 1.0], [5, 5], [True, True], 3), np.zeros(2))
    writer.on_sync(snapshot([2.0, 2.0], [6, 9], [True, False]), np.zeros(2))
    if status == "interrupted":
        writer.interrupt({"signal": "SIGTERM"})
    elif status == "failed":
        writer.fail("RuntimeError: the lattice broke")
    assert open_results(store).attrs["status"] == status
    return store


def test_concat_leaves_out_each_partial_interrupted_and_failed_run_with_one_warning(sources, tmp_path,
                                                                                   record_property):
    source = sources("static")
    link_copy(source.store, tmp_path / "done" / STORE)
    for status in ("running", "interrupted", "failed"):
        partial_store(tmp_path / f"{status}_run" / STORE, status)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        ds = warpcrack.open(tmp_path, concat=True)
    skipped = sorted(str(w.message) for w in caught if issubclass(w.category, SkippedRunWarning))
    assert skipped == [f"{status}_run: left out of the concatenation: status {status} (not complete)"
                       for status in ("failed", "interrupted", "running")]
    assert set(ds["run"].values) == {"done"} and ds.sizes["replica"] == source.replicas
    np.testing.assert_array_equal(ds["velocity"].values, source.dataset["velocity"].values)
    record_property("cases", 3)


# a sweep of both protocols, and the folder task = zener_jump leaves (its runs per ratio: static, bisection
# rounds, dynamic; the Kelvin-Voigt comparison; its own summary store, zener_jump.zarr)
MIXED_LAYOUTS = {
    "a sweep": {"static_run": "static", "dynamic_run": "dynamic"},
    "a zener_jump folder": {"ratio_10/static": "static", "ratio_10/bisect/round_0": "static",
                            "ratio_10/dynamic": "dynamic", "kelvin_voigt/static": "static",
                            "kelvin_voigt/dynamic": "dynamic"},
}


@pytest.mark.parametrize("layout", list(MIXED_LAYOUTS))
def test_concat_refuses_static_and_dynamic_runs_together_in_one_line(layout, sources, tmp_path):
    runs = MIXED_LAYOUTS[layout]
    for folder, kind in runs.items():
        link_copy(sources(kind).store, tmp_path / folder / STORE)
    if layout == "a zener_jump folder":
        zarr.open_group(str(tmp_path / "zener_jump.zarr"), mode="w").update_attributes({"status": "complete"})
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        with pytest.raises(StoreError, match="static and dynamic runs cannot share one dataset") as info:
            warpcrack.open(tmp_path, concat=True)
    message = str(info.value)
    assert one_line(info.value)
    for kind in ("static", "dynamic"):  # each protocol named with a run of its own
        assert any(f"{kind}: {folder}" in message for folder, k in runs.items() if k == kind), (kind, message)
    assert not [w for w in caught if issubclass(w.category, SkippedRunWarning)]  # all complete: none left out
    assert set(warpcrack.open(tmp_path)) == set(runs)  # without concat: a dict of every run


def test_concat_of_only_partial_runs_is_refused_in_one_line(tmp_path):
    for status in ("running", "interrupted", "failed"):
        partial_store(tmp_path / f"{status}_run" / STORE, status)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        with pytest.raises(StoreError, match="no complete run to concatenate") as info:
            warpcrack.open(tmp_path, concat=True)
    assert one_line(info.value)
    assert len([w for w in caught if issubclass(w.category, SkippedRunWarning)]) == 3


# -- family 4: orphans of writes cut short by a kill ----------------------------------------------------------
def orphan(folder: Path, stem: str, data: bytes = b'{"zarr_format": 3, "node_') -> Path:
    """zarr's temporary file for ``folder/stem`` (``path.with_suffix(f".{uuid4().hex}.partial")``), half written."""
    file = folder / f"{stem}.{uuid.uuid4().hex}.partial"
    file.write_bytes(data)
    return file


def with_orphans(store: Path) -> list[Path]:
    """Orphans at the root, in an array folder, in two chunk folders, and a killed creation beside the store."""
    made = [orphan(store, "zarr"), orphan(store / "time", "zarr"), orphan(store / "time" / "c" / "0", "0", b"\x28"),
            orphan(store / "event_row" / "c", "0", b"\x28\xb5")]
    creating = store.with_name(store.name + ".creating")
    zarr.open_group(str(creating), mode="w")  # a creation killed before its rename: a group, no attributes
    orphan(creating, "zarr")
    return [*made, creating]


@pytest.mark.parametrize("status", ["complete", "running"])
def test_orphaned_temporary_files_change_nothing_a_reader_sees(status, sources, tmp_path, record_property):
    intact = sources("static").store if status == "complete" else partial_store(tmp_path / "intact" / STORE)
    store = shutil.copytree(intact, tmp_path / "run" / STORE)
    made = with_orphans(store)
    reference = open_results(intact)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        ds = open_results(store)
        one = warpcrack.open(store.parent)
        code, out, err = run_inspect(store.parent)
    assert [str(w.message) for w in caught] == []  # not one warning, of any kind
    assert code == 0 and "damaged" not in out and "Traceback" not in out + err and err == "", (code, out, err)
    assert f"status={status}" in out
    for got in (ds, one):
        assert got.attrs == reference.attrs and set(got.variables) == set(reference.variables)
        for name in reference.variables:
            np.testing.assert_array_equal(got[name].values, reference[name].values, err_msg=name)
    assert all(p.exists() for p in made)  # readers leave them: only a writer, under the lock, removes orphans
    record_property("cases", len(made))
