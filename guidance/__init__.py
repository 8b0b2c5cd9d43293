"""Guidance: conflict detection, grazing avoidance, multi-target resolution, tracker, gains.

Pure numerics on numpy/scipy/control: no I/O, no fmpy.
"""

# -- detection, miss distance, grazing, resolution (issue 3) ---------------------------
from guidance.detection import ConflictArrays, ConflictData, conflict, conflicts
from guidance.distance import closest_point, miss_distance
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

__all__ = [
    "ConflictArrays",
    "ConflictData",
    "Decision",
    "LagrangeConvergenceError",
    "LagrangeResult",
    "SpeedGrazing",
    "closest_point",
    "conflict",
    "conflicts",
    "grazing_direction",
    "grazing_direction_at_speed",
    "grazing_directions",
    "lagrange_grazing",
    "miss_distance",
    "resolve",
]
# -- end of issue 3 exports --------------------------------------------------------------
