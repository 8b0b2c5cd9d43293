"""The FMU side of the master: what it steps and how a scenario becomes a plant.

- :mod:`cosim.slaves.base`: the Slave and Plant protocols, the roles, the built-in
  plant's parameters and variable names, :class:`SlavePlant`;
- :mod:`cosim.slaves.fmu`: :class:`FMUSlave`, an FMI 2.0 / 3.0 co-simulation FMU on fmpy;
- :mod:`cosim.slaves.python_plant`: the plant's equations in Python (tests);
- :mod:`cosim.slaves.portmap`: the port-map schema (pure: it builds nothing);
- :mod:`cosim.slaves.fmucheck`: an FMU checked against a map, every problem at once;
- :mod:`cosim.slaves.system`: several FMUs as one plant (:class:`SystemPlant`);
- :mod:`cosim.slaves.factory`: the one way from a scenario to its plant (:func:`make_plant`).
"""

from __future__ import annotations

from cosim._face import lazy_face

__all__ = [
    "COMMAND_ROLES",
    "OWN_ROLES",
    "FMUSlave",
    "FmuReport",
    "Plant",
    "PortMap",
    "PythonPlantSlave",
    "Slave",
    "SlavePlant",
    "SystemPlant",
    "builtin_parameters",
    "builtin_plant",
    "check_fmu",
    "fmu_plant",
    "load_port_map",
    "make_plant",
    "mapped_plant",
    "parse_port_map",
    "python_plant",
]

_WHERE = {
    "COMMAND_ROLES": "cosim.slaves.base",
    "FMUSlave": "cosim.slaves.fmu",
    "FmuReport": "cosim.slaves.fmucheck",
    "OWN_ROLES": "cosim.slaves.base",
    "Plant": "cosim.slaves.base",
    "PortMap": "cosim.slaves.portmap",
    "PythonPlantSlave": "cosim.slaves.python_plant",
    "Slave": "cosim.slaves.base",
    "SlavePlant": "cosim.slaves.base",
    "SystemPlant": "cosim.slaves.system",
    "builtin_parameters": "cosim.slaves.base",
    "builtin_plant": "cosim.slaves.factory",
    "check_fmu": "cosim.slaves.fmucheck",
    "fmu_plant": "cosim.slaves.factory",
    "load_port_map": "cosim.slaves.portmap",
    "make_plant": "cosim.slaves.factory",
    "mapped_plant": "cosim.slaves.factory",
    "parse_port_map": "cosim.slaves.portmap",
    "python_plant": "cosim.slaves.python_plant",
}

__getattr__, __dir__ = lazy_face(__name__, _WHERE)
