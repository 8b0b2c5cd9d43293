"""The live view of a run: the log's topics served over the Foxglove WebSocket protocol.

:class:`LiveObserver` starts foxglove-sdk's WebSocket server (``foxglove.start_server``;
subprotocol ``foxglove.sdk.v1``) when the run starts and stops it when the run ends.
Its messages are made by :class:`cosim.log.topics.RunTopics`, the same code, topics,
schemas and bytes as the MCAP log, on a foxglove context of its own. It batches steps
like the log (a `TraceRecorder` of its own) but in small batches, about
:data:`LATENCY_S` of wall-clock time each at the run's pace, so a client sees the run
as it goes; after each batch it broadcasts the simulated time (the server's ``Time``
capability), which Foxglove's timeline follows.

It is a per-step observer and must come after the pacer (``--realtime``), which is what
makes a live run go at the pace of the wall clock; :func:`cosim.run.run_observers` puts
it there, before the log, so a port that is taken stops the run before a log file is
created, and puts its :attr:`LiveObserver.closer` last: the server stops after the log
is finalised.

Clients cannot hold a run, nor write to the user's terminal:

- the server's stop is bounded (:data:`STOP_S`): a client that never completes its
  handshake, or never reads, delays the end of a run by at most that long (the SDK's
  server would wait for it for ever); signals act as in a run without ``--live``;
- each client's queue holds at most :data:`BACKLOG` messages (the oldest go first), so
  clients that do not read cost bounded memory;
- what the server says about its clients (a malformed message, a failed handshake, text
  a client chose) goes through :class:`ClientMessages`: control characters escaped, each
  line cut at :data:`MAX_MESSAGE_CHARS`, at most :data:`MAX_MESSAGES` lines a run, and a
  count of those left out;
- serving beyond this machine (``--live-host`` not a loopback address) is warned about
  (there is no authentication), and the addresses a client can open are announced
  (``ws://0.0.0.0:PORT`` is not one).
"""

from __future__ import annotations

import ipaddress
import logging
import math
import socket
import sys
import threading
import time
from collections.abc import Callable

from cosim.errors import InputError
from cosim.log.topics import RunTopics
from cosim.observers import TRACE_ROWS, RunContext, StepRecord, Trace, TraceRecorder

__all__ = [
    "BACKLOG",
    "LATENCY_S",
    "LINGER_S",
    "MAX_MESSAGES",
    "MAX_MESSAGE_CHARS",
    "STOP_S",
    "ClientMessages",
    "LiveObserver",
    "check_port",
    "client_addresses",
    "escape",
    "is_loopback",
]

LATENCY_S = 0.05  # wall-clock time of steps a batch holds at the run's pace
LINGER_S = 0.3  # the server waits this long after the last batch before it stops
#: messages queued per client before the oldest is dropped: about 1.5 s of a run at the
#: pace of the wall clock (10 ms steps, every topic), a few MB per client at most
BACKLOG = 1024
STOP_S = 1.0  # longest the end of a run waits for the server to stop
MAX_MESSAGES = 20  # lines about clients shown per run (the rest are counted)
MAX_MESSAGE_CHARS = 300  # longest such line, escaped


def is_loopback(host: str) -> bool:
    """Whether ``host`` (an address or a name) is this machine only."""
    if host in ("localhost", "localhost.localdomain"):
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        try:
            infos = socket.getaddrinfo(host, None)
        except OSError:
            return False
        return bool(infos) and all(ipaddress.ip_address(i[4][0]).is_loopback for i in infos)


def client_addresses(host: str, port: int) -> list[str]:
    """The ``ws://`` addresses a client can open for a server bound to ``host``: the
    address itself, or for a wildcard (``0.0.0.0``, ``::``) loopback and this machine's
    own addresses (a client cannot connect to the wildcard)."""

    def url(addr: str) -> str:
        return f"ws://[{addr}]:{port}" if ":" in addr else f"ws://{addr}:{port}"

    try:
        wildcard = ipaddress.ip_address(host.strip("[]")).is_unspecified
    except ValueError:
        wildcard = False
    if not wildcard:
        return [url(host.strip("[]"))]
    v6 = ":" in host
    found = ["::1" if v6 else "127.0.0.1"]
    try:
        infos = socket.getaddrinfo(socket.gethostname(), None)
    except OSError:
        infos = []
    for info in infos:
        addr = info[4][0]
        family_ok = info[0] == (socket.AF_INET6 if v6 else socket.AF_INET) or (
            v6 and info[0] == socket.AF_INET
        )
        if family_ok and addr not in found and not ipaddress.ip_address(addr).is_loopback:
            found.append(addr)
    return [url(a) for a in found]


def escape(text: str, limit: int = MAX_MESSAGE_CHARS) -> str:
    """``text`` on one line with nothing a terminal acts on: control characters (escape
    sequences, newlines, carriage returns) and other unprintable ones as ``\\xNN`` or
    ``\\uNNNN``; cut at ``limit`` characters."""
    out = []
    for ch in text:
        if ch.isprintable():
            out.append(ch)
        else:
            code = ord(ch)
            out.append(f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}")
    line = "".join(out)
    return line if len(line) <= limit else line[:limit] + " [cut]"


class ClientMessages(logging.Handler):
    """What the WebSocket server logs (about its clients), shown safely: escaped
    (:func:`escape`), ``cosim: live:`` before each line, at most ``limit`` lines (then
    one line saying more are left out) and a count in :meth:`summary`."""

    def __init__(self, limit: int = MAX_MESSAGES, stream=None) -> None:
        super().__init__(logging.WARNING)
        self.limit = limit
        self.stream = stream
        self.shown = 0
        self.dropped = 0
        self._lock2 = threading.Lock()

    def emit(self, record: logging.LogRecord) -> None:
        try:
            text = escape(record.getMessage())
        except Exception:  # pragma: no cover - a record that cannot be formatted
            text = "(a message that could not be formatted)"
        with self._lock2:
            if self.shown >= self.limit:
                self.dropped += 1
                return
            self.shown += 1
            last = self.shown == self.limit
        stream = self.stream or sys.stderr
        stream.write(f"cosim: live: {text}\n")
        if last:
            stream.write(
                f"cosim: live: (further messages about clients are not shown; at most "
                f"{self.limit} a run)\n"
            )
        stream.flush()

    def summary(self) -> str | None:
        """One line on the messages left out, or None."""
        if not self.dropped:
            return None
        return f"cosim: live: {self.dropped} more message(s) about clients were not shown"


_HANDLER: ClientMessages | None = None


def _route_sdk_logging() -> ClientMessages:
    """The SDK's own log (its server's messages about clients) through one
    :class:`ClientMessages` handler, instead of raw to stderr (once per process; the SDK
    allows one call, before its first sink)."""
    global _HANDLER
    if _HANDLER is not None:
        return _HANDLER
    import foxglove

    handler = ClientMessages()
    sdk = logging.getLogger("foxglove")
    sdk.addHandler(handler)
    sdk.propagate = False  # never the root logger's handlers
    sdk.setLevel(logging.WARNING)
    root = logging.getLogger()
    placeholder = None
    if not root.handlers:  # set_log_level calls basicConfig, which would add one
        placeholder = logging.NullHandler()
        root.addHandler(placeholder)
    try:
        foxglove.set_log_level("WARNING")
    finally:
        if placeholder is not None:
            root.removeHandler(placeholder)
    _HANDLER = handler
    return handler


def check_port(port: int, flag: str = "--live") -> int:
    """The port, or InputError if it is not one (0 means any free port)."""
    if not 0 <= port <= 65535:
        raise InputError(f"{flag} {port}: not a TCP port; give 0-65535 (0: any free port)")
    return port


class LiveObserver:
    """Serves the run to Foxglove WebSocket clients while it runs (module docstring).

    Parameters
    ----------
    port : int
        TCP port to listen on (0: any free port; `port` holds the one bound).
    host : str
        Address to bind (default loopback only).
    realtime : float, optional
        The run's pace (multiple of real time), to size the batches; None: unpaced.
    announce : callable, optional
        Called with the server's ``ws://`` address once it listens.
    """

    def __init__(
        self,
        port: int,
        *,
        host: str = "127.0.0.1",
        realtime: float | None = None,
        announce: Callable[[str], None] | None = None,
    ) -> None:
        self.port = check_port(port)
        self.host = host
        self.realtime = realtime
        self.announce = announce
        self.server = None
        #: the observer that stops the server: told last (cosim.run.run_observers)
        self.closer = _LiveStop(self)

    def simulation_initialized(self, ctx: RunContext) -> None:
        import foxglove
        from foxglove.websocket import Capability

        scn = ctx.scenario
        self.messages = _route_sdk_logging()
        self.messages.shown = self.messages.dropped = 0
        self.context = foxglove.Context()
        try:
            self.server = foxglove.start_server(
                name=f"cosim {scn.name}",
                host=self.host,
                port=self.port,
                capabilities=[Capability.Time],
                context=self.context,
                message_backlog_size=BACKLOG,
            )
        except RuntimeError as exc:
            why = str(exc).removeprefix("FoxgloveError: ")
            if "in use" in why:
                why = f"port {self.port} on {self.host} is already in use"
            raise InputError(
                f"--live {self.port} (--live-host {self.host}): cannot serve the live view: "
                f"{why}; give a free port (0: any free port) and an address of this machine"
            ) from None
        self.port = self.server.port
        if self.realtime is None:
            rows = TRACE_ROWS
        else:
            rows = max(1, min(TRACE_ROWS, math.ceil(LATENCY_S * self.realtime / scn.step_s)))
        self.recorder = TraceRecorder([_Feed(self)], rows=rows)
        self.recorder.simulation_initialized(ctx)
        if not is_loopback(self.host):
            print(
                f"cosim: warning: --live-host {self.host}: the live view is served beyond "
                f"this machine: anyone who can reach port {self.port} can watch the run (the "
                "server asks for no password); use 127.0.0.1 (the default) to keep it local",
                file=sys.stderr,
                flush=True,
            )
        if self.announce is not None:
            self.announce(" or ".join(client_addresses(self.host, self.port)))

    def step_complete(self, rec: StepRecord) -> None:
        self.recorder.step_complete(rec)

    def simulation_finished(self, status: str, error: str | None) -> None:
        """The last batch goes out; the server stops later (:attr:`closer`), after the
        log is finalised."""
        if self.server is None:
            return
        try:
            self.recorder.simulation_finished(status, error)
        except BaseException:
            self.stop(linger=False)
            raise

    def stop(self, linger: bool = True) -> None:
        """Stop the server, waiting at most :data:`STOP_S` (after :data:`LINGER_S` for
        the clients' queues to drain): a client that holds the SDK's stop (a handshake
        never completed) is left to the end of the process."""
        server, self.server = self.server, None
        if server is None:
            return
        if linger:
            time.sleep(LINGER_S)
        done = threading.Event()

        def stop() -> None:
            try:
                server.stop()
            finally:
                done.set()

        threading.Thread(target=stop, name="cosim-live-stop", daemon=True).start()
        done.wait(STOP_S)
        note = self.messages.summary() if hasattr(self, "messages") else None
        if note is not None:
            print(note, file=sys.stderr, flush=True)


class _LiveStop:
    """The (batch) observer told last: stops the live server once the log is finalised."""

    def __init__(self, live: LiveObserver) -> None:
        self.live = live

    def simulation_initialized(self, ctx: RunContext) -> None:
        pass

    def steps_complete(self, trace: Trace) -> None:
        pass

    def simulation_finished(self, status: str, error: str | None) -> None:
        self.live.stop()


class _Feed:
    """The batch observer behind the live view's recorder: log a batch, tell the time."""

    def __init__(self, live: LiveObserver) -> None:
        self.live = live

    def simulation_initialized(self, ctx: RunContext) -> None:
        self.topics = RunTopics(ctx, self.live.context)

    def steps_complete(self, trace: Trace) -> None:
        self.topics.log(trace)
        self.live.server.broadcast_time(round(self.topics.last_t * 1e9))

    def simulation_finished(self, status: str, error: str | None) -> None:
        pass
