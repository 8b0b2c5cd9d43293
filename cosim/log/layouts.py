"""The log's topics: their names, the fixed-layout CDR messages, the /guidance JSON schema.

The per-step topics carry only numbers and flags, so each is a ROS 2 message definition
(schema encoding ``ros2msg``, message encoding ``cdr``) that Foxglove decodes natively.
A message is the 4-byte CDR little-endian encapsulation header followed by the
``float64`` fields (8-byte aligned from the start of the body, so packed) and then the
``bool`` fields (one byte each). Every message of a topic has the same size, so a batch
of rows is one numpy structured array, encoded with one ``tobytes`` and decoded with one
``frombuffer``.

Field names follow ROS 2's rule (:data:`FIELD_NAME`: lower case, digits and single
underscores, starting with a letter, not ending with ``_``), which ``mcap-ros2-support``
and Foxglove enforce on the whole schema; :class:`CdrLayout` refuses any other name.
Logs written before the rename used ``V_H`` (own horizontal speed) and ``A``, ``B``,
``C`` (a target's conflict coefficients); :data:`LEGACY_FIELDS` maps them to today's
``v_h``, ``a_vv``, ``b_rv``, ``c_rr``, so those logs are still read. With ``r`` the own
position minus the target's, ``v`` the own velocity minus the target's and ``s`` the
target's semi-axes, the conflict coefficients of the entry/exit quadratic
``a_vv t^2 + 2 b_rv t + c_rr = 0`` are::

    a_vv = sum_i v_i^2 / s_i^2          [1/s^2]
    b_rv = sum_i v_i r_i / s_i^2        [1/s]
    c_rr = sum_i r_i^2 / s_i^2 - 1      [1]   (negative inside the ellipsoid)
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass

import numpy as np

from cosim.observers import PHASES

__all__ = [
    "BANDS_SCHEMA",
    "BANDS_TOPIC",
    "CDR_LE_HEADER",
    "CONTROL",
    "CONTROL_TOPIC",
    "DAA",
    "DAA_PREFIX",
    "ESTIMATE",
    "ESTIMATE_PREFIX",
    "ESTIMATE_STATE",
    "FIELD_NAME",
    "GUIDANCE_PROPERTIES",
    "GUIDANCE_TOPIC",
    "LAYOUTS",
    "LEGACY_FIELDS",
    "OWN",
    "OWN_TOPIC",
    "REQUIRED_TOPICS",
    "SCENE_TOPIC",
    "TARGET",
    "TARGET_PREFIX",
    "TF_TOPIC",
    "TIMING",
    "TIMING_TOPIC",
    "TYPE_NAME",
    "CdrLayout",
    "cov_field",
    "guidance_schema",
    "schema_fields",
]

OWN_TOPIC = "/ownship/state"
CONTROL_TOPIC = "/control"
TIMING_TOPIC = "/timing"
GUIDANCE_TOPIC = "/guidance"
VERIFY_TOPIC = "/guidance/verify"  # only when guidance.verify is on (cosim.lookahead.verify)
SCENE_TOPIC = "/scene"
TF_TOPIC = "/tf"
TARGET_PREFIX = "/targets/"
BANDS_TOPIC = "/bands"  # at the alerting samples (1 Hz): DAA bands while alerting (cosim.daa)
DAA_PREFIX = "/daa/"  # per target, every step: DO-365 well clear and alerting (cosim.daa)
ESTIMATE_PREFIX = "/estimates/"  # only with a link that has report errors or an estimator
REQUIRED_TOPICS = (OWN_TOPIC, CONTROL_TOPIC, TIMING_TOPIC)

CDR_LE_HEADER = b"\x00\x01\x00\x00"

_HEADER = np.frombuffer(CDR_LE_HEADER, dtype="V4")[0]  # the header as one numpy item

# ROS 2 field names (rosidl): lower case, digits and underscores, a letter first, no
# "__", no trailing "_"; the pattern mcap-ros2-support checks every field against.
FIELD_NAME = re.compile(r"^(?!.*__)(?!.*_$)[a-z][a-z0-9_]*$")
# ROS 2 message type names: package/msg/Type, the package like a field, the type CamelCase.
TYPE_NAME = re.compile(r"^(?!.*__)(?!.*_/)[a-z][a-z0-9_]*/msg/[A-Z][A-Za-z0-9]*$")

# Field names of logs written before the ROS 2 rename -> today's names.
LEGACY_FIELDS = {"V_H": "v_h", "A": "a_vv", "B": "b_rv", "C": "c_rr"}


@dataclass(frozen=True)
class CdrLayout:
    """One topic's message: its name, float64 fields with units, and bool fields.

    Raises ValueError at construction for a type name or a field name that ROS 2
    parsers refuse, or a field named twice.
    """

    name: str  # ros2msg type name, package/msg/Type
    floats: tuple[str, ...]
    bools: tuple[str, ...] = ()
    units: tuple[tuple[str, str], ...] = ()

    def __post_init__(self) -> None:
        if not TYPE_NAME.match(self.name):
            raise ValueError(
                f"CdrLayout {self.name!r}: not a ROS 2 message type name "
                "(package/msg/Type: package lower case, Type CamelCase)"
            )
        bad = [f for f in self.fields if not FIELD_NAME.match(f)]
        if bad:
            raise ValueError(
                f"CdrLayout {self.name}: {', '.join(map(repr, bad))} not ROS 2 field "
                f"name(s); accepted: {FIELD_NAME.pattern} (lower case, digits, single "
                "underscores, a letter first, no trailing underscore)"
            )
        twice = sorted({f for f in self.fields if self.fields.count(f) > 1})
        if twice:
            raise ValueError(f"CdrLayout {self.name}: field(s) {', '.join(twice)} named twice")

    @property
    def fields(self) -> tuple[str, ...]:
        return self.floats + self.bools

    @functools.cached_property
    def dtype(self) -> np.dtype:
        """The numpy structured dtype of one message (made once: the writer asks for it
        with every batch of every topic)."""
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
        rows["_cdr"] = _HEADER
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
    ("v_h", "m/s, horizontal speed"),
    ("phi_com", "rad"),
    ("theta_com", "rad"),
    ("a_vv", "1/s^2, sum v_i^2/s_i^2"),
    ("b_rv", "1/s, sum v_i r_i/s_i^2, <= 0 closing"),
    ("c_rr", "1, sum r_i^2/s_i^2 - 1, < 0 inside"),
    ("t_entry_s", "s, nan if none"),
    ("t_exit_s", "s, nan if none"),
    ("miss_distance_m", "m, negative inside"),
    *((f"{p}_us", "us") for p in (*PHASES, "total", "late")),
)

OWN = CdrLayout(
    "cosim/msg/OwnshipState",
    ("t", "x", "y", "z", "vx", "vy", "vz", "psi", "theta", "phi", "v_h"),
    units=_UNITS,
)
CONTROL = CdrLayout("cosim/msg/Control", ("phi_com", "phi", "theta_com", "theta"), units=_UNITS)
TARGET = CdrLayout(
    "cosim/msg/Target",
    (
        *("x", "y", "z", "vx", "vy", "vz"),
        *("a_vv", "b_rv", "c_rr", "t_entry_s", "t_exit_s", "miss_distance_m"),
    ),
    ("known", "upcoming", "conflict"),
    units=_UNITS,
)
DAA = CdrLayout(
    "cosim/msg/WellClear",
    ("alert_level", "time_to_loss_s", "h_sep_m", "v_sep_m", "hmd_m", "vmd_m", "tcpa_s"),
    ("well_clear_lost", "nmac"),
    units=(
        ("alert_level", "0 none, 1 preventive, 2 corrective, 3 warning (DO-365B Phase I)"),
        ("time_to_loss_s", "s, to loss of DO-365 Phase I well clear; 0 lost, nan none"),
        ("h_sep_m", "m, horizontal separation"),
        ("v_sep_m", "m, vertical separation"),
        ("hmd_m", "m, projected horizontal miss distance"),
        ("vmd_m", "m, projected vertical miss distance"),
        ("tcpa_s", "s, time of horizontal closest approach"),
    ),
)
TIMING = CdrLayout(
    "cosim/msg/Timing", (*[f"{p}_us" for p in PHASES], "total_us", "late_us"), units=_UNITS
)
# /estimates/<name>: what guidance knew of a target at each guidance step (cosim.master
# DataLink with report errors or an estimator): the estimate, its covariance (upper
# triangle of the 6x6 over x, y, z, vx, vy, vz), the turn rate and the region guidance
# avoided (grown by the uncertainty when guidance.inflation is on; before the margin)
ESTIMATE_STATE = ("x", "y", "z", "vx", "vy", "vz")


def cov_field(i: int, j: int) -> str:
    """The /estimates field of the covariance entry (i, j), i <= j: ``cov_x_vx``."""
    return f"cov_{ESTIMATE_STATE[i]}_{ESTIMATE_STATE[j]}"


_COV_UNIT = {0: "m", 1: "m/s"}
ESTIMATE = CdrLayout(
    "cosim/msg/TargetEstimate",
    (
        "t",
        *ESTIMATE_STATE,
        "turn_rate",
        *(cov_field(i, j) for i in range(6) for j in range(i, 6)),
        "a_m",
        "b_m",
        "c_m",
    ),
    ("known",),
    units=(
        *_UNITS[:7],
        ("turn_rate", "rad/s, counter-clockwise from above"),
        *(
            (cov_field(i, j), f"{_COV_UNIT[i // 3]} * {_COV_UNIT[j // 3]}")
            for i in range(6)
            for j in range(i, 6)
        ),
        ("a_m", "m, region semi-axis along x guidance avoided"),
        ("b_m", "m, along y"),
        ("c_m", "m, along z"),
    ),
)

LAYOUTS = {OWN_TOPIC: OWN, CONTROL_TOPIC: CONTROL, TIMING_TOPIC: TIMING}

# /guidance's fields, one line each: a new field is one more line here (and its value
# where the message is made, cosim.log.topics). t_entry_s is filled per run from the
# target names, since Foxglove derives its message definition from "properties".
GUIDANCE_PROPERTIES: dict[str, dict] = {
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
    "t_entry_s": {
        "type": "object",
        "description": "predicted entry time along the nominal direction [s] of each known "
        "target; a target with none is left out",
    },
    "cause": {
        "type": "string",
        "description": "why the command may have changed: start | new report | status "
        "A -> B | conflict set changed | graze refinement | nominal | goal reached",
    },
    "reason": {"type": "string", "description": "how guidance chose the direction"},
}


def guidance_schema(target_names: tuple[str, ...] | list[str]) -> dict:
    """The JSON Schema of /guidance for a run with these targets."""
    props = {k: dict(v) for k, v in GUIDANCE_PROPERTIES.items()}
    props["t_entry_s"]["properties"] = {name: {"type": "number"} for name in target_names}
    props["t_entry_s"]["additionalProperties"] = False
    return {"title": "cosim.Guidance", "type": "object", "properties": props}


def schema_fields(text: str | bytes) -> tuple[str, ...]:
    """The field names of a ros2msg definition (comments and constants skipped)."""
    if isinstance(text, bytes):
        text = text.decode("utf-8", errors="replace")
    out = []
    for line in text.splitlines():
        line = line.split("#", 1)[0].strip()
        if line.startswith("=" * 8):  # a dependency's definition follows
            break
        parts = line.split()
        if len(parts) >= 2 and "=" not in line:
            out.append(parts[1])
    return tuple(out)


def _band_items(lo: str, hi: str, unit: str) -> dict:
    return {
        "type": "array",
        "items": {
            "type": "object",
            "properties": {
                lo: {"type": "number", "description": f"where the band starts, {unit}"},
                hi: {"type": "number", "description": f"where it ends, {unit}"},
                "level": {
                    "type": "integer",
                    "description": "0 conflict-free, 2 corrective, 3 warning, -1 recovery",
                },
                "region": {"type": "string", "description": "none|corrective|warning|recovery"},
            },
        },
    }


BANDS_SCHEMA = {
    "title": "cosim.DaaBands",
    "description": "DAA bands of one alerting sample against the known targets (cosim.daa)",
    "type": "object",
    "properties": {
        "targets": {"type": "array", "items": {"type": "string"}},
        "computed": {
            "type": "boolean",
            "description": "bands computed (a known target at alert level 1 or above); "
            "when false no other key follows",
        },
        "own_track_deg": {"type": "number", "description": "clockwise from north, deg"},
        "turn_rate_dps": {"type": "number", "description": "own turn rate at the bank limit"},
        "own_vs_mps": {"type": "number"},
        "vertical_accel_mps2": {"type": "number"},
        "level_ahead": {"type": "integer", "description": "band level of the own track"},
        "recovery": {"type": "boolean", "description": "directions: none conflict-free"},
        "free_left_deg": {
            "type": "number",
            "description": "nearest conflict-free (else recovery) track to the left, deg",
        },
        "free_right_deg": {"type": "number", "description": "the same to the right, deg"},
        "directions": _band_items("from_deg", "to_deg", "deg (track, left to right)"),
        "level_vs_now": {"type": "integer", "description": "band level of the own vs"},
        "vs_recovery": {"type": "boolean", "description": "vertical: none conflict-free"},
        "free_up_mps": {"type": "number", "description": "nearest free vs above, m/s"},
        "free_down_mps": {"type": "number", "description": "nearest free vs below, m/s"},
        "vertical_speeds": _band_items("from_mps", "to_mps", "m/s"),
    },
}


VERIFY_SCHEMA = {
    "title": "cosim.GuidanceVerify",
    "description": "One plant-verified look-ahead (cosim.lookahead): the tries and the choice",
    "type": "object",
    "properties": {
        "mode": {"type": "string", "description": "plant | model"},
        "trigger": {"type": "string", "description": "why this decision was verified"},
        "guard_m": {"type": "number", "description": "clearance a try must keep, m"},
        "tries": {
            "type": "array",
            "items": {
                "type": "object",
                "properties": {
                    "margin": {"type": "number"},
                    "shaped": {
                        "type": "boolean",
                        "description": "the tracker's rate estimate on (else the raw reference)",
                    },
                    "escape": {
                        "type": "array",
                        "items": {"type": "number"},
                        "description": "bank and pitch commands held (an escape), rad; "
                        "left out for a plan",
                    },
                    "status": {"type": "string"},
                    "direction": {"type": "array", "items": {"type": "number"}},
                    "clearance_m": {
                        "type": "number",
                        "description": "smallest predicted true miss distance, m",
                    },
                    "closest": {"type": "string", "description": "the target it is of"},
                    "t_closest_s": {"type": "number"},
                    "steps": {"type": "integer", "description": "steps flown ahead"},
                    "cleared": {"type": "boolean"},
                },
            },
        },
        "chosen": {"type": "integer", "description": "index of the try flown"},
        "margin": {"type": "number", "description": "the margin flown from now on"},
        "cleared": {"type": "boolean"},
        "clearance_m": {
            "type": "object",
            "description": "the chosen try's predicted clearance of each known target, m",
            "additionalProperties": {"type": "number"},
        },
        "horizon_s": {"type": "number", "description": "how far ahead it flew, s"},
        "skipped": {
            "type": "object",
            "description": "the plan in force, not flown: its straight path passes closer "
            "than the guard to a true region by design; left out when the plan was flown",
            "properties": {
                "margin": {"type": "number"},
                "designed_clearance_m": {"type": "number"},
            },
        },
        "polyline": {
            "type": "array",
            "description": "the chosen try's flown track, m, every 0.5 s",
            "items": {
                "type": "object",
                "properties": {
                    "x": {"type": "number"},
                    "y": {"type": "number"},
                    "z": {"type": "number"},
                },
            },
        },
    },
}
