"""Manoeuvring targets' true tracks flown by the built-in plant FMU in the kernel's loop.

:func:`cosim.traffic.true_positions` judges a run against each manoeuvring target's true
track, sampled on a grid of ``cosim.traffic.TRUE_TRACK_S``. :func:`install` gives it
:func:`plant_flight`: the built-in plant with the own UAV inactive, the target in slot 1,
stepped by ``cosim_fly`` (``stepper.c``) with no Python between the steps. Without the
kernel library :mod:`cosim.traffic` flies :class:`plant.model.TargetMotion`, whose
numbers are the FMU's to the bit.
"""

from __future__ import annotations

import threading

import numpy as np

from cosim import traffic
from cosim.errors import InputError, RunError
from cosim.kernel.binding import fly, library
from cosim.slaves.base import builtin_fmu, target_output_names, target_parameters
from cosim.slaves.fmu import FMUSlave

__all__ = ["install", "plant_flight"]

_SLAVES = threading.local()  # each thread's plant instance, reset between tracks


def _slave() -> FMUSlave | None:
    slave = getattr(_SLAVES, "slave", None)
    if slave is None:
        try:
            slave = FMUSlave(builtin_fmu(2), name="true track")
        except (RunError, InputError):  # no FMU: traffic flies the Python model
            return None
        slave.configure([], target_output_names(1))
        _SLAVES.slave = slave
    return slave


def plant_flight(p0, v, manoeuvres, start_s: float, h: float, n: int) -> np.ndarray | None:
    """A target's outputs ``x, y, z, vx, vy, vz`` (n + 1, 6) at ``start_s + j h``, flown
    from ``p0`` (m) at ``v`` (m/s) with ``manoeuvres`` (:class:`plant.model.Manoeuvre`)
    by the built-in plant FMU with sub-steps of at most ``h``; None when the kernel
    library or the FMU is not available. RunError if the FMU fails a step."""
    lib, _ = library()
    slave = None if lib is None else _slave()
    if slave is None:
        return None
    params = target_parameters(1, p0, v, manoeuvres)
    params.update(ownship_active=False, max_substep=h)
    slave.setup(start_s, params)
    rows, failed, status = fly(lib, slave.c_interface(), start_s, h, n)
    if failed:
        raise RunError(
            f"the built-in plant failed flying a target's true track (step {failed}, "
            f"status {status}{': ' + '; '.join(slave.messages) if slave.messages else ''})"
        )
    return rows


def install() -> bool:
    """Give :mod:`cosim.traffic` the plant's flight of true tracks; False (and the Python
    model stays) when there is no kernel library."""
    lib, _ = library()
    traffic.use_plant_flight(None if lib is None else plant_flight)
    return lib is not None
