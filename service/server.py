"""The HTTP server's connection protocol: uvicorn's httptools protocol (h11 where httptools is missing) with a
deadline on the request headers.

uvicorn closes idle keep-alive connections but has no deadline for headers that trickle in (a client
sending one byte every few seconds keeps a connection, and its memory, for ever). A connection whose
request line and headers are not complete ``header_timeout`` seconds after the request's first byte (or
after the connection opened) is closed here. The body's deadline is the app's (``BodyLimit``, 408).

The httptools protocol (llhttp, in C) is the default: it sends a large answer with a fraction of the h11
protocol's Python work per chunk (``docs/benchmarks.md``, "HTTP edge"). ``protocol_with_header_timeout``
gives either protocol the same deadline.
"""

from __future__ import annotations

import asyncio
import importlib.util
import logging

import h11
from uvicorn.protocols.http.h11_impl import H11Protocol

__all__ = ["protocol_with_header_timeout", "h11_with_header_timeout", "httptools_with_header_timeout"]


def protocol_with_header_timeout(header_timeout: float) -> type[asyncio.Protocol]:
    """The server's protocol class: httptools' (``httptools_with_header_timeout``) where the ``httptools``
    package is installed, else h11's (``h11_with_header_timeout``); either closes a connection whose
    headers take over ``header_timeout`` s."""
    if importlib.util.find_spec("httptools") is not None:
        return httptools_with_header_timeout(header_timeout)
    return h11_with_header_timeout(header_timeout)  # pragma: no cover - httptools is a dependency


class _HeaderDeadline:
    """The deadline shared by both protocols: a timer armed while the request's headers are pending
    (``_headers_pending``, the protocol's own test) and disarmed once they are complete; when it fires with the
    headers still pending the connection is closed. Mixed into a uvicorn protocol class (``loop``,
    ``transport``, ``logger`` are the protocol's)."""

    header_timeout: float
    _header_timer: asyncio.TimerHandle | None = None
    loop: asyncio.AbstractEventLoop
    transport: asyncio.Transport
    logger: logging.Logger

    def _headers_pending(self) -> bool:
        raise NotImplementedError

    def _arm(self) -> None:
        if self._header_timer is None:
            self._header_timer = self.loop.call_later(self.header_timeout, self._expire)

    def _disarm(self) -> None:
        if self._header_timer is not None:
            self._header_timer.cancel()
            self._header_timer = None

    def _expire(self) -> None:
        self._header_timer = None
        if self._headers_pending() and not self.transport.is_closing():
            self.logger.info("closing a connection whose request headers took over %g s", self.header_timeout)
            self.transport.close()

    def _after_data(self) -> None:
        if self._headers_pending():
            self._arm()  # headers incomplete: the deadline runs from the request's first byte
        else:
            self._disarm()


def httptools_with_header_timeout(header_timeout: float) -> type[asyncio.Protocol]:
    """An ``HttpToolsProtocol`` subclass that closes a connection whose headers take over ``header_timeout`` s.

    The headers are pending from the connection's start and from each request's first byte
    (``on_message_begin``) until the parser has them all (``on_headers_complete``)."""
    from uvicorn.protocols.http.httptools_impl import HttpToolsProtocol

    class HeaderDeadlineHttpToolsProtocol(_HeaderDeadline, HttpToolsProtocol):  # type: ignore[misc]
        _in_headers = True

        def _headers_pending(self) -> bool:
            return self._in_headers

        def connection_made(self, transport: asyncio.Transport) -> None:  # type: ignore[override]
            super().connection_made(transport)
            self._in_headers = True
            self._arm()

        def data_received(self, data: bytes) -> None:
            super().data_received(data)
            self._after_data()

        def on_message_begin(self) -> None:
            super().on_message_begin()
            self._in_headers = True

        def on_headers_complete(self) -> None:
            self._in_headers = False
            self._disarm()
            super().on_headers_complete()

        def on_response_complete(self) -> None:
            super().on_response_complete()
            if not self._in_headers:
                self._disarm()  # the next request's deadline starts with its first byte (keep-alive covers idling)

        def connection_lost(self, exc: Exception | None) -> None:
            self._disarm()
            super().connection_lost(exc)

    HeaderDeadlineHttpToolsProtocol.header_timeout = header_timeout
    return HeaderDeadlineHttpToolsProtocol


def h11_with_header_timeout(header_timeout: float) -> type[H11Protocol]:
    """An ``H11Protocol`` subclass that closes a connection whose headers take over ``header_timeout`` s."""

    class HeaderDeadlineProtocol(_HeaderDeadline, H11Protocol):  # type: ignore[misc]
        def _headers_pending(self) -> bool:
            return bool(self.conn.their_state is h11.IDLE)

        def connection_made(self, transport: asyncio.Transport) -> None:  # type: ignore[override]
            super().connection_made(transport)
            self._arm()

        def data_received(self, data: bytes) -> None:
            super().data_received(data)
            self._after_data()

        def on_response_complete(self) -> None:
            super().on_response_complete()
            self._disarm()  # the next request's deadline starts with its first byte (keep-alive covers idling)

        def connection_lost(self, exc: Exception | None) -> None:
            self._disarm()
            super().connection_lost(exc)

    HeaderDeadlineProtocol.header_timeout = header_timeout
    return HeaderDeadlineProtocol
