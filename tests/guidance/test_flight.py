"""guidance.flight.FlightComputer (the built-in controller and the controller FMU fly it)
and Tracker.prime (the delayed design's first command in flight)."""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest

from guidance.design import design_gains
from guidance.flight import STATUS_CODES, FlightComputer, status_name
from guidance.tracker import Tracker

SPEED = 187.0


@functools.cache
def gains(delay_steps: int = 0):
    return design_gains(0.5, 0.5, 0.01, SPEED, delay_steps=delay_steps)


def computer(**kw):
    args = dict(
        speed_mps=SPEED,
        semi_axes=[[2000.0, 1500.0, 1000.0]],
        margin=1.05,
        mode="exact",
        guidance_every=10,
        look_ahead_s=120.0,
        bank_limit_rad=math.radians(60),
        pitch_limit_rad=math.radians(45),
        nominal_direction=[1.0, 0.0, 0.0],
        start_velocity=[SPEED, 0.0, 0.0],
    )
    args.update(kw)
    return FlightComputer(gains(), **args)


def test_guidance_runs_on_its_steps_and_reports_a_status():
    fc = computer()
    own = np.array([0.0, 0, 0, SPEED, 0, 0, 0, 0, 0, SPEED])
    reports = np.array([[5000.0, 0, 0, 0, 0, 0]])
    assert fc.status == "blind"  # a slot, nothing known yet
    assert not fc.guide(3, own, reports, np.array([True]))  # not a guidance step
    assert fc.guide(10, own, reports, np.array([False]))  # a step, nothing known
    assert fc.decision is None and fc.status == "blind"
    assert fc.guide(20, own, reports, np.array([True]))
    assert fc.status == "avoiding" and STATUS_CODES[fc.status] == 1
    assert abs(np.linalg.norm(fc.direction) - 1) < 1e-12 and fc.direction[0] < 1
    phi, theta = fc.command(0.0, 0.0, 0.0, SPEED)
    assert math.isfinite(phi) and math.isfinite(theta)
    off = computer(mode="off")
    assert not off.guide(0, own, reports, np.array([True])) and off.status == "off"
    assert status_name(3) == "infeasible" and status_name(9) == "unknown 9"


def test_bad_settings_are_refused():
    with pytest.raises(ValueError, match="mode must be one of"):
        computer(mode="fast")
    with pytest.raises(ValueError, match="guidance_every must be an integer >= 1"):
        computer(guidance_every=0)
    with pytest.raises(ValueError, match="goal needs goal_capture_m > 0"):
        computer(goal=[1e4, 0, 0])


def test_prime_sets_the_command_in_flight_of_a_delayed_design():
    delayed = gains(1)
    lim = math.radians(60), math.radians(45)
    state = (0.0, -0.5, 0.0, SPEED)  # flying straight, diving at 0.5 rad
    cold, primed = Tracker(delayed, *lim), Tracker(delayed, *lim)
    primed.prime(0.0, -0.5)
    direction = [math.cos(0.5), 0.0, -math.sin(0.5)]
    a, b = cold.command(direction, *state), primed.command(direction, *state)
    assert b[1] == pytest.approx(-0.5, abs=1e-9)  # in trim: it keeps the pitch
    assert abs(a[1] - b[1]) > 1e-3  # unprimed, it corrects a pitch-up it never sent
    plain = Tracker(gains(), *lim)
    before = plain.command(direction, *state)
    plain.reset()
    plain.prime(0.3, 0.2)  # no delay memory: nothing changes
    assert plain.command(direction, *state) == before
