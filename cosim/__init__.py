"""uav-cosim: co-simulation for UAV collision avoidance.

The package root is the API::

    import cosim

    result = cosim.run_scenario("scenarios/pairwise.yaml")
    runlog = cosim.read_log(result.log)

The core modules are flat (errors, scenario, gains, margins, observers, master, run,
summary, analysis, resolvability); the wings are sub-packages with faces of their own:
:mod:`cosim.slaves` (the FMU side), :mod:`cosim.controller` (guidance and tracker
behind one seam, the controller FMU), :mod:`cosim.log` (MCAP writer and reader),
:mod:`cosim.studies` (sweeps, encounters, calibration) and :mod:`cosim.cli` (the
command line). Names are imported on first use, so ``cosim --help`` stays fast.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from cosim._face import lazy_face

__all__ = [
    "BatchObserver",
    "CosimError",
    "InputError",
    "Master",
    "Observer",
    "Plant",
    "RunError",
    "RunLog",
    "RunResult",
    "Scenario",
    "StepRecord",
    "analyze_log",
    "check_fmu",
    "load_scenario",
    "parse_scenario",
    "read_log",
    "run_scenario",
    "write_figures",
]

_WHERE = {
    "BatchObserver": "cosim.observers",
    "CosimError": "cosim.errors",
    "InputError": "cosim.errors",
    "Master": "cosim.master",
    "Observer": "cosim.observers",
    "Plant": "cosim.slaves.base",
    "RunError": "cosim.errors",
    "RunLog": "cosim.log.reader",
    "RunResult": "cosim.summary",
    "Scenario": "cosim.scenario",
    "StepRecord": "cosim.observers",
    "analyze_log": "cosim.analysis",
    "check_fmu": "cosim.slaves.fmucheck",
    "load_scenario": "cosim.scenario",
    "parse_scenario": "cosim.scenario",
    "read_log": "cosim.log.reader",
    "run_scenario": "cosim.run",
    "write_figures": "cosim.analysis",
}

if TYPE_CHECKING:
    from cosim.analysis import analyze_log, write_figures
    from cosim.errors import CosimError, InputError, RunError
    from cosim.log.reader import RunLog, read_log
    from cosim.master import Master
    from cosim.observers import BatchObserver, Observer, StepRecord
    from cosim.run import run_scenario
    from cosim.scenario import Scenario, load_scenario, parse_scenario
    from cosim.slaves.base import Plant
    from cosim.slaves.fmucheck import check_fmu
    from cosim.summary import RunResult

__getattr__, __dir__ = lazy_face(__name__, _WHERE)
