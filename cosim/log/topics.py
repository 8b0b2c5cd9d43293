"""The run's topics on one foxglove ``Context``: its channels and every message of a trace.

One :class:`RunTopics` makes the messages of a run and logs them to the channels of a
foxglove context; whatever sinks that context has receive them: the MCAP file
(:class:`cosim.log.writer.McapObserver`) or the WebSocket server of a live view
(:class:`cosim.log.live.LiveObserver`). The two share this code, so a live client sees
the same topics, schemas and bytes as the log.

``/ownship/state``   every step: t, x, y, z [m], vx, vy, vz [m/s], psi, theta, phi [rad],
                     v_h [m/s]
``/control``         every step: phi_com, phi, theta_com, theta [rad] (commanded vs achieved)
``/guidance``        each guidance update: mode, status, desired direction, heading and
                     flight-path commands, conflicting and known targets, predicted entries
``/daa/<name>``      at 1 Hz (cosim.daa.DAA_RATE_HZ: the steps at whole seconds and the
                     last), written when the run ends: DO-365 well clear lost, NMAC,
                     alert level 0-3, time to loss, separations, projected HMD/VMD, TCPA
                     (:mod:`cosim.daa`)
``/bands``           at the alerting samples (1 Hz), JSON: the known targets, and where one
                     of them is at alert level 1 or above (``computed``) the
                     horizontal-direction and vertical-speed bands against them
                     (:func:`cosim.daa.bands_messages`); in a log written when the run
                     ends, in a live view as the run goes
``/targets/<name>``  every step: true position and velocity, whether guidance knows it,
                     conflict data (a_vv, b_rv, c_rr, upcoming, conflict, t_entry_s,
                     t_exit_s) of the current own velocity against the true ellipsoid,
                     signed miss distance
``/guidance/verify`` each plant-verified look-ahead (``guidance.verify`` on; not logged
                     when off): why, every try, the choice, its predicted track
``/estimates/<name>`` each guidance update, only with a link that has report errors or
                     an estimator: what guidance knew of the target (estimate, covariance,
                     turn rate) and the region it avoided (inflated by the uncertainty)
``/timing``          every step: wall-clock microseconds of each phase of the step
``/scene``           foxglove.SceneUpdate at ``log.scene_rate_hz`` (:mod:`cosim.log.scene`)
``/tf``              foxglove.FrameTransforms with each scene: world -> uav, world -> <target>

What a step of the log costs (issue 17; ``benchmarks/log_write.py`` measures the writer
alone). Every message is one call to foxglove-sdk (it has no call for many), so the
Python around those calls is kept to the least: the per-step topics of a batch are numpy
structured arrays turned into their messages' bytes in one call each (:func:`_log_rows`),
their conflict data and miss distances computed for the whole batch at once; ``/scene``
and ``/tf`` are encoded to protobuf bytes by :meth:`SceneBuilder.encode` instead of being
built as SDK objects, and logged on plain channels with the SDK's schemas. What is left
is the SDK's own per-message work (and the chunk compression it does as messages come,
:func:`cosim.log.writer.write_options`), the miss distances' iterations, and /guidance's
JSON (its floats' ``repr`` mostly).
"""

from __future__ import annotations

import json
import math

import numpy as np
import orjson

import guidance
from cosim.daa import DAA_LOOK_AHEAD_S, bands_messages, daa_batch, sample_rows
from cosim.log.layouts import (
    BANDS_SCHEMA,
    BANDS_TOPIC,
    CONTROL,
    CONTROL_TOPIC,
    DAA,
    DAA_PREFIX,
    ESTIMATE,
    ESTIMATE_PREFIX,
    GUIDANCE_TOPIC,
    OWN,
    OWN_TOPIC,
    SCENE_TOPIC,
    TARGET,
    TARGET_PREFIX,
    TF_TOPIC,
    TIMING,
    TIMING_TOPIC,
    VERIFY_SCHEMA,
    VERIFY_TOPIC,
    CdrLayout,
    guidance_schema,
)
from cosim.log.scene import SceneBuilder
from cosim.lookahead.verify import GUARD_M, VerifyReport
from cosim.observers import PHASES, GuidanceEvent, RunContext, Trace
from guidance import daa as wc

__all__ = ["CONFLICT_FIELDS", "RunTopics", "estimate_rows", "guidance_message", "verify_message"]

# guidance.ConflictArrays fields -> /targets/<name> fields
CONFLICT_FIELDS = {
    "A": "a_vv",
    "B": "b_rv",
    "C": "c_rr",
    "t_entry": "t_entry_s",
    "t_exit": "t_exit_s",
    "upcoming": "upcoming",
    "conflict": "conflict",
}


def guidance_message(
    ev: GuidanceEvent, names: tuple[str, ...], mode: str
) -> tuple[dict, list[int]]:
    """The /guidance message of a guidance event, and the indices of its conflicting targets."""
    dec = ev.decision
    d = ev.direction.tolist()
    idx = [i for i, kn in enumerate(ev.known.tolist()) if kn]  # the targets it knew
    if dec is None:
        status, conflicting, entries = "blind" if names else "clear", [], {}
    else:
        status = dec.status
        conflicting = [idx[j] for j in dec.conflicting]
        entries = {  # a target with no predicted entry is left out (one JSON type a field)
            names[idx[j]]: v
            for j, v in enumerate(np.asarray(dec.t_entry_s, dtype=float).tolist())
            if math.isfinite(v)
        }
    msg = {
        "mode": mode,
        "status": status,
        "direction": d,
        "heading_cmd_rad": math.atan2(d[1], d[0]),
        "flight_path_cmd_rad": math.asin(max(-1.0, min(1.0, d[2]))),
        "conflicting": [names[i] for i in conflicting],
        "known": [names[i] for i in idx],
        "t_entry_s": entries,
        "cause": ev.cause,
        "reason": "" if dec is None else dec.reason,
    }
    return msg, conflicting


class RunTopics:
    """The channels of a run on ``context``, and the messages of each trace logged to them."""

    def __init__(self, ctx: RunContext, context, bands_at_end: bool = False) -> None:
        import foxglove
        import foxglove.messages as fg

        self.ctx = ctx
        self.names = ctx.target_names
        self.mode = ctx.scenario.guidance_mode
        self.scene_every = ctx.scenario.scene_every

        def channel(topic: str, layout: CdrLayout):
            schema = foxglove.Schema(name=layout.name, encoding="ros2msg", data=layout.schema)
            return foxglove.Channel(
                topic, schema=schema, message_encoding="cdr", context=context
            ).base

        self.ch_own = channel(OWN_TOPIC, OWN)
        self.ch_ctl = channel(CONTROL_TOPIC, CONTROL)
        self.ch_tm = channel(TIMING_TOPIC, TIMING)
        self.ch_tg = [channel(TARGET_PREFIX + name, TARGET) for name in self.names]
        self.ch_daa = [channel(DAA_PREFIX + name, DAA) for name in self.names]
        self.t0 = ctx.scenario.start_s
        self.daa_t: list[np.ndarray] = []  # the DO-365 samples, until finish()
        self.daa_own: list[np.ndarray] = []
        self.daa_tg: list[np.ndarray] = []
        # the alert levels as the run goes, at the same samples (for /scene and /bands)
        self.alert = np.zeros(len(self.names), dtype=np.int64)  # at the latest sample
        self.ch_bands = None
        # /bands: at the end of the run for a log (all its samples' bands at once, about a
        # fifth of the cost of one sample at a time), as the run goes for a live view
        self.bands_at_end = bands_at_end
        self.bands_known: list[np.ndarray] = []
        self.bands_levels: list[np.ndarray] = []
        if self.names:
            self.ch_bands = foxglove.Channel(BANDS_TOPIC, schema=BANDS_SCHEMA, context=context).base
        # no /guidance when the controller has no guidance outputs (the provenance says why)
        self.ch_gd = None
        if ctx.guidance_note is None:
            self.ch_gd = foxglove.Channel(
                GUIDANCE_TOPIC, schema=guidance_schema(self.names), context=context
            ).base
        self.ch_es = []  # /estimates/<name>: only with an uncertain link (cosim.surveillance)
        scn = ctx.scenario
        if self.names and (scn.noisy_link or scn.estimator != "off"):
            self.ch_es = [channel(ESTIMATE_PREFIX + name, ESTIMATE) for name in self.names]
        # /guidance/verify: only when the look-ahead is on (cosim.lookahead.verify)
        self.ch_vf = None
        if ctx.verify != "off":
            self.ch_vf = foxglove.Channel(VERIFY_TOPIC, schema=VERIFY_SCHEMA, context=context).base

        # /scene and /tf: the SDK's own SceneUpdate and FrameTransforms channels would take
        # SDK objects; these plain channels with the same schemas take the same messages
        # already encoded (SceneBuilder.encode, the fast path), so the channel records and
        # the message bytes are what SceneUpdateChannel and FrameTransformsChannel write.
        def protobuf_channel(topic: str, message) -> object:
            schema = message.get_schema()
            return foxglove.Channel(
                topic, schema=schema, message_encoding="protobuf", context=context
            ).base

        self.ch_scene = protobuf_channel(SCENE_TOPIC, fg.SceneUpdate)
        self.ch_tf = protobuf_channel(TF_TOPIC, fg.FrameTransforms)
        self.scene = SceneBuilder(ctx)
        scn = ctx.scenario
        self.conflicting = np.zeros(len(self.names), bool)  # as of the latest decision
        self.conflicting_idx: list[int] = []  # the same, as target indices
        self.picture = None  # what guidance knew at its latest decision (uncertain link)
        self.direction = scn.velocity / scn.speed
        self.last_t = scn.start_s  # simulated time of the last step logged [s]

    def log(self, trace: Trace) -> None:
        """Log every step of ``trace``: in step order, as they happened, the guidance
        update and the scene of a step, then the per-step topics of the whole batch."""
        m, k0, every = trace.n, trace.k0, self.scene_every
        if m == 0:
            return
        scenes = list(range(-k0 % every, m, every))
        if trace.final and (not scenes or scenes[-1] != m - 1):
            scenes.append(m - 1)
        events = iter(trace.guidance)
        ev = next(events, None)
        # the DO-365 samples (cosim.daa): kept, evaluated once when the run ends (finish)
        rows = sample_rows(trace.t[:m], self.t0, final=trace.final)
        levels = None
        if rows.size and self.names:
            self.daa_t.append(trace.t[rows].copy())
            self.daa_own.append(trace.own[rows, :6].copy())
            self.daa_tg.append(trace.targets[rows].copy())
            levels = self._alert_levels(trace, rows)
        done = 0  # samples whose level the scenes have taken
        for row in scenes:
            while levels is not None and done < rows.size and rows[done] <= row:
                self.alert = levels[done]
                done += 1
            while ev is not None and ev.k <= k0 + row:
                self._log_guidance(ev)
                ev = next(events, None)
            t = float(trace.t[row])
            scene, tf = self.scene.encode(
                t,
                trace.own[row],
                trace.targets[row],
                trace.known[row],
                self.conflicting,
                self.direction,
                alert=self.alert if self.names else None,
                estimate=self.picture,
            )
            ns = _ns(t)
            self.ch_scene.log(scene, ns)
            self.ch_tf.log(tf, ns)
        while ev is not None:
            self._log_guidance(ev)
            ev = next(events, None)
        if levels is not None:
            self.alert = levels[-1]
        self._drain(trace)
        self.last_t = float(trace.t[m - 1])

    def _alert_levels(self, trace: Trace, rows: np.ndarray) -> np.ndarray:
        """The alert levels (len(rows), N) at the batch's alerting samples, carried on from
        the previous batch's (the same as the /daa topics' at the end); their /bands are
        logged now, or kept for the end of the run (``bands_at_end``)."""
        own = trace.own[rows, :6]
        tg = trace.targets[rows]
        s = own[:, None, :3] - tg[:, :, :3]
        v = own[:, None, 3:6] - tg[:, :, 3:6]
        levels = wc.alert_levels(
            trace.t[rows], s, v, look_ahead_s=DAA_LOOK_AHEAD_S, previous=self.alert
        )
        if self.ch_bands is not None:
            known = trace.known[rows]
            if self.bands_at_end:
                self.bands_known.append(known.copy())
                self.bands_levels.append(levels)
            else:
                self._log_bands(trace.t[rows], own, tg, known, levels)
        return levels

    def _log_bands(self, t, own, tg, known, levels) -> None:
        """Log the /bands of alerting samples at ``t`` (S,): own (S, 6), targets (S, N, 6),
        which are known and their alert levels (S, N). The bands, where a known target is
        at level 1 or above, are computed for all the samples that know the same targets
        at once (`cosim.daa.bands_messages`)."""
        scn = self.ctx.scenario
        near = ((levels >= 1) & known).any(axis=1)
        bands: dict[int, dict] = {}
        patterns = known[near]
        for kn in np.unique(patterns, axis=0) if patterns.size else ():
            idx = np.flatnonzero(near & (known == kn).all(axis=1))
            msgs = bands_messages(
                own[idx],
                tg[idx][:, kn],
                levels[idx][:, kn],
                scn.bank_limit_rad,
                scn.pitch_limit_rad,
            )
            bands.update(zip(idx.tolist(), msgs, strict=True))
        for j, (kn, ts) in enumerate(zip(known.tolist(), t.tolist(), strict=True)):
            msg = {
                "targets": [n for n, k in zip(self.names, kn, strict=True) if k],
                "computed": j in bands,
            }
            msg.update(bands.get(j, {}))  # the bands' cost only while a target alerts
            self.ch_bands.log(orjson.dumps(msg), _ns(ts))

    def _log_guidance(self, ev: GuidanceEvent) -> None:
        msg, conflicting = guidance_message(ev, self.names, self.mode)
        if conflicting != self.conflicting_idx:  # most decisions keep the set
            self.conflicting_idx = conflicting
            self.conflicting[:] = False
            self.conflicting[conflicting] = True
        self.direction = ev.direction.copy()
        if ev.picture is not None:
            self.picture = ev.picture
        ns = _ns(ev.t)
        if self.ch_gd is not None:
            # orjson: 0.3 us a message against json's 5 (the same JSON, compact)
            self.ch_gd.log(orjson.dumps(msg), ns)
        if ev.verify is not None and self.ch_vf is not None:
            self.ch_vf.log(verify_message(ev.verify, self.names), ns)
        if ev.picture is not None and self.ch_es:
            for ch, row in zip(self.ch_es, estimate_rows(ev.picture), strict=True):
                ch.log(row, ns)

    def finish(self) -> None:
        """Log the /daa topics: the run's DO-365 samples evaluated at once (cosim.daa), and
        the /bands kept for the end (``bands_at_end``)."""
        if not self.daa_t:
            return
        t = np.concatenate(self.daa_t)
        own, tg = np.concatenate(self.daa_own), np.concatenate(self.daa_tg)
        b = daa_batch(t, own, tg)
        if self.bands_known:
            known, levels = np.concatenate(self.bands_known), np.concatenate(self.bands_levels)
            self._log_bands(t, own, tg, known, levels)
        self.daa_t, self.daa_own, self.daa_tg = [], [], []
        self.bands_known, self.bands_levels = [], []
        times = np.rint(t * 1e9).astype(np.int64).tolist()
        for i, ch in enumerate(self.ch_daa):
            rows = DAA.empty(len(t))
            rows["alert_level"] = b.alert_level[:, i]
            for f in ("time_to_loss_s", "h_sep_m", "v_sep_m", "hmd_m", "vmd_m", "tcpa_s"):
                rows[f] = getattr(b, f)[:, i]
            rows["well_clear_lost"] = b.well_clear_lost[:, i]
            rows["nmac"] = b.nmac[:, i]
            _log_rows(ch.log, rows, times)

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
        targets = self.ctx.scenario.targets
        rot = trace.rotations(targets)
        cd = guidance.conflicts(
            r.reshape(-1, 3),
            v.reshape(-1, 3),
            np.broadcast_to(axes, r.shape).reshape(-1, 3),
            rotations=None if rot is None else rot[:m].reshape(-1, 3, 3),
        )
        cols = {f: getattr(cd, f).reshape(shape) for f in CONFLICT_FIELDS}
        miss = trace.miss_distances(axes, targets)  # (m, N)
        for i, ch in enumerate(self.ch_tg):
            rows = TARGET.empty(m)
            for j, f in enumerate(("x", "y", "z", "vx", "vy", "vz")):
                rows[f] = tg[:, i, j]
            for f, name in CONFLICT_FIELDS.items():
                rows[name] = cols[f][:, i]
            rows["miss_distance_m"] = miss[:, i]
            rows["known"] = trace.known[:m, i]
            _log_rows(ch.log, rows, times)


def estimate_rows(picture) -> list[bytes]:
    """The /estimates/<name> message of each target slot of a `TargetPicture`."""
    n = len(picture.known)
    rows = ESTIMATE.empty(n)
    rows["t"] = picture.t
    for j, f in enumerate(ESTIMATE.floats[1:7]):
        rows[f] = picture.states[:, j]
    rows["turn_rate"] = picture.turn_rates
    cov = picture.covariances
    f = 8
    for i in range(6):
        for j in range(i, 6):
            rows[ESTIMATE.floats[f]] = cov[:, i, j]
            f += 1
    for j, name in enumerate(("a_m", "b_m", "c_m")):
        rows[name] = picture.semi_axes[:, j]
    rows["known"] = picture.known
    return rows.view(f"V{rows.itemsize}").tolist()


def verify_message(report: VerifyReport, names: tuple[str, ...]) -> bytes:
    """The /guidance/verify JSON of a report (target names for the indices)."""
    # every field has one JSON type (viewers derive one message definition from the
    # schema): a value that is absent is a key left out, never a null
    tries = []
    for tr in report.tries:
        t = {"margin": tr.margin, "shaped": tr.shaped}
        if tr.escape is not None:
            t["escape"] = list(tr.escape)
        t.update(
            status=tr.status,
            direction=list(tr.direction),
            clearance_m=tr.clearance_m,
            closest=names[tr.closest],
            t_closest_s=tr.t_closest_s,
            steps=tr.steps,
            cleared=tr.cleared,
        )
        tries.append(t)
    msg = {
        "mode": report.mode,
        "trigger": report.trigger,
        "guard_m": GUARD_M,
        "tries": tries,
        "chosen": report.chosen,
        "margin": report.margin,
        "cleared": report.cleared,
        "clearance_m": {names[i]: c for i, c in report.clearance_m},
        "horizon_s": report.horizon_s,
    }
    if report.skipped is not None:
        msg["skipped"] = {"margin": report.skipped[0], "designed_clearance_m": report.skipped[1]}
    msg["polyline"] = [{"x": p[0], "y": p[1], "z": p[2]} for p in report.polyline]
    return json.dumps(msg).encode()


def _ns(t: float) -> int:
    return round(t * 1e9)


def _log_rows(log, rows: np.ndarray, times: list[int]) -> None:
    """Log each row of a CDR batch as one message at its time.

    The fast path of the per-step topics: viewed as one opaque item of ``itemsize`` bytes
    each (numpy's void type: no field decoding, no trailing NUL stripped), the rows become
    their messages' bytes objects in one ``tolist`` (about 5x cheaper than slicing the
    batch's bytes row by row), and ``map`` hands each to the channel's ``log`` with its
    time without a Python loop around the call.
    """
    bodies = rows.view(f"V{rows.itemsize}").tolist()
    list(map(log, bodies, times))
