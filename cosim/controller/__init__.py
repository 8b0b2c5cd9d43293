"""The controller side of the master: guidance and tracker behind one seam.

- :mod:`cosim.controller.base`: the :class:`Controller` protocol and `GuidanceUpdate`;
- :mod:`cosim.controller.builtin`: :class:`PythonController`, guidance and the tracker in
  Python (`guidance.flight.FlightComputer`);
- controller maps (pure: the schema) are in the core, :mod:`cosim.portschema`;
- :mod:`cosim.controller.fmu`: :class:`FMUController`, a controller FMU through its map;
- :mod:`cosim.controller.export`: :func:`build_controller_fmu`, ``cosim controller build``
  (its FMU's model is :mod:`cosim.controller.fmu_model`, run inside the FMU only);
- :mod:`cosim.controller.factory`: :func:`make_controller`, from a scenario.
"""

from __future__ import annotations

from cosim._face import lazy_face

__all__ = [
    "Controller",
    "ControllerMap",
    "FMUController",
    "GuidanceUpdate",
    "PythonController",
    "build_controller_fmu",
    "load_controller_map",
    "make_controller",
    "parse_controller_map",
]

_WHERE = {
    "Controller": "cosim.controller.base",
    "ControllerMap": "cosim.portschema",
    "FMUController": "cosim.controller.fmu",
    "GuidanceUpdate": "cosim.controller.base",
    "PythonController": "cosim.controller.builtin",
    "build_controller_fmu": "cosim.controller.export",
    "load_controller_map": "cosim.portschema",
    "make_controller": "cosim.controller.factory",
    "parse_controller_map": "cosim.portschema",
}

__getattr__, __dir__ = lazy_face(__name__, _WHERE)
