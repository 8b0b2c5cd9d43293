"""The tracker's two loops as named python-control block diagrams.

`guidance.design.loops` builds them from a gain set; this module holds the containers,
the reference block the tracker implements today (`tracker_reference`) and the
assembly with ``control.interconnect``. Every part is a discrete ``control.StateSpace``
(``dt`` = the communication step ``h``) with named inputs, outputs and states, and the
closed loop is assembled by signal name, so any part can be swapped for another with
the same signals -- a reference-shaping block in particular (`TrackerLoop.with_reference`).

Block diagram (heading; flight path in brackets)::

    psi_ref ->[reference]-> psi_r, psi_r_rate ->[controller]-> w_com ->[plant]-+-> psi
   (gamma_ref)           (gamma_r, gamma_r_rate)    ^        (theta_com)      |  (theta)
                                                    +--- psi, w (theta) ------+

``controller`` is the tracker's law (and the data-path delay, if any), ``plant`` the
ZOH-sampled actuator lag and kinematics, ``reference`` what the tracker makes of the
reference before the law sees it.

Signals (SI, rad and rad/s)
---------------------------
psi_ref, gamma_ref
    The heading and flight-path references guidance gives the tracker
    (`guidance.tracker.Tracker.command_angles`): the closed loop's input.
psi_r, psi_r_rate, gamma_r, gamma_r_rate
    The reference the feedback law tracks and its rate, as the reference block makes
    them from ``psi_ref``/``gamma_ref``: in ``tracker.py`` the (extrapolated)
    ``psi_ref`` and the ``psi_ref_rate`` of the law, after the rate estimate.
w_com
    ``tan(phi_com)``: the heading loop is designed in the turn-rate-equivalent bank
    ``w = tan(phi)`` (``psi' = g w / V_H`` holds at any bank; the bank lag
    ``w' = (w_com - w) / tau_phi`` is its linearisation about wings level, where
    ``w = phi`` to first order). The tracker returns ``phi_com = atan(w_com)``.
w, psi
    ``tan(phi)`` and heading: the plant's outputs the heading controller reads.
theta_com, theta
    Pitch (flight-path) command and flight-path angle.

States are named too: the plant's ``psi, w`` (``theta``); the controller's ``z_psi``
(``z_gamma``), the integrated error if the gains have integral action, and
``p_1 .. p_m`` (``q_1 .. q_m``), the commands it sent ``j`` steps ago; the reference
block's ``psi_ref_prev`` (``gamma_ref_prev``) for the rate estimate. In an
interconnected system a state is named ``<block>_<state>``, e.g. ``heading_plant_psi``.

A data-path delay of ``d`` steps (the command computed at ``t_k`` applied from
``t_{k+d}``) is part of the controller block: its output ``w_com`` is then ``p_d``, the
command sent ``d`` steps ago, and it keeps ``max(d, len(gains.k_bank_delay))`` stored
commands. The tracker's memory and the data path hold the same values, so one chain of
states serves both; a separate delay block would add ``d`` pole-zero cancellations at
``z = 0`` to the loop, a non-minimal realisation on which python-control's polynomial
margins go further wrong. The plant is the ZOH-sampled actuator and kinematics alone.

The reference path of ``tracker.py`` (`tracker_reference`)
----------------------------------------------------------
The law uses the reference rate as feed-forward: ``w_ff = psi_ref_rate V_H / g``
(the steady turn at that rate) for heading, ``gamma_ff = gamma_ref + tau_theta
gamma_ref_rate`` (the pitch command that leads the lag ``tau_theta`` of the tracker's
gains) for flight path; the stored commands are fed back as deviations from them. In
`Tracker.command` the rate is estimated: a reference change ``delta`` that arrives
``n`` steps after the previous one, ``n h <= rate_window_s``, gives the rate
``delta / (n h)``, used for ``n`` steps while the reference is extrapolated with it;
a change that comes later than that, or implies a heading rate beyond
``g tan(bank_limit) / V_H`` (flight-path rate beyond ``g / V_H``), is taken as a step
(zero rate). Linear and time-invariant at the step ``h`` are its two limits:

- ``rate_estimate=True``: a reference that guidance updates every step by changes
  below those limits: ``psi_r = psi_ref``, ``psi_r_rate = (psi_ref_k - psi_ref_{k-1})
  / h``, a backward difference (a ramp gets its exact rate; a small step a one-step
  rate pulse, which kicks the command). Exact while the changes keep coming every
  step; the first change after a hold of ``n > 1`` steps gets ``delta / (n h)``, or
  zero beyond ``rate_window_s``, where this block gives ``delta / h``;
- ``rate_estimate=False``: references the tracker takes as steps -- a heading change
  of more than ``h g tan(bank_limit) / V_H`` in one step (3.0e-4 rad at 187 m/s,
  h = 0.01 s, a 30 deg bank limit), a flight-path change of more than ``h g / V_H``
  (5.2e-4 rad), or any change with ``rate_window_s=0``: ``psi_r = psi_ref``, zero
  rate. The step metrics of `guidance.design.analyze_gains` are this case.

A guidance update slower than ``h`` (rate held and extrapolated over ``n`` steps) is
multirate and in neither. Saturation (bank and pitch limits, the feed-forward's clamp)
and the heading wrap are left out: the models are the small-signal tracker.

Extending: a reference shaper
-----------------------------
Any discrete ``StateSpace`` on the same step with input ``psi_ref`` and outputs
``psi_r, psi_r_rate`` (``gamma_ref`` -> ``gamma_r, gamma_r_rate``) replaces the
reference block; the open loop does not change::

    shaper = control.ss(A, B, C, D, h, inputs=["psi_ref"],
                        outputs=["psi_r", "psi_r_rate"], name="heading_shaper")
    heading = loops(gains).heading.with_reference(shaper)
    control.step_response(heading.closed_loop).plot()

Margins
-------
``open_loop`` is broken at the plant input, after the data path: input ``w_com``,
output ``w_com_fb``, the command the controller returns, negated so that ``open_loop``
is the loop transfer ``L`` of negative feedback (``1 / (1 + L)``; ``control.feedback(
open_loop)`` closes it). It has the transfer and the number of states of
`guidance.design.LoopReport.loop`, and `TrackerLoop.margins` gives the report's
margins. ``control.stability_margins(open_loop, method="poly", epsw=1e-6 / h)`` gives
the same for the undelayed loops without integral action, except the gain margin,
which sits at the Nyquist frequency ``pi / h`` there and which python-control leaves
out (inf); the default ``method='best'`` warns and misses crossings
(`guidance.design.loop_margins` says why, with numbers).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from guidance.gains import TrackerGains
from guidance.loop_margins import LoopMargins, loop_margins

if TYPE_CHECKING:
    import control

__all__ = [
    "FLIGHT_PATH_SIGNALS",
    "HEADING_SIGNALS",
    "LoopSignals",
    "TrackerLoop",
    "TrackerLoops",
    "passthrough_reference",
    "tracker_reference",
]


@dataclass(frozen=True)
class LoopSignals:
    """Signal names of one loop (module docstring).

    Attributes
    ----------
    reference : str
        Closed-loop input, the reference guidance gives (``psi_ref``).
    tracked, tracked_rate : str
        The reference block's outputs, the controller's reference inputs
        (``psi_r``, ``psi_r_rate``).
    command : str
        Controller output, plant input (``w_com``).
    output : str
        The controlled angle, closed-loop output (``psi``).
    measured : tuple of str
        Plant outputs the controller reads (``psi``, ``w``).
    """

    reference: str
    tracked: str
    tracked_rate: str
    command: str
    output: str
    measured: tuple[str, ...]

    @property
    def feedback(self) -> str:
        """Output name of the open loop: the returned command, negated."""
        return f"{self.command}_fb"

    @property
    def controller_inputs(self) -> tuple[str, ...]:
        """Controller inputs in order: reference, its rate, then the measured outputs."""
        return (self.tracked, self.tracked_rate, *self.measured)


HEADING_SIGNALS = LoopSignals("psi_ref", "psi_r", "psi_r_rate", "w_com", "psi", ("psi", "w"))
FLIGHT_PATH_SIGNALS = LoopSignals(
    "gamma_ref", "gamma_r", "gamma_r_rate", "theta_com", "theta", ("theta",)
)


def tracker_reference(
    signals: LoopSignals,
    step_s: float,
    *,
    time_constant_s: float,
    rate_estimate: bool = True,
    name: str | None = None,
) -> control.StateSpace:
    """The reference path of ``tracker.py`` for one loop, linear (module docstring).

    The reference passes as it is; its rate for the feed-forward is the tracker's
    low-pass ``w_hat`` (time constant ``time_constant_s``) of the backward difference,
    as for a reference that rotates and is updated every step (``rate_estimate``), or 0,
    as for the references the tracker takes as steps (the first change after a pause, a
    wobble, a change faster than any turn). The rate clamp is left out.

    Parameters
    ----------
    signals : LoopSignals
        `HEADING_SIGNALS` or `FLIGHT_PATH_SIGNALS`.
    step_s : float
        Communication step h, s (the block's ``dt``).
    time_constant_s : float
        ``T_w`` (`guidance.tracker.reference_time_constants`), s.
    rate_estimate : bool
        With the rate estimate (True) or without (False: a pass-through).
    name : str, optional
        System name; ``"<loop>_reference"`` by default.

    Returns
    -------
    control.StateSpace
        Input ``signals.reference``; outputs ``signals.tracked, signals.tracked_rate``;
        states ``<reference>_w`` (the estimate) and ``<reference>_prev`` with the rate
        estimate, none without.
    """
    import control

    h = float(step_s)
    if name is None:
        name = f"{_loop_name(signals)}_reference"
    if not rate_estimate:
        return passthrough_reference(signals, h, name=name)
    ref = signals.reference
    b = h / float(time_constant_s)
    # X = [w, u_prev]; w+ = (1 - b) w + (b / h) (u - u_prev); outputs u and w+
    A = [[1.0 - b, -b / h], [0.0, 0.0]]
    B = [[b / h], [1.0]]
    C = [[0.0, 0.0], [1.0 - b, -b / h]]
    D = [[1.0], [b / h]]
    return control.ss(
        A,
        B,
        C,
        D,
        h,
        states=[f"{ref}_w", f"{ref}_prev"],
        inputs=[ref],
        outputs=[signals.tracked, signals.tracked_rate],
        name=name,
    )


def passthrough_reference(
    signals: LoopSignals, step_s: float, *, name: str | None = None
) -> control.StateSpace:
    """A reference block with no shaping and no rate: ``psi_r = psi_ref``, zero rate
    (the feedback loop alone, as the design report's step metrics describe it)."""
    import control

    if name is None:
        name = f"{_loop_name(signals)}_passthrough"
    return control.ss(
        np.zeros((0, 0)),
        np.zeros((0, 1)),
        np.zeros((2, 0)),
        [[1.0], [0.0]],
        float(step_s),
        inputs=[signals.reference],
        outputs=[signals.tracked, signals.tracked_rate],
        name=name,
    )


@dataclass(frozen=True, eq=False)
class TrackerLoop:
    """One loop of the tracker: its named parts and the two systems assembled from them.

    Attributes
    ----------
    name : str
        ``"heading"`` or ``"flight_path"``.
    signals : LoopSignals
        The signal names.
    plant : control.StateSpace
        ZOH-sampled actuator lag and kinematics: ``command`` in, ``measured`` out.
    controller : control.StateSpace
        The tracker's linear law and the data-path delay: ``tracked, tracked_rate,
        *measured`` in, ``command`` (as the plant receives it) out. Saturation and
        anti-windup, inactive for small signals, are left out.
    reference : control.StateSpace
        ``reference`` in, ``tracked, tracked_rate`` out (`tracker_reference`, or a
        block given to `with_reference`).
    open_loop : control.LinearICSystem
        Loop transfer broken at the plant input: ``command`` in, ``feedback`` (the
        command the controller returns, negated) out. ``control.feedback(open_loop)``
        closes it again.
    closed_loop : control.LinearICSystem
        ``reference`` in, ``output`` out: reference block, controller and plant
        connected by name.
    """

    name: str
    signals: LoopSignals
    plant: control.StateSpace
    controller: control.StateSpace
    reference: control.StateSpace
    open_loop: control.StateSpace
    closed_loop: control.StateSpace

    @classmethod
    def from_parts(
        cls,
        name: str,
        signals: LoopSignals,
        plant: control.StateSpace,
        controller: control.StateSpace,
        reference: control.StateSpace,
    ) -> TrackerLoop:
        """Assemble the open and closed loop from named parts with ``control.interconnect``.

        Raises
        ------
        ValueError
            A part is not a discrete ``StateSpace`` on the plant's step, or lacks the
            inputs and outputs ``signals`` names.
        """
        import control

        dt = plant.dt
        _check_part("plant", plant, dt, [signals.command], signals.measured)
        _check_part("controller", controller, dt, signals.controller_inputs, [signals.command])
        _check_part(
            "reference", reference, dt, [signals.reference], [signals.tracked, signals.tracked_rate]
        )
        if signals.output not in signals.measured:
            raise ValueError(f"output {signals.output!r} must be one of {signals.measured}")
        open_loop = control.interconnect(
            [controller, plant],
            connections=[[f"{controller.name}.{y}", f"{plant.name}.{y}"] for y in signals.measured],
            inplist=[f"{plant.name}.{signals.command}"],
            outlist=[f"-{controller.name}.{signals.command}"],
            inputs=[signals.command],
            outputs=[signals.feedback],
            ignore_inputs=[signals.tracked, signals.tracked_rate],
            name=f"{name}_open_loop",
        )
        closed_loop = _closed_loop(name, signals, plant, controller, reference)
        return cls(name, signals, plant, controller, reference, open_loop, closed_loop)

    def with_reference(self, reference: control.StateSpace) -> TrackerLoop:
        """The same loop with another reference block (a reference shaper, say).

        ``reference`` must be a discrete ``StateSpace`` on the same step with input
        ``signals.reference`` and outputs ``signals.tracked, signals.tracked_rate``; the
        open loop does not change.
        """
        _check_part(
            "reference",
            reference,
            self.plant.dt,
            [self.signals.reference],
            [self.signals.tracked, self.signals.tracked_rate],
        )
        closed_loop = _closed_loop(self.name, self.signals, self.plant, self.controller, reference)
        return dataclasses.replace(self, reference=reference, closed_loop=closed_loop)

    def margins(self) -> LoopMargins:
        """The margins of ``open_loop`` as `guidance.design.analyze_gains` reports them."""
        return loop_margins(self.open_loop)


@dataclass(frozen=True, eq=False)
class TrackerLoops:
    """Both loops of a gain set on a plant (`guidance.design.loops`).

    Attributes
    ----------
    heading, flight_path : TrackerLoop
        The two loops.
    gains : TrackerGains
        The gains of the controllers.
    tau_phi_s, tau_theta_s, step_s, speed_mps : float
        The plant's lags, the step (``gains.step_s``) and the horizontal speed V_H.
    delay_steps : int
        The plant's data-path delay, steps.
    rate_estimate : bool
        Whether the reference blocks estimate the rate (`tracker_reference`).
    """

    heading: TrackerLoop
    flight_path: TrackerLoop
    gains: TrackerGains
    tau_phi_s: float
    tau_theta_s: float
    step_s: float
    speed_mps: float
    delay_steps: int
    rate_estimate: bool

    def __iter__(self):
        """Iterate over ``(heading, flight_path)``."""
        return iter((self.heading, self.flight_path))


def _loop_name(signals: LoopSignals) -> str:
    if signals == HEADING_SIGNALS:
        return "heading"
    if signals == FLIGHT_PATH_SIGNALS:
        return "flight_path"
    return signals.output


def _closed_loop(
    name: str,
    signals: LoopSignals,
    plant: control.StateSpace,
    controller: control.StateSpace,
    reference: control.StateSpace,
) -> control.StateSpace:
    import control

    return control.interconnect(
        [reference, controller, plant],
        inputs=[signals.reference],
        outputs=[signals.output],
        name=f"{name}_closed_loop",
    )


def _check_part(role: str, sys: object, dt: object, inputs: object, outputs: object) -> None:
    import control

    if not isinstance(sys, control.StateSpace):
        raise ValueError(f"{role} must be a control.StateSpace, got {type(sys).__name__}")
    if isinstance(dt, bool) or not isinstance(dt, int | float) or not dt > 0:
        raise ValueError(f"the plant must be discrete with a step dt > 0, got dt={dt!r}")
    if sys.dt != dt:
        raise ValueError(f"{role} has dt={sys.dt!r}, the plant dt={dt!r}")
    if list(sys.input_labels) != list(inputs):
        raise ValueError(f"{role} inputs must be {list(inputs)}, got {sys.input_labels}")
    if list(sys.output_labels) != list(outputs):
        raise ValueError(f"{role} outputs must be {list(outputs)}, got {sys.output_labels}")
