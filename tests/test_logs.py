"""Structured request logs: one line per request with its id, status, duration, problem code and worker."""

from __future__ import annotations

import json
import logging
from collections.abc import Iterator

import pytest
from fastapi.testclient import TestClient

from surfbridge.converters import example
from surfbridge.service.app import create_app
from surfbridge.service.cli import build_parser
from surfbridge.service.logs import REQUEST_FIELDS, JsonFormatter, TextFormatter
from surfbridge.service.settings import Settings

MARKER = 987654.123456789


@pytest.fixture(scope="module")
def client() -> Iterator[TestClient]:
    with TestClient(create_app(Settings(workers=1))) as c:
        yield c


def _request_lines(caplog: pytest.LogCaptureFixture) -> list[logging.LogRecord]:
    return [r for r in caplog.records if r.name == "surfbridge" and getattr(r, "request_id", None)]


def test_one_line_per_request_with_id_status_code_and_worker(
    client: TestClient, caplog: pytest.LogCaptureFixture
) -> None:
    caplog.set_level(logging.INFO, logger="surfbridge")
    ok = client.post("/v1/convert", json={"surface": example("nurbs_wave")})
    bad = client.post("/v1/evaluate", json={"surface": example("nurbs_wave"), "params": [[2.0, 0.5]]})
    assert ok.status_code == 200 and bad.status_code == 422
    lines = _request_lines(caplog)
    assert len(lines) == 2
    first, second = lines
    assert first.request_id == ok.headers["x-request-id"]  # type: ignore[attr-defined]
    assert (first.method, first.path, first.status) == ("POST", "/v1/convert", 200)  # type: ignore[attr-defined]
    assert first.code is None and first.job == "convert"  # type: ignore[attr-defined]
    assert isinstance(first.worker_pid, int) and first.worker_pid > 0  # type: ignore[attr-defined]
    assert first.duration_ms > 0  # type: ignore[attr-defined]
    assert second.request_id == bad.headers["x-request-id"] == bad.json()["request_id"]  # type: ignore[attr-defined]
    assert (second.status, second.code) == (422, "out_of_domain")  # type: ignore[attr-defined]
    assert second.levelno == logging.INFO


def test_json_lines_parse_and_never_hold_the_body(client: TestClient, caplog: pytest.LogCaptureFixture) -> None:
    caplog.set_level(logging.INFO, logger="surfbridge")
    spec = example("nurbs_wave")
    spec["poles"][0][0][2] = MARKER
    r = client.post("/v1/export/step", json={"surface": spec, "crosscheck": False})
    assert r.status_code == 200
    bad = client.post("/v1/convert", content=b'{"surface": "%f"' % MARKER, headers={"content-type": "application/json"})
    assert bad.status_code == 422
    lines = _request_lines(caplog)
    assert len(lines) == 2
    fmt, text = JsonFormatter(), TextFormatter()
    for record in lines:
        out = json.loads(fmt.format(record))
        assert out["ts"].endswith("Z") and out["level"] in ("info", "error")
        assert set(REQUEST_FIELDS[:5]) <= set(out)
        assert str(MARKER)[:8] not in fmt.format(record) and str(MARKER)[:8] not in text.format(record)
        assert f"request_id={record.request_id}" in text.format(record)  # type: ignore[attr-defined]
    assert json.loads(fmt.format(lines[1]))["code"] == bad.json()["code"]


def test_serve_takes_a_log_format() -> None:
    args = build_parser().parse_args(["serve", "--log-format", "text"])
    assert args.log_format == "text" and args.host is None
    assert build_parser().parse_args(["serve"]).log_format == "json"
    with pytest.raises(SystemExit):
        build_parser().parse_args(["serve", "--log-format", "xml"])
