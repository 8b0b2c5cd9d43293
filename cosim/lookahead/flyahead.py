"""Fly a guidance plan ahead: the engines (the plant itself, or its equations) and the flight.

The plant-verified look-ahead (:mod:`cosim.lookahead.verify`) asks "if guidance flies
with this margin from now on, how close does the real UAV come to each target?". :func:`fly`
answers it by running the master's own loop (`cosim.kernel.loop.event_loop`, its runs of
held steps in Python) ahead of time, with everything the real loop has except the
observers:

- the master's flight computer, branched (`guidance.flight.FlightComputer.branch`):
  the same guidance (mode, margin, look-ahead, seed, pitch-limit envelope, the nominal
  and the goal) every ``guidance_every`` steps, the direction held in between, and the
  same tracker law (a scratch tracker, its state restored from the master's), the
  command held over each step ``h``;
- the targets as guidance predicts them from its reports, ``p + v (t_j - t)`` from what
  it uses now (never the plant's own target states), both for its re-plans and for the
  clearance: a data link of predictions (`FlightSetup.seen`);
- the own UAV from a :class:`PlantEngine` (the plant itself: its state saved first and
  restored after, FMI ``GetFMUstate`` / ``SetFMUstate``) or a :class:`ModelEngine` (the
  project's own equations of the plant, docs/method.md section 2, seeded with the own
  state: for FMUs that cannot save their state); both are plants to the loop.

It flies until guidance is clear again and every target that conflicted on the way
(those of the first plan and of every re-plan) is past its closest approach (``B > 0`` in
the metric scaled by the semi-axes, in each region's own axes), at least ``MIN_FLY_S``,
and then ``TAIL_S`` longer; or until the horizon or the end of the run: the flight's
controller ends the loop there. A region oriented along its target's velocity turns with
the predicted velocity (`FlightSetup.rotations`).
No logging: it is the hot path (``benchmarks/verify.py``). Time is ``t0 + j h``, never
summed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

import guidance
from cosim.errors import RunError
from cosim.kernel.loop import PythonSteps, event_loop
from cosim.scenario import Scenario
from guidance.flight import FlightComputer
from guidance.orientation import to_body, velocity_frames
from guidance.prediction import predict_arcs
from guidance.tracker import Tracker
from plant import model as plant_model

__all__ = [
    "BAIL_RHO",
    "MIN_FLY_S",
    "TAIL_S",
    "Flight",
    "FlightSetup",
    "ModelEngine",
    "PlantEngine",
    "clearances",
    "fly",
]

MIN_FLY_S = 3.0  # s: fly at least this long (the turn a new plan starts)
TAIL_S = 2.0  # s: and this long after the last conflicting target is past its CPA
BAIL_RHO = 0.95  # a bailing flight stops this deep inside a true region (normalised radius)
_OWN = ("x", "y", "z", "vx", "vy", "vz", "psi", "theta", "phi", "V_H")  # the own outputs


_NO_TARGETS = np.zeros((0, 6))  # the fly-ahead's plants report no targets: it predicts them


class PlantEngine:
    """The plant itself: saved before a fly-ahead, restored after each try.

    A plant to the loop (``read``, ``write``, ``do_step``), without its targets. The
    plant's read buffers are overwritten while it flies ahead; `finish` restores the
    state and reads it again, so the master's views of them hold the values of now.
    Every restore is checked: the outputs read after it must equal, bit for bit, those
    read when the state was saved. An FMU that declares ``canGetAndSetFMUstate`` but
    restores only part of its state is a RunError naming what differs, before the run
    flies on from a state that is not the one it had (``guidance.verify: model`` flies
    such an FMU).
    """

    kind = "plant"

    def __init__(self, plant, scn: Scenario) -> None:
        self.plant = plant
        self.h = scn.step_s
        self.t0 = scn.start_s

    def begin(self, x: list[float]) -> None:
        self.plant.save_state()
        own, targets = self.plant.read()
        self._saved = (own.tolist(), targets.tolist())
        self._fresh = True

    def _check_restored(self) -> None:
        own, targets = self.plant.read()
        got = (own.tolist(), targets.tolist())
        if got == self._saved:
            return
        names = [
            f"{n} {a!r} -> {b!r}"
            for n, a, b in zip(_OWN, self._saved[0], got[0], strict=False)
            if a != b
        ]
        if not names:
            names = ["the targets' outputs"]
        slaves = getattr(self.plant, "slaves", None) or [getattr(self.plant, "slave", None)]
        who = ", ".join(f"'{getattr(s, 'name', 'plant')}'" for s in slaves if s is not None)
        raise RunError(
            f"the plant FMU {who} declares canGetAndSetFMUstate but did not restore its "
            f"state: after restoring the state it saved its outputs differ from those it "
            f"had then ({', '.join(names[:4])}); the run cannot go on "
            "from a state that is not its own: fly this FMU with guidance.verify: model"
        )

    def rewind(self) -> None:
        if not self._fresh:
            self.plant.restore_state()
            self._check_restored()
        self._fresh = False

    def read(self) -> tuple[np.ndarray, np.ndarray]:
        return self.plant.read()[0], _NO_TARGETS

    def write(self, phi_com: float, theta_com: float) -> None:
        self.plant.write(phi_com, theta_com)

    def do_step(self, t: float, h: float) -> None:
        self.plant.do_step(t, h)

    def finish(self) -> None:
        self.plant.restore_state()
        self._check_restored()


class ModelEngine:
    """The built-in plant's equations (:mod:`plant.model`, docs/method.md section 2),
    seeded with the own state ``x, y, z, psi, phi, theta`` as the plant reports it."""

    kind = "model"

    def __init__(self, scn: Scenario) -> None:
        self.h = scn.step_s
        self.t0 = scn.start_s
        self.p = plant_model.OwnParameters(
            V=scn.speed,
            tau_phi=scn.tau_phi_s,
            tau_theta=scn.tau_theta_s,
            max_substep=scn.max_substep_s,
        )

    def begin(self, x: list[float]) -> None:
        self.seed = (x[0], x[1], x[2], x[6], x[8], x[7])
        self._x0 = x

    def rewind(self) -> None:
        self.s = self.seed
        self._x = self._x0

    def step(self, j: int, phi_com: float, theta_com: float) -> list[float]:
        self.s = plant_model.own_step(self.s, phi_com, theta_com, self.h, self.p)
        return plant_model.own_outputs(self.s, self.p.V)

    def finish(self) -> None:
        pass

    # -- a plant to the loop: the state `step` returns, the commands held over a step

    def read(self) -> tuple[np.ndarray, np.ndarray]:
        return np.array(self._x), _NO_TARGETS

    def write(self, phi_com: float, theta_com: float) -> None:
        self._u = (phi_com, theta_com)

    def do_step(self, t: float, h: float) -> None:
        self._x = self.step(0, *self._u)


@dataclass
class FlightSetup:
    """What every try of one verification shares: the scenario's timing and guidance
    settings, and the known targets as guidance predicts them from its reports.

    The targets are where their reports, dead-reckoned, put them: ``C0 + VT (t_j - t_k)``.
    Guidance sees the same with a dead-reckoning link (``stale`` None, ``P0 = C0``).
    Without dead-reckoning (``stale = (every, latency, t_report)``) it sees the last
    report delivered: the link samples every ``every`` steps and delivers ``latency``
    steps later, each sample what the reports predict for its time (never the plant's
    own target states), and until a newer one arrives the one it has, ``P0``.
    """

    scn: Scenario
    k: int  # the step of the decision
    k_end: int  # the last step a fly-ahead may reach
    P0: np.ndarray  # (n, 3) positions guidance uses at step k
    VT: np.ndarray  # (n, 3) velocities
    axes: np.ndarray  # (n, 3) true semi-axes of the known targets
    held: np.ndarray | None  # the nominal the master holds after the goal (or None)
    near: tuple[int, ...] = ()  # targets to fly past besides the conflicting ones
    C0: np.ndarray | None = None  # (n, 3) predicted positions at step k (default P0)
    stale: tuple[int, int, np.ndarray] | None = None  # (every, latency, t_report (n,))
    W: np.ndarray | None = None  # (n,) turn rates of the turning prediction, rad/s
    # (None: constant velocity; the targets then fly ``C0 + VT dt``)
    R0: np.ndarray | None = None  # (n, 3, 3) the regions' orientations at step k (None:
    # all aligned with ENU), as guidance used them
    by_velocity: np.ndarray | None = None  # (n,) bool: the region turns with the velocity
    slots: tuple[int, ...] = ()  # the known targets' slots among all the targets

    def __post_init__(self) -> None:
        if self.C0 is None:
            self.C0 = self.P0

    def predicted(self, dt) -> tuple[np.ndarray, np.ndarray]:
        """Positions and velocities (K, n, 3) of the known targets ``dt`` (K,) seconds
        after step k as guidance predicts them: straight on, or along the arc of their
        turn rates ``W``."""
        dt = np.asarray(dt, float).reshape(-1)
        if self.W is None:
            pos = self.C0[None, :, :] + self.VT[None, :, :] * dt[:, None, None]
            return pos, np.broadcast_to(self.VT[None], pos.shape)
        return predict_arcs(self.C0, self.VT, self.W, dt)

    def rotations(self, velocities) -> np.ndarray | None:
        """The regions' orientations (K, n, 3, 3) where the targets have the predicted
        ``velocities`` (K, n, 3) (`predicted`'s; None: all aligned): fixed ones as at
        step k, those that turn with the velocity along it (the same frames guidance
        takes from its reports; under constant velocity those of step k)."""
        if self.R0 is None:
            return None
        rot = np.broadcast_to(self.R0, (len(velocities), *self.R0.shape)).copy()
        if self.W is not None and self.by_velocity is not None:
            rot[:, self.by_velocity] = velocity_frames(velocities[:, self.by_velocity])
        return rot

    def seen(self, j: int) -> np.ndarray:
        """The target positions guidance uses at step ``j`` (m, (n, 3))."""
        scn = self.scn
        h, t0 = scn.step_s, scn.start_s
        t_k = t0 + self.k * h
        if self.stale is None:
            if self.W is not None:
                return self.predicted([(t0 + j * h) - t_k])[0][0]
            return self.P0 + self.VT * ((t0 + j * h) - t_k)
        every, latency, t_rep = self.stale
        s = (j - latency) // every * every  # the newest sample delivered by step j
        t_s = t0 + s * h
        newer = (t_s > t_rep + 1e-9)[:, None]
        return np.where(newer, self.C0 + self.VT * (t_s - t_k), self.P0)


@dataclass
class Flight:
    """One fly-ahead: the track (own state lists, steps k .. k + len - 1), guidance's
    decision at each of its updates, and the targets that conflicted on the way."""

    margin: float
    track: list[list[float]]
    decisions: dict[int, guidance.Decision | None] = field(default_factory=dict)  # None:
    # the escape's commands were held there
    relevant: set[int] = field(default_factory=set)  # indices into the known targets
    bailed: bool = False  # stopped early, deep inside a region (fly's ``bail``)
    hand_back: int | None = None  # the step guidance took over from a held escape


def _past(x: list[float], P: np.ndarray, VT: np.ndarray, axes: np.ndarray, idx, rot=None) -> bool:
    """Whether every target in ``idx`` is past its closest approach (B > 0 in the metric
    scaled by the semi-axes, in each region's own axes where ``rot`` (n, 3, 3) is given)."""
    if rot is not None and idx:
        idx = list(idx)
        r = to_body(rot[idx], np.array(x[:3]) - P[idx])
        v = to_body(rot[idx], np.array(x[3:6]) - VT[idx])
        return bool((np.einsum("ij,ij->i", r, v / (axes[idx] * axes[idx])) > 0.0).all())
    for i in idx:
        p, v, s = P[i].tolist(), VT[i].tolist(), axes[i].tolist()
        b = sum((x[a] - p[a]) * (x[3 + a] - v[a]) / (s[a] * s[a]) for a in range(3))
        if b <= 0.0:
            return False
    return True


def fly(
    engine,
    fc: FlightComputer,
    tracker: Tracker,
    setup: FlightSetup,
    first: guidance.Decision,
    margin: float,
    bail: bool = False,
    hold: tuple[float, float] | None = None,
    screen: bool = False,
) -> Flight:
    """Fly guidance's plan ahead from step ``setup.k`` (the engine's state, rewound),
    decision ``first`` taken there at ``margin``, on a branch of the master's flight
    computer ``fc`` flying ``tracker`` (which must hold the master's state of step k and
    the plan's reference shaping). With ``bail`` the flight stops at the first guidance
    update found deeper than ``BAIL_RHO`` inside a true region (the try has failed).

    With ``hold`` (an escape manoeuvre: bank and pitch commands) those commands are held
    instead, until a guidance update finds every conflicting target past its closest
    approach; there guidance takes over (the tracker's reference history restarted), or
    with ``screen`` the flight ends."""
    scn = setup.scn
    branch = fc.branch(
        first,
        tracker=tracker,
        semi_axes=setup.axes,
        margin=margin,
        held_nominal=setup.held,
        slots=setup.slots,
    )
    ahead = _Flight(branch, setup, first, margin, bail, hold, screen)
    steps = PythonSteps(
        engine, ahead, [ahead], n=setup.k_end, t0=scn.start_s, h=scn.step_s,
        interrupted=_never, name_step=False,
    )  # fmt: skip
    event_loop(
        steps, ahead, _Predictions(setup), [ahead], k0=setup.k, end=ahead.end_step,
        t0=scn.start_s, h=scn.step_s, n_targets=len(setup.P0), direction=first.direction,
        interrupted=_never,
    )  # fmt: skip
    return ahead.flight


def _never() -> bool:
    return False


class _Predictions:
    """The fly-ahead's data link: every known target reported, where guidance predicts
    it (`FlightSetup.seen`), with its velocity."""

    ideal = True
    delivered_k = -1

    def __init__(self, setup: FlightSetup) -> None:
        self.setup = setup
        self.known = np.ones(len(setup.P0), bool)
        self.out = np.zeros((len(setup.P0), 6))

    def update(self, k: int, t: float, own, targets) -> None:
        setup = self.setup
        if setup.W is not None and setup.stale is None:  # along the arcs
            scn = setup.scn
            dt = (scn.start_s + k * scn.step_s) - (scn.start_s + setup.k * scn.step_s)
            pos, vel = setup.predicted([dt])
            self.out = np.concatenate((pos[0], vel[0]), axis=1)
            return
        self.out = np.concatenate((setup.seen(k), setup.VT), axis=1)

    def next_update(self, k: int) -> None:
        return None


class _Flight:
    """One fly-ahead as the loop sees it: its controller (the branched flight computer,
    or an escape's held commands) and its one observer (the track), which also ends
    the flight (module notes)."""

    def __init__(self, fc, setup, first, margin, bail, hold, screen) -> None:
        scn = setup.scn
        self.fc, self.setup = fc, setup
        self.k, self.every = setup.k, scn.guidance_every
        self.h, self.t0 = scn.step_s, scn.start_s
        self.bail, self.hold, self.screen = bail, hold, screen
        self.holding = hold is not None
        self.min_steps = math.ceil(MIN_FLY_S / self.h - 1e-9)
        self.tail = math.ceil(TAIL_S / self.h - 1e-9)
        self.end = setup.k_end
        self.stopping = False
        fl = self.flight = Flight(margin, [])
        fl.decisions[self.k] = None if hold is not None else first
        fl.relevant.update(first.conflicting, first.inside, first.active, setup.near)

    def end_step(self) -> int:
        return self.end

    def next_guidance(self, j: int) -> int:
        return self.k + ((j - self.k) // self.every + 1) * self.every

    def guide(self, j: int, t: float, own, reports, known) -> None:
        if j == self.k:  # the first decision is given
            return None
        setup, fl = self.setup, self.flight
        x = own.tolist()
        VT, axes = setup.VT, setup.axes
        dt = (self.t0 + j * self.h) - (self.t0 + self.k * self.h)
        if setup.W is None:
            C = setup.C0 + VT * dt
        else:  # along the arcs: the position and the velocity now
            C, VT = (a[0] for a in setup.predicted([dt]))
        rot = setup.rotations(VT[None])
        rot = None if rot is None else rot[0]
        if self.holding:
            if not _past(x, C, VT, axes, fl.relevant, rot):
                fl.decisions[j] = None  # still escaping: no guidance
                return None
            self.holding, fl.hand_back = False, j
            if self.screen:
                self.end = j
                return None
            self.fc.tracker.restart_reference()
        fc = self.fc
        fc.guide(j, own, reports, known, None, setup.W)
        dec = fc.decision
        fl.decisions[j] = dec
        fl.relevant.update(dec.conflicting, dec.inside)
        if self.bail:
            d = np.array(x[:3]) - C
            q = (d if rot is None else to_body(rot, d)) / axes
            if float(np.min(np.einsum("ij,ij->i", q, q))) < BAIL_RHO * BAIL_RHO:
                fl.bailed = True
                self.end = j
                return None
        if (
            not self.stopping
            and j - self.k >= self.min_steps
            and dec.status == "clear"
            and _past(x, C, VT, axes, fl.relevant, rot)
        ):
            self.stopping = True
            self.end = min(self.end, j + self.tail)
        return None

    def command(self, x: list[float]) -> tuple[float, float]:
        if self.holding:
            return self.hold
        return self.fc.command(x[6], x[7], x[8], x[9])

    def step_complete(self, rec) -> None:
        self.flight.track.append(rec.own.tolist())


def clearances(fl: Flight, setup: FlightSetup) -> list[tuple[float, int]]:
    """Per known target: the smallest true miss distance of the flown track from the
    target as guidance predicts it (m, negative inside) and the step where it occurs.

    The closest sample in the metric scaled by the semi-axes is found for all of them at
    once; the Euclidean distance is then taken there and followed downhill to its
    smallest sample (a step apart, a few metres: far below what the guard resolves).
    """
    scn = setup.scn
    X = np.array(fl.track)[:, :3]  # (K, 3)
    K = len(X)
    h, t0 = scn.step_s, scn.start_s
    dt = (t0 + (setup.k + np.arange(K)) * h) - (t0 + setup.k * h)  # as fly's t_j - t_k
    C, V = setup.predicted(dt)  # (K, n, 3) each
    rot = setup.rotations(V)  # (K, n, 3, 3) or None
    d = X[:, None, :] - C
    q = (d if rot is None else to_body(rot, d)) / setup.axes[None]
    rho2 = np.einsum("kni,kni->kn", q, q)
    out = []
    for i in range(len(setup.P0)):
        j = int(np.argmin(rho2[:, i]))

        def dist(j, i=i):
            r = None if rot is None else rot[j, i]
            return float(guidance.miss_distance(X[j], C[j, i], setup.axes[i], r))

        best = dist(j)
        for sign in (-1, 1):
            jj = j + sign
            while 0 <= jj < K:
                dj = dist(jj)
                if dj >= best:
                    break
                best, j = dj, jj
                jj += sign
        out.append((best, setup.k + j))
    return out
