"""The 3D view of a run: Foxglove ``SceneUpdate`` messages for ``/scene`` and
``FrameTransforms`` for ``/tf``.

Every scene update is whole on its own (each entity replaces the one of the same id),
so a viewer that jumps to any time shows the full picture:

``target/<name>``  the target's true ellipsoid, its margin surface (the semi-axes times
                   the guidance margin, ``RunContext.margin``) as a second, fainter
                   shell, and its name above them; coloured by state: grey ``unknown``
                   (guidance has no report of it yet), red ``conflicting`` (in the latest
                   guidance decision's conflicting list), green ``clear`` (known, not in
                   conflict); the state is also the entity's metadata ``state``
``daa/<name>``     the DO-365 Phase I well-clear cylinder around the target (radius
                   0.66 nmi, 450 ft above and below), coloured by the alert level of
                   the step (:mod:`cosim.daa`): faint grey none, yellow preventive,
                   orange corrective, red warning; the level is its metadata ``alert``
``uav``            an arrow along the own UAV's heading and pitch
``command``        an arrow along the direction guidance commands
``estimate/<name>`` only with a link that has report errors or an estimator, for each
                   known target: where guidance believed it at its latest decision (the
                   true-size region at the estimated position, magenta) and the region
                   guidance avoided there (inflated by the uncertainty when
                   ``guidance.inflation`` is on, times the margin: a fainter shell)
``trail``          the own UAV's path from the start, one point about every second of
                   simulated time (at most :data:`TRAIL_POINTS`; beyond that every other
                   point is dropped and the spacing doubles), then the current position

All in the ``world`` frame (x east, y north, z up, metres). ``/tf`` carries
``world -> uav`` (position and attitude: yaw psi, pitch theta, bank phi) and
``world -> <target name>`` (position) for each target, so a 3D panel can follow the UAV.

Two ways to the same bytes. :meth:`SceneBuilder.update` builds the messages as
foxglove-sdk objects (``foxglove.messages``): the readable definition of what a scene
holds, and the reference. :meth:`SceneBuilder.encode` is the fast path the log and the
live view use: it returns the protobuf bytes of the same two messages, byte for byte what
the SDK's ``encode()`` of ``update``'s objects gives (tests/cosim/log/test_scene_encode.py
checks every scene of whole runs). Building some forty SDK objects a scene (and the
trail's hundreds of points) and having the SDK convert and encode them cost most of the
/scene time; here every part that does not change during a run (colours, sizes, ids,
metadata, the text and arrow settings) is encoded once, by the SDK itself, when the
builder is made, and only the numbers that change (time stamps, positions, orientations,
the trail's new points) are encoded per scene with the few protobuf rules they need
(:func:`_double`, :func:`_field`): fields in field-number order, a scalar equal to its
default (0, false, empty) left out as prost leaves it out, a present sub-message always
written.
"""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass

import numpy as np

from cosim.observers import RunContext
from guidance.daa import DO365_PHASE1

__all__ = ["STATES", "TRAIL_POINTS", "TRAIL_SPACING_S", "SceneBuilder", "attitude_quaternion"]

TRAIL_POINTS = 512
TRAIL_SPACING_S = 1.0
STATES = ("unknown", "conflicting", "clear")

# r, g, b per state; the ellipsoid, the shell and the label differ in alpha only
_STATE_RGB = {
    "unknown": (0.6, 0.6, 0.6),
    "conflicting": (0.9, 0.2, 0.15),
    "clear": (0.2, 0.75, 0.3),
}
_ALPHA = (0.4, 0.12, 1.0)  # ellipsoid, margin shell, label
# the well-clear cylinder per alert level 0..3: r, g, b, a
_ALERT_RGBA = (
    (0.6, 0.6, 0.6, 0.05),
    (1.0, 0.85, 0.1, 0.18),
    (1.0, 0.5, 0.0, 0.22),
    (0.95, 0.1, 0.1, 0.28),
)
_ALERT_NAMES = ("none", "preventive", "corrective", "warning")


def _levels(alert) -> list[int]:
    """Alert levels as ints 0..3 (anything else clipped)."""
    return [min(max(int(x), 0), 3) for x in np.asarray(alert).tolist()]


def attitude_quaternion(psi: float, theta: float, phi: float) -> tuple[float, float, float, float]:
    """(x, y, z, w) of the body frame (x forward, y left, z up) in ENU.

    Yaw ``psi`` about z (from +x, counter-clockwise), then pitch about y (``theta`` nose
    up, so -theta about y), then roll about x (a positive bank ``phi`` turns left, so
    -phi about x): q = qz(psi) qy(-theta) qx(-phi).
    """
    cy, sy = math.cos(psi / 2), math.sin(psi / 2)
    cp, sp = math.cos(-theta / 2), math.sin(-theta / 2)
    cr, sr = math.cos(-phi / 2), math.sin(-phi / 2)
    return (
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
        cr * cp * cy + sr * sp * sy,
    )


def matrix_quaternion(rot) -> tuple[float, float, float, float]:
    """(x, y, z, w) of a rotation matrix (3, 3) (a region's orientation, cosim.regions)."""
    m = np.asarray(rot, dtype=float)
    tr = float(m[0, 0] + m[1, 1] + m[2, 2])
    if tr > 0.0:
        s = 2.0 * math.sqrt(tr + 1.0)
        q = ((m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, s / 4)
    elif m[0, 0] >= m[1, 1] and m[0, 0] >= m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        q = (s / 4, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s, (m[2, 1] - m[1, 2]) / s)
    elif m[1, 1] >= m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        q = ((m[0, 1] + m[1, 0]) / s, s / 4, (m[1, 2] + m[2, 1]) / s, (m[0, 2] - m[2, 0]) / s)
    else:
        s = 2.0 * math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
        q = ((m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, s / 4, (m[1, 0] - m[0, 1]) / s)
    return tuple(float(c) for c in q)


def region_quaternion(orientation, velocity) -> tuple[float, float, float, float] | None:
    """(x, y, z, w) of a region's orientation (`Target.orientation`) for a target
    velocity (3,) m/s, or None when the region is aligned with ENU."""
    if orientation is None:
        return None
    if isinstance(orientation, str):  # "velocity": Rz(yaw) Ry(-pitch), as the body frame
        vx, vy, vz = (float(c) for c in velocity)
        return attitude_quaternion(math.atan2(vy, vx), math.atan2(vz, math.hypot(vx, vy)), 0.0)
    return matrix_quaternion(orientation)


# -- protobuf wire format: what the fast path encodes by hand --------------------------
#
# Field numbers of the foxglove schemas (foxglove/schemas, the .proto files) for the
# fields encoded here; the parts that never change are encoded by the SDK (__init__).
_ENTITY_TIMESTAMP = 1  # SceneEntity.timestamp; FrameTransform.timestamp is 1 as well
_ENTITY_ARROWS, _ENTITY_SPHERES, _ENTITY_LINES, _ENTITY_TEXTS = 7, 9, 11, 13
_ENTITY_CYLINDERS = 10
_PRIMITIVE_POSE = 1  # SpherePrimitive, TextPrimitive, ArrowPrimitive: pose = 1
_LINE_POINTS, _LINE_COLOR = 5, 6
_POSE_POSITION, _POSE_ORIENTATION = 1, 2
_TF_TRANSLATION, _TF_ROTATION = 4, 5
_UPDATE_ENTITIES = 2  # SceneUpdate.entities
_TFS_TRANSFORMS = 1  # FrameTransforms.transforms
_DOUBLE = struct.Struct("<d").pack


def _varint(n: int) -> bytes:
    """An unsigned protobuf varint (7 bits a byte, low bits first)."""
    if n < 0:
        raise ValueError(f"protobuf varint of a negative number {n}")
    out = bytearray()
    while n >= 0x80:
        out.append((n & 0x7F) | 0x80)
        n >>= 7
    out.append(n)
    return bytes(out)


# Every field number used here is below 16, so each key is one byte; lengths below 128
# are one byte too (most sub-messages of a scene): both looked up, not computed.
_LEN_KEY = [_varint(n << 3 | 2) for n in range(16)]  # wire type 2: length-delimited
_F64_KEY = [_varint(n << 3 | 1) for n in range(16)]  # wire type 1: 64-bit
_SHORT = [bytes((n,)) for n in range(0x80)]


def _field(number: int, payload: bytes) -> bytes:
    """A length-delimited field (a sub-message): key, length, bytes. Always written."""
    n = len(payload)
    return _LEN_KEY[number] + (_SHORT[n] if n < 0x80 else _varint(n)) + payload


def _double(number: int, value: float) -> bytes:
    """A double field, left out when it equals the default 0.0 (-0.0 too, as prost)."""
    return b"" if value == 0.0 else _F64_KEY[number] + _DOUBLE(value)


# key, value, key, value...: a Vector3 (or Point3) and a Quaternion with no zero field
_XYZ = struct.Struct("<BdBdBd")
_XYZW = struct.Struct("<BdBdBdBd")


def _xyz(x: float, y: float, z: float) -> bytes:
    """The body of a Vector3 or a Point3 (fields x = 1, y = 2, z = 3)."""
    if x != 0.0 and y != 0.0 and z != 0.0:  # the usual case, in one pack
        return _XYZ.pack(0x09, x, 0x11, y, 0x19, z)
    return _double(1, x) + _double(2, y) + _double(3, z)


def _quaternion(q: tuple[float, float, float, float]) -> bytes:
    """The body of a Quaternion (x = 1, y = 2, z = 3, w = 4)."""
    x, y, z, w = q
    if x != 0.0 and y != 0.0 and z != 0.0 and w != 0.0:  # the usual case, in one pack
        return _XYZW.pack(0x09, x, 0x11, y, 0x19, z, 0x21, w)
    return _double(1, x) + _double(2, y) + _double(3, z) + _double(4, w)


def _timestamp(ns: int) -> bytes:
    """The body of a Timestamp (sec = 1, nsec = 2, varints; zero left out)."""
    sec, nsec = divmod(ns, 1_000_000_000)
    return (b"\x08" + _varint(sec) if sec else b"") + (b"\x10" + _varint(nsec) if nsec else b"")


# -- one scene's numbers, shared by both paths ---------------------------------------


@dataclass(slots=True)
class _Frame:
    """What changes from one scene to the next (computed once, by `SceneBuilder._frame`)."""

    ns: int  # log time of the scene [ns]
    here: tuple[float, float, float]  # own position
    targets: list[tuple[float, float, float]]  # each target's position
    states: list[str]  # each target's state (STATES)
    uav: tuple[float, float, float, float]  # arrow along heading and pitch
    command: tuple[float, float, float, float]  # arrow along the commanded direction
    attitude: tuple[float, float, float, float]  # world -> uav: heading, pitch and bank


class SceneBuilder:
    """Builds the ``/scene`` and ``/tf`` messages of one run (see the module docstring).

    Use one builder for one path: :meth:`encode` (bytes, the log) or :meth:`update` (SDK
    objects, the reference); each call adds to the trail.
    """

    def __init__(self, ctx: RunContext) -> None:
        import foxglove.messages as fg

        self.fg = fg
        self.names = ctx.target_names
        axes = np.asarray(ctx.semi_axes, dtype=float).reshape(-1, 3)
        margin = float(ctx.margin)
        self.sizes = [fg.Vector3(x=2 * a[0], y=2 * a[1], z=2 * a[2]) for a in axes.tolist()]
        self.shells = [
            fg.Vector3(x=2 * margin * a[0], y=2 * margin * a[1], z=2 * margin * a[2])
            for a in axes.tolist()
        ]
        self.label_dz = (axes[:, 2] * margin + 0.15 * axes.max(axis=1)).tolist()
        self.colors = {
            state: tuple(fg.Color(r=r, g=g, b=b, a=a) for a in _ALPHA)
            for state, (r, g, b) in _STATE_RGB.items()
        }
        self.meta = {state: [fg.KeyValuePair(key="state", value=state)] for state in STATES}
        self.level = fg.Quaternion(w=1.0)
        self.blue = fg.Color(r=0.1, g=0.5, b=1.0, a=1.0)
        self.green = fg.Color(r=0.1, g=0.85, b=0.35, a=1.0)
        wc = (2 * DO365_PHASE1.dthr_m, 2 * DO365_PHASE1.dthr_m, 2 * DO365_PHASE1.zthr_m)
        self.wc_size = fg.Vector3(x=wc[0], y=wc[1], z=wc[2])
        self.alert_colors = [fg.Color(r=r, g=g, b=b, a=a) for r, g, b, a in _ALERT_RGBA]
        self.alert_meta = [[fg.KeyValuePair(key="alert", value=n)] for n in _ALERT_NAMES]
        self.magenta = (
            fg.Color(r=0.85, g=0.2, b=0.85, a=0.3),
            fg.Color(r=0.85, g=0.2, b=0.85, a=0.1),
        )
        self.true_axes = axes
        self.margin = margin
        #: each region's orientation (`Target.orientation`), or None: all aligned
        kinds = [t.orientation for t in ctx.scenario.targets]
        self.orient = None if all(k is None for k in kinds) else kinds
        self.trail: list[tuple[float, float, float]] = []  # the thinned path
        self.trail_every = TRAIL_SPACING_S
        self.trail_next = -math.inf
        self._encode_constants()

    # -- the shared part ------------------------------------------------------------------

    def _frame(self, t, own, targets, known, conflicting, direction) -> _Frame:
        """The numbers of the scene at ``t``; adds to the trail when it is due."""
        x, y, z, _, _, _, psi, theta, phi = own[:9].tolist()
        here = (x, y, z)
        if t >= self.trail_next:
            self._trail_add(here)
            self.trail_next = t + self.trail_every - 1e-9
            if len(self.trail) > TRAIL_POINTS:
                self._trail_thin()
                self.trail_every *= 2
        states = [
            "conflicting" if cf else ("clear" if kn else "unknown")
            for kn, cf in zip(known.tolist(), conflicting.tolist(), strict=True)
        ]
        dx, dy, dz = (float(c) for c in direction)
        return _Frame(
            ns=round(t * 1e9),
            here=here,
            targets=[tuple(p) for p in targets[:, :3].tolist()],
            states=states,
            uav=attitude_quaternion(psi, theta, 0.0),
            command=attitude_quaternion(
                math.atan2(dy, dx), math.asin(max(-1.0, min(1.0, dz))), 0.0
            ),
            attitude=attitude_quaternion(psi, theta, phi),
        )

    def _trail_add(self, point: tuple[float, float, float]) -> None:
        self.trail.append(point)
        self._trail_pb += _field(_LINE_POINTS, _xyz(*point))

    def _trail_thin(self) -> None:
        """Drop every other point of the trail (it keeps the first)."""
        self.trail = self.trail[::2]
        self._trail_pb = b"".join(_field(_LINE_POINTS, _xyz(*p)) for p in self.trail)

    # -- the reference: foxglove-sdk objects -----------------------------------------------

    def update(
        self,
        t: float,
        own: np.ndarray,
        targets: np.ndarray,
        known: np.ndarray,
        conflicting: np.ndarray,
        direction,
        alert: np.ndarray | None = None,
        estimate=None,
    ) -> tuple[object, object]:
        """The SceneUpdate and FrameTransforms at time ``t`` [s], as SDK objects.

        ``own`` is the own state (x, y, z, vx, vy, vz, psi, theta, phi, ...), ``targets``
        (N, 6) the true target states, ``known`` and ``conflicting`` (N,) flags,
        ``direction`` the commanded unit direction, ``alert`` (N,) the DO-365 alert
        levels 0-3 (None: no well-clear cylinders), ``estimate`` the latest
        `guidance.prediction.TargetPicture` (None: no estimate entities).
        """
        fg = self.fg
        fr = self._frame(t, own, targets, known, conflicting, direction)
        ts = fg.Timestamp(*divmod(fr.ns, 1_000_000_000))
        x, y, z = fr.here
        here = fg.Point3(x=x, y=y, z=z)
        ents = []
        tfs = []
        level = self.level
        turn = self._turns(targets)
        for i, (name, pos, state) in enumerate(zip(self.names, fr.targets, fr.states, strict=True)):
            body, shell, text = self.colors[state]
            centre = fg.Vector3(x=pos[0], y=pos[1], z=pos[2])
            q = turn[i]
            quat = level if q is None else fg.Quaternion(x=q[0], y=q[1], z=q[2], w=q[3])
            pose = fg.Pose(position=centre, orientation=quat)
            top = fg.Vector3(x=pos[0], y=pos[1], z=pos[2] + self.label_dz[i])
            ents.append(
                fg.SceneEntity(
                    timestamp=ts,
                    frame_id="world",
                    id=f"target/{name}",
                    metadata=self.meta[state],
                    spheres=[
                        fg.SpherePrimitive(pose=pose, size=self.sizes[i], color=body),
                        fg.SpherePrimitive(pose=pose, size=self.shells[i], color=shell),
                    ],
                    texts=[
                        fg.TextPrimitive(
                            pose=fg.Pose(position=top, orientation=level),
                            billboard=True,
                            font_size=14.0,
                            scale_invariant=True,
                            color=text,
                            text=name,
                        )
                    ],
                )
            )
            tfs.append(
                fg.FrameTransform(
                    timestamp=ts,
                    parent_frame_id="world",
                    child_frame_id=name,
                    translation=centre,
                    rotation=level,
                )
            )
        at = fg.Vector3(x=x, y=y, z=z)

        def quat(q):
            return fg.Quaternion(x=q[0], y=q[1], z=q[2], w=q[3])

        ents.append(self._arrow(ts, "uav", at, quat(fr.uav), 300.0))
        ents.append(self._arrow(ts, "command", at, quat(fr.command), 600.0, self.green))
        trail = [fg.Point3(x=p[0], y=p[1], z=p[2]) for p in self.trail]
        ents.append(
            fg.SceneEntity(
                timestamp=ts,
                frame_id="world",
                id="trail",
                lines=[
                    fg.LinePrimitive(
                        points=[*trail, here],
                        thickness=3.0,
                        scale_invariant=True,
                        color=self.blue,
                    )
                ],
            )
        )
        if alert is not None:
            for name, pos, lv in zip(self.names, fr.targets, _levels(alert), strict=True):
                centre = fg.Vector3(x=pos[0], y=pos[1], z=pos[2])
                ents.append(
                    fg.SceneEntity(
                        timestamp=ts,
                        frame_id="world",
                        id=f"daa/{name}",
                        metadata=self.alert_meta[lv],
                        cylinders=[
                            fg.CylinderPrimitive(
                                pose=fg.Pose(position=centre, orientation=level),
                                size=self.wc_size,
                                bottom_scale=1.0,
                                top_scale=1.0,
                                color=self.alert_colors[lv],
                            )
                        ],
                    )
                )
        tfs.insert(
            0,
            fg.FrameTransform(
                timestamp=ts,
                parent_frame_id="world",
                child_frame_id="uav",
                translation=at,
                rotation=quat(fr.attitude),
            ),
        )
        ents += self._estimates(fr.ns, estimate)
        return fg.SceneUpdate(entities=ents), fg.FrameTransforms(transforms=tfs)

    def _estimates(self, ns: int, picture) -> list:
        """The ``estimate/<name>`` entities of a TargetPicture (SDK objects)."""
        if picture is None:
            return []
        fg = self.fg
        ts = fg.Timestamp(*divmod(ns, 1_000_000_000))
        out = []
        m = self.margin
        for i, name in enumerate(self.names):
            if not bool(picture.known[i]):
                continue
            x, y, z = (float(c) for c in picture.states[i, :3])
            a, b, c = (float(v) for v in self.true_axes[i])
            ai, bi, ci = (float(v) * m for v in picture.semi_axes[i])
            q = None
            if self.orient is not None:
                q = region_quaternion(self.orient[i], picture.states[i, 3:6])
            quat = self.level if q is None else fg.Quaternion(x=q[0], y=q[1], z=q[2], w=q[3])
            pose = fg.Pose(position=fg.Vector3(x=x, y=y, z=z), orientation=quat)
            out.append(
                fg.SceneEntity(
                    timestamp=ts,
                    frame_id="world",
                    id=f"estimate/{name}",
                    spheres=[
                        fg.SpherePrimitive(
                            pose=pose,
                            size=fg.Vector3(x=2 * a, y=2 * b, z=2 * c),
                            color=self.magenta[0],
                        ),
                        fg.SpherePrimitive(
                            pose=pose,
                            size=fg.Vector3(x=2 * ai, y=2 * bi, z=2 * ci),
                            color=self.magenta[1],
                        ),
                    ],
                )
            )
        return out

    def _arrow(self, ts, name: str, at, quat, length: float, color=None) -> object:
        fg = self.fg
        return fg.SceneEntity(
            timestamp=ts,
            frame_id="world",
            id=name,
            arrows=[self._arrow_primitive(length, color, fg.Pose(position=at, orientation=quat))],
        )

    def _arrow_primitive(self, length: float, color, pose=None) -> object:
        return self.fg.ArrowPrimitive(
            pose=pose,
            shaft_length=length,
            shaft_diameter=length / 5,
            head_length=length / 2,
            head_diameter=length / 2,
            color=self.blue if color is None else color,
        )

    # -- the fast path: the same messages as protobuf bytes ----------------------------

    def _encode_constants(self) -> None:
        """Encode, with the SDK, every part of a scene that stays the same all run.

        Each constant piece is the SDK's encoding of a message with its changing fields
        left unset; as those fields come first (lowest numbers) or last, the message is
        the changing fields encoded here joined with the constant piece, in field order.
        """
        fg = self.fg
        self._trail_pb = b""
        self._level = self.level.encode()
        self._level_field = _field(_POSE_ORIENTATION, self._level)  # a pose's orientation
        # a target: entity fields 2, 3, 6 (frame, id, metadata) of each state; sphere and
        # text fields after the pose (field 1): size and colour, and the text settings
        self._target_head = [
            {
                s: fg.SceneEntity(
                    frame_id="world", id=f"target/{n}", metadata=self.meta[s]
                ).encode()
                for s in STATES
            }
            for n in self.names
        ]
        self._sphere_tail = [
            {
                s: (
                    fg.SpherePrimitive(size=self.sizes[i], color=self.colors[s][0]).encode(),
                    fg.SpherePrimitive(size=self.shells[i], color=self.colors[s][1]).encode(),
                )
                for s in STATES
            }
            for i in range(len(self.names))
        ]
        self._text_tail = [
            {
                s: fg.TextPrimitive(
                    billboard=True,
                    font_size=14.0,
                    scale_invariant=True,
                    color=self.colors[s][2],
                    text=n,
                ).encode()
                for s in STATES
            }
            for n in self.names
        ]
        self._tf_child = [
            fg.FrameTransform(parent_frame_id="world", child_frame_id=n).encode()
            for n in ("uav", *self.names)
        ]
        self._arrow_head = {
            name: fg.SceneEntity(frame_id="world", id=name).encode() for name in ("uav", "command")
        }
        self._arrow_tail = {
            "uav": self._arrow_primitive(300.0, None).encode(),
            "command": self._arrow_primitive(600.0, self.green).encode(),
        }
        self._trail_head = fg.SceneEntity(frame_id="world", id="trail").encode()
        # the well-clear cylinders: entity fields 2, 3, 6 per target and level, and the
        # cylinder's fields after its pose (size, scales, colour) per level
        self._daa_head = [
            [
                fg.SceneEntity(frame_id="world", id=f"daa/{n}", metadata=meta).encode()
                for meta in self.alert_meta
            ]
            for n in self.names
        ]
        self._cylinder_tail = [
            fg.CylinderPrimitive(
                size=self.wc_size, bottom_scale=1.0, top_scale=1.0, color=c
            ).encode()
            for c in self.alert_colors
        ]
        # the line: fields 3, 4 (thickness, scale_invariant), then the points (5), then
        # the colour (6)
        self._line_head = fg.LinePrimitive(thickness=3.0, scale_invariant=True).encode()
        self._line_tail = _field(_LINE_COLOR, self.blue.encode())

    def encode(
        self,
        t: float,
        own: np.ndarray,
        targets: np.ndarray,
        known: np.ndarray,
        conflicting: np.ndarray,
        direction,
        alert: np.ndarray | None = None,
        estimate=None,
    ) -> tuple[bytes, bytes]:
        """The SceneUpdate and FrameTransforms at time ``t`` [s] as protobuf bytes: what
        ``update`` with the same arguments returns, encoded (the module docstring). The
        estimate entities (only with an uncertain link) are encoded by the SDK itself."""
        fr = self._frame(t, own, targets, known, conflicting, direction)
        stamp = _field(_ENTITY_TIMESTAMP, _timestamp(fr.ns))
        level = self._level_field
        ents = []
        tfs = []
        turn = self._turns(targets)
        level_poses = []  # each target's pose, level: the well-clear cylinder's too
        for i, (pos, state) in enumerate(zip(fr.targets, fr.states, strict=True)):
            centre = _xyz(*pos)
            q = turn[i]
            level_pose = _field(_PRIMITIVE_POSE, _field(_POSE_POSITION, centre) + level)
            level_poses.append(level_pose)
            if q is None:
                pose = level_pose
            else:
                quat = _field(_POSE_ORIENTATION, _quaternion(q))
                pose = _field(_PRIMITIVE_POSE, _field(_POSE_POSITION, centre) + quat)
            top = _xyz(pos[0], pos[1], pos[2] + self.label_dz[i])
            text_pose = _field(_PRIMITIVE_POSE, _field(_POSE_POSITION, top) + level)
            body, shell = self._sphere_tail[i][state]
            ents.append(
                stamp
                + self._target_head[i][state]
                + _field(_ENTITY_SPHERES, pose + body)
                + _field(_ENTITY_SPHERES, pose + shell)
                + _field(_ENTITY_TEXTS, text_pose + self._text_tail[i][state])
            )
            tfs.append(self._transform(stamp, i + 1, centre, self._level))
        at = _xyz(*fr.here)
        for name, quat in (("uav", fr.uav), ("command", fr.command)):
            pose = _field(_POSE_POSITION, at) + _field(_POSE_ORIENTATION, _quaternion(quat))
            arrow = _field(_PRIMITIVE_POSE, pose) + self._arrow_tail[name]
            ents.append(stamp + self._arrow_head[name] + _field(_ENTITY_ARROWS, arrow))
        line = self._line_head + self._trail_pb + _field(_LINE_POINTS, at) + self._line_tail
        ents.append(stamp + self._trail_head + _field(_ENTITY_LINES, line))
        if alert is not None:
            for i, (pose, lv) in enumerate(zip(level_poses, _levels(alert), strict=True)):
                ents.append(
                    stamp
                    + self._daa_head[i][lv]
                    + _field(_ENTITY_CYLINDERS, pose + self._cylinder_tail[lv])
                )
        tfs.insert(0, self._transform(stamp, 0, at, _quaternion(fr.attitude)))
        ents += [e.encode() for e in self._estimates(fr.ns, estimate)]
        scene = b"".join(_field(_UPDATE_ENTITIES, e) for e in ents)
        tf = b"".join(_field(_TFS_TRANSFORMS, f) for f in tfs)
        return scene, tf

    def _turns(self, targets: np.ndarray) -> list:
        """Each target sphere's orientation (x, y, z, w), None where it is aligned."""
        if self.orient is None:
            return [None] * len(self.names)
        return [region_quaternion(k, row[3:6]) for k, row in zip(self.orient, targets, strict=True)]

    def _transform(self, stamp: bytes, child: int, translation: bytes, rotation: bytes) -> bytes:
        """A FrameTransform: time stamp, frames (world -> child), translation, rotation."""
        return (
            stamp
            + self._tf_child[child]
            + _field(_TF_TRANSLATION, translation)
            + _field(_TF_ROTATION, rotation)
        )
