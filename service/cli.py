"""The ``surfbridge`` command: serve | convert | check | compare | examples | op | import | batch | openapi.

Every input goes through the HTTP API's own request model (``service.schemas``): the CLI accepts and
refuses exactly what the API does, and names the refused field the way the API's problem ``field`` does.

Exit codes: 0 success; 1 a failed cross-check; 2 invalid input (the spec, an option, ``--args``: one line
on stderr naming the field and the rule); 3 an internal error (a bug).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import textwrap
from dataclasses import dataclass
from pathlib import Path
from typing import Any, NoReturn, TypeVar

from pydantic import BaseModel

from surfbridge import __version__
from surfbridge.converters.core.errors import InvalidInput, SurfbridgeError

from .inputs import parse_object as _parse_object
from .inputs import unwrap_spec
from .inputs import validate_request as _validate
from .schemas import (
    AnalyzeRequest,
    CrosscheckRequest,
    ElevateRequest,
    ExportRequest,
    ExtractBezierRequest,
    InsertKnotsRequest,
    IsocurveRequest,
    SplitRequest,
    TSplineRefineRequest,
)

__all__ = ["main", "build_parser", "write_openapi", "openapi_json", "OPERATIONS"]

OPENAPI_PATH = Path("openapi") / "openapi.json"

EXIT_OK, EXIT_CHECK_FAILED, EXIT_INVALID, EXIT_INTERNAL = 0, 1, 2, 3

#: ``-`` as SPEC.json reads stdin, as ``-o`` writes stdout.
STDIO = "-"

#: file extensions that are other names of an export format.
FORMAT_ALIASES = {"stp": "step", "igs": "iges"}

Model = TypeVar("Model", bound=BaseModel)


@dataclass(frozen=True)
class Operation:
    """One ``surfbridge op NAME``: the request model of its route POST /v1/operations/NAME, and what it does."""

    request: type[BaseModel]
    summary: str


#: name -> the operation (the names are ``engine.OPERATIONS``; tests/test_cli.py checks both tables and the routes).
OPERATIONS: dict[str, Operation] = {
    "split": Operation(
        SplitRequest,
        "subdivide at u and/or v (a Bézier patch by de Casteljau, a B-spline by knot insertion); checked against "
        "the input and OCCT's Segment",
    ),
    "elevate": Operation(
        ElevateRequest,
        "degree elevation by u_increase, v_increase; checked against the input and OCCT's IncreaseDegree",
    ),
    "insert-knots": Operation(
        InsertKnotsRequest,
        "knot insertion (Boehm) in one direction; checked against the input and OCCT's InsertUKnot/InsertVKnot",
    ),
    "extract-bezier": Operation(
        ExtractBezierRequest, "one Bézier patch per knot span; checked against the input and OCCT's Segment"
    ),
    "analyze": Operation(
        AnalyzeRequest,
        "corner twists, the normal surface (7.2.5), the convexity condition of the nets and the convex hull "
        "property, each compared with a brute-force evaluation",
    ),
    "isocurve": Operation(
        IsocurveRequest,
        "the iso-parametric curve S(at, v) or S(u, at) as exact curve(s), checked against the native evaluator "
        'and OCCT\'s UIso/VIso; "format": "step"|"iges" (or -o CURVE.step|.iges) writes the curve file instead',
    ),
    "tspline-refine": Operation(
        TSplineRefineRequest,
        "local T-spline refinement (Sederberg 2004): insert control points [[s, t], ...]; the report gives the "
        "measured deviation of the unchanged surface",
    ),
}


def openapi_json() -> str:
    """The service's OpenAPI document, deterministic (sorted keys, fixed indentation)."""
    from .app import create_app
    from .settings import Settings

    return json.dumps(create_app(Settings()).openapi(), indent=2, sort_keys=True, ensure_ascii=False) + "\n"


def write_openapi(path: Path = OPENAPI_PATH) -> Path:
    """Write ``openapi_json()`` to ``path`` (its folder created) and return the path."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(openapi_json(), encoding="utf-8")
    return path


# --------------------------------------------------------------------------- input


def _read_spec(path: str) -> Any:
    """SPEC.json (``-``: stdin) as the surface object: the file's object, or its ``surface`` field when the
    file is a request body (an object with ``surface`` and no ``kind``); validated later, with the request.

    Raises:
        InvalidInput: naming ``spec``: ``unreadable_file``, ``invalid_json`` or ``not_an_object``.
    """
    if path == STDIO:
        data: str | bytes = getattr(sys.stdin, "buffer", sys.stdin).read()
        where = "stdin"
    else:
        try:
            data = Path(path).read_bytes()
        except OSError as exc:
            raise InvalidInput(
                f"cannot read {path}: {exc.strerror or exc}", code="unreadable_file", field=("spec",)
            ) from None
        where = path
    return unwrap_spec(_parse_object(data, "spec", where))


def _build(model: BaseModel) -> Any:
    """A validated surface model built (errors name ``surface.<field>``), as the API's routes build it."""
    from . import engine

    return engine.build_surface(model)


def _format_name(name: str) -> str:
    name = name.lower().lstrip(".")
    return FORMAT_ALIASES.get(name, name)


def _output_format(output: str, given: str | None) -> str:
    """The export format: ``--format`` for ``-o -`` (required there); otherwise the file's extension
    (a ``--format`` naming another format is refused).

    Raises:
        InvalidInput: ``missing_format``, ``format_mismatch`` or ``unknown_format``, naming ``format``.
    """
    from .engine import EXPORT_FORMATS

    known = ", ".join(EXPORT_FORMATS)
    if output == STDIO:
        if given is None:
            raise InvalidInput(
                f"-o - (stdout) has no extension to give the format: add --format ({known})",
                code="missing_format",
                field=("format",),
            )
        return _format_name(given)
    ext = _format_name(Path(output).suffix)
    if not ext:
        raise InvalidInput(
            f"{output} has no extension to give the format ({known})", code="unknown_format", field=("format",)
        )
    if given is not None and _format_name(given) != ext:
        raise InvalidInput(
            f"--format {given} contradicts the extension of {output} ({ext}); --format is for -o -",
            code="format_mismatch",
            field=("format",),
        )
    return ext


def _write_output(output: str, data: bytes) -> None:
    """``data`` to the file ``output`` (its folder created) or, for ``-``, to stdout's binary stream.

    Raises:
        InvalidInput: ``unwritable_file`` naming ``output``.
    """
    if output == STDIO:
        sys.stdout.flush()
        sys.stdout.buffer.write(data)
        sys.stdout.buffer.flush()
        return
    out = Path(output)
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_bytes(data)
    except OSError as exc:
        raise InvalidInput(
            f"cannot write {output}: {exc.strerror or exc}", code="unwritable_file", field=("output",)
        ) from None


def _given(**options: Any) -> dict[str, Any]:
    """The options given on the command line (not None): the request model supplies the defaults."""
    return {k: v for k, v in options.items() if v is not None}


def _print_report(report: Any, out: Any = None) -> None:
    out = sys.stdout if out is None else out
    d = report.to_dict()
    print(
        f"cross-check {'PASSED' if d['passed'] else 'FAILED'}  (OCCT {d['occt_version']}, {d['samples']} samples, "
        f"{d['patches']} patch(es), {'exact' if d['exact'] else 'approximate'} conversion '{d['method']}')",
        file=out,
    )
    print(f"  model size {d['size']:.6g}, point tolerance {d['tolerance']:.3g}", file=out)
    for c in d["checks"]:
        mark = "ok  " if c["passed"] else "FAIL"
        print(f"  {mark} {c['name']:<18} {c['max_deviation']:.3e}  (tol {c['tolerance']:.1e})  {c['detail']}", file=out)


# --------------------------------------------------------------------------- commands


def _url_host(host: str) -> str:
    return f"[{host}]" if ":" in host and not host.startswith("[") else host


def _cmd_serve(args: argparse.Namespace) -> int:
    from .app import create_app, serve
    from .logs import configure
    from .settings import Settings
    from .viewer import STATIC

    configure(args.log_format, args.log_level)
    settings = Settings.from_env()
    # one structured line per request comes from the app itself (service.logs): no uvicorn access log
    host = args.host or settings.host
    port = settings.port if args.port is None else args.port
    app = create_app(settings)
    base = f"http://{_url_host(host)}:{port}"
    viewer = f"viewer {base}/" if (STATIC / "index.html").is_file() else "viewer not built"
    # on stdout: stderr carries the (JSON) request log
    print(f"surfbridge: {viewer}  API docs {base}/docs  OpenAPI {base}/openapi.json", flush=True)
    serve(app, host, port, args.log_level)  # uvicorn with the header deadline (service.app.serve)
    return EXIT_OK


def _cmd_check(args: argparse.Namespace) -> int:
    from . import engine

    body = _given(samples=args.samples, tolerance=args.tolerance)
    spec = _read_spec(args.spec)
    if isinstance(spec, dict) and set(spec) == {"model"}:
        return _check_model(args, spec["model"], body)
    req = _validate(CrosscheckRequest, {"surface": spec, "step_roundtrip": args.step_roundtrip, **body})
    assert req.surface is not None  # given above
    report = engine.check(
        _build(req.surface),
        samples=req.samples,
        tolerance=req.tolerance,
        step_roundtrip=req.step_roundtrip,
        operations=req.operations,
        deviation_map=req.deviation_map,
    )
    if args.json:
        print(json.dumps(report.to_dict(), indent=2))
    else:
        _print_report(report)
    return EXIT_OK if report.passed else EXIT_CHECK_FAILED


def _check_model(args: argparse.Namespace, model_spec: Any, body: dict[str, Any]) -> int:
    """``check`` of a model: as POST /v1/crosscheck with ``model`` (every face inside its loops; every body's
    sewing, BRepCheck, area and volume native against OCCT)."""
    from . import engine

    if args.step_roundtrip:
        raise InvalidInput("--step-roundtrip is for one surface", code="roundtrip_for_model", field=("step_roundtrip",))
    req = _validate(CrosscheckRequest, {"model": model_spec, **body})
    out = engine.check_model(engine.build_model(req.model), req.samples, req.tolerance)
    if args.json:
        print(json.dumps(out, indent=2))
        return EXIT_OK if out["passed"] else EXIT_CHECK_FAILED
    print(f"{'PASSED' if out['passed'] else 'FAILED'}  max point deviation {out['max_point_deviation']:.3g} "
          f"({len(out['faces'])} faces, {out['samples']} samples, OCCT {out['occt_version']})")
    for f in out["faces"]:
        if not f["passed"]:
            print(f"  {f['field']}: deviation {f['max_point_deviation']:.3g} over {f['tolerance']:.3g}")
    for c in out["checks"]:
        print(f"  {'ok  ' if c['passed'] else 'FAIL'} {c['name']}: {c['max_deviation']:.3g} ({c['detail']})")
    print(f"  area native {out['area']['native']!r}, OCCT {out['area']['occt']!r}")
    print(f"  volume native {out['volume']['native']!r}, OCCT {out['volume']['occt']!r}")
    return EXIT_OK if out["passed"] else EXIT_CHECK_FAILED


def _cmd_convert(args: argparse.Namespace) -> int:
    from . import engine
    from .settings import Settings

    fmt = _output_format(args.output, args.format)
    mesh = _given(linear_deflection=args.linear_deflection, angular_deflection=args.angular_deflection)
    spec = _read_spec(args.spec)
    if isinstance(spec, dict) and set(spec) == {"model"}:
        return _convert_model(args, spec["model"], fmt, mesh)
    body: dict[str, Any] = {"surface": spec, "solid": args.solid, "schema": args.schema}
    if mesh:
        body["mesh"] = mesh
    req = _validate(ExportRequest, body)
    assert req.surface is not None  # given above
    surface = _build(req.surface)
    # as POST /v1/export/{format} does, without its headers' short check: the full report follows
    result = engine.export(
        surface,
        fmt,
        Settings.from_env(),
        mesh=req.mesh.model_dump() if req.mesh else None,
        solid=req.solid,
        schema=req.schema_,
        run_check=False,
    )
    report = engine.check(surface, step_roundtrip=fmt == "step")
    _write_output(args.output, result.data)
    # with -o -, stdout is the file alone: the report goes to stderr
    log = sys.stderr if args.output == STDIO else sys.stdout
    where = "stdout" if args.output == STDIO else args.output
    print(f"wrote {where} ({len(result.data)} bytes, {fmt}{', solid' if req.solid else ''})", file=log)
    _print_report(report, log)
    return EXIT_OK if report.passed else EXIT_CHECK_FAILED


def _convert_model(args: argparse.Namespace, model_spec: Any, fmt: str, mesh: dict[str, Any]) -> int:
    """``convert`` of a model (bodies of trimmed faces): as POST /v1/export/{format} with ``model``."""
    from . import engine
    from .settings import Settings

    if args.solid:
        raise InvalidInput(
            'a model says per body what it is ("kind": "solid"); --solid is for one surface',
            code="solid_for_model",
            field=("solid",),
        )
    body: dict[str, Any] = {"model": model_spec, "schema": args.schema}
    if mesh:
        body["mesh"] = mesh
    req = _validate(ExportRequest, body)
    model = engine.build_model(req.model)
    result = engine.export_model(
        model, fmt, Settings.from_env(), mesh=req.mesh.model_dump() if req.mesh else None, schema=req.schema_
    )
    _write_output(args.output, result.data)
    log = sys.stderr if args.output == STDIO else sys.stdout
    where = "stdout" if args.output == STDIO else args.output
    print(f"wrote {where} ({len(result.data)} bytes, {fmt})", file=log)
    for key, value in result.headers.items():
        print(f"  {key.removeprefix('X-Surfbridge-').lower()}: {value}", file=log)
    valid = result.headers.get("X-Surfbridge-Valid") == "true"
    passed = result.headers.get("X-Surfbridge-Check-Passed") == "true"
    return EXIT_OK if valid and passed else EXIT_CHECK_FAILED


def _cmd_import(args: argparse.Namespace) -> int:
    """``import FILE -o model.json``: as POST /v1/import; writes the model (warnings on stderr)."""
    from . import engine
    from .settings import Settings
    from .uploads import UploadLimits, check_upload

    if args.file == STDIO:
        raw = getattr(sys.stdin, "buffer", sys.stdin).read()
        data = raw.encode() if isinstance(raw, str) else bytes(raw)
    else:
        try:
            data = Path(args.file).read_bytes()
        except OSError as exc:
            raise InvalidInput(
                f"cannot read {args.file}: {exc.strerror or exc}", code="unreadable_file", field=("file",)
            ) from None
    fmt = check_upload(data, args.format, UploadLimits.from_settings(Settings.from_env()))
    result = engine.import_file(data, fmt)
    out = result["model"] if not args.full else result
    _write_output(args.output, (json.dumps(out, indent=None if args.output == STDIO else 1) + "\n").encode())
    log = sys.stderr if args.output == STDIO else sys.stdout
    model = result["model"]
    faces = sum(len(b["faces"]) for b in model["bodies"])
    holes = sum(len(f.get("holes", [])) for b in model["bodies"] for f in b["faces"])
    solids = sum(b["kind"] == "solid" for b in model["bodies"])
    print(f"read {fmt}: {len(model['bodies'])} bodies ({solids} solids), {faces} faces, {holes} holes", file=log)
    for w in result["warnings"]:
        print(f"  warning: {w}", file=sys.stderr)
    for f in result["failed_faces"]:
        print(f"  face {f['index']} not converted: {f['reason']}", file=sys.stderr)
    return EXIT_OK


def _cmd_compare(args: argparse.Namespace) -> int:
    """``compare SPEC FILE``: as POST /v1/compare; exit 0 when both directions are within the tolerance, 1 when
    not, 2 on invalid input."""
    from .routes.compare import artifact_format, compare_job
    from .schemas import CompareRequest
    from .settings import Settings

    spec = _read_spec(args.spec)
    body: dict[str, Any] = dict(spec) if isinstance(spec, dict) and set(spec) == {"model"} else {"surface": spec}
    if args.tolerance is not None:
        body["tolerance"] = args.tolerance
    if args.samples is not None:
        body["samples"] = args.samples
    if args.format is not None:
        body["format"] = args.format
    req = _validate(CompareRequest, body)
    try:
        data = Path(args.file).read_bytes()
    except OSError as exc:
        raise InvalidInput(
            f"cannot read {args.file}: {exc.strerror or exc}", code="unreadable_file", field=("file",)
        ) from None
    kwargs = {
        "surface": req.surface,
        "model": req.model,
        "tolerance": req.tolerance,
        "samples": req.samples,
        "format": artifact_format(req.format, args.file, data),
        "data": data,
        "settings": Settings.from_env(),
    }
    out = compare_job(kwargs)
    if args.json:
        print(json.dumps({k: v for k, v in out.items() if k != "deviation_map"}, indent=1))
    else:
        a, d = out["artifact_to_definition"], out["definition_to_artifact"]
        print(f"{'PASSED' if out['passed'] else 'FAILED'} at tolerance {out['tolerance']:.6g} ({out['units']})")
        print(f"  file -> definition: max {a['max']:.6g}  rms {a['rms']:.6g}  points {a['count']}")
        print(f"  definition -> file: max {d['max']:.6g}  rms {d['rms']:.6g}  points {d['count']}")
        at = a["at"] if a["max"] >= d["max"] else d["at"]
        if at:
            where = at.get("field") or at.get("definition_field") or ""
            print(f"  largest at {at['point']} ({where})")
        for f in out["faces"]:
            if len(out["faces"]) > 1 and not f["passed"]:
                print(f"  {f['field']}: max {f['max']:.6g} over the tolerance")
    return EXIT_OK if out["passed"] else EXIT_CHECK_FAILED


def _cmd_examples(args: argparse.Namespace) -> int:
    from surfbridge.converters.examples import EXAMPLES, example

    from . import engine
    from .settings import Settings

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    failed = 0
    settings = Settings.from_env()
    for name in sorted(EXAMPLES):
        spec = example(name)
        (out / f"{name}.json").write_text(json.dumps(spec, indent=1), encoding="utf-8")
        surface = engine.build_surface(spec)
        report = engine.check(surface, step_roundtrip=True)
        for fmt in args.formats.split(","):
            res = engine.export(surface, fmt, settings, run_check=False, name=name)
            (out / res.filename).write_bytes(res.data)
        (out / f"{name}.check.json").write_text(json.dumps(report.to_dict(), indent=1), encoding="utf-8")
        status = "ok  " if report.passed else "FAIL"
        failed += not report.passed
        print(f"{status} {name:<24} max point deviation {report.max_point_deviation:.2e}  ({EXAMPLES[name][0]})")
    print(f"{len(EXAMPLES) - failed} of {len(EXAMPLES)} examples passed; files in {out}")
    return EXIT_CHECK_FAILED if failed else EXIT_OK


def _curve_format(req: IsocurveRequest, output: str | None) -> str:
    """isocurve's answer: ``format`` of --args, or step / iges from the -o file's extension."""
    ext = _format_name(Path(output).suffix) if output and output != STDIO else ""
    if ext not in ("step", "iges"):
        return req.format
    if req.format not in ("json", ext):
        raise InvalidInput(
            f'"format": "{req.format}" contradicts the extension of {output} ({ext})',
            code="format_mismatch",
            field=("format",),
        )
    return ext


def _cmd_op(args: argparse.Namespace) -> int:
    from . import engine

    op = OPERATIONS[args.name]
    given = _parse_object(args.args, "args", "--args") if args.args else {}
    if "surface" in given:
        raise InvalidInput("the surface comes from SPEC.json, not --args", code="surface_in_args", field=("surface",))
    req = _validate(op.request, {"surface": _read_spec(args.spec), **given})
    surface = _build(req.surface)  # type: ignore[attr-defined]
    if isinstance(req, IsocurveRequest) and (fmt := _curve_format(req, args.output)) != "json":
        res = engine.isocurve_file(surface, req.direction, req.at, fmt)
        _write_output(args.output or STDIO, res.data)
        if args.output and args.output != STDIO:
            print(f"wrote {args.output} ({len(res.data)} bytes, {fmt})")
        return EXIT_OK
    # the body the route hands to the engine
    result = engine.operation(args.name, surface, req.model_dump(exclude={"surface", "format"}))
    text = json.dumps(result, indent=2, default=lambda o: o.tolist() if hasattr(o, "tolist") else str(o))
    if args.output and args.output != STDIO:
        _write_output(args.output, (text + "\n").encode("utf-8"))
        print(f"wrote {args.output}")
    else:
        print(text)
    check = result.get("check") if isinstance(result, dict) else None
    passed = result.get("passed", True) if isinstance(result, dict) else True
    if isinstance(check, dict):
        passed = bool(check.get("passed", True))
    return EXIT_OK if passed else EXIT_CHECK_FAILED


def _cmd_batch(args: argparse.Namespace) -> int:
    """``batch IN -o OUT``: every input converted (and checked) in parallel; OUT/report.jsonl (service.batch)."""
    from .batch import Options, collect, run_batch
    from .engine import EXPORT_FORMATS

    formats = tuple(_format_name(f) for f in args.formats.split(",") if f.strip())
    for fmt in formats:
        if fmt not in EXPORT_FORMATS:
            raise InvalidInput(
                f"unknown format {fmt!r} (known: {', '.join(EXPORT_FORMATS)})",
                code="unknown_format",
                field=("formats",),
            )
    mesh = _parse_object(args.mesh, "mesh", "--mesh") if args.mesh else None
    if args.jobs < 1:
        raise InvalidInput("-j must be at least 1", code="invalid_jobs", field=("jobs",))
    items = collect(args.input)
    code, _ = run_batch(
        items,
        Path(args.output),
        Options(formats=formats or ("step",), check=args.check, mesh=mesh, schema=args.schema),
        jobs=args.jobs,
        scheduler=args.scheduler,
        force=args.force,
        progress=not args.no_progress,
    )
    return code


def _cmd_openapi(args: argparse.Namespace) -> int:
    path = write_openapi(Path(args.output))
    print(f"wrote {path}")
    return EXIT_OK


# --------------------------------------------------------------------------- parser


class _Parser(argparse.ArgumentParser):
    """Usage errors as one line on stderr, exit 2 (argparse's own code for them)."""

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_INVALID, f"{self.prog}: error [usage] {message} (see {self.prog} --help)\n")


def _fields(model: type[BaseModel]) -> str:
    """The --args fields of a request model: ``name*`` required, ``name=default`` otherwise."""
    out = []
    for name, info in model.model_fields.items():
        if name == "surface":
            continue
        key = info.alias or name
        out.append(
            f"{key}*" if info.is_required() else f"{key}={json.dumps(info.get_default(call_default_factory=True))}"
        )
    return ", ".join(out) if out else "(none)"


def _operations_help() -> str:
    lines = [
        "operations (NAME; --args takes the other fields of the body of POST /v1/operations/NAME, validated and",
        "refused exactly like the API; * = required):",
    ]
    for name, op in OPERATIONS.items():
        lines.append(f"  {name}")
        lines += textwrap.wrap(op.summary, 100, initial_indent="      ", subsequent_indent="      ")
        lines += textwrap.wrap(
            f"--args: {_fields(op.request)}", 100, initial_indent="      ", subsequent_indent="        "
        )
    lines += [
        "",
        "example:",
        "  surfbridge op split wave.json --args '{\"u\": 0.3}'",
        '  surfbridge op isocurve wave.json --args \'{"direction": "v", "at": 0.25}\' -o curve.step',
        "",
        "exit codes: 0 done, 1 the result's check failed, 2 invalid input (one line on stderr: [code] field: rule)",
    ]
    return "\n".join(lines)


EXIT_HELP = (
    "exit codes: 0 done; 1 the cross-check failed; 2 invalid input (SPEC.json, an option or --args: one line on "
    "stderr, 'surfbridge: error [code] field: rule'); 3 an internal error (a bug)"
)


def build_parser() -> argparse.ArgumentParser:
    """The ``surfbridge`` argument parser."""
    p = _Parser(prog="surfbridge", description="CAGD surfaces, exact in OCCT, checked, exported.", epilog=EXIT_HELP)
    p.add_argument("--version", action="version", version=f"surfbridge {__version__}")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")
    spec_help = "SPEC.json: a surface object (or a request body with 'surface'); - reads stdin"

    s = sub.add_parser("serve", help="run the HTTP service (prints the viewer's and the docs' addresses)")
    s.add_argument("--host", default=None, help="default: SURFBRIDGE_HOST or 127.0.0.1 (loopback only)")
    s.add_argument("--port", type=int, default=None, help="default: SURFBRIDGE_PORT or 8000")
    s.add_argument("--log-level", default="info")
    s.add_argument("--log-format", default="json", choices=["json", "text"], help="request log lines (default: json)")
    s.set_defaults(func=_cmd_serve)

    c = sub.add_parser(
        "convert",
        help="one construction to a file, with the cross-check report",
        description="Write the surface as a file (as POST /v1/export/{format}) and print the cross-check report "
        "(on stderr when the file goes to stdout).",
        epilog=EXIT_HELP,
    )
    c.add_argument("spec", metavar="SPEC", help=spec_help)
    c.add_argument(
        "-o",
        "--output",
        required=True,
        metavar="OUT",
        help="OUT.step|.stp|.iges|.igs|.brep|.stl|.obj|.glb|.ply (the extension gives the format), or - for stdout",
    )
    c.add_argument(
        "--format", metavar="FORMAT", help="the format when the output is - (required there; otherwise the extension's)"
    )
    c.add_argument("--solid", action="store_true", help="a solid bounded by the closed surface (refused when open)")
    c.add_argument("--schema", default="AP214", choices=["AP214", "AP242"], help="STEP application protocol")
    c.add_argument("--linear-deflection", type=float, default=None, help="meshes: absolute chordal deflection")
    c.add_argument("--angular-deflection", type=float, default=None, help="meshes: radians (BRepMesh)")
    c.set_defaults(func=_cmd_convert)

    k = sub.add_parser(
        "check",
        help="the cross-check report alone",
        description="The cross-check of POST /v1/crosscheck, as text or JSON: of one surface, or of a model "
        '(a file {"model": ...}, as `import` writes it).',
        epilog=EXIT_HELP,
    )
    k.add_argument("spec", metavar="SPEC", help=spec_help)
    k.add_argument("--samples", type=int, default=None, help="grid values per direction (default 21)")
    k.add_argument("--tolerance", type=float, default=None, help="absolute point tolerance (default 1e-9 x size)")
    k.add_argument("--step-roundtrip", action="store_true", help="also write STEP, read it back and compare")
    k.add_argument("--json", action="store_true", help="print the report as JSON")
    k.set_defaults(func=_cmd_check)

    e = sub.add_parser("examples", help="every built-in example converted, checked and written")
    e.add_argument("--out", required=True)
    e.add_argument("--formats", default="step,stl")
    e.set_defaults(func=_cmd_examples)

    op = sub.add_parser(
        "op",
        help=f"an operation on the surface: {', '.join(OPERATIONS)} (op --help describes each)",
        description="Run an operation (POST /v1/operations/NAME) and print its JSON result.",
        epilog=_operations_help(),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    op.add_argument("name", metavar="NAME", choices=list(OPERATIONS), help="the operation (listed below)")
    op.add_argument("spec", metavar="SPEC", help=spec_help)
    op.add_argument(
        "--args",
        default="",
        metavar="JSON",
        help='the operation\'s other fields as a JSON object, e.g. \'{"direction": "u", "at": 0.3}\'',
    )
    op.add_argument(
        "-o",
        "--output",
        metavar="OUT",
        help="write the result there (isocurve: .step/.iges writes the curve file); - is stdout",
    )
    op.set_defaults(func=_cmd_op)

    i = sub.add_parser(
        "import",
        help="a STEP, IGES or BREP file -> the model JSON (bodies of trimmed faces), as POST /v1/import",
    )
    i.add_argument("file", metavar="FILE", help="the file (- for stdin)")
    i.add_argument("-o", "--output", required=True, metavar="OUT", help="the model JSON (- for stdout)")
    i.add_argument("--format", choices=["step", "iges", "brep"], help="default: detected from the bytes")
    i.add_argument("--full", action="store_true", help="write the whole /v1/import answer, not the model alone")
    i.set_defaults(func=_cmd_import)

    b = sub.add_parser(
        "batch",
        help="many inputs (a folder, a JSONL file or -) converted and checked in parallel, with OUT/report.jsonl",
        description="Convert every input of IN (a folder of surface/model JSON, STEP or IGES files; a JSONL file; "
        "- for JSONL on stdin) to every --formats format in OUT, in parallel (-j processes, or a Dask cluster "
        "with --scheduler), with a progress bar, a closing summary and OUT/report.jsonl (one line per input: "
        "status, error code and field, cross-check figures, timings, outputs). Items already done are skipped "
        "unless --force.",
        epilog=EXIT_HELP,
    )
    b.add_argument("input", metavar="IN", help="a folder, a .jsonl file, one .json/.step/.iges file, or -")
    b.add_argument("-o", "--output", required=True, metavar="OUT", help="the output folder (report.jsonl in it)")
    b.add_argument("--formats", default="step", help="comma-separated export formats (default step), e.g. step,stl")
    b.add_argument("--check", action="store_true", help="cross-check every item (the figures go to the report)")
    b.add_argument("--mesh", metavar="JSON", help='mesh options of the meshes, e.g. \'{"linear_deflection": 0.01}\'')
    b.add_argument("--schema", default="AP214", choices=["AP214", "AP242"], help="STEP application protocol")
    b.add_argument(
        "-j", "--jobs", type=int, default=max(1, os.cpu_count() or 1), help="worker processes (default: the cores)"
    )
    b.add_argument("--scheduler", metavar="tcp://HOST:8786", help="run on this Dask scheduler instead (dask extra)")
    b.add_argument("--force", action="store_true", help="run items the report lists as done again")
    b.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    b.set_defaults(func=_cmd_batch)

    cm = sub.add_parser(
        "compare",
        help="a surface or a model against a file another system wrote (STEP, IGES, BREP, STL, OBJ, PLY)",
        description="The deviation both ways between SPEC (a surface, or {\"model\": ...}) and FILE, as POST "
        "/v1/compare: max, RMS, per face, where the largest lies; exit 0 when within the tolerance, 1 when not.",
        epilog=EXIT_HELP,
    )
    cm.add_argument("spec", metavar="SPEC", help=spec_help)
    cm.add_argument("file", metavar="FILE", help="the artifact: .step/.stp, .iges/.igs, .brep, .stl, .obj or .ply")
    cm.add_argument("--tolerance", type=float, default=None, help="absolute (default 1e-6 x the definition's size)")
    cm.add_argument("--samples", type=int, default=None, help="grid values per direction on each face (default 33)")
    cm.add_argument("--format", choices=["step", "iges", "brep", "stl", "obj", "ply"], help="default: the extension")
    cm.add_argument("--json", action="store_true", help="print the figures as JSON (without the deviation map)")
    cm.set_defaults(func=_cmd_compare)

    o = sub.add_parser("openapi", help="write openapi/openapi.json")
    o.add_argument("-o", "--output", default=str(OPENAPI_PATH))
    o.set_defaults(func=_cmd_openapi)
    return p


def _one_line(text: str) -> str:
    return " ".join(text.split())


def main(argv: list[str] | None = None) -> int:
    """Run the command line; returns the exit code (0 done, 1 a failed cross-check, 2 invalid input, 3 a bug)."""
    try:
        args = build_parser().parse_args(argv)
    except SystemExit as exc:  # --help, --version (0) and usage errors (2), already printed
        return exc.code if isinstance(exc.code, int) else (EXIT_OK if exc.code is None else EXIT_INVALID)
    try:
        return int(args.func(args))
    except SurfbridgeError as exc:
        print(f"surfbridge: error [{exc.code}] {_one_line(str(exc))}", file=sys.stderr)
        return EXIT_INVALID
    except BrokenPipeError:  # the reader of stdout went away (e.g. `| head`): nothing more to say to it
        try:
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        except (OSError, ValueError):
            pass
        print("surfbridge: error [broken_pipe] stdout was closed before the output was written", file=sys.stderr)
        return EXIT_INTERNAL
    except Exception as exc:  # noqa: BLE001 - one line, never a traceback; the exit code says it is a bug
        print(f"surfbridge: internal error {type(exc).__name__}: {_one_line(str(exc))}", file=sys.stderr)
        return EXIT_INTERNAL


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
