"""Studies: many runs of one scenario, on Dask.

- :mod:`cosim.studies.keys`: scenario keys and aliases, axes, cases, sweep files;
- :mod:`cosim.studies.runner`: cases on a Dask cluster, streamed to a table; a
  :class:`CaseHook` lets a study add observers and columns;
- :mod:`cosim.studies.table`: the table's columns and rows, CSV and Parquet;
- :mod:`cosim.studies.plots`: PNG plots of sweep and encounter tables;
- :mod:`cosim.studies.encounters`: seeded Monte Carlo encounters and their metrics;
- :mod:`cosim.studies.calibration`: the margin calibration study behind ``margin: auto``.
"""

from __future__ import annotations

from cosim._face import lazy_face

__all__ = [
    "ALIASES",
    "KINDS",
    "AssessHook",
    "Axis",
    "Case",
    "CaseHook",
    "Encounter",
    "EncounterConfig",
    "Sweep",
    "SweepRun",
    "calibration_cases",
    "generate",
    "generate_many",
    "load_sweep",
    "needed_clearance",
    "plot_encounters",
    "plot_sweep",
    "read_table",
    "run_cases",
    "run_encounters",
    "run_sweep",
    "summarize",
]

_WHERE = {
    "ALIASES": "cosim.studies.keys",
    "AssessHook": "cosim.studies.encounters",
    "Axis": "cosim.studies.keys",
    "Case": "cosim.studies.keys",
    "CaseHook": "cosim.studies.runner",
    "Encounter": "cosim.studies.encounters",
    "EncounterConfig": "cosim.studies.encounters",
    "KINDS": "cosim.studies.encounters",
    "Sweep": "cosim.studies.keys",
    "SweepRun": "cosim.studies.runner",
    "calibration_cases": "cosim.studies.calibration",
    "generate": "cosim.studies.encounters",
    "generate_many": "cosim.studies.encounters",
    "load_sweep": "cosim.studies.keys",
    "needed_clearance": "cosim.studies.calibration",
    "plot_encounters": "cosim.studies.plots",
    "plot_sweep": "cosim.studies.plots",
    "read_table": "cosim.studies.table",
    "run_cases": "cosim.studies.runner",
    "run_encounters": "cosim.studies.encounters",
    "run_sweep": "cosim.studies.runner",
    "summarize": "cosim.studies.encounters",
}

__getattr__, __dir__ = lazy_face(__name__, _WHERE)
