"""The controller side of the master: guidance and tracker behind one seam.

- :mod:`cosim.controller.base`: the :class:`Controller` protocol and `GuidanceUpdate`;
- :mod:`cosim.controller.builtin`: :class:`PythonController`, guidance and the tracker in
  Python (`guidance.flight.FlightComputer`);
- :mod:`cosim.controller.factory`: :func:`make_controller`, from a scenario.
"""

from __future__ import annotations

from cosim._face import lazy_face

__all__ = [
    "Controller",
    "GuidanceUpdate",
    "PythonController",
    "make_controller",
]

_WHERE = {
    "Controller": "cosim.controller.base",
    "GuidanceUpdate": "cosim.controller.base",
    "PythonController": "cosim.controller.builtin",
    "make_controller": "cosim.controller.factory",
}

__getattr__, __dir__ = lazy_face(__name__, _WHERE)
