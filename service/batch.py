"""``surfbridge batch IN -o OUT``: many inputs converted (and checked) in parallel, with a resumable report.

Inputs (``collect``): a folder of ``*.json`` (a surface object, a request body with ``surface`` or ``model``, or
a model as ``import`` writes it), ``*.step``/``*.stp``/``*.iges``/``*.igs`` files (imported, then exported as
models); a ``*.jsonl`` file (one such JSON object a line); or ``-`` (JSONL on stdin). Every item has an ``id``
(the file's name without its extension; ``<stem>-<line>`` for a JSONL line, or the object's own ``"id"``).

Work (``process_item``): each item is validated exactly as ``convert`` validates it, built, exported to every
``--formats`` format and, with ``--check``, cross-checked (``engine.check`` for a surface, with the STEP round
trip when STEP is asked for; ``engine.check_model`` for a model). The worker reads no file and writes none:
it is given the input's bytes and answers the outputs' bytes, so the same function runs in a local process
pool (``-j N``) and on a Dask cluster (``--scheduler``), and the files and the report are the same.

Guarantees:

- ``OUT/report.jsonl`` has exactly one line per input, in input order, once the batch ends: ``id``,
  ``input``, ``status`` (``ok``, ``check_failed``, ``invalid``, ``internal_error``), ``code`` and ``field`` of an
  error, the cross-check figures, ``outputs`` (paths relative to OUT), ``seconds`` (the item's work) and the
  input's ``sha256``. Lines are appended as items finish, so an interrupted batch keeps what it did; the
  file is rewritten in input order at the end (atomically).
- Output files are written atomically (a temporary name, then ``os.replace``) by the process that runs the
  batch: a worker that dies mid-item leaves nothing behind, and an item run again (its worker killed) is
  written and reported once.
- Resumable: an item whose last report line is ``ok``, for the same input bytes and formats, with every output
  still present, is skipped (``--force`` runs everything again).
- Exit code as ``convert``: 3 when any item met an internal error, else 2 when any input was invalid, else 1
  when any cross-check failed, else 0.
"""

from __future__ import annotations

import hashlib
import json
import os
import sys
import time
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from surfbridge.converters.core.errors import InvalidInput, SurfbridgeError

__all__ = [
    "Item",
    "Options",
    "collect",
    "process_item",
    "run_batch",
    "REPORT",
    "EXIT_OK",
    "EXIT_CHECK_FAILED",
    "EXIT_INVALID",
    "EXIT_INTERNAL",
]

EXIT_OK, EXIT_CHECK_FAILED, EXIT_INVALID, EXIT_INTERNAL = 0, 1, 2, 3
#: the report's file name inside OUT.
REPORT = "report.jsonl"
#: file extension -> import format.
CAD_FORMATS = {".step": "step", ".stp": "step", ".iges": "iges", ".igs": "iges"}
#: status -> exit code.
_EXIT = {"ok": EXIT_OK, "check_failed": EXIT_CHECK_FAILED, "invalid": EXIT_INVALID, "internal_error": EXIT_INTERNAL}
#: attempts of one item in the local pool before it is reported ``worker_crashed`` (a kernel crash kills the pool).
MAX_ATTEMPTS = 2


@dataclass(frozen=True)
class Item:
    """One input: its ``id`` (unique in the batch), where it came from, its bytes and their kind."""

    id: str
    source: str
    data: bytes
    #: ``json`` (a surface or model object) or an import format (``step``, ``iges``).
    kind: str

    @property
    def sha256(self) -> str:
        return hashlib.sha256(self.data).hexdigest()


@dataclass(frozen=True)
class Options:
    """What every item gets: the export formats, the cross-check, the mesh options (``ExportRequest.mesh``)."""

    formats: tuple[str, ...] = ("step",)
    check: bool = False
    mesh: dict[str, Any] | None = None
    schema: str = "AP214"


# --------------------------------------------------------------------------- inputs


def _unique(ids: Iterable[str]) -> Iterator[str]:
    seen: dict[str, int] = {}
    for i in ids:
        n = seen.get(i, 0)
        seen[i] = n + 1
        yield i if n == 0 else f"{i}~{n}"


def _jsonl_items(text: bytes, stem: str, source: str) -> list[Item]:
    items: list[tuple[str, str, bytes]] = []
    for number, line in enumerate(text.splitlines(), start=1):
        if not line.strip():
            continue
        given = None
        try:
            value = json.loads(line)
            given = value.get("id") if isinstance(value, dict) else None
        except ValueError:
            pass  # refused by its worker, with the other item errors
        ident = str(given) if isinstance(given, str | int) and str(given).strip() else f"{stem}-{number:05d}"
        items.append((ident, f"{source}:{number}", line))
    return [Item(i, src, data, "json") for i, (_, src, data) in zip(_unique(x[0] for x in items), items, strict=True)]


def collect(source: str, stdin: Any = None) -> list[Item]:
    """The batch's items from a folder, a JSONL file, one JSON/STEP/IGES file, or ``-`` (JSONL on ``stdin``).

    Raises:
        InvalidInput: ``unreadable_file`` (naming ``input``) when IN cannot be read.
    """
    if source == "-":
        stream = stdin if stdin is not None else sys.stdin
        data = getattr(stream, "buffer", stream).read()
        return _jsonl_items(data.encode() if isinstance(data, str) else data, "stdin", "-")
    path = Path(source)
    try:
        if path.is_dir():
            files = sorted(
                p for p in path.iterdir() if p.is_file() and p.suffix.lower() in {".json", ".jsonl", *CAD_FORMATS}
            )
            items: list[Item] = []
            for f in files:
                items.extend(_file_items(f))
            ids = list(_unique(i.id for i in items))
            return [Item(i, it.source, it.data, it.kind) for i, it in zip(ids, items, strict=True)]
        return _file_items(path)
    except OSError as exc:
        raise InvalidInput(
            f"cannot read {source}: {exc.strerror or exc}", code="unreadable_file", field=("input",)
        ) from None


def _file_items(f: Path) -> list[Item]:
    ext = f.suffix.lower()
    data = f.read_bytes()
    if ext == ".jsonl":
        return _jsonl_items(data, f.stem, str(f))
    return [Item(f.stem, str(f), data, CAD_FORMATS.get(ext, "json"))]


# --------------------------------------------------------------------------- one item (in a worker)


def _figures_of_surface(report: dict[str, Any]) -> dict[str, Any]:
    keys = ("passed", "max_point_deviation", "max_derivative_deviation", "max_normal_angle_deg", "tolerance", "samples")
    out = {k: report.get(k) for k in keys}
    out["checks"] = [{k: c.get(k) for k in ("name", "max_deviation", "tolerance", "passed")} for c in report["checks"]]
    return out


def _figures_of_model(report: dict[str, Any]) -> dict[str, Any]:
    out = {k: report.get(k) for k in ("passed", "max_point_deviation", "samples", "area", "volume")}
    out["checks"] = [{k: c.get(k) for k in ("name", "max_deviation", "passed")} for c in report.get("checks", [])]
    return out


def _spec(item: Item) -> Any:
    """The item's surface object, or ``{"model": ...}`` (the rules of ``surfbridge convert``'s SPEC.json)."""
    from .inputs import parse_object, unwrap_spec

    raw = parse_object(item.data, "spec", item.source)
    raw.pop("id", None)  # a JSONL line's own id names the item; it is no field of the surface
    return unwrap_spec(raw)


def _run(item: Item, options: Options) -> tuple[dict[str, Any], dict[str, bytes]]:
    from . import engine
    from .inputs import validate_request
    from .schemas import CrosscheckRequest, ExportRequest
    from .settings import Settings

    settings = Settings.from_env()
    files: dict[str, bytes] = {}
    record: dict[str, Any] = {}
    mesh = {"mesh": options.mesh} if options.mesh else {}
    if item.kind in ("step", "iges"):
        from .uploads import UploadLimits, check_upload

        fmt = check_upload(item.data, item.kind, UploadLimits.from_settings(settings))
        imported = engine.import_file(item.data, fmt)
        spec: Any = {"model": imported["model"]}
        record["imported"] = {"warnings": len(imported["warnings"]), "failed_faces": len(imported["failed_faces"])}
    else:
        spec = _spec(item)
    if isinstance(spec, dict) and set(spec) == {"model"}:
        req = validate_request(ExportRequest, {"model": spec["model"], "schema": options.schema, **mesh})
        model = engine.build_model(req.model)
        for fmt in options.formats:
            res = engine.export_model(
                model,
                fmt,
                settings,
                mesh=req.mesh.model_dump() if req.mesh else None,
                schema=req.schema_,
                run_check=False,
            )
            files[f"{item.id}.{fmt}"] = res.data
        if options.check:
            creq = validate_request(CrosscheckRequest, {"model": spec["model"]})
            record["check"] = _figures_of_model(engine.check_model(model, creq.samples, creq.tolerance))
        return record, files
    req = validate_request(ExportRequest, {"surface": spec, "schema": options.schema, **mesh})
    assert req.surface is not None  # given above
    surface = engine.build_surface(req.surface)
    for fmt in options.formats:
        res = engine.export(
            surface,
            fmt,
            settings,
            mesh=req.mesh.model_dump() if req.mesh else None,
            schema=req.schema_,
            run_check=False,
            name=item.id,
        )
        files[f"{item.id}.{fmt}"] = res.data
    if options.check:
        record["check"] = _figures_of_surface(engine.check(surface, step_roundtrip="step" in options.formats).to_dict())
    return record, files


def process_item(item: Item, options: Options) -> tuple[dict[str, Any], dict[str, bytes]]:
    """Run one item: its report line (without ``outputs``) and its files' bytes by name. Never raises:
    an error is the line's ``status`` (``invalid`` with ``code`` and ``field``, or ``internal_error``)."""
    started = time.monotonic()
    files: dict[str, bytes] = {}
    try:
        record, files = _run(item, options)
        passed = record.get("check", {}).get("passed", True)
        record = {"status": "ok" if passed else "check_failed", **record}
    except SurfbridgeError as exc:
        from .errors import field_path

        record = {"status": "invalid", "code": exc.code, "field": field_path(exc.field), "error": str(exc)}
        files = {}
    except Exception as exc:  # noqa: BLE001 - reported as the item's internal error, the batch goes on
        record = {"status": "internal_error", "code": "internal_error", "error": f"{type(exc).__name__}: {exc}"}
        files = {}
    record["seconds"] = round(time.monotonic() - started, 6)
    return record, files


def _warm_worker() -> None:
    """A local worker's start: single-threaded BLAS (occt-notes.md), kernels and OCCT loaded once."""
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")


# --------------------------------------------------------------------------- the batch (in the calling process)


def _atomic_write(path: Path, data: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.part")
    tmp.write_bytes(data)
    os.replace(tmp, path)


def _previous(out: Path) -> dict[str, dict[str, Any]]:
    """The last report line of each id in ``OUT/report.jsonl`` (lines that do not parse are ignored)."""
    found: dict[str, dict[str, Any]] = {}
    try:
        text = (out / REPORT).read_text(encoding="utf-8")
    except OSError:
        return found
    for line in text.splitlines():
        try:
            rec = json.loads(line)
        except ValueError:
            continue
        if isinstance(rec, dict) and isinstance(rec.get("id"), str):
            found[rec["id"]] = rec
    return found


def _done(rec: dict[str, Any] | None, item: Item, options: Options, out: Path) -> bool:
    if rec is None or rec.get("status") != "ok" or rec.get("sha256") != item.sha256:
        return False
    if rec.get("formats") != list(options.formats) or bool(rec.get("checked")) != options.check:
        return False
    return all((out / p).is_file() for p in rec.get("outputs", []))


#: submits one item and answers a future of ``process_item``'s result.
Submit = Callable[[Item, Options], Any]


def _local_results(
    items: list[Item], options: Options, jobs: int
) -> Iterator[tuple[Item, tuple[dict[str, Any], dict[str, bytes]]]]:
    """``process_item`` of every item in ``jobs`` spawned processes, as they finish. A pool broken by a dying
    worker is replaced and its unfinished items run again, each at most ``MAX_ATTEMPTS`` times in all."""
    import multiprocessing as mp
    from concurrent.futures import FIRST_COMPLETED, wait

    attempts = {i.id: 0 for i in items}
    pending = list(items)
    while pending:
        with ProcessPoolExecutor(
            max_workers=max(1, jobs), mp_context=mp.get_context("spawn"), initializer=_warm_worker
        ) as ex:
            futures: dict[Future[Any], Item] = {}
            for it in pending:
                attempts[it.id] += 1
                futures[ex.submit(process_item, it, options)] = it
            pending = []
            waiting = set(futures)
            broken = False
            while waiting:
                done, waiting = wait(waiting, return_when=FIRST_COMPLETED)
                for fut in done:
                    it = futures[fut]
                    try:
                        yield it, fut.result()
                    except BrokenProcessPool:
                        broken = True
                        if attempts[it.id] >= MAX_ATTEMPTS:
                            crash = {
                                "status": "internal_error",
                                "code": "worker_crashed",
                                "seconds": 0.0,
                                "error": "the worker process died running this item (a kernel crash)",
                            }
                            yield it, (crash, {})
                        else:
                            pending.append(it)
            if broken:
                pending.sort(key=lambda i: items.index(i))


def _dask_results(
    items: list[Item], options: Options, scheduler: str
) -> Iterator[tuple[Item, tuple[dict[str, Any], dict[str, bytes]]]]:
    """``process_item`` of every item on the Dask cluster at ``scheduler``, as they finish. A worker that dies
    mid-item has its items rescheduled by Dask; each item's result is taken once (its future's)."""
    try:
        from distributed import Client, as_completed
    except ImportError as exc:  # pragma: no cover - the dask extra is missing
        raise InvalidInput(
            "--scheduler needs dask.distributed: pip install 'surfbridge[dask]'",
            code="missing_dask",
            field=("scheduler",),
        ) from exc
    with Client(scheduler, timeout=30) as client:
        futures = {
            client.submit(process_item, it, options, key=f"surfbridge-batch-{it.id}-{it.sha256[:12]}", pure=False): it
            for it in items
        }
        for fut in as_completed(list(futures)):
            it = futures[fut]
            try:
                yield it, fut.result()
            except Exception as exc:  # noqa: BLE001 - KilledWorker (the item killed its workers) and the like
                yield (
                    it,
                    (
                        {
                            "status": "internal_error",
                            "code": "worker_crashed",
                            "seconds": 0.0,
                            "error": f"{type(exc).__name__}: {exc}",
                        },
                        {},
                    ),
                )


def run_batch(
    items: list[Item],
    out: Path,
    options: Options,
    jobs: int = 1,
    scheduler: str | None = None,
    force: bool = False,
    progress: bool = True,
) -> tuple[int, list[dict[str, Any]]]:
    """Run the batch into ``out``: the exit code and the report's lines in input order (see the module)."""
    out.mkdir(parents=True, exist_ok=True)
    previous = _previous(out)
    records: dict[str, dict[str, Any]] = {}
    todo: list[Item] = []
    for it in items:
        rec = previous.get(it.id)
        if not force and _done(rec, it, options, out):
            assert rec is not None
            records[it.id] = {**rec, "skipped": True}
        else:
            todo.append(it)
    source = _dask_results(todo, options, scheduler) if scheduler else _local_results(todo, options, jobs)
    started = time.monotonic()
    with open(out / REPORT, "a", encoding="utf-8") as log, _progress(len(todo), progress) as advance:
        for it, (result, files) in source:
            if it.id in records:  # already taken once (a result that arrived twice is ignored)
                continue
            for name, data in files.items():
                _atomic_write(out / name, data)
            rec = {
                "id": it.id,
                "input": it.source,
                **result,
                "outputs": sorted(files),
                "sha256": it.sha256,
                "formats": list(options.formats),
                "checked": options.check,
            }
            records[it.id] = rec
            log.write(json.dumps(rec) + "\n")
            log.flush()
            advance(rec["status"])
    ordered = [records[it.id] for it in items]
    text = "".join(json.dumps({k: v for k, v in r.items() if k != "skipped"}) + "\n" for r in ordered)
    _atomic_write(out / REPORT, text.encode("utf-8"))
    code = max((_EXIT.get(str(r["status"]), EXIT_INTERNAL) for r in ordered), default=EXIT_OK)
    _summary(ordered, time.monotonic() - started, out)
    return code, ordered


class _progress:
    """A rich progress bar on stderr (``advance(status)`` per finished item), silent when disabled."""

    def __init__(self, total: int, enabled: bool) -> None:
        self.total = total
        self.enabled = enabled and total > 0
        self._bar: Any = None
        self._task: Any = None

    def __enter__(self) -> Callable[[str], None]:
        if self.enabled:
            from rich.console import Console
            from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

            self._bar = Progress(
                TextColumn("batch"),
                BarColumn(),
                MofNCompleteColumn(),
                TimeRemainingColumn(),
                console=Console(stderr=True),
                transient=False,
            )
            self._bar.start()
            self._task = self._bar.add_task("batch", total=self.total)

        def advance(status: str) -> None:
            if self._bar is not None:
                self._bar.advance(self._task)

        return advance

    def __exit__(self, *exc: object) -> None:
        if self._bar is not None:
            self._bar.stop()


def _summary(records: list[dict[str, Any]], seconds: float, out: Path) -> None:
    counts: dict[str, int] = {}
    for r in records:
        counts[str(r["status"])] = counts.get(str(r["status"]), 0) + 1
    skipped = sum(1 for r in records if r.get("skipped"))
    ran = len(records) - skipped
    parts = ", ".join(f"{n} {s}" for s, n in sorted(counts.items()))
    rate = f", {ran / seconds:.2f} items/s" if ran and seconds > 0 else ""
    print(
        f"batch: {len(records)} items ({parts}); {skipped} skipped as done; {seconds:.1f} s{rate}; "
        f"report {out / REPORT}"
    )
    for r in records:
        if r["status"] in ("invalid", "internal_error"):
            print(f"  {r['id']}: [{r.get('code')}] {r.get('field') or ''} {r.get('error', '')}".rstrip())
        elif r["status"] == "check_failed":
            print(f"  {r['id']}: cross-check failed (max point deviation {r['check'].get('max_point_deviation')})")
