"""The flight computer: guidance and the tracker of one UAV, as a master steps them.

One object holds everything between the own state and the commands: where the UAV
wants to fly (a fixed nominal direction, or towards a goal until it is captured, then
on along the direction it had), conflict resolution against the known targets
(`guidance.resolve`, the exact mode confined to the flight-path envelope) every
``guidance_every`` steps, and the tracker that turns the held direction into
``phi_com, theta_com`` every step. Pure numerics (no I/O): the built-in controller of
the cosim master (``cosim.controller.builtin``) and the exported controller FMU
(``cosim.controller.fmu_model``, which carries a copy of this package) both run it, so
the two fly the same code.

Timing (SI; module notes of guidance.tracker). Step ``k`` at ``t_k = t0 + k h``:
``guide(k, ...)`` with the own state and the target reports at ``t_k`` (a no-op except
every ``guidance_every`` steps), then ``command(psi, theta, phi, V_H)`` with the same
state. The command is meant to be applied over ``[t_{k+d}, t_{k+d+1})`` with ``d`` the
``delay_steps`` the tracker's gains were designed for (`guidance.design.design_gains`).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from guidance.bands import resolve_bands
from guidance.envelope import constrain_flight_path
from guidance.gains import TrackerGains
from guidance.orientation import velocity_frames
from guidance.prediction import Inflation, inflated_semi_axes, tangent_lines
from guidance.resolution import Decision, resolve
from guidance.tracker import Tracker

__all__ = ["MODES", "STATUS_CODES", "STATUS_NAMES", "FlightComputer", "status_name"]

MODES = ("exact", "paper", "bands", "off")

#: The guidance status as an integer (the controller FMU's ``status`` output): a
#: `Decision.status`, "blind" (targets exist but none is known yet: flying the nominal)
#: or "off" (guidance mode off: flying the start direction). "clear" also when there
#: are no target slots at all.
STATUS_CODES = {"clear": 0, "avoiding": 1, "recovering": 2, "infeasible": 3, "blind": 4, "off": 5}
STATUS_NAMES = {code: name for name, code in STATUS_CODES.items()}


def status_name(code: int) -> str:
    """The status name of a code of `STATUS_CODES` ("unknown <code>" for any other)."""
    return STATUS_NAMES.get(int(code), f"unknown {int(code)}")


def _orientations(orientations, n: int):
    """``(rotations (N, 3, 3) or None, by_velocity (N,) bool or None)`` of the
    `FlightComputer` argument: both None when every region is aligned."""
    if orientations is None:
        return None, None
    items = list(orientations)
    if len(items) != n:
        raise ValueError(
            f"orientations must give one entry per target slot ({n}), got {len(items)}"
        )
    rots = np.broadcast_to(np.eye(3), (n, 3, 3)).copy()
    by_velocity = np.zeros(n, dtype=bool)
    for i, item in enumerate(items):
        if isinstance(item, str):
            if item != "velocity":
                raise ValueError(
                    f"orientations[{i}] must be None, 'velocity' or (3, 3), got {item!r}"
                )
            by_velocity[i] = True
        elif item is not None:
            rots[i] = np.asarray(item, dtype=float).reshape(3, 3)
    if not by_velocity.any() and (rots == np.eye(3)).all():
        return None, None
    return rots, (by_velocity if by_velocity.any() else None)


class FlightComputer:
    """Guidance and tracker of one UAV for a stepped master.

    Parameters
    ----------
    gains : TrackerGains
        Tracker gains; ``gains.step_s`` is the master's communication step.
    speed_mps : float
        The own constant speed V, m/s (guidance holds it).
    semi_axes : array_like, shape (N, 3)
        True semi-axes of each target slot's ellipsoid, m (the margin is applied here).
    margin : float
        Semi-axis scale factor guidance uses (>= 1; ``auto`` resolved by the caller).
    mode : {"exact", "paper", "bands", "off"}
        Guidance mode; "off" flies the start direction; "bands" steers by the DAA bands
        (`guidance.bands`: the regions, margin and look-ahead are not used).
    guidance_every : int
        Guidance runs on the steps ``k`` with ``k % guidance_every == 0``.
    look_ahead_s : float
        Conflicts entered later than this are ignored, s.
    bank_limit_rad, pitch_limit_rad : float
        Command limits, rad; the pitch limit also bounds the flight path (exact mode).
    nominal_direction : array_like, shape (3,)
        Fixed nominal unit direction when there is no goal (used as given).
    start_velocity : array_like, shape (3,)
        The start velocity: the direction flown until guidance first runs.
    goal : array_like, shape (3,), optional
        Fly towards this point (m) until within ``goal_capture_m``, then hold the
        direction flown at that moment.
    goal_capture_m : float, optional
        Capture distance of the goal, m (required with a goal).
    seed : int
        Seed of the paper mode's perturbation.
    inflation : guidance.prediction.Inflation, optional
        Grow each target's region by its estimate's uncertainty (the covariances given
        to `guide`) with these z-scores; None: the true-size regions.
    orientations : sequence, optional
        Each target slot's region orientation: None (aligned with x, y, z), a rotation
        matrix (3, 3) (guidance.orientation) or "velocity" (the frame of the slot's
        reported velocity at each guidance run, held over the straight-line prediction).
        None for the whole argument, or every slot None: aligned, today's code path.
    """

    def __init__(
        self,
        gains: TrackerGains,
        *,
        speed_mps: float,
        semi_axes,
        margin: float,
        mode: str,
        guidance_every: int,
        look_ahead_s: float,
        bank_limit_rad: float,
        pitch_limit_rad: float,
        nominal_direction,
        start_velocity,
        goal=None,
        goal_capture_m: float | None = None,
        seed: int = 0,
        inflation: Inflation | None = None,
        orientations=None,
    ) -> None:
        if mode not in MODES:
            raise ValueError(f"mode must be one of {', '.join(MODES)}, got {mode!r}")
        if isinstance(guidance_every, bool) or not isinstance(guidance_every, int):
            raise ValueError(f"guidance_every must be an integer >= 1, got {guidance_every!r}")
        if guidance_every < 1:
            raise ValueError(f"guidance_every must be an integer >= 1, got {guidance_every!r}")
        if goal is not None and not (goal_capture_m is not None and goal_capture_m > 0):
            raise ValueError(f"a goal needs goal_capture_m > 0, got {goal_capture_m!r}")
        self.tracker = Tracker(gains, bank_limit_rad, pitch_limit_rad)
        self.bank_limit = float(bank_limit_rad)
        #: bands mode: each slot's alert level at the previous update (the early times)
        self.alert_levels = np.zeros(len(np.asarray(semi_axes, float).reshape(-1, 3)), int)
        self.speed = float(speed_mps)
        self.axes = np.asarray(semi_axes, float).reshape(-1, 3)
        self.margin = float(margin)
        self.mode = mode
        self.every = guidance_every
        self.look_ahead = float(look_ahead_s)
        self.pitch_limit = float(pitch_limit_rad)
        self.seed = int(seed)
        self.inflation = inflation
        self.rotations, self.by_velocity = _orientations(orientations, len(self.axes))
        #: the orientations (N, 3, 3) guidance used at its latest run (None: aligned)
        self.rotations_used: np.ndarray | None = self.rotations
        #: the semi-axes (N, 3) guidance avoided at its latest run, before the margin
        self.axes_used = self.axes
        self.nominal = np.asarray(nominal_direction, float)  # as given: a unit vector
        self.goal = None if goal is None else np.asarray(goal, float)
        self.goal_capture = None if goal_capture_m is None else float(goal_capture_m)
        v0 = np.asarray(start_velocity, float)
        self.direction = v0 / float(np.linalg.norm(v0))
        self._d = self.direction.tolist()
        self.decision: Decision | None = None  # the latest decision (None: no target known)
        self.goal_reached_k: int | None = None  # the step the goal was captured on
        self._held: np.ndarray | None = None  # the nominal held after the goal
        self._own_velocity = v0
        #: ``(args, common)`` of `guidance.resolve` at the latest run with a target known
        #: (None otherwise): what a caller that checks the decision re-plans with
        self.plan_inputs: tuple[tuple, dict] | None = None

    def nominal_at(self, k: int, p_own: np.ndarray) -> np.ndarray:
        """Where the UAV wants to fly at step ``k``: the fixed nominal, or towards the goal
        until it is within ``goal_capture_m``, then on along the direction it had then."""
        if self.goal is None:
            return self.nominal
        if self._held is not None:
            return self._held
        d = self.goal - p_own
        norm = float(np.linalg.norm(d))
        if norm <= self.goal_capture:
            self.goal_reached_k = k
            own_v = self._own_velocity
            self._held = own_v / float(np.linalg.norm(own_v))
            return self._held
        return d / norm

    def guide(
        self,
        k: int,
        own: np.ndarray,
        reports: np.ndarray,
        known: np.ndarray,
        covariances: np.ndarray | None = None,
        turn_rates: np.ndarray | None = None,
    ) -> bool:
        """Run guidance if step ``k`` is a guidance step; True if it ran.

        ``own`` (10,): x, y, z, vx, vy, vz, psi, theta, phi, V_H (SI, ENU); ``reports``
        (N, 6): each slot's reported (or estimated) position and velocity; ``known`` (N,)
        bool: which slots guidance may use; ``covariances`` (N, 6, 6): each one's
        uncertainty (None: exact), which grows the regions when ``inflation`` is set;
        ``turn_rates`` (N,) rad/s: each one's estimated turn rate for the turning
        prediction (None: constant velocity; module notes of `predicted_args`).
        After a run, ``direction`` is the new desired unit direction and ``decision`` the
        `Decision` (None when no target is known: the direction is then the nominal one).
        """
        if self.mode == "off" or k % self.every:
            return False
        speed = self.speed
        axes = self.axes
        p_own, v_own = own[:3], own[3:6]
        rots = self.rotations
        if self.by_velocity is not None:
            rots = rots.copy()
            rots[self.by_velocity] = velocity_frames(reports[self.by_velocity, 3:])
        self.rotations_used = rots
        if rots is not None and covariances is not None and self.inflation is not None:
            # the uncertainty in each region's own axes (position and velocity blocks)
            big = np.zeros((len(rots), 6, 6))
            big[:, :3, :3] = rots
            big[:, 3:, 3:] = rots
            covariances = np.einsum("nji,njk,nkl->nil", big, covariances, big)
        if covariances is not None and self.inflation is not None and len(axes):
            # a velocity error counts until the closest approach (within the look-ahead)
            r = p_own - reports[:, :3]
            v = v_own - reports[:, 3:]
            vv = np.einsum("ij,ij->i", v, v)
            rv = np.einsum("ij,ij->i", r, v)
            horizon = np.where(vv > 0, -rv / np.where(vv > 0, vv, 1.0), 0.0)
            horizon = np.clip(horizon, 0.0, self.look_ahead)
            axes = inflated_semi_axes(axes, covariances, self.inflation, horizon)
        self.axes_used = axes
        self._own_velocity = v_own
        nominal = self.nominal_at(k, p_own)
        flags = known.tolist()  # any() and all() of a few flags: cheaper as a list
        if any(flags):
            every = all(flags)
            rep = reports if every else reports[known]
            args = (p_own, speed, nominal, rep[:, :3], rep[:, 3:])
            args += (axes if every else axes[known],)
            common = dict(look_ahead_s=self.look_ahead, margin=self.margin, current=v_own / speed)
            if turn_rates is not None and self.mode != "bands":
                w = np.asarray(turn_rates, float)
                common["turn_rates"] = w.copy() if every else w[known]
            if rots is not None:  # the regions' orientations (bands mode has none)
                common["rotations"] = rots if every else rots[known]
            if self.mode == "bands":
                prev = self.alert_levels if every else self.alert_levels[known]
                dec, levels = resolve_bands(
                    p_own,
                    v_own,
                    nominal,
                    rep[:, :3],
                    rep[:, 3:],
                    self.bank_limit,
                    self.pitch_limit,
                    previous=prev,
                )
                self.alert_levels = np.where(known, 0, self.alert_levels)
                self.alert_levels[known] = levels
                self.plan_inputs = None  # no re-planning at another margin
            else:
                dec = self.decide(args, common)
                self.plan_inputs = (args, common)
            direction = dec.direction
        else:
            dec = None
            direction = nominal
            self.plan_inputs = None
        self.decision = dec
        self.direction = direction
        self._d = direction.tolist()
        return True

    def decide(self, args: tuple, common: dict) -> Decision:
        """Guidance's decision on `plan_inputs`-shaped ``(args, common)``: `resolve` in
        this mode and seed, then in exact mode the flight-path envelope (fly only what
        the pitch limit lets it hold). What `guide` runs; a caller that checks a
        decision re-plans with it (another margin in ``common``). With ``turn_rates`` in
        ``common`` the targets are first replaced by `predicted_args`' lines."""
        if "turn_rates" in common:
            args = self.predicted_args(args, common)
            common = {key: v for key, v in common.items() if key != "turn_rates"}
        dec = resolve(*args, mode=self.mode, seed=self.seed, **common)
        if self.mode == "exact":
            dec = constrain_flight_path(dec, *args, max_flight_path_rad=self.pitch_limit, **common)
        return dec

    @staticmethod
    def predicted_args(args: tuple, common: dict) -> tuple:
        """``args`` with the targets as the straight-line conflict test sees them.

        Without ``turn_rates`` in ``common`` (constant-velocity prediction) ``args`` as
        given. With them (the turning prediction) each turning target's position and
        velocity are replaced by the line tangent to its predicted arc where the arc
        comes closest to the own UAV flying on at its current velocity, within the
        look-ahead, in the metric of the margined regions
        (`guidance.prediction.tangent_lines`): exact there, approximate before and after.
        """
        w = common.get("turn_rates")
        if w is None:
            return args
        p_own, speed, nominal, P, V, axes = args
        v_own = speed * np.asarray(common["current"], float)
        S = np.asarray(axes, float) * common["margin"]
        P2, V2 = tangent_lines(p_own, v_own, P, V, w, S, common["look_ahead_s"])
        return (p_own, speed, nominal, P2, V2, axes)

    @property
    def held_nominal(self) -> np.ndarray | None:
        """The nominal direction held since the goal was captured (None before)."""
        return self._held

    @property
    def held_direction(self) -> list[float]:
        """The direction the tracker flies now, as the list `command` passes it."""
        return self._d

    def replace_decision(self, dec: Decision) -> None:
        """Fly ``dec`` instead of the decision the latest `guide` took (a caller that
        checked it, e.g. the cosim master's plant-verified look-ahead)."""
        self.decision = dec
        self.direction = dec.direction
        self._d = dec.direction.tolist()

    def branch(
        self,
        dec: Decision,
        *,
        tracker: Tracker,
        semi_axes,
        margin: float,
        held_nominal,
        slots: Sequence[int] | None = None,
    ) -> FlightComputer:
        """A flight computer with this one's settings that goes on from ``dec``: flying
        its direction with ``tracker``, against targets of ``semi_axes`` (true, m,
        (M, 3)) at ``margin``, the nominal held since the goal ``held_nominal`` (None:
        not captured yet). What a fly-ahead steps (cosim.lookahead.flyahead): the same
        guidance, nominal and tracker law as this one, on a copy. Its M target slots are
        this one's ``slots`` (the targets known when it branches; None: all of them), so
        each keeps its region's orientation."""
        other = FlightComputer.__new__(FlightComputer)
        other.__dict__.update(self.__dict__)
        if self.rotations is not None:
            idx = list(range(len(self.axes)) if slots is None else slots)
            if len(idx) != len(np.reshape(semi_axes, (-1, 3))):
                raise ValueError(
                    f"branch: {len(idx)} slots for {len(np.reshape(semi_axes, (-1, 3)))} "
                    "targets' semi-axes"
                )
            other.rotations = self.rotations[idx]
            by_velocity = None if self.by_velocity is None else self.by_velocity[idx]
            other.by_velocity = (
                by_velocity if by_velocity is not None and by_velocity.any() else None
            )
            other.rotations_used = other.rotations
        other.tracker = tracker
        other.axes = np.asarray(semi_axes, float).reshape(-1, 3)
        other.margin = float(margin)
        other._held = held_nominal
        other.plan_inputs = None
        other.replace_decision(dec)
        return other

    @property
    def status(self) -> str:
        """The latest guidance status (a name of `STATUS_CODES`)."""
        if self.mode == "off":
            return "off"
        if self.decision is None:
            return "blind" if len(self.axes) else "clear"
        return self.decision.status

    def command(self, psi: float, theta: float, phi: float, V_H: float) -> tuple[float, float]:
        """``(phi_com, theta_com)``, rad, to fly the held direction from this state."""
        return self.tracker.command(self._d, psi, theta, phi, V_H)
