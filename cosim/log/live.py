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
created.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

from cosim.errors import InputError
from cosim.log.topics import RunTopics
from cosim.observers import TRACE_ROWS, RunContext, StepRecord, Trace, TraceRecorder

__all__ = ["BACKLOG", "LATENCY_S", "LINGER_S", "LiveObserver", "check_port"]

LATENCY_S = 0.05  # wall-clock time of steps a batch holds at the run's pace
LINGER_S = 0.3  # the server waits this long after the last batch before it stops
BACKLOG = 1 << 16  # messages queued per client before the oldest is dropped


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

    def simulation_initialized(self, ctx: RunContext) -> None:
        import foxglove
        from foxglove.websocket import Capability

        scn = ctx.scenario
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
        if self.announce is not None:
            host = f"[{self.host}]" if ":" in self.host else self.host
            self.announce(f"ws://{host}:{self.port}")

    def step_complete(self, rec: StepRecord) -> None:
        self.recorder.step_complete(rec)

    def simulation_finished(self, status: str, error: str | None) -> None:
        if self.server is None:
            return
        try:
            self.recorder.simulation_finished(status, error)
            time.sleep(LINGER_S)  # let the clients' queues drain
        finally:
            self.server.stop()
            self.server = None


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
