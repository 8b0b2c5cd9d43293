"""Plant-verified look-ahead (``guidance.verify``): fly guidance's plan ahead before flying it.

Guidance plans on a lag-free straight-line model; the real UAV lags (``tau_phi``,
``tau_theta``), reacts late (the step, the guidance period, the link) and cuts into the
region while it turns. ``margin: auto`` (:mod:`cosim.margins`) covers that with a rule
fitted to sweeps. Verification instead asks the plant: at a guidance decision that
changes the plan, the built-in controller (:mod:`cosim.controller.builtin`) flies the
plan ahead (:func:`cosim.lookahead.flyahead.fly`: the same tracker state, command timing and
re-planning, the targets as guidance predicts them from its reports), measures how
close the flown track comes to each target's true region, and if it comes closer than
``GUARD_M`` raises the margin for this decision, or takes the next candidate (below),
and tries again.

Modes
-----
``plant``  the plant itself flies ahead: its state is saved (``fmi2GetFMUstate`` /
           ``fmi3GetFMUState``, every FMU of a multi-FMU system) and restored after each
           try, so the main run goes on exactly where it was.
``model``  the project's own equations of the plant (docs/method.md section 2), seeded
           with the own state: for FMUs that cannot save their state
           (``canGetAndSetFMUstate`` false, as many exported FMUs). ``plant`` falls back
           to it, with a note in the run's warnings and provenance.
``off``    (default) no verification: every result as before.

When
----
A verified plan comes with its prediction: guidance's decision at each update of the
fly-ahead. A later update is verified again only if it departs from that prediction
(another status, other conflicting or grazed targets, or a direction more than
``TURN_DEG`` away), if the set of known targets changed, or after the prediction ends.
In plant mode with constant-velocity targets the prediction is the run itself (to
rounding), so a plan is verified once and then only when something new happens. A
"clear" decision with no target near its straight path needs no fly-ahead (and puts the
margin back to the scenario's).

Candidates
----------
Tried in this order until one flies clear of every true region by ``GUARD_M`` (at most
``MAX_TRIES`` plans, then the escapes):

1. the plan in force: at first guidance's own decision at the scenario's margin, the
   tracker with its rate estimate ``w_hat`` on ("shaped": its default, the unverified
   run's, module notes of guidance.tracker). When it clears, nothing changes: a run whose
   predictions were never needed is the run without verification. An "avoiding" plan
   whose straight path passes closer than the guard by design (``(margin - 1)`` times
   the grazed semi-axis: margin 1.0 grazes the true region itself) is not flown; the
   first try is then the margin that moves that path out to ``AIM_M``;
2. a larger margin, same shaping: ``GAIN`` times the shortfall (``AIM_M`` minus the
   clearance) over the region's radius where the track came closest; for shortfalls up
   to ``SHAPED_DEFICIT_M`` (a slow slide along a region), at most twice;
3. the raw reference: the tracker with ``shape_reference`` False (the loops alone, no
   feed-forward from the rate estimate), at the margin that clears a perfect graze by
   ``AIM_M``, then larger margins while the clearance improves. The tracker flies a step
   of the reference with its loops anyway, so this differs from 2 only while the
   reference keeps rotating (a slide along a region, where ``w_hat`` feeds its rate
   forward): a different flight for the fly-ahead to judge, rarely the one that clears;
4. when no plan clears, the 8 hardest manoeuvres of :mod:`cosim.lookahead.resolvability` (bank
   and pitch commands at 0 or their limits, held) until every conflicting target is past
   its closest approach, then guidance again: all 8 flown up to that hand-over, the
   ``ESCAPES_FLOWN`` best then flown whole. The controller holds the commands meanwhile
   (:class:`Pilot`). A geometry is resolvable (the criterion of ``cosim encounters``)
   when one of these clears, so they are the candidates of last resort.

The first candidate that clears is flown, else the one that came closest (of those
flown whole). Its margin and shaping hold for the re-plans until the next verification.
Each verification is logged on ``/guidance/verify`` (schema
:data:`cosim.log.layouts.VERIFY_SCHEMA`, message :func:`cosim.log.topics.verify_message`):
why, every try (margin, shaping, escape, predicted clearance, steps flown), the choice,
and its predicted track as a polyline.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

import guidance
from cosim.errors import RunError
from cosim.lookahead.flyahead import FlightSetup, ModelEngine, PlantEngine, clearances, fly
from cosim.lookahead.resolvability import escape_manoeuvres
from cosim.margins import MAX_MARGIN
from cosim.scenario import Scenario
from guidance.flight import FlightComputer
from guidance.orientation import to_body, velocity_frames
from guidance.prediction import predict_arcs
from guidance.resolution import angle_between
from guidance.tracker import Tracker

__all__ = [
    "AIM_M",
    "ESCAPES_FLOWN",
    "GAIN",
    "GUARD_M",
    "HORIZON_S",
    "MAX_TRIES",
    "MIN_STEP",
    "NEAR_RHO",
    "POLYLINE_S",
    "SHAPED_DEFICIT_M",
    "TURN_DEG",
    "VERIFY_MODES",
    "Pilot",
    "Try",
    "Verifier",
    "VerifyReport",
    "make_verifier",
    "plant_verify_mode",
]

VERIFY_MODES = ("plant", "model", "off")
GUARD_M = 2.0  # m: the flown track must stay this far outside every true region
AIM_M = 3.0  # m: the clearance a raised margin aims at (above the guard: a raise falls short)
MAX_TRIES = 4  # fly-aheads per verification at most
GAIN = 1.5  # margin raise per unit shortfall / region radius
MIN_STEP = 0.01  # smallest margin raise between tries
SHAPED_DEFICIT_M = 6.0  # m: a shortfall up to this is met by a larger margin, shaped;
# a larger one moves on to the raw reference (rate estimate off) with a fresh margin
TURN_DEG = 1.0  # a decision this far off the prediction is verified again
HORIZON_S = 60.0  # s: the longest fly-ahead (also bounded by the look-ahead and the run)
NEAR_RHO = 1.5  # a clear plan is flown ahead when a closing target's straight-line CPA
# is within this many semi-axes (times the margin)
POLYLINE_S = 0.5  # s between logged points of the chosen track
ESCAPES_FLOWN = 2  # escape manoeuvres flown whole after the screening


def plant_verify_mode(plant) -> str:
    """The verification a plant supports: ``plant`` if it can save and restore its state
    (every FMU of it), else ``model``."""
    return "plant" if getattr(plant, "can_save_state", False) else "model"


def make_verifier(scn: Scenario, plant, fc: FlightComputer, margin: float) -> Verifier | None:
    """The verifier a scenario asks for (None with ``guidance.verify: off`` or guidance
    off), for the flight computer ``fc`` (its decisions, its tracker)."""
    if scn.verify == "off" or scn.guidance_mode == "off":
        return None
    mode, notes = scn.verify, ()
    if mode == "plant" and plant_verify_mode(plant) != "plant":
        mode = "model"
        notes = (
            "guidance.verify: plant, but the plant cannot save and restore its state "
            "(the FMU's canGetAndSetFMUstate is false): the plan is flown ahead on the "
            "plant's equations instead (verify: model)",
        )
    return Verifier(scn, plant, fc, margin, mode, notes)


@dataclass(frozen=True)
class Try:
    """One fly-ahead of a verification."""

    margin: float
    shaped: bool  # the tracker's rate estimate on (False: raw reference, shape_reference off)
    status: str  # guidance's decision at this margin, now
    direction: tuple[float, float, float]
    clearance_m: float  # smallest predicted true miss distance over the known targets
    closest: int  # the target it belongs to (scenario index)
    t_closest_s: float
    steps: int  # steps flown ahead
    cleared: bool  # clearance_m >= GUARD_M
    escape: tuple[float, float] | None = None  # held (bank, pitch) commands, rad, if one


@dataclass(frozen=True)
class VerifyReport:
    """What one verification tried and chose (logged on /guidance/verify)."""

    k: int
    t: float
    mode: str  # plant | model
    trigger: str  # why this decision was verified
    tries: tuple[Try, ...]
    chosen: int  # index into tries
    margin: float  # the margin flown from now on
    cleared: bool
    clearance_m: tuple[tuple[int, float], ...]  # chosen try: (target index, clearance)
    polyline: tuple[tuple[float, float, float], ...]  # chosen try's track
    horizon_s: float  # how far ahead the chosen try flew
    skipped: tuple[float, float] | None = None  # (margin, designed clearance m) of the
    # plan in force when it was not flown: its straight path passes closer than the guard


class Pilot:
    """What the built-in controller commands with: the tracker, or for a while an escape manoeuvre's
    held commands; when the hold ends the tracker takes over, its reference history
    restarted (w_hat from 0, as in the fly-ahead that chose the escape)."""

    def __init__(self, tracker: Tracker) -> None:
        self.tracker = tracker
        self.hold: tuple[float, float] | None = None
        self.left = 0

    def hold_for(self, commands: tuple[float, float], steps: int) -> None:
        self.hold, self.left = (float(commands[0]), float(commands[1])), int(steps)

    def release(self) -> None:
        """End a hold now (a new plan takes over)."""
        if self.hold is not None:
            self.hold, self.left = None, 0
            self.tracker.restart_reference()

    def command(self, direction, psi: float, theta: float, phi: float, V_H: float):
        if self.left > 0:
            self.left -= 1
            return self.hold
        if self.hold is not None:
            self.release()
        return self.tracker.command(direction, psi, theta, phi, V_H)


class Verifier:
    """The look-ahead of one run (module notes); the controller calls `check` at each
    guidance decision and flies the decision it returns, at `margin` until the next."""

    def __init__(
        self,
        scn: Scenario,
        plant,
        fc: FlightComputer,
        margin: float,
        mode: str,
        notes: tuple[str, ...] = (),
    ) -> None:
        if mode not in ("plant", "model"):
            raise ValueError(f"verify mode must be plant or model, got {mode!r}")
        self.scn = scn
        self.mode = mode
        self.notes = tuple(notes)
        self.base = float(margin)
        self.margin = float(margin)  # the margin guidance re-plans with
        self.fc = fc  # the master's: it decides, the fly-aheads branch it
        self.tracker = tracker = fc.tracker
        self.pilot = Pilot(tracker)  # what the controller commands with
        self._scratch = tracker.copy()
        self.engine = PlantEngine(plant, scn) if mode == "plant" else ModelEngine(scn)
        self._pred: dict[int, tuple] | None = None  # step -> predicted decision
        self._pred_end = -1
        self._known: tuple[int, ...] | None = None  # the known targets of the prediction
        self._adopted: tuple[int, ...] | None = None  # known since, found to leave it be
        # cost counters (benchmarks/verify.py): fly-aheads, steps flown, wall seconds
        self.flights = 0
        self.steps_flown = 0
        self.wall_s = 0.0

    # -- the controller's call ---------------------------------------------------------

    def check(
        self,
        k: int,
        t: float,
        x: list[float],
        dec: guidance.Decision,
        args: tuple,
        common: dict,
        datalink,
        held: np.ndarray | None,
    ) -> tuple[guidance.Decision, VerifyReport | None]:
        """The decision to fly at step ``k`` and the report of its verification (None
        when this decision needed none). ``dec`` was taken with ``args`` and ``common``
        (the flight computer's, at `margin`); ``x`` is the own state, ``held`` the nominal
        held since the goal, ``datalink`` the master's `cosim.master.DataLink`. Raises
        RunError, naming the step, if the plant fails while flying ahead."""
        known = tuple(np.flatnonzero(datalink.known).tolist())
        self._turn_rates = common.get("turn_rates")
        self._rotations = common.get("rotations")
        trigger = self._trigger(k, dec, known, args)
        if trigger is None:
            return dec, None
        near = self._near(x, self.fc.predicted_args(args, common), common.get("rotations"))
        if dec.status == "clear" and not near:
            self._pred, self._known = None, known
            self.pilot.release()  # nothing to protect: back to the plain plan
            self.tracker.shape_reference = True
            if self.margin != self.base:
                self.margin = self.base
                dec = self._decide(args, common, self.base)
            return dec, None
        c0 = time.perf_counter()
        try:
            out = self._verify(k, t, x, dec, args, common, held, known, trigger, near, datalink)
        except RunError as exc:
            scn = self.scn
            raise RunError(
                f"step {k} of {scn.n_steps} (t = {t:.6f} s): verifying guidance's plan "
                f"(flying ahead on the {'plant' if self.mode == 'plant' else 'model'}): {exc}"
            ) from exc
        finally:
            self.wall_s += time.perf_counter() - c0
        return out

    # -- when ----------------------------------------------------------------------------

    def _trigger(self, k: int, dec, known: tuple[int, ...], args: tuple) -> str | None:
        """Why this decision must be verified, or None (module notes: When)."""
        if self._known is None:
            return "first plan"
        if self._pred is None:
            return "new plan" if known == self._known else "known targets changed"
        if k > self._pred_end:
            return "prediction ended"
        if k not in self._pred:
            return "no prediction for this update"
        p = self._pred[k]
        if p is None:  # an escape manoeuvre is being flown: guidance is not asked
            return None if known == self._known else "known targets changed"
        status, conflicting, active, d = p
        if dec.status != status:
            return f"status {dec.status}, predicted {status}"
        same = known == self._known  # a newly known target conflicts along the nominal,
        # which need not change the plan: then only the grazed targets must be as predicted
        if same and {known[i] for i in dec.conflicting} != conflicting:
            return "conflicting targets differ from the prediction"
        if {known[i] for i in dec.active} != active:
            return "grazed targets differ from the prediction"
        off = angle_between(dec.direction, d)
        if off > math.radians(TURN_DEG):
            return f"direction {math.degrees(off):.2f} deg off the prediction"
        if not same and known != self._adopted:  # the plan is as predicted: do the new
            # targets come near its track? If not, the prediction stands (checked once)
            if not set(self._known) <= set(known) or self._close_to_track(k, known, args):
                return "known targets changed"
            self._adopted = known
        return None

    def _close_to_track(self, k: int, known: tuple[int, ...], args: tuple) -> bool:
        """Whether a newly known target comes within ``NEAR_RHO`` of its semi-axes (times
        the margin) of the rest of the predicted track, as the reports predict it."""
        scn = self.scn
        rest = self._track[k - self._track_k0 :]
        if not len(rest):
            return True
        h, t0 = scn.step_s, scn.start_s
        dt = (t0 + (k + np.arange(len(rest))) * h) - (t0 + k * h)
        S = np.broadcast_to(np.asarray(args[5], float), np.shape(args[3]))
        W, R = self._turn_rates, self._rotations
        turns = self.fc.by_velocity
        for i, g in enumerate(known):
            if g in self._known:
                continue
            c = np.asarray(args[3][i], float) + np.asarray(args[4][i], float) * dt[:, None]
            vel = np.broadcast_to(np.asarray(args[4][i], float), c.shape)
            if W is not None and i < len(W) and W[i] != 0.0:  # along its arc
                c, vel = (a[:, 0] for a in predict_arcs(args[3][i], args[4][i], W[i : i + 1], dt))
            d = rest - c
            if R is not None:  # in the region's own axes, turning with the velocity or not
                rot = velocity_frames(vel) if turns is not None and turns[g] else R[i]
                d = to_body(rot, d)
            q = d / (S[i] * self.margin)
            if float(np.min(np.einsum("ij,ij->i", q, q))) < NEAR_RHO * NEAR_RHO:
                return True
        return False

    def _near(self, x: list[float], args: tuple, rot=None) -> tuple[int, ...]:
        """The known targets (indices among them) closing on the own UAV whose
        straight-line CPA is within ``NEAR_RHO`` margined semi-axes and the horizon (in
        each region's own axes where ``rot`` (n, 3, 3) is given)."""
        P, VT, S = np.asarray(args[3]), np.asarray(args[4]), np.asarray(args[5])
        S = np.broadcast_to(S, P.shape)
        r, v = np.array(x[:3]) - P, np.array(x[3:6]) - VT
        if rot is not None:
            r, v = to_body(rot, r), to_body(rot, v)
        r, v = r / S, v / S
        a = np.einsum("ij,ij->i", v, v)
        b = np.einsum("ij,ij->i", r, v)
        with np.errstate(divide="ignore", invalid="ignore"):
            t_cpa = np.where(a > 0, -b / a, np.inf)
            rho2 = np.einsum("ij,ij->i", r, r) - np.where(a > 0, b * b / a, 0.0)
        near = (b < 0) & (t_cpa <= HORIZON_S) & (rho2 <= (NEAR_RHO * self.base) ** 2)
        return tuple(np.flatnonzero(near).tolist())

    # -- what ----------------------------------------------------------------------------

    def _decide(self, args: tuple, common: dict, margin: float) -> guidance.Decision:
        return self.fc.decide(args, {**common, "margin": margin})

    def _verify(self, k, t, x, dec, args, common, held, known, trigger, near, datalink):
        scn = self.scn
        # the master's arguments may be views of the plant's buffers, which flying ahead
        # overwrites: copies (the same values, so the same decisions)
        args = tuple(np.array(a, float) if isinstance(a, np.ndarray) else a for a in args)
        common = {
            key: (np.array(v) if isinstance(v, np.ndarray) else v) for key, v in common.items()
        }
        horizon = min(scn.look_ahead_s, HORIZON_S)
        k_end = min(scn.n_steps, k + math.ceil(horizon / scn.step_s - 1e-9))
        P0, VT = np.asarray(args[3], float), np.asarray(args[4], float)
        C0, stale = P0, None
        if not (datalink.ideal or datalink.extrapolate):  # guidance uses old reports
            t_rep = np.asarray(datalink.report_t, float)[list(known)]
            C0 = P0 + VT * (t - t_rep)[:, None]  # the reports, dead-reckoned to now
            stale = (datalink.every, datalink.latency, t_rep)
        rot = common.get("rotations")  # the known regions' orientations (None: aligned)
        by_velocity = None
        if rot is not None and self.fc.by_velocity is not None:
            by_velocity = self.fc.by_velocity[list(known)]
            by_velocity = by_velocity if by_velocity.any() else None
        W = common.get("turn_rates")  # the turning prediction (None: constant velocity)
        if W is not None and (stale is not None or not np.any(W)):
            W = None  # without dead-reckoning the fly-ahead predicts straight on
        self.setup = FlightSetup(
            scn=scn,
            k=k,
            k_end=k_end,
            P0=P0,
            VT=VT,
            axes=np.broadcast_to(np.asarray(args[5], float), np.shape(args[3])).copy(),
            held=held,
            near=near,
            C0=C0,
            stale=stale,
            W=None if W is None else np.array(W, float),
            R0=None if rot is None else np.array(rot, float),
            by_velocity=by_velocity,
            slots=known,
        )
        self.pilot.release()  # an escape being flown ends with a new plan
        self.engine.begin(x)
        self._state = self.tracker.snapshot()
        self._knownv = known
        tries: list[Try] = []
        flights: list = []
        self._skipped: tuple[float, float] | None = None
        # no `finally`: after a fault the FMU may not be called again (FMI: after Fatal)
        self._plans(dec, args, common, tries, flights)
        if not any(tr.cleared for tr in tries):
            self._escapes(dec, tries, flights)
        self.engine.finish()
        chosen = next((i for i, tr in enumerate(tries) if tr.cleared), None)
        if chosen is None:  # none clears: the closest to clearing, of those flown whole
            whole = [i for i, (_, fl, _) in enumerate(flights) if not fl.bailed] or list(
                range(len(tries))
            )
            chosen = max(whole, key=lambda i: tries[i].clearance_m)
        d_c, fl, clr = flights[chosen]
        best = tries[chosen]
        self.margin = best.margin
        self.tracker.shape_reference = best.shaped
        if best.escape is not None:
            stop = fl.hand_back if fl.hand_back is not None else k + len(fl.track) - 1
            self.pilot.hold_for(best.escape, stop - k)
        self._known = known
        self._pred = {  # in scenario target indices
            j: None
            if dj is None
            else (
                dj.status,
                {known[i] for i in dj.conflicting},
                {known[i] for i in dj.active},
                dj.direction,
            )
            for j, dj in fl.decisions.items()
        }
        self._pred_end = max(fl.decisions)
        self._track, self._track_k0 = np.array(fl.track)[:, :3], k
        every = max(1, round(POLYLINE_S / scn.step_s))
        pts = fl.track[::every]
        if (len(fl.track) - 1) % every:
            pts = [*pts, fl.track[-1]]
        report = VerifyReport(
            k=k,
            t=t,
            mode=self.mode,
            trigger=trigger,
            tries=tuple(tries),
            chosen=chosen,
            margin=self.margin,
            cleared=best.cleared,
            clearance_m=tuple((known[i], c) for i, (c, _) in enumerate(clr)),
            polyline=tuple((p[0], p[1], p[2]) for p in pts),
            horizon_s=(len(fl.track) - 1) * scn.step_s,
            skipped=self._skipped,
        )
        return d_c, report

    def _try(self, d_i, margin, shaped, tries, flights, hold=None, screen=False):
        """Fly one candidate ahead from the saved state; record it; its flight."""
        scn, setup = self.scn, self.setup
        self.engine.rewind()
        scratch = self._scratch
        scratch.restore(self._state)
        scratch.shape_reference = shaped
        bail = shaped and hold is None
        fl = fly(self.engine, self.fc, scratch, setup, d_i, margin, bail, hold, screen)
        self.flights += 1
        self.steps_flown += len(fl.track) - 1
        clr = clearances(fl, setup)
        worst = min(range(len(clr)), key=lambda i: clr[i][0])
        c_min, k_min = clr[worst]
        tr = Try(
            margin=margin,
            shaped=shaped,
            status=d_i.status,
            direction=tuple(d_i.direction.tolist()),
            clearance_m=c_min,
            closest=self._knownv[worst],
            t_closest_s=scn.start_s + k_min * scn.step_s,
            steps=len(fl.track) - 1,
            cleared=c_min >= GUARD_M and not screen,
            escape=None if hold is None else (float(hold[0]), float(hold[1])),
        )
        if not screen:
            tries.append(tr)
            flights.append((d_i, fl, clr))
        return tr, fl, worst, k_min

    def _plans(self, dec, args, common, tries, flights) -> None:
        """Guidance's own plans: the plan in force first (at first: the scenario's margin,
        shaped), then larger margins, then the raw reference (module notes)."""
        shaped, margin = self.tracker.shape_reference, self.margin
        raised_shaped = 0
        designed = self._designed_clearance(dec, margin)
        if designed < GUARD_M:  # its straight path grazes closer than the guard: by design
            # it cannot clear, so the first try is the margin that moves it out to AIM_M
            self._skipped = (margin, designed)
            margin = min(MAX_MARGIN, margin + (AIM_M - designed) / self._s_min(dec))
            raised_shaped = 1
        for _ in range(MAX_TRIES):
            d_i = dec if margin == self.margin else self._decide(args, common, margin)
            tr, fl, worst, k_min = self._try(d_i, margin, shaped, tries, flights)
            if tr.cleared:
                return
            c_min = tr.clearance_m
            radius = self._radius(fl, self.setup, worst, k_min)
            step = max(MIN_STEP, GAIN * (AIM_M - c_min) / radius)
            gained = (
                len(tries) > 1
                and tries[-2].shaped
                and shaped
                and (c_min - tries[-2].clearance_m >= 0.5 * (GUARD_M - tries[-2].clearance_m))
            )
            if (
                shaped
                and not fl.bailed
                and GUARD_M - c_min <= SHAPED_DEFICIT_M
                and (raised_shaped == 0 or (raised_shaped == 1 and gained))
            ):  # a small shortfall: the same plan with a larger margin
                margin = min(MAX_MARGIN, margin + step)
                raised_shaped += 1
            elif shaped:  # a large shortfall: the raw reference (rate estimate off), with
                # the margin that clears a perfect graze by AIM_M
                shaped = False
                margin = min(MAX_MARGIN, self.base + max(MIN_STEP, GAIN * AIM_M / radius))
            elif margin >= MAX_MARGIN or (
                len(tries) > 1 and not tries[-2].shaped and c_min <= tries[-2].clearance_m
            ):
                return  # raw tracking at a larger margin got no closer to clearing
            else:
                margin = min(MAX_MARGIN, margin + step)

    def _s_min(self, dec) -> float:
        """The smallest true semi-axis of the targets the plan grazes (else conflicts with)."""
        idx = list(dec.active or dec.conflicting)
        return float(np.min(self.setup.axes[idx])) if idx else math.inf

    def _designed_clearance(self, dec, margin: float) -> float:
        """How far outside the true regions an "avoiding" plan's straight path passes by
        construction, at least: ``(margin - 1)`` times the smallest grazed semi-axis, m
        (inf for other statuses: only a flight can tell)."""
        if dec.status != "avoiding" or not (dec.active or dec.conflicting):
            return math.inf
        return (margin - 1.0) * self._s_min(dec)

    def _escapes(self, dec, tries, flights) -> None:
        """The last candidates, when no plan of guidance clears: the 8 hardest manoeuvres
        (cosim.lookahead.resolvability's escapes: bank and pitch commands at 0 or their limits,
        held) until every conflicting target is past its closest approach, then guidance
        again at the scenario's margin, shaped. All 8 are screened up to the hand-over,
        the ``ESCAPES_FLOWN`` best are then flown whole."""
        screened = []
        for b, p in escape_manoeuvres(self.scn).tolist():
            tr, *_ = self._try(dec, self.base, True, tries, flights, hold=(b, p), screen=True)
            screened.append((tr.clearance_m, b, p))
        screened.sort(reverse=True)
        for _, b, p in screened[:ESCAPES_FLOWN]:
            tr, *_ = self._try(dec, self.base, True, tries, flights, hold=(b, p))
            if tr.cleared:
                return

    @staticmethod
    def _radius(fl, setup, i, k_min) -> float:
        """Target ``i``'s true radius along the direction from its (predicted) centre to
        the track's closest point, m: how far a margin of 1 moves its surface there."""
        scn = setup.scn
        j = k_min - setup.k
        p = np.array(fl.track[j][:3])
        dt = (scn.start_s + k_min * scn.step_s) - (scn.start_s + setup.k * scn.step_s)
        pos, vel = setup.predicted([dt])
        e = p - (setup.C0[i] + setup.VT[i] * dt if setup.W is None else pos[0, i])
        rot = setup.rotations(vel)
        if rot is not None:  # in the region's own axes
            e = to_body(rot[0, i], e)
        norm = float(np.linalg.norm(e))
        s = setup.axes[i]
        return float(np.min(s)) if norm == 0.0 else 1.0 / float(np.linalg.norm(e / norm / s))
