"""The ``surfbridge`` command: serve | convert | check | examples | openapi."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from pydantic import TypeAdapter, ValidationError

from surfbridge.converters.core.errors import SurfbridgeError

__all__ = ["main", "write_openapi", "openapi_json"]

OPENAPI_PATH = Path("openapi") / "openapi.json"


def openapi_json() -> str:
    """The service's OpenAPI document, deterministic (sorted keys, fixed indentation)."""
    from .app import create_app
    from .settings import Settings

    return json.dumps(create_app(Settings()).openapi(), indent=2, sort_keys=True, ensure_ascii=False) + "\n"


def write_openapi(path: Path = OPENAPI_PATH) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(openapi_json(), encoding="utf-8")
    return path


def _load_surface(path: str) -> Any:
    """Read SPEC.json (a surface object, or a request body with a 'surface' field), validated like the API."""
    from . import engine
    from .schemas import SurfaceModel

    try:
        raw = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError) as exc:
        raise SystemExit(f"surfbridge: cannot read {path}: {exc}") from exc
    if isinstance(raw, dict) and "surface" in raw and "kind" not in raw:
        raw = raw["surface"]
    try:
        model = TypeAdapter(SurfaceModel).validate_python(raw)
    except ValidationError as exc:
        first = exc.errors()[0]
        where = ".".join(str(p) for p in first["loc"])
        raise SystemExit(f"surfbridge: {path}: {where}: {first['msg']}") from exc
    return engine.build_surface(model.model_dump(exclude_none=True))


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


def _cmd_serve(args: argparse.Namespace) -> int:
    import uvicorn

    from .app import create_app
    from .logs import configure
    from .settings import Settings

    configure(args.log_format, args.log_level)
    settings = Settings.from_env()
    # one structured line per request comes from the app itself (service.logs): no uvicorn access log
    host = args.host or settings.host
    port = settings.port if args.port is None else args.port
    uvicorn.run(create_app(settings), host=host, port=port, log_level=args.log_level, access_log=False)
    return 0


def _cmd_check(args: argparse.Namespace) -> int:
    from . import engine

    surface = _load_surface(args.spec)
    report = engine.check(surface, args.samples, args.tolerance, args.step_roundtrip)
    if args.json:
        print(json.dumps(report.to_dict(), indent=2))
    else:
        _print_report(report)
    return 0 if report.passed else 1


def _cmd_convert(args: argparse.Namespace) -> int:
    from . import engine
    from .settings import Settings

    surface = _load_surface(args.spec)
    out = Path(args.output)
    fmt = (args.format or out.suffix.lstrip(".")).lower()
    fmt = {"stp": "step", "igs": "iges"}.get(fmt, fmt)
    mesh = {"linear_deflection": args.linear_deflection, "angular_deflection": args.angular_deflection}
    result = engine.export(surface, fmt, Settings.from_env(), mesh=mesh, schema=args.schema, run_check=False)
    report = engine.check(surface, step_roundtrip=fmt == "step")
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_bytes(result.data)
    print(f"wrote {out} ({len(result.data)} bytes, {fmt})")
    _print_report(report)
    return 0 if report.passed else 1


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
    return 1 if failed else 0


def _cmd_op(args: argparse.Namespace) -> int:
    from . import engine

    surface = _load_surface(args.spec)
    try:
        body = json.loads(args.args) if args.args else {}
    except json.JSONDecodeError as exc:
        raise SystemExit(f"surfbridge: --args is not JSON: {exc}") from exc
    if not isinstance(body, dict):
        raise SystemExit("surfbridge: --args must be a JSON object")
    if args.output and args.name == "isocurve":
        out = Path(args.output)
        fmt = {"stp": "step", "igs": "iges"}.get(out.suffix.lstrip(".").lower(), out.suffix.lstrip(".").lower())
        res = engine.isocurve_file(surface, str(body.get("direction", "u")), float(body.get("at", 0.5)), fmt)
        out.write_bytes(res.data)
        print(f"wrote {out} ({len(res.data)} bytes, {fmt})")
        return 0
    result = engine.operation(args.name, surface, body)
    text = json.dumps(result, indent=2, default=lambda o: o.tolist() if hasattr(o, "tolist") else str(o))
    if args.output:
        Path(args.output).write_text(text + "\n", encoding="utf-8")
        print(f"wrote {args.output}")
    else:
        print(text)
    check = result.get("check") if isinstance(result, dict) else None
    passed = result.get("passed", True) if isinstance(result, dict) else True
    if isinstance(check, dict):
        passed = bool(check.get("passed", True))
    return 0 if passed else 1


def _cmd_openapi(args: argparse.Namespace) -> int:
    path = write_openapi(Path(args.output))
    print(f"wrote {path}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="surfbridge", description="CAGD surfaces, exact in OCCT, checked, exported.")
    sub = p.add_subparsers(dest="command", required=True)

    s = sub.add_parser("serve", help="run the HTTP service")
    s.add_argument("--host", default=None, help="default: SURFBRIDGE_HOST or 127.0.0.1 (loopback only)")
    s.add_argument("--port", type=int, default=None, help="default: SURFBRIDGE_PORT or 8000")
    s.add_argument("--log-level", default="info")
    s.add_argument("--log-format", default="json", choices=["json", "text"], help="request log lines (default: json)")
    s.set_defaults(func=_cmd_serve)

    c = sub.add_parser("convert", help="one construction to a file, with the cross-check report")
    c.add_argument("spec", help="SPEC.json: a surface object (or a request body with 'surface')")
    c.add_argument("-o", "--output", required=True, help="OUT.step|.iges|.brep|.stl|.obj|.glb|.ply")
    c.add_argument("--format", help="override the format given by the extension")
    c.add_argument("--schema", default="AP214", choices=["AP214", "AP242"])
    c.add_argument("--linear-deflection", type=float, default=None)
    c.add_argument("--angular-deflection", type=float, default=None)
    c.set_defaults(func=_cmd_convert)

    k = sub.add_parser("check", help="the cross-check report alone")
    k.add_argument("spec")
    k.add_argument("--samples", type=int, default=21)
    k.add_argument("--tolerance", type=float, default=None)
    k.add_argument("--step-roundtrip", action="store_true")
    k.add_argument("--json", action="store_true", help="print the report as JSON")
    k.set_defaults(func=_cmd_check)

    e = sub.add_parser("examples", help="every built-in example converted, checked and written")
    e.add_argument("--out", required=True)
    e.add_argument("--formats", default="step,stl")
    e.set_defaults(func=_cmd_examples)

    op = sub.add_parser(
        "op", help="an operation: split, elevate, insert-knots, extract-bezier, analyze, isocurve, tspline-refine"
    )
    op.add_argument("name")
    op.add_argument("spec")
    op.add_argument(
        "--args", default="", help='the operation\'s fields as JSON, e.g. \'{"direction": "u", "at": 0.3}\''
    )
    op.add_argument("-o", "--output", help="write the result there (isocurve: .step/.iges writes the curve file)")
    op.set_defaults(func=_cmd_op)

    o = sub.add_parser("openapi", help="write openapi/openapi.json")
    o.add_argument("-o", "--output", default=str(OPENAPI_PATH))
    o.set_defaults(func=_cmd_openapi)
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args.func(args))
    except SurfbridgeError as exc:
        print(f"surfbridge: error [{exc.code}] {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
