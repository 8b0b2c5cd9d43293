"""Guidance: conflict detection, grazing avoidance, multi-target resolution, tracker, gains.

Pure numerics on numpy/scipy/control: no I/O, no fmpy.
"""

# detection, miss distance, grazing, resolution (issue 3); the tracker and its gains
# (issue 4): python-control is imported only inside design_gains/analyze_gains/loops;
# the named loop models (issue 19) are guidance.design.loops, their classes guidance.tracker_loops
from guidance.design import DesignSpec, TrackerGains, analyze_gains, design_gains, loops
from guidance.detection import ConflictArrays, ConflictData, conflict, conflicts
from guidance.distance import closest_point, miss_distance, miss_near_minimum
from guidance.grazing import (
    LagrangeConvergenceError,
    LagrangeResult,
    SpeedGrazing,
    grazing_direction,
    grazing_direction_at_speed,
    grazing_directions,
    lagrange_grazing,
)
from guidance.resolution import Decision, resolve
from guidance.tracker import Tracker

__all__ = [
    "ConflictArrays",
    "ConflictData",
    "Decision",
    "DesignSpec",
    "LagrangeConvergenceError",
    "LagrangeResult",
    "SpeedGrazing",
    "Tracker",
    "TrackerGains",
    "analyze_gains",
    "closest_point",
    "conflict",
    "conflicts",
    "design_gains",
    "grazing_direction",
    "grazing_direction_at_speed",
    "grazing_directions",
    "lagrange_grazing",
    "loops",
    "miss_distance",
    "miss_near_minimum",
    "resolve",
]
