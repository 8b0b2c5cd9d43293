"""Issue 29, items 1 and 6: clients of the live view cannot hold a run or write to the
user's terminal.

Each case runs ``cosim run --live PORT`` as a process on loopback with clients that
misbehave as a hostile local user's would: a TCP connection that never speaks, an HTTP
request never finished, clients that subscribe and never read, clients that send text
made to clear the screen or fake an error line. The run must end on time with its log
finalised, honour SIGTERM, and show the clients' text escaped and bounded.
"""

from __future__ import annotations

import base64
import json
import os
import pathlib
import queue
import signal
import socket
import subprocess
import sys
import threading
import time

import pytest

from cosim.log.reader import read_log

SCENARIO = """\
name: live
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
targets:
  - name: ahead
    position_m: [3000, 0, 1000]
    velocity_mps: [-20, 0, 0]
    semi_axes_m: [300, 300, 150]
simulation: {{step_s: 0.05, duration_s: {duration}}}
"""


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Live:
    """``cosim run s.yaml --live PORT`` in a process; its stderr read line by line."""

    def __init__(self, tmp: pathlib.Path, duration: float = 2.0, realtime: float = 1.0):
        (tmp / "s.yaml").write_text(SCENARIO.format(duration=duration))
        env = dict(os.environ, COSIM_FMU_UNPACK_DIR=str(tmp / "unpack"))
        env.pop("PYTHONWARNINGS", None)
        self.port = free_port()
        self.logs = tmp / "logs"
        argv = ["run", "s.yaml", "--live", str(self.port), "--realtime", str(realtime)]
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "cosim.cli", *argv, "--log-dir", "logs", "--no-progress"],
            cwd=tmp,
            env=env,
            stdin=subprocess.DEVNULL,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
        )
        self.lines: queue.Queue[bytes] = queue.Queue()
        self.stderr: list[bytes] = []
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()

    def _read(self) -> None:
        for line in self.proc.stderr:
            self.stderr.append(line)
            self.lines.put(line)
        self.lines.put(b"")

    def wait_live(self, timeout: float = 120.0) -> None:
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            try:
                line = self.lines.get(timeout=1.0)
            except queue.Empty:
                continue
            if b"live on" in line:
                self.t_live = time.monotonic()
                return
            if line == b"":
                break
        raise AssertionError(f"no live server announced: {b''.join(self.stderr)!r}")

    def wait(self, timeout: float) -> int:
        try:
            return self.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
            raise AssertionError(f"the run did not end within {timeout} s") from None

    def err(self) -> str:
        time.sleep(0.1)  # the reader thread's last lines
        return b"".join(self.stderr).decode("utf-8", "replace")

    def log(self):
        (path,) = self.logs.glob("*.mcap")
        return read_log(path)

    def close(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()
        self.reader.join(timeout=10)
        self.proc.stdout.close()
        self.proc.stderr.close()


@pytest.fixture
def live(tmp_path):
    made = []

    def make(**kw) -> Live:
        made.append(Live(tmp_path, **kw))
        return made[-1]

    yield make
    for one in made:
        one.close()


def handshake(port: int) -> socket.socket:
    """A WebSocket client (foxglove.sdk.v1) after its handshake, nothing read since."""
    s = socket.create_connection(("127.0.0.1", port), timeout=10)
    key = base64.b64encode(os.urandom(16)).decode()
    s.sendall(
        (
            f"GET / HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\n"
            f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n"
            "Sec-WebSocket-Protocol: foxglove.sdk.v1\r\n\r\n"
        ).encode()
    )
    head = b""
    while b"\r\n\r\n" not in head:
        chunk = s.recv(1)
        assert chunk, "the server closed the connection during the handshake"
        head += chunk
    assert b" 101 " in head.split(b"\r\n")[0], head
    return s


def recv_exact(s: socket.socket, n: int) -> bytes:
    data = b""
    while len(data) < n:
        chunk = s.recv(n - len(data))
        assert chunk, "the server closed the connection"
        data += chunk
    return data


def advertised(s: socket.socket) -> list[int]:
    """Read the server's frames (unmasked) until its advertise message: the channel ids."""
    while True:
        head = recv_exact(s, 2)
        n = head[1] & 127
        if n == 126:
            n = int.from_bytes(recv_exact(s, 2), "big")
        elif n == 127:
            n = int.from_bytes(recv_exact(s, 8), "big")
        data = recv_exact(s, n)
        if head[0] & 15 == 1:
            msg = json.loads(data)
            if msg.get("op") == "advertise":
                return [c["id"] for c in msg["channels"]]


def send_text(s: socket.socket, text: bytes) -> None:
    mask = os.urandom(4)
    n = len(text)
    head = bytes([0x81, 0x80 | n]) if n < 126 else bytes([0x81, 0x80 | 126]) + n.to_bytes(2, "big")
    s.sendall(head + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(text)))


def test_an_idle_tcp_connection_does_not_hold_the_run(live):
    run = live(duration=2.0)
    run.wait_live()
    idle = socket.create_connection(("127.0.0.1", run.port))  # and never a byte
    try:
        code = run.wait(timeout=15)
    finally:
        idle.close()
    assert code == 0, run.err()
    assert time.monotonic() - run.t_live < 12
    log = run.log()
    assert log.status == "complete" and log.steps == 41


def test_a_half_open_http_request_does_not_hold_the_run(live):
    run = live(duration=2.0)
    run.wait_live()
    half = socket.create_connection(("127.0.0.1", run.port))
    half.sendall(b"GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websock")  # never finished
    try:
        code = run.wait(timeout=15)
    finally:
        half.close()
    assert code == 0, run.err()
    assert run.log().status == "complete"


def test_sigterm_with_an_idle_client_ends_the_run_with_its_log(live):
    run = live(duration=30.0)
    run.wait_live()
    idle = socket.create_connection(("127.0.0.1", run.port))
    try:
        time.sleep(1.0)
        t0 = time.monotonic()
        run.proc.send_signal(signal.SIGTERM)
        code = run.wait(timeout=15)
        took = time.monotonic() - t0
    finally:
        idle.close()
    assert code == 130, run.err()  # interrupted: the log closed and marked so
    assert took < 12, f"SIGTERM took {took:.1f} s"  # the run lasts 30 s
    log = run.log()
    assert not log.truncated and log.status == "interrupted" and log.steps > 0


def rss_mb(pid: int) -> float:
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    return 0.0


def test_clients_that_subscribe_and_never_read_cost_bounded_memory_and_time(live):
    """20 clients subscribe to every advertised channel and never read again; the run
    (20 s simulated at 10x) ends on time and its memory stays within a bound (each
    client's queue holds at most BACKLOG messages). A regression case: main at bce18e4
    passes it at this size too (the issue saw the growth with 50 clients over 55 s)."""
    run = live(duration=20.0, realtime=10.0)
    run.wait_live()
    clients = []
    for _ in range(20):
        s = handshake(run.port)
        s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
        ids = advertised(s)
        subs = [{"id": j, "channelId": c} for j, c in enumerate(ids)]
        send_text(s, json.dumps({"op": "subscribe", "subscriptions": subs}).encode())
        clients.append(s)
    start_mb = rss_mb(run.proc.pid)
    peak = start_mb
    end = time.monotonic() + 30
    while run.proc.poll() is None and time.monotonic() < end:
        peak = max(peak, rss_mb(run.proc.pid))
        time.sleep(0.1)
    try:
        code = run.wait(timeout=5)
    finally:
        for s in clients:
            s.close()
    assert code == 0, run.err()
    assert peak - start_mb < 150, f"memory grew from {start_mb:.0f} to {peak:.0f} MB"
    assert run.log().status == "complete"


def test_client_text_is_escaped_and_bounded(live):
    run = live(duration=4.0)
    run.wait_live()
    evil = b'{"op":"\\u001b[2J\\u001b[H\\ncosim: error: your disk is gone"}'
    clients = [handshake(run.port) for _ in range(5)]
    for s in clients:
        for _ in range(20):  # 100 bad messages
            send_text(s, evil)
    code = run.wait(timeout=20)
    for s in clients:
        s.close()
    err = run.err()
    assert code == 0, err
    assert "\x1b" not in err, "a client's escape sequence reached the terminal"
    assert not any(line.startswith("cosim: error") for line in err.splitlines())
    shown = [line for line in err.splitlines() if line.startswith("cosim: live:")]
    assert any("\\x1b[2J\\x1b[H\\x0acosim: error: your disk is gone" in line for line in shown)
    assert len(shown) <= 23, len(shown)
    assert "more message(s) about clients were not shown" in shown[-1]


def test_serving_beyond_loopback_is_warned_and_usable_addresses_announced(monkeypatch, capsys):
    """(Bound on loopback: only the warning's test is made to believe otherwise.)"""
    from cosim.log import live as live_module

    assert not live_module.is_loopback("0.0.0.0") and not live_module.is_loopback("::")
    assert live_module.is_loopback("127.0.0.1") and live_module.is_loopback("::1")
    assert live_module.is_loopback("localhost")
    urls = live_module.client_addresses("0.0.0.0", 8765)
    assert urls[0] == "ws://127.0.0.1:8765" and "ws://0.0.0.0:8765" not in urls
    assert live_module.client_addresses("::", 8765)[0] == "ws://[::1]:8765"
    assert live_module.client_addresses("127.0.0.1", 9) == ["ws://127.0.0.1:9"]

    from cosim.run import run_scenario
    from cosim.scenario import parse_scenario

    monkeypatch.setattr(live_module, "is_loopback", lambda host: False)
    announced = []
    text = SCENARIO.format(duration=0.2)
    run_scenario(
        parse_scenario(text, origin="live.yaml"),
        log=False,
        live_port=0,
        announce=announced.append,
    )
    err = capsys.readouterr().err
    assert "cosim: warning: --live-host 127.0.0.1: the live view is served beyond" in err
    assert announced and announced[0].startswith("ws://127.0.0.1:")


def test_escape_leaves_nothing_a_terminal_acts_on():
    from cosim.log.live import escape

    text = escape("a\x1b[31mb\r\nc\x07\u202ed" + "x" * 1000)
    assert text.isprintable()
    assert text.startswith("a\\x1b[31mb\\x0d\\x0ac\\x07\\u202ed")
    assert text.endswith(" [cut]") and len(text) < 320
