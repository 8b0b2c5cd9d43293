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
``uav``            an arrow along the own UAV's heading and pitch
``command``        an arrow along the direction guidance commands
``trail``          the own UAV's path from the start, one point about every second of
                   simulated time (at most :data:`TRAIL_POINTS`; beyond that every other
                   point is dropped and the spacing doubles), then the current position

All in the ``world`` frame (x east, y north, z up, metres). ``/tf`` carries
``world -> uav`` (position and attitude: yaw psi, pitch theta, bank phi) and
``world -> <target name>`` (position) for each target, so a 3D panel can follow the UAV.
"""

from __future__ import annotations

import math

import numpy as np

from cosim.observers import RunContext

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


class SceneBuilder:
    """Builds the ``/scene`` and ``/tf`` messages of one run (see the module docstring)."""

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
        self.trail: list = []  # fg.Point3 of the thinned path
        self.trail_every = TRAIL_SPACING_S
        self.trail_next = -math.inf

    def update(
        self,
        t: float,
        own: np.ndarray,
        targets: np.ndarray,
        known: np.ndarray,
        conflicting: np.ndarray,
        direction,
    ) -> tuple[object, object]:
        """The SceneUpdate and FrameTransforms at time ``t`` [s].

        ``own`` is the own state (x, y, z, vx, vy, vz, psi, theta, phi, ...), ``targets``
        (N, 6) the true target states, ``known`` and ``conflicting`` (N,) flags,
        ``direction`` the commanded unit direction.
        """
        fg = self.fg
        x, y, z, _, _, _, psi, theta, phi = own[:9].tolist()
        ns = round(t * 1e9)
        ts = fg.Timestamp(*divmod(ns, 1_000_000_000))
        here = fg.Point3(x=x, y=y, z=z)
        if t >= self.trail_next:
            self.trail.append(here)
            self.trail_next = t + self.trail_every - 1e-9
            if len(self.trail) > TRAIL_POINTS:
                self.trail = self.trail[::2]
                self.trail_every *= 2
        ents = []
        tfs = []
        level = self.level
        for i, (name, pos, kn, cf) in enumerate(
            zip(
                self.names,
                targets[:, :3].tolist(),
                known.tolist(),
                conflicting.tolist(),
                strict=True,
            )
        ):
            state = "conflicting" if cf else ("clear" if kn else "unknown")
            body, shell, text = self.colors[state]
            centre = fg.Vector3(x=pos[0], y=pos[1], z=pos[2])
            pose = fg.Pose(position=centre, orientation=level)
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
        qx, qy, qz, qw = attitude_quaternion(psi, theta, 0.0)
        ents.append(self._arrow(ts, "uav", at, fg.Quaternion(x=qx, y=qy, z=qz, w=qw), 300.0))
        dx, dy, dz = (float(c) for c in direction)
        qx, qy, qz, qw = attitude_quaternion(
            math.atan2(dy, dx), math.asin(max(-1.0, min(1.0, dz))), 0.0
        )
        ents.append(
            self._arrow(ts, "command", at, fg.Quaternion(x=qx, y=qy, z=qz, w=qw), 600.0, self.green)
        )
        ents.append(
            fg.SceneEntity(
                timestamp=ts,
                frame_id="world",
                id="trail",
                lines=[
                    fg.LinePrimitive(
                        points=[*self.trail, here],
                        thickness=3.0,
                        scale_invariant=True,
                        color=self.blue,
                    )
                ],
            )
        )
        qx, qy, qz, qw = attitude_quaternion(psi, theta, phi)
        tfs.insert(
            0,
            fg.FrameTransform(
                timestamp=ts,
                parent_frame_id="world",
                child_frame_id="uav",
                translation=at,
                rotation=fg.Quaternion(x=qx, y=qy, z=qz, w=qw),
            ),
        )
        return fg.SceneUpdate(entities=ents), fg.FrameTransforms(transforms=tfs)

    def _arrow(self, ts, name: str, at, quat, length: float, color=None) -> object:
        fg = self.fg
        return fg.SceneEntity(
            timestamp=ts,
            frame_id="world",
            id=name,
            arrows=[
                fg.ArrowPrimitive(
                    pose=fg.Pose(position=at, orientation=quat),
                    shaft_length=length,
                    shaft_diameter=length / 5,
                    head_length=length / 2,
                    head_diameter=length / 2,
                    color=self.blue if color is None else color,
                )
            ],
        )
