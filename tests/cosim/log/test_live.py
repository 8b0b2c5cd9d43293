"""The live view with a real client: ``cosim run --live`` in a process, a WebSocket client.

The client speaks the Foxglove WebSocket protocol as Foxglove does (subprotocol
``foxglove.sdk.v1``, the one foxglove-sdk's server accepts): it reads the advertised
channels, subscribes to ``/ownship/state`` and decodes the binary message frames
(opcode 1, u32 subscription id, u64 timestamp, payload) with the advertised ros2msg
schema through mcap-ros2-support. Only loopback is used.
"""

from __future__ import annotations

import asyncio
import json
import os
import pathlib
import queue
import socket
import struct
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]
SUBPROTOCOL = "foxglove.sdk.v1"
RUN = (sys.executable, "-m", "cosim.cli", "run", "scenarios/pairwise.yaml")
pytestmark = pytest.mark.slow


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Live:
    """A ``cosim run ... --live PORT`` process, with its stderr read line by line."""

    def __init__(self, tmp: pathlib.Path, *args: str) -> None:
        env = dict(os.environ)
        env.pop("PYTHONWARNINGS", None)
        self.port = _free_port()
        self.logs = tmp / "logs"
        self.proc = subprocess.Popen(
            [*RUN, "--live", str(self.port), "--log-dir", str(self.logs), "--no-progress", *args],
            cwd=ROOT,
            env=env,
            stdin=subprocess.DEVNULL,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        self.lines: queue.Queue[str] = queue.Queue()
        self.stderr: list[str] = []
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self) -> None:
        for line in self.proc.stderr:
            self.stderr.append(line)
            self.lines.put(line)
        self.lines.put("")

    def wait_live(self, timeout: float = 120.0) -> str:
        """The announced address, once the server listens."""
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            try:
                line = self.lines.get(timeout=1.0)
            except queue.Empty:
                continue
            if "live on" in line:
                return line.split("live on ")[1].split()[0]
            if line == "":
                break
        raise AssertionError(f"no live server announced; stderr: {''.join(self.stderr)}")

    def close(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
        self.proc.communicate()


@pytest.fixture
def live(tmp_path, plant_fmu2):
    procs = []

    def start(*args: str) -> Live:
        procs.append(Live(tmp_path, *args))
        return procs[-1]

    yield start
    for p in procs:
        p.close()


async def _client(url: str, seconds: float | None):
    """Subscribe to /ownship/state; frames (timestamp, payload) until ``seconds`` pass or
    the server closes (None: until it closes), the advertised channels, closed or not."""
    from websockets.asyncio.client import connect
    from websockets.exceptions import ConnectionClosed

    frames: list[tuple[int, bytes]] = []
    channels: dict[str, dict] = {}
    closed = False
    async with connect(url, subprotocols=[SUBPROTOCOL], max_size=None, close_timeout=1) as ws:
        assert ws.subprotocol == SUBPROTOCOL
        loop = asyncio.get_running_loop()
        while "/ownship/state" not in channels:
            msg = json.loads(await asyncio.wait_for(ws.recv(), 10.0))
            if msg["op"] == "advertise":
                channels.update({ch["topic"]: ch for ch in msg["channels"]})
        own = channels["/ownship/state"]
        sub = 7
        await ws.send(
            json.dumps({"op": "subscribe", "subscriptions": [{"id": sub, "channelId": own["id"]}]})
        )
        t0 = loop.time()
        while seconds is None or loop.time() - t0 < seconds:
            left = 60.0 if seconds is None else seconds - (loop.time() - t0)
            try:
                msg = await asyncio.wait_for(ws.recv(), max(left, 0.01))
            except TimeoutError:
                break
            except ConnectionClosed:
                closed = True
                break
            if isinstance(msg, bytes) and msg[0] == 1:
                sid, ts = struct.unpack_from("<IQ", msg, 1)
                assert sid == sub
                frames.append((ts, msg[13:]))
            elif isinstance(msg, str):
                op = json.loads(msg)
                if op["op"] == "advertise":
                    channels.update({ch["topic"]: ch for ch in op["channels"]})
    return frames, channels, closed


def _decoder(channel: dict):
    from mcap.records import Schema
    from mcap_ros2.decoder import DecoderFactory

    assert channel["encoding"] == "cdr" and channel["schemaEncoding"] == "ros2msg"
    schema = Schema(
        id=1, name=channel["schemaName"], encoding="ros2msg", data=channel["schema"].encode()
    )
    return DecoderFactory().decoder_for("cdr", schema)


def test_live_run_serves_the_log_topics_and_stops_at_the_end(live):
    from mcap.reader import make_reader

    run = live("--realtime", "20")
    url = run.wait_live()
    assert url == f"ws://127.0.0.1:{run.port}"
    frames, channels, closed = asyncio.run(_client(url, None))
    assert closed, "the server did not close the connection at the end of the run"
    assert run.proc.wait(timeout=30) == 0, "".join(run.stderr)

    # the same topics and schemas as the log
    (log,) = run.logs.glob("*.mcap")
    with open(log, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        logged = {
            msg.log_time: msg.data for _, _, msg in reader.iter_messages(topics=["/ownship/state"])
        }
    log_channels = {ch.topic: summary.schemas[ch.schema_id] for ch in summary.channels.values()}
    assert set(channels) == set(log_channels)
    for topic, ch in channels.items():
        assert ch["schemaName"] == log_channels[topic].name, topic
    assert channels["/ownship/state"]["schema"].encode() == log_channels["/ownship/state"].data

    # decoded with the advertised schema, the positions move; the bytes are the log's
    decode = _decoder(channels["/ownship/state"])
    states = [decode(payload) for _, payload in frames]
    assert len(states) > 1000
    xyz = np.array([[s.x, s.y, s.z] for s in states])
    t = np.array([s.t for s in states])
    assert np.all(np.diff(t) > 0)
    speed = np.linalg.norm(np.diff(xyz, axis=0), axis=1) / np.diff(t)
    np.testing.assert_allclose(speed, np.hypot(np.hypot(70, 130), 115), rtol=1e-3)
    for ts, payload in frames:
        assert logged[ts] == payload


def test_live_run_at_15x_delivers_frames_at_its_pace(live):
    run = live("--realtime", "15")
    url = run.wait_live()
    t0 = time.monotonic()
    frames, _, _ = asyncio.run(_client(url, 8.0))
    elapsed = time.monotonic() - t0
    run.proc.terminate()  # SIGTERM: the run stops at a step boundary, interrupted
    # (or it ended while the client closed its connection: the run takes 10 s)
    assert run.proc.wait(timeout=30) in (0, 130)
    assert elapsed < 12.0
    assert len(frames) >= 50, len(frames)
    # paced: about 15 x 100 steps a second, not the unpaced thousands
    t = np.array([ts for ts, _ in frames]) / 1e9
    assert t[-1] - t[0] < 15 * 8.5


def test_live_port_in_use_is_a_clear_input_error(tmp_path, plant_fmu2):
    env = dict(os.environ)
    env.pop("PYTHONWARNINGS", None)
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        proc = subprocess.run(
            [*RUN, "--live", str(port), "--log-dir", str(tmp_path / "logs")],
            cwd=ROOT,
            env=env,
            capture_output=True,
            text=True,
            timeout=120,
            stdin=subprocess.DEVNULL,
        )
    assert proc.returncode == 2, proc.stderr
    assert "Traceback" not in proc.stderr
    assert f"cosim: error: --live {port}" in proc.stderr
    assert "already in use" in proc.stderr
    assert not (tmp_path / "logs").exists() or not list((tmp_path / "logs").iterdir())


@pytest.mark.parametrize("port", ["70000", "-1", "http"])
def test_live_port_must_be_a_port(port, tmp_path):
    proc = subprocess.run(
        [*RUN, "--live", port],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=60,
        stdin=subprocess.DEVNULL,
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    assert "--live" in proc.stderr and "not a TCP port" in proc.stderr
