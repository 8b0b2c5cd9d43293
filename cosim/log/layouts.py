"""The log's topics: their names, the fixed-layout CDR messages, the /guidance JSON schema.

The per-step topics carry only numbers and flags, so each is a ROS 2 message definition
(schema encoding ``ros2msg``, message encoding ``cdr``) that Foxglove decodes natively.
A message is the 4-byte CDR little-endian encapsulation header followed by the
``float64`` fields (8-byte aligned from the start of the body, so packed) and then the
``bool`` fields (one byte each). Every message of a topic has the same size, so a batch
of rows is one numpy structured array, encoded with one ``tobytes`` and decoded with one
``frombuffer``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cosim.observers import PHASES

__all__ = [
    "CDR_LE_HEADER",
    "CONTROL",
    "CONTROL_TOPIC",
    "GUIDANCE_SCHEMA",
    "GUIDANCE_TOPIC",
    "LAYOUTS",
    "OWN",
    "OWN_TOPIC",
    "REQUIRED_TOPICS",
    "SCENE_TOPIC",
    "TARGET",
    "TARGET_PREFIX",
    "TIMING",
    "TIMING_TOPIC",
    "CdrLayout",
]

OWN_TOPIC = "/ownship/state"
CONTROL_TOPIC = "/control"
TIMING_TOPIC = "/timing"
GUIDANCE_TOPIC = "/guidance"
SCENE_TOPIC = "/scene"
TARGET_PREFIX = "/targets/"
REQUIRED_TOPICS = (OWN_TOPIC, CONTROL_TOPIC, TIMING_TOPIC)

CDR_LE_HEADER = b"\x00\x01\x00\x00"


@dataclass(frozen=True)
class CdrLayout:
    """One topic's message: its name, float64 fields with units, and bool fields."""

    name: str  # ros2msg type name, package/msg/Type
    floats: tuple[str, ...]
    bools: tuple[str, ...] = ()
    units: tuple[tuple[str, str], ...] = ()

    @property
    def fields(self) -> tuple[str, ...]:
        return self.floats + self.bools

    @property
    def dtype(self) -> np.dtype:
        return np.dtype(
            [("_cdr", "V4")] + [(f, "<f8") for f in self.floats] + [(b, "u1") for b in self.bools]
        )

    @property
    def schema(self) -> bytes:
        """The ros2msg definition, units as comments."""
        units = dict(self.units)
        lines = [f"float64 {f}" + (f"  # [{units[f]}]" if f in units else "") for f in self.floats]
        lines += [f"bool {b}" for b in self.bools]
        return ("\n".join(lines) + "\n").encode()

    def empty(self, n: int) -> np.ndarray:
        """A batch of ``n`` rows with the header filled in."""
        rows = np.zeros(n, self.dtype)
        rows["_cdr"] = np.frombuffer(CDR_LE_HEADER, dtype="V4")[0]
        return rows

    def decode(self, bodies: list[bytes]) -> dict[str, np.ndarray]:
        """Columns of the messages ``bodies`` (each one message of this layout)."""
        dt = self.dtype
        bad = [len(b) for b in bodies if len(b) != dt.itemsize]
        if bad:
            raise ValueError(
                f"{self.name}: message of {bad[0]} bytes, expected {dt.itemsize} "
                f"(fields {', '.join(self.fields)})"
            )
        rows = np.frombuffer(b"".join(bodies), dtype=dt)
        out = {f: rows[f].astype(np.float64) for f in self.floats}
        out.update({b: rows[b].astype(bool) for b in self.bools})
        return out


_UNITS = (
    ("t", "s"),
    ("x", "m"),
    ("y", "m"),
    ("z", "m"),
    ("vx", "m/s"),
    ("vy", "m/s"),
    ("vz", "m/s"),
    ("psi", "rad"),
    ("theta", "rad"),
    ("phi", "rad"),
    ("V_H", "m/s"),
    ("phi_com", "rad"),
    ("theta_com", "rad"),
    ("t_entry_s", "s, nan if none"),
    ("t_exit_s", "s, nan if none"),
    ("miss_distance_m", "m, negative inside"),
    *((f"{p}_us", "us") for p in (*PHASES, "total", "late")),
)

OWN = CdrLayout(
    "cosim/msg/OwnshipState",
    ("t", "x", "y", "z", "vx", "vy", "vz", "psi", "theta", "phi", "V_H"),
    units=_UNITS,
)
CONTROL = CdrLayout("cosim/msg/Control", ("phi_com", "phi", "theta_com", "theta"), units=_UNITS)
TARGET = CdrLayout(
    "cosim/msg/Target",
    ("x", "y", "z", "vx", "vy", "vz", "A", "B", "C", "t_entry_s", "t_exit_s", "miss_distance_m"),
    ("known", "upcoming", "conflict"),
    units=_UNITS,
)
TIMING = CdrLayout(
    "cosim/msg/Timing", (*[f"{p}_us" for p in PHASES], "total_us", "late_us"), units=_UNITS
)
LAYOUTS = {OWN_TOPIC: OWN, CONTROL_TOPIC: CONTROL, TIMING_TOPIC: TIMING}

GUIDANCE_SCHEMA = {
    "title": "cosim.Guidance",
    "type": "object",
    "properties": {
        "mode": {"type": "string"},
        "status": {
            "type": "string",
            "description": "clear | avoiding | recovering | infeasible | blind",
        },
        "direction": {
            "type": "array",
            "items": {"type": "number"},
            "description": "desired unit velocity direction (ENU)",
        },
        "heading_cmd_rad": {"type": "number"},
        "flight_path_cmd_rad": {"type": "number"},
        "conflicting": {"type": "array", "items": {"type": "string"}},
        "known": {"type": "array", "items": {"type": "string"}},
        "t_entry_s": {"type": "object", "additionalProperties": {"type": ["number", "null"]}},
        "cause": {
            "type": "string",
            "description": "why the command may have changed: start | new report | status "
            "A -> B | conflict set changed | graze refinement | nominal | goal reached",
        },
        "reason": {"type": "string", "description": "how guidance chose the direction"},
    },
}
