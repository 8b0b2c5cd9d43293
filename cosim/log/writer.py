"""The MCAP log of a run, written with foxglove-sdk, read back with ``mcap``.

One file a run; message log time is simulated time in nanoseconds. The per-step topics
are fixed-layout CDR messages with ros2msg schemas (:mod:`cosim.log.layouts`), ``/guidance`` is
JSON with a JSON Schema, ``/scene`` is Foxglove's own SceneUpdate:

``/ownship/state``   every step: t, x, y, z [m], vx, vy, vz [m/s], psi, theta, phi [rad], V_H
``/control``         every step: phi_com, phi, theta_com, theta [rad] (commanded vs achieved)
``/guidance``        each guidance update: mode, status, desired direction, heading and
                     flight-path commands, conflicting and known targets, predicted entries
``/targets/<name>``  every step: true position and velocity, whether guidance knows it,
                     conflict data (A, B, C, upcoming, conflict, t_entry_s, t_exit_s) of the
                     current own velocity against the true ellipsoid, signed miss distance
``/timing``          every step: wall-clock microseconds of each phase of the step
``/scene``           foxglove.SceneUpdate: the ellipsoids, the UAV and its trail (3D panel)

It is a batch observer: the master hands it its `Trace` of recent steps (500 at a time),
whose rows are computed and written together (the conflict data and miss distances
vectorised); the writer is flushed every ``flush_every`` steps so a killed run leaves
every finished chunk readable.
Attachments: ``scenario.yaml``, ``gains.yaml``, ``provenance.json``, and at the end
``summary.json``; metadata records ``provenance`` and ``run`` (status, error, summary).
"""

from __future__ import annotations

import datetime as _dt
import json
import math
import pathlib
import platform
import time
from importlib import metadata as _md

import numpy as np
import yaml

import guidance
from cosim.errors import InputError
from cosim.log.layouts import (
    CONTROL,
    CONTROL_TOPIC,
    GUIDANCE_SCHEMA,
    GUIDANCE_TOPIC,
    OWN,
    OWN_TOPIC,
    SCENE_TOPIC,
    TARGET,
    TARGET_PREFIX,
    TIMING,
    TIMING_TOPIC,
    CdrLayout,
)
from cosim.observers import PHASES, GuidanceEvent, RunContext, Trace
from cosim.verify import VERIFY_SCHEMA, VERIFY_TOPIC, verify_message

__all__ = ["McapObserver", "new_log_path", "versions"]


def versions() -> dict[str, str]:
    """Versions of the packages a run depends on."""
    out = {"python": platform.python_version()}
    for pkg in ("uav-cosim", "fmpy", "numpy", "scipy", "control", "foxglove-sdk", "mcap"):
        try:
            out[pkg] = _md.version(pkg)
        except _md.PackageNotFoundError:
            out[pkg] = "not installed"
    return out


def new_log_path(log_dir: str | pathlib.Path, scenario: str) -> pathlib.Path:
    """A fresh file name ``<scenario>-<UTC time>.mcap`` that does not exist yet.

    Nothing is created here: the observer creates the folder and the file when the run
    starts, so a run refused before its first step leaves nothing behind.
    """
    log_dir = pathlib.Path(log_dir)
    stamp = _dt.datetime.now(_dt.UTC).strftime("%Y%m%dT%H%M%SZ")
    base = f"{scenario}-{stamp}"
    path = log_dir / f"{base}.mcap"
    i = 1
    while path.exists():
        i += 1
        path = log_dir / f"{base}-{i}.mcap"
    return path


class McapObserver:
    """Writes the run to an MCAP file; see the module docstring for the topics."""

    def __init__(self, path: str | pathlib.Path, *, summary=None, flush_every: int = 1000) -> None:
        self.path = pathlib.Path(path)
        self.summary = summary
        self.flush_every = flush_every
        self.writer = None

    # -- start ---------------------------------------------------------------------

    def simulation_initialized(self, ctx: RunContext) -> None:
        import foxglove
        from foxglove.channels import SceneUpdateChannel

        scn = ctx.scenario
        self.ctx = ctx
        self.names = ctx.target_names
        self.context = foxglove.Context()
        # Exclusive create: never overwrite an existing log.
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._file = open(self.path, "xb")
        except OSError as exc:
            raise InputError(f"{self.path}: cannot create the log file ({exc})") from None
        self.writer = foxglove.open_mcap(self._file, context=self.context)
        ctx_ = self.context

        def channel(topic: str, layout: CdrLayout):
            schema = foxglove.Schema(name=layout.name, encoding="ros2msg", data=layout.schema)
            return foxglove.Channel(topic, schema=schema, message_encoding="cdr", context=ctx_).base

        self.ch_own = channel(OWN_TOPIC, OWN)
        self.ch_ctl = channel(CONTROL_TOPIC, CONTROL)
        self.ch_tm = channel(TIMING_TOPIC, TIMING)
        self.ch_tg = [channel(TARGET_PREFIX + name, TARGET) for name in self.names]
        self.ch_gd = foxglove.Channel(GUIDANCE_TOPIC, schema=GUIDANCE_SCHEMA, context=ctx_).base
        self.ch_scene = SceneUpdateChannel(SCENE_TOPIC, context=ctx_)
        self.ch_vf = None  # /guidance/verify: only when the look-ahead is on (cosim.verify)
        if ctx.verify != "off":
            self.ch_vf = foxglove.Channel(VERIFY_TOPIC, schema=VERIFY_SCHEMA, context=ctx_).base

        self.trail: list = []  # foxglove Point3 of the current trail segment
        self.trail_id = 0
        self.scene_every = scn.scene_every
        self.steps_since_flush = 0

        now_ns = time.time_ns()
        prov = {
            "scenario": scn.name,
            "scenario_file": str(scn.path) if scn.path else "",
            "seed": str(scn.seed),
            "started_utc": _dt.datetime.now(_dt.UTC).isoformat(),
            "margin": repr(ctx.margin),
            "verify": ctx.verify,
            **({"notes": " | ".join(ctx.notes)} if ctx.notes else {}),
            **{f"plant.{k}": v for k, v in ctx.provenance.items()},
            **{f"version.{k}": v for k, v in versions().items()},
        }
        self.writer.write_metadata("provenance", prov)
        self.writer.attach(
            log_time=0,
            create_time=now_ns,
            name="scenario.yaml",
            media_type="application/yaml",
            data=scn.source.encode(),
        )
        gains = getattr(ctx.gains, "to_dict", None)
        if gains is not None:
            self.writer.attach(
                log_time=0,
                create_time=now_ns,
                name="gains.yaml",
                media_type="application/yaml",
                data=yaml.safe_dump(gains(), sort_keys=False).encode(),
            )
        self.writer.attach(
            log_time=0,
            create_time=now_ns,
            name="provenance.json",
            media_type="application/json",
            data=json.dumps(prov, indent=2).encode(),
        )
        self._scene_static()

    # -- per step ------------------------------------------------------------------

    def steps_complete(self, trace: Trace) -> None:
        # In step order, as they happened: the guidance update and the scene of a step,
        # then the per-step topics of the whole batch.
        m, k0, every = trace.n, trace.k0, self.scene_every
        scenes = list(range(-k0 % every, m, every))
        if trace.final and (not scenes or scenes[-1] != m - 1):
            scenes.append(m - 1)
        events = iter(trace.guidance)
        ev = next(events, None)
        for row in scenes:
            while ev is not None and ev.k <= k0 + row:
                self._log_guidance(ev)
                ev = next(events, None)
            self._scene(float(trace.t[row]), trace.own[row], trace.targets[row])
        while ev is not None:
            self._log_guidance(ev)
            ev = next(events, None)
        self._drain(trace)
        self.steps_since_flush += m
        if self.steps_since_flush >= self.flush_every:
            self.steps_since_flush = 0
            self.writer.flush()

    def _log_guidance(self, ev: GuidanceEvent) -> None:
        dec = ev.decision
        d = ev.direction.tolist()
        names = self.names
        idx = [i for i, kn in enumerate(ev.known.tolist()) if kn]  # the targets it knew
        if dec is None:
            status, conflicting, entries = "blind" if names else "clear", [], {}
        else:
            status = dec.status
            conflicting = [names[idx[j]] for j in dec.conflicting]
            entries = {
                names[idx[j]]: (v if math.isfinite(v) else None)
                for j, v in enumerate(np.asarray(dec.t_entry_s, dtype=float).tolist())
            }
        msg = {
            "mode": self.ctx.scenario.guidance_mode,
            "status": status,
            "direction": d,
            "heading_cmd_rad": math.atan2(d[1], d[0]),
            "flight_path_cmd_rad": math.asin(max(-1.0, min(1.0, d[2]))),
            "conflicting": conflicting,
            "known": [names[i] for i in idx],
            "t_entry_s": entries,
            "cause": ev.cause,
            "reason": "" if dec is None else dec.reason,
        }
        self.ch_gd.log(json.dumps(msg).encode(), _ns(ev.t))
        if ev.verify is not None and self.ch_vf is not None:
            self.ch_vf.log(verify_message(ev.verify, names), _ns(ev.t))

    def _drain(self, trace: Trace) -> None:
        m = trace.n
        t = trace.t[:m]
        own = trace.own[:m]
        times = np.rint(t * 1e9).astype(np.int64).tolist()  # = _ns of each, vectorised
        rows = OWN.empty(m)
        rows["t"] = t
        for j, f in enumerate(OWN.floats[1:]):
            rows[f] = own[:, j]
        _log_rows(self.ch_own.log, rows, times)
        rows = CONTROL.empty(m)
        cmd = trace.cmd[:m]  # commanded; achieved from the own state
        for f, col in zip(
            CONTROL.floats, (cmd[:, 0], own[:, 8], cmd[:, 1], own[:, 7]), strict=True
        ):
            rows[f] = col
        _log_rows(self.ch_ctl.log, rows, times)
        tm = trace.timing_ns[:m] / 1000.0
        rows = TIMING.empty(m)
        for j, p in enumerate(PHASES):
            rows[f"{p}_us"] = tm[:, j]
        rows["total_us"] = tm.sum(axis=1)
        rows["late_us"] = trace.late_us[:m]
        _log_rows(self.ch_tm.log, rows, times)
        if not self.ch_tg:
            return
        # every target's conflict data and miss distance in one vectorised call each
        # (each row is computed on its own: the same values as one target at a time)
        tg = trace.targets[:m]  # (m, N, 6)
        axes = self.ctx.semi_axes  # (N, 3)
        r = own[:, None, :3] - tg[:, :, :3]
        v = own[:, None, 3:6] - tg[:, :, 3:]
        shape = r.shape[:2]
        cd = guidance.conflicts(
            r.reshape(-1, 3), v.reshape(-1, 3), np.broadcast_to(axes, r.shape).reshape(-1, 3)
        )
        cols = {f: getattr(cd, f).reshape(shape) for f in _CONFLICT_FIELDS}
        miss = guidance.miss_distance(own[:, None, :3], tg[:, :, :3], axes)  # (m, N)
        for i, ch in enumerate(self.ch_tg):
            rows = TARGET.empty(m)
            for j, f in enumerate(("x", "y", "z", "vx", "vy", "vz")):
                rows[f] = tg[:, i, j]
            for f, name in _CONFLICT_FIELDS.items():
                rows[name] = cols[f][:, i]
            rows["miss_distance_m"] = miss[:, i]
            rows["known"] = trace.known[:m, i]
            _log_rows(ch.log, rows, times)

    # -- the 3D scene ------------------------------------------------------------------

    def _scene_static(self) -> None:
        fg = self._fg = __import__("foxglove.messages", fromlist=["x"])
        # the parts every scene repeats, built once
        self._sizes = [
            fg.Vector3(x=2 * float(a[0]), y=2 * float(a[1]), z=2 * float(a[2]))
            for a in self.ctx.semi_axes
        ]
        self._level = fg.Quaternion(w=1.0)
        self._red = fg.Color(r=0.9, g=0.3, b=0.2, a=0.35)
        self._blue = fg.Color(r=0.1, g=0.5, b=1.0, a=1.0)
        scn = self.ctx.scenario
        zero = fg.Timestamp(0, 0)
        ents = [self._ellipsoid(i, tgt.position, zero) for i, tgt in enumerate(scn.targets)]
        self.ch_scene.log(fg.SceneUpdate(entities=ents), log_time=_ns(scn.start_s))

    def _ellipsoid(self, i: int, position: np.ndarray, ts) -> object:
        fg = self._fg
        x, y, z = np.asarray(position, dtype=float)[:3].tolist()
        return fg.SceneEntity(
            timestamp=ts,
            frame_id="world",
            id=f"ellipsoid/{self.names[i]}",
            spheres=[
                fg.SpherePrimitive(
                    pose=fg.Pose(position=fg.Vector3(x=x, y=y, z=z), orientation=self._level),
                    size=self._sizes[i],
                    color=self._red,
                )
            ],
        )

    def _scene(self, t: float, own: np.ndarray, targets: np.ndarray) -> None:
        fg = self._fg
        x, y, z, _, _, _, psi, theta = own[:8].tolist()
        self.trail.append(fg.Point3(x=x, y=y, z=z))
        ts = fg.Timestamp(*divmod(_ns(t), 1_000_000_000))
        ents = [self._ellipsoid(i, targets[i], ts) for i in range(len(self.names))]
        # Arrow along +x rotated by yaw psi then pitch -theta (z up, theta climb positive).
        cy, sy = math.cos(psi / 2), math.sin(psi / 2)
        cp, sp = math.cos(-theta / 2), math.sin(-theta / 2)
        quat = fg.Quaternion(x=-sy * sp, y=cy * sp, z=sy * cp, w=cy * cp)
        ents.append(
            fg.SceneEntity(
                timestamp=ts,
                frame_id="world",
                id="uav",
                arrows=[
                    fg.ArrowPrimitive(
                        pose=fg.Pose(position=fg.Vector3(x=x, y=y, z=z), orientation=quat),
                        shaft_length=300.0,
                        shaft_diameter=60.0,
                        head_length=150.0,
                        head_diameter=150.0,
                        color=self._blue,
                    )
                ],
            )
        )
        if len(self.trail) >= 2:
            ents.append(
                fg.SceneEntity(
                    timestamp=ts,
                    frame_id="world",
                    id=f"trail/{self.trail_id}",
                    lines=[
                        fg.LinePrimitive(
                            points=self.trail,
                            thickness=3.0,
                            scale_invariant=True,
                            color=self._blue,
                        )
                    ],
                )
            )
            if len(self.trail) >= 50:  # start a new persistent segment
                self.trail_id += 1
                self.trail = self.trail[-1:]
        self.ch_scene.log(fg.SceneUpdate(entities=ents), log_time=_ns(t))

    # -- end ---------------------------------------------------------------------------

    def simulation_finished(self, status: str, error: str | None) -> None:
        if self.writer is None:
            return
        try:
            run = {"status": status, "error": error or ""}
            result = getattr(self.summary, "result", None)
            now_ns = time.time_ns()
            if result is not None:
                text = result.to_json()
                run["summary"] = text
                self.writer.attach(
                    log_time=now_ns,
                    create_time=now_ns,
                    name="summary.json",
                    media_type="application/json",
                    data=text.encode(),
                )
            self.writer.write_metadata("run", run)
        finally:
            self.writer.close()
            self._file.close()
            self.writer = None


# ConflictArrays fields -> /targets/<name> fields
_CONFLICT_FIELDS = {
    "A": "A",
    "B": "B",
    "C": "C",
    "t_entry": "t_entry_s",
    "t_exit": "t_exit_s",
    "upcoming": "upcoming",
    "conflict": "conflict",
}


def _ns(t: float) -> int:
    return round(t * 1e9)


def _log_rows(log, rows: np.ndarray, times: list[int]) -> None:
    """Log each row of a CDR batch as one message at its time."""
    raw = rows.tobytes()
    size = rows.itemsize
    for j, ns in enumerate(times):
        log(raw[j * size : (j + 1) * size], ns)
