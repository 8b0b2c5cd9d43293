"""Studies on a real Dask cluster: a ``dask scheduler`` and ``dask worker`` processes.

Not a LocalCluster: the scheduler and each worker are separate processes started here
(each in its own process group, on loopback, killed with their groups however a test
ends), and the study runs as ``cosim encounters --scheduler ADDRESS`` in another. One
worker is killed with SIGKILL mid-study, or the whole cluster is stopped and the study
continued with ``--resume`` on a new one: every encounter must be in the table exactly
once, with the results of a LocalCluster run of the same seed, and a killed worker may
cost at most the encounter it was running (one case per task here, ``--batch 1``; the
per-case MCAP logs count the runs). A scheduler that is not one, and a cluster left
without workers, are refused or stopped with one message.

Encounters are short (30 s at 50 ms steps) so the module takes about a minute on a quiet
machine; every wait is generous for a loaded one.
"""

from __future__ import annotations

import contextlib
import csv
import json
import os
import pathlib
import resource
import signal
import socket
import subprocess
import sys
import threading
import time

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
DASK = pathlib.Path(sys.executable).with_name("dask")
N = 16
STUDY = [
    "encounters",
    "--kind",
    "mixed",
    "--n",
    str(N),
    "--seed",
    "5",
    "--duration",
    "30",
    "--step",
    "0.05",
    "--no-plots",
    "--no-progress",
]
START_TIMEOUT_S = 180.0  # a scheduler or worker that has not started by then: the test fails
RUN_TIMEOUT_S = 600.0
VOLATILE = ("wall_time_s", "log")  # columns that differ between two runs of one case

pytestmark = pytest.mark.skipif(not DASK.exists(), reason="the dask command is not installed")


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT), env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    env.pop("PYTHONWARNINGS", None)
    return env


def _spawn(
    argv: list[str], log: pathlib.Path, cwd: pathlib.Path, max_file_bytes: int | None = None
) -> subprocess.Popen:
    """A process in its own session (its own process group), output to ``log``; with
    ``max_file_bytes`` no file it writes may grow beyond that (a disk that is full)."""

    def limit():
        if max_file_bytes is not None:  # writes past it fail with EFBIG (SIGXFSZ ignored)
            resource.setrlimit(resource.RLIMIT_FSIZE, (max_file_bytes, max_file_bytes))

    with open(log, "wb") as out:
        return subprocess.Popen(
            [str(a) for a in argv],
            cwd=cwd,
            env=_env(),
            stdin=subprocess.DEVNULL,
            stdout=out,
            stderr=subprocess.STDOUT,
            start_new_session=True,
            preexec_fn=limit,
        )


def _kill(proc: subprocess.Popen) -> None:
    """SIGKILL ``proc``'s process group and reap it (nothing of it is left)."""
    with contextlib.suppress(ProcessLookupError, PermissionError):
        os.killpg(proc.pid, signal.SIGKILL)
    with contextlib.suppress(subprocess.TimeoutExpired):
        proc.wait(timeout=30)


class Cluster:
    """``dask scheduler`` and ``n_workers`` ``dask worker`` processes (no nanny: a killed
    worker stays dead), one thread each, on 127.0.0.1, in ``folder``."""

    def __init__(self, folder: pathlib.Path, n_workers: int = 2) -> None:
        self.folder = folder
        folder.mkdir(parents=True, exist_ok=True)
        self.file = folder / "scheduler.json"
        self.scheduler: subprocess.Popen | None = None
        self.workers: list[subprocess.Popen] = []
        self.n_workers = n_workers
        self.address = ""

    def start(self) -> Cluster:
        argv = [DASK, "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                "--scheduler-file", self.file]  # fmt: skip
        self.scheduler = _spawn(argv, self.folder / "scheduler.log", self.folder)
        self._wait(lambda: self.file.is_file() and self.file.stat().st_size > 0, "scheduler file")
        self.address = json.loads(self.file.read_text())["address"]
        for i in range(self.n_workers):
            argv = [DASK, "worker", "--scheduler-file", self.file, "--nthreads", "1",
                    "--no-nanny", "--no-dashboard", "--name", f"w{i}", "--host", "127.0.0.1",
                    "--local-directory", self.folder / f"w{i}"]  # fmt: skip
            self.workers.append(_spawn(argv, self.folder / f"worker{i}.log", self.folder))
        self._wait(lambda: self.n_registered() == self.n_workers, "workers")
        return self

    def n_registered(self) -> int:
        """Workers the scheduler has (-1 if it does not answer within 5 s)."""
        import asyncio

        from distributed.comm import connect

        async def identity():
            comm = await connect(self.address, timeout=5)
            try:
                await comm.write({"op": "identity", "reply": True})
                return await comm.read()
            finally:
                comm.abort()

        try:
            return int(asyncio.run(asyncio.wait_for(identity(), 5))["n_workers"])
        except Exception:
            return -1

    def _wait(self, ready, what: str) -> None:
        deadline = time.monotonic() + START_TIMEOUT_S
        while not ready():
            for p in [self.scheduler, *self.workers]:
                if p is not None and p.poll() is not None:
                    raise AssertionError(f"a cluster process died starting: {self.logs()}")
            if time.monotonic() > deadline:
                raise AssertionError(f"the {what} did not start in {START_TIMEOUT_S} s")
            time.sleep(0.2)

    def kill_worker(self, i: int) -> None:
        _kill(self.workers[i])

    def stop(self) -> None:
        for p in [*self.workers, self.scheduler]:
            if p is not None:
                _kill(p)

    def logs(self) -> str:
        return "\n".join(
            f"--- {p.name}\n{p.read_text(errors='replace')[-3000:]}"
            for p in sorted(self.folder.glob("*.log"))
        )


@pytest.fixture
def cluster_factory(tmp_path):
    """``cluster_factory(name, n_workers=2) -> Cluster`` started; all stopped at the end."""
    made: list[Cluster] = []

    def make(name: str = "cluster", n_workers: int = 2) -> Cluster:
        c = Cluster(tmp_path / name, n_workers)
        made.append(c)
        return c.start()

    yield make
    for c in made:
        c.stop()


class Study:
    """``cosim ARGV`` as a process in its own group; killed at the end if still running."""

    def __init__(self, argv: list, cwd: pathlib.Path, max_file_bytes: int | None = None) -> None:
        self.log = cwd / f"study-{time.monotonic_ns()}.log"
        argv = [sys.executable, "-m", "cosim.cli", *argv]
        self.proc = _spawn(argv, self.log, cwd, max_file_bytes)

    def wait(self, timeout: float = RUN_TIMEOUT_S) -> tuple[int, str]:
        try:
            code = self.proc.wait(timeout=timeout)
        finally:
            _kill(self.proc)
        return code, self.log.read_text(errors="replace")


@pytest.fixture
def study(tmp_path):
    made: list[Study] = []

    def start(argv: list, max_file_bytes: int | None = None) -> Study:
        s = Study(argv, tmp_path, max_file_bytes)
        made.append(s)
        return s

    yield start
    for s in made:
        _kill(s.proc)


def _rows(table: pathlib.Path) -> list[dict[str, str]]:
    if not table.exists():
        return []
    with open(table, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def _wait_rows(table: pathlib.Path, n: int, proc: subprocess.Popen) -> int:
    """Wait until the table has at least ``n`` rows (or the study ended); how many."""
    deadline = time.monotonic() + RUN_TIMEOUT_S
    while time.monotonic() < deadline:
        got = len(_rows(table))
        if got >= n or proc.poll() is not None:
            return got
        time.sleep(0.02)
    raise AssertionError(f"{table}: not {n} rows in {RUN_TIMEOUT_S} s")


@pytest.fixture(scope="module")
def reference(tmp_path_factory) -> dict[int, dict[str, str]]:
    """The study on a LocalCluster of two workers: rows by case."""
    folder = tmp_path_factory.mktemp("reference")
    table = folder / "ref.csv"
    proc = subprocess.run(
        [sys.executable, "-m", "cosim.cli", *STUDY, "--workers", "2", "--out", str(table)],
        cwd=folder,
        env=_env(),
        capture_output=True,
        text=True,
        timeout=RUN_TIMEOUT_S,
        stdin=subprocess.DEVNULL,
    )
    assert proc.returncode == 0, proc.stderr
    rows = _rows(table)
    assert sorted(int(r["case"]) for r in rows) == list(range(N))
    assert all(r["status"] == "ok" for r in rows), rows
    return {int(r["case"]): r for r in rows}


def _same_as_reference(table: pathlib.Path, reference) -> None:
    rows = _rows(table)
    cases = [int(r["case"]) for r in rows]
    assert sorted(cases) == list(range(N)), f"cases missing or twice: {sorted(cases)}"
    for r in rows:
        ref = reference[int(r["case"])]
        assert r["status"] == "ok", r
        diff = {k: (v, ref[k]) for k, v in r.items() if k not in VOLATILE and v != ref[k]}
        assert not diff, f"case {r['case']} differs from the LocalCluster run: {diff}"


def test_a_killed_worker_costs_only_its_encounter(cluster_factory, study, tmp_path, reference):
    cluster = cluster_factory()
    table = tmp_path / "killed.csv"
    logs = tmp_path / "mcap"
    run = study(
        [*STUDY, "--scheduler", cluster.address, "--batch", "1", "--out", table, "--mcap", logs]
    )
    seen = _wait_rows(table, 3, run.proc)
    assert seen < N - 2, "the study ended before a worker could be killed mid-study"
    cluster.kill_worker(0)
    code, out = run.wait()
    assert code == 0, out + cluster.logs()
    _same_as_reference(table, reference)
    # every case ran once, bar the one the killed worker was running (its log is cut):
    # the client fetches and releases each result the moment its task is done
    # (runner._Fetched), so no finished one is left on the worker to be lost with it
    runs = {i: sorted(logs.glob(f"*-case{i:05d}-*.mcap")) for i in range(N)}
    assert all(runs.values()), runs
    again = {i: len(p) - 1 for i, p in runs.items() if len(p) > 1}
    assert sum(again.values()) <= 1, f"a killed worker cost more than its one run: {again}"
    cut = [i for i, paths in runs.items() for p in paths if p.stat().st_size < 4096]
    assert len(cut) <= 1, f"more than one run was cut by the kill: {cut}"


def test_resume_after_the_whole_cluster_stopped(cluster_factory, study, tmp_path, reference):
    first = cluster_factory("first")
    table = tmp_path / "resumed.csv"
    run = study([*STUDY, "--scheduler", first.address, "--batch", "1", "--out", table])
    seen = _wait_rows(table, 3, run.proc)
    assert seen < N - 2, "the study ended before the cluster could be stopped"
    first.stop()
    code, out = run.wait()
    assert code == 1, out
    assert out.count("cosim: error:") == 1 and "lost" in out, out
    assert "Traceback" not in out, out
    partial = _rows(table)
    assert 3 <= len(partial) < N and all(r["status"] == "ok" for r in partial), partial
    second = cluster_factory("second")
    run = study([*STUDY, "--scheduler", second.address, "--out", table, "--resume"])
    code, out = run.wait()
    assert code == 0, out + second.logs()
    assert f"{len(partial)} already in the table" in out, out
    _same_as_reference(table, reference)


def test_a_cluster_without_workers_stops_after_the_timeout(cluster_factory, study, tmp_path):
    cluster = cluster_factory("lonely", n_workers=1)
    table = tmp_path / "lonely.csv"
    argv = [*STUDY, "--scheduler", cluster.address, "--batch", "1", "--out", table]
    run = study([*argv, "--worker-timeout", "3"])
    seen = _wait_rows(table, 1, run.proc)
    assert seen < N - 2, "the study ended before its worker could be killed"
    cluster.kill_worker(0)
    code, out = run.wait(timeout=180)  # it waited for ever
    assert code == 1, out
    assert out.count("cosim: error:") == 1 and "no Dask worker" in out, out
    rows = _rows(table)
    assert rows and len(rows) < N and all(r["status"] == "ok" for r in rows), rows


def test_a_full_disk_keeps_whole_rows_and_resume_completes(
    cluster_factory, study, tmp_path, reference
):
    """The table's disk fills mid-study (the client may write no file past 4 kB, which
    the kernel enforces as a disk would: a write stops short, then fails): one error,
    whole rows only, no temporary file left, and ``--resume`` completes the table."""
    cluster = cluster_factory("full")
    table = tmp_path / "full.csv"
    argv = [*STUDY, "--scheduler", cluster.address, "--batch", "1", "--out", table]
    code, out = study(argv, max_file_bytes=4000).wait()
    assert code == 1, out
    assert out.count("cosim: error:") == 1 and "cannot write the table" in out, out
    assert "Traceback" not in out and "internal error" not in out, out
    text = table.read_text(encoding="utf-8")
    assert text.endswith("\n"), "the last row was cut"
    lines = list(csv.reader(text.splitlines()))
    assert len(lines) >= 2 and {len(x) for x in lines} == {len(lines[0])}, lines
    kept = len(lines) - 1
    assert kept < N
    assert sorted(tmp_path.glob("*.sorting")) == [] and sorted(tmp_path.glob(".*")) == []
    code, out = study([*argv, "--resume"]).wait()
    assert code == 0, out
    assert f"{kept} already in the table" in out, out
    _same_as_reference(table, reference)


@contextlib.contextmanager
def _server(reply: bytes | None):
    """A TCP server on loopback that accepts and then says ``reply`` (or nothing)."""
    srv = socket.socket()
    srv.bind(("127.0.0.1", 0))
    srv.listen(8)
    conns: list[socket.socket] = []

    def serve():
        with contextlib.suppress(OSError):
            while True:
                c, _ = srv.accept()
                conns.append(c)
                if reply is not None:
                    with contextlib.suppress(OSError):
                        c.recv(1024)
                        c.sendall(reply)

    threading.Thread(target=serve, daemon=True).start()
    try:
        yield f"tcp://127.0.0.1:{srv.getsockname()[1]}"
    finally:
        srv.close()
        for c in conns:
            c.close()


def _closed_port() -> str:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return f"tcp://127.0.0.1:{s.getsockname()[1]}"


@pytest.mark.parametrize("server", ["silent", "http", "closed"])
def test_a_scheduler_that_is_not_dask_is_refused_and_nothing_written(
    server, tmp_path, cosim_process, clean_error
):
    table = tmp_path / "t.csv"
    reply = {"silent": None, "http": b"HTTP/1.1 400 Bad Request\r\n\r\n" * 20}.get(server)
    with contextlib.ExitStack() as stack:
        address = _closed_port() if server == "closed" else stack.enter_context(_server(reply))
        t0 = time.monotonic()
        proc = cosim_process([*STUDY, "--scheduler", address, "--out", table], tmp_path, 120)
        took = time.monotonic() - t0
    message = clean_error(proc.returncode, proc.stderr)
    assert "--scheduler" in message and address in message, message
    assert took < 60, f"it took {took:.0f} s to give up"
    assert list(tmp_path.iterdir()) == [], "a refused --scheduler left files behind"
