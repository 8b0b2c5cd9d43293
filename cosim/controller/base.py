"""The Controller seam of the master: what turns the own state into commands.

The master (:mod:`cosim.master`) owns the plant, the data link and the observers; a
:class:`Controller` owns guidance and the tracker. Each step ``k`` at ``t = t0 + k h``
(never summed), after the plant's outputs are read and the data link has decided what
is known:

1. ``guide(k, t, own, reports, known)``: the own state ``own`` (10,) ``x, y, z, vx, vy,
   vz, psi, theta, phi, V_H`` (SI, ENU, psi from +x counter-clockwise), each target
   slot's reported position and velocity ``reports`` (N, 6) and the ``known`` flags (N,);
   returns a :class:`GuidanceUpdate` on the steps that carry a guidance decision (the
   log's ``/guidance`` rate), else None;
2. ``command(own)``: ``(phi_com, theta_com)`` (rad) for the plant over ``[t, t + h)``,
   from the same state (``own`` as a list of Python floats).

``setup(scenario)`` comes once before step 0, ``terminate()`` once at the end (also
after a fault; it must not raise). Optional attributes: ``verify`` (the look-ahead the
controller flies, ``plant`` | ``model`` | ``off``; missing means off), ``notes``
(sentences for the run's warnings), read after ``setup``, and ``next_guidance(k)``: the
first step after ``k`` on which ``guide`` may return a decision (None: not before the
data link's next update, or never); between the two the master calls only ``command``
(missing: ``guide`` every step). Implementations:
:mod:`cosim.controller.builtin` (guidance and tracker in Python) and
:mod:`cosim.controller.fmu` (a controller FMU through a controller map).
"""

from __future__ import annotations

from typing import NamedTuple, Protocol

import numpy as np

import guidance
from cosim.scenario import Scenario

__all__ = ["Controller", "GuidanceUpdate"]


class GuidanceUpdate(NamedTuple):
    """One guidance decision, as the master logs it.

    ``decision``: the `guidance.Decision` (None when no target was known);
    ``direction``: the desired unit direction from this step on (a new array each
    update); ``goal_reached``: the goal was captured at this update; ``verify``: the
    `cosim.lookahead.verify.VerifyReport` when the built-in controller flew the plan ahead
    first (``guidance.verify``), else None; ``picture``: the
    `guidance.prediction.TargetPicture` guidance decided on when the link has report
    errors or an estimator (the log's ``/estimates``), else None.
    """

    decision: guidance.Decision | None
    direction: np.ndarray
    goal_reached: bool = False
    verify: object | None = None
    picture: object | None = None


class Controller(Protocol):
    """Guidance and tracker as one object the master steps (module notes)."""

    name: str
    provenance: dict[str, str]
    #: a sentence when the controller has no guidance outputs (the log then has no
    #: /guidance topic and says so), else None
    guidance_note: str | None

    def setup(self, scenario: Scenario) -> None: ...
    def guide(
        self, k: int, t: float, own: np.ndarray, reports: np.ndarray, known: np.ndarray
    ) -> GuidanceUpdate | None: ...
    def command(self, own: list[float]) -> tuple[float, float]: ...
    def terminate(self) -> None: ...
