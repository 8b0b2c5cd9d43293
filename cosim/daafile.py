"""DAIDALUS ``.daa`` encounter files: read, write, and turn into a scenario.

The format (as NASA DAIDALUS reads it)
--------------------------------------
Plain text. Lines starting with ``#`` and blank lines are skipped; ``key = value`` lines
before the header are file parameters (ignored here). The first other line names the
columns (comma- and/or space-separated), the next gives each column's unit in brackets
(``[m]``, ``[ft]``, ``[nmi]``, ``[deg]``, ``[knot]``, ``[fpm]``, ``[s]``, ``[none]`` ...).
Then one row per aircraft per time: its name, its position either Euclidean
(``sx sy sz``: east, north, up) or geodetic (``lat lon alt``), its velocity either
Cartesian (``vx vy vz``: east, north, up) or polar (``trk gs vs``: track clockwise from
north, ground speed, vertical speed), and the time. Rows of equal time form one time step;
the first aircraft of the file is the ownship. Other columns (DAIDALUS's ``alerter`` and
the sensor-uncertainty ``*_std`` columns) are read past.

Geodetic files are projected onto the plane tangent to a sphere (radius 6,366,707 m, the
one DAIDALUS uses) at a reference point (for `read_daa`: the ownship's first position);
`relative_states` re-projects at the ownship of each time step, as DAIDALUS does.

Written files are Euclidean with SI units, so no projection is involved.
"""

from __future__ import annotations

import math
import pathlib
import re
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from cosim.errors import InputError
from guidance.daa import FPM, FT, KNOT, NMI

__all__ = [
    "EARTH_RADIUS_M",
    "DaaFile",
    "format_daa",
    "parse_daa",
    "read_daa",
    "relative_states",
    "scenario_data",
    "write_daa",
]

EARTH_RADIUS_M = 6366707.019493707  # the spherical Earth of the DAIDALUS projection

# unit -> factor to SI; the kinds say which columns may use it
_LENGTH = {"m": 1.0, "km": 1000.0, "ft": FT, "nmi": NMI, "mi": 1609.344}
_ANGLE = {"deg": math.pi / 180.0, "rad": 1.0}
_SPEED = {
    "m/s": 1.0,
    "mps": 1.0,
    "knot": KNOT,
    "knots": KNOT,
    "kn": KNOT,
    "kts": KNOT,
    "fpm": FPM,
    "ft/min": FPM,
    "ft/s": FT,
    "km/h": 1000.0 / 3600.0,
    "kph": 1000.0 / 3600.0,
    "m/min": 1.0 / 60.0,
}
_TIME = {"s": 1.0, "min": 60.0, "h": 3600.0, "hr": 3600.0, "ms": 1e-3}
_NONE = ("none", "unitless", "unspecified", "")

# accepted column names (lower case) for each role
_ALIASES = {
    "name": ("name", "aircraft", "id"),
    "sx": ("sx",),
    "sy": ("sy",),
    "sz": ("sz",),
    "lat": ("lat", "latitude"),
    "lon": ("lon", "long", "longitude"),
    "alt": ("alt", "altitude"),
    "vx": ("vx",),
    "vy": ("vy",),
    "vz": ("vz",),
    "trk": ("trk", "track"),
    "gs": ("gs", "groundspeed", "groundspd"),
    "vs": ("vs", "verticalspeed", "hdot"),
    "time": ("time", "tm", "st"),
}
_KIND = {
    "sx": _LENGTH,
    "sy": _LENGTH,
    "sz": _LENGTH,
    "alt": _LENGTH,
    "lat": _ANGLE,
    "lon": _ANGLE,
    "trk": _ANGLE,
    "vx": _SPEED,
    "vy": _SPEED,
    "vz": _SPEED,
    "gs": _SPEED,
    "vs": _SPEED,
    "time": _TIME,
}
_SPLIT = re.compile(r"[,\s]+")


@dataclass(frozen=True)
class DaaFile:
    """A `.daa` file in SI units, every aircraft sampled at the file's times.

    names     aircraft names, the ownship first
    times     the distinct times of the file, increasing (T,), s
    position  (T, A, 3) m, east-north-up (projected for geodetic files); nan where an
              aircraft has no row at that time
    velocity  (T, A, 3) m/s, likewise
    geodetic  the file gave lat/lon (then `reference` is the projection's (lat, lon) rad)
    rows      per time per aircraft, the file's line number (0 where none)
    """

    path: str
    names: tuple[str, ...]
    times: np.ndarray
    position: np.ndarray
    velocity: np.ndarray
    geodetic: bool = False
    reference: tuple[float, float] | None = None
    latlon: np.ndarray | None = None  # (T, A, 2) rad for geodetic files
    local_velocity: np.ndarray | None = None  # geodetic: in each aircraft's own ENU axes
    rows: np.ndarray | None = None

    @property
    def ownship(self) -> str:
        return self.names[0]


def _fields(line: str) -> list[str]:
    return [f for f in _SPLIT.split(line.strip()) if f]


def _role_of(column: str) -> str | None:
    c = column.lower()
    for role, names in _ALIASES.items():
        if c in names:
            return role
    return None


def _enu_basis(lat, lon):
    """Unit vectors east, north, up (…, 3) of the sphere at lat, lon (rad)."""
    sl, cl = np.sin(lat), np.cos(lat)
    so, co = np.sin(lon), np.cos(lon)
    east = np.stack([-so, co, np.zeros_like(lat)], axis=-1)
    north = np.stack([-sl * co, -sl * so, cl], axis=-1)
    up = np.stack([cl * co, cl * so, sl], axis=-1)
    return east, north, up


def _tangent_projection(lat, lon, vel_enu, lat0, lon0):
    """Orthographic projection on the tangent plane at (lat0, lon0) of points and velocities.

    Returns (x east, y north) (…, 2) m and the velocities (…, 3) m/s turned into the
    reference's east-north-up axes (the vertical speed kept as given).
    """
    e0, n0, _ = _enu_basis(np.asarray(lat0, dtype=float), np.asarray(lon0, dtype=float))
    e, n, u = _enu_basis(lat, lon)
    p = EARTH_RADIUS_M * u
    xy = np.stack([p @ e0, p @ n0], axis=-1)
    v3 = vel_enu[..., :1] * e + vel_enu[..., 1:2] * n
    v = np.stack([v3 @ e0, v3 @ n0, vel_enu[..., 2]], axis=-1)
    return xy, v


def parse_daa(text: str, origin: str = "<daa>") -> DaaFile:
    """Parse `.daa` text; every problem is an InputError naming `origin` and the line."""
    lines = text.splitlines()
    k = 0
    header: list[str] | None = None
    header_line = 0
    while k < len(lines):
        raw = lines[k].strip()
        k += 1
        if not raw or raw.startswith("#"):
            continue
        if header is None and "=" in raw:
            continue  # a file parameter, key = value
        header = _fields(raw)
        header_line = k
        break
    if header is None:
        raise InputError(f"{origin}: no header line (NAME, sx, sy, sz, vx, vy, vz, time ...)")
    roles = [_role_of(c) for c in header]
    where = {r: i for i, r in reversed(list(enumerate(roles))) if r is not None}
    pos_cols = ("lat", "lon", "alt") if "lat" in where or "lon" in where else ("sx", "sy", "sz")
    vel_cols = ("trk", "gs", "vs") if "trk" in where or "gs" in where else ("vx", "vy", "vz")
    needed = ("name", *pos_cols, *vel_cols, "time")
    missing = [r for r in needed if r not in where]
    if missing:
        raise InputError(
            f"{origin}: line {header_line}: the header lacks column(s) {', '.join(missing)}; "
            "a .daa file needs NAME, a position (sx sy sz or lat lon alt), a velocity "
            "(vx vy vz or trk gs vs) and time"
        )
    # the units line
    units_line = 0
    units: list[str] | None = None
    while k < len(lines):
        raw = lines[k].strip()
        k += 1
        if not raw or raw.startswith("#"):
            continue
        units_line = k
        found = re.findall(r"\[([^\]]*)\]", raw)
        plain = _fields(raw)
        if not found and not all(p.lower() in _NONE for p in plain):
            raise InputError(
                f"{origin}: line {units_line}: expected the units line after the header "
                f"(one unit in brackets per column, e.g. [none], [m], [m/s], [s]), got {raw!r}"
            )
        # DAIDALUS writes the name column's unit as a bare 'unitless' at times
        units = [u.strip() for u in found]
        if len(units) == len(header) - 1 and plain and plain[0].lower() in _NONE:
            units = ["none", *units]
        break
    if units is None:
        raise InputError(
            f"{origin}: no units line after the header (line {header_line}); give one unit in "
            "brackets per column, e.g. [none], [m], [m], [m], [m/s], [m/s], [m/s], [s]"
        )
    if len(units) != len(header):
        raise InputError(
            f"{origin}: line {units_line}: the units line has {len(units)} units for "
            f"{len(header)} columns"
        )
    factor = {}
    for role in needed[1:]:
        i = where[role]
        u = units[i].lower()
        table = _KIND[role]
        if u not in table:
            raise InputError(
                f"{origin}: line {units_line}: unknown unit [{units[i]}] for column "
                f"{header[i]!r}; accepted: {', '.join('[' + x + ']' for x in table)}"
            )
        factor[role] = table[u]
    # rows
    names: list[str] = []
    recs: list[tuple[int, float, list[float], int]] = []  # (aircraft, t, values, line)
    cols = [where[r] for r in needed[1:]]
    ncol = len(header)
    for j in range(k, len(lines)):
        raw = lines[j].strip()
        if not raw or raw.startswith("#"):
            continue
        f = _fields(raw)
        if len(f) != ncol:
            raise InputError(
                f"{origin}: line {j + 1}: {len(f)} values for {ncol} columns ({', '.join(header)})"
            )
        vals = []
        for role, i in zip(needed[1:], cols, strict=True):
            try:
                x = float(f[i])
            except ValueError:
                raise InputError(
                    f"{origin}: line {j + 1}: column {header[i]!r}: {f[i]!r} is not a number"
                ) from None
            if not math.isfinite(x):
                raise InputError(
                    f"{origin}: line {j + 1}: column {header[i]!r}: {f[i]!r} is not finite"
                )
            vals.append(x * factor[role])
        name = f[where["name"]]
        if name not in names:
            names.append(name)
        recs.append((names.index(name), vals[-1], vals[:-1], j + 1))
    if not recs:
        raise InputError(
            f"{origin}: no ownship: no aircraft rows after the units line (line {units_line}); "
            "the first aircraft of the file is the ownship"
        )
    times = np.array(sorted({r[1] for r in recs}))
    t_index = {t: i for i, t in enumerate(times.tolist())}
    T, A = len(times), len(names)
    vals = np.full((T, A, 6), np.nan)
    rows = np.zeros((T, A), dtype=np.int64)
    for a, t, v, line in recs:
        i = t_index[t]
        if rows[i, a]:
            raise InputError(
                f"{origin}: line {line}: a second row of {names[a]!r} at time {t:g} s "
                f"(the first on line {rows[i, a]})"
            )
        vals[i, a] = v
        rows[i, a] = line
    own_times = rows[:, 0] > 0
    if not own_times.all():
        i = int(np.argmin(own_times))
        raise InputError(
            f"{origin}: no ownship ({names[0]!r}, the first aircraft of the file) row at time "
            f"{times[i]:g} s (line {int(rows[i][rows[i] > 0].min())}); every time step needs one"
        )
    p, w = vals[..., :3], vals[..., 3:]
    if vel_cols[0] == "trk":
        trk, gs = w[..., 0], w[..., 1]
        w = np.stack([gs * np.sin(trk), gs * np.cos(trk), w[..., 2]], axis=-1)
    if pos_cols[0] == "lat":
        lat, lon = p[..., 0], p[..., 1]
        ref = (float(lat[0, 0]), float(lon[0, 0]))
        xy, vel = _tangent_projection(lat, lon, w, *ref)
        position = np.concatenate([xy, p[..., 2:]], axis=-1)
        return DaaFile(origin, tuple(names), times, position, vel, True, ref, p[..., :2], w, rows)
    return DaaFile(origin, tuple(names), times, p, w, rows=rows)


def read_daa(path: str | pathlib.Path) -> DaaFile:
    """Read a `.daa` file (InputError naming the file and line for anything malformed)."""
    path = pathlib.Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError(f"{path}: no such .daa file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"{path}: cannot read the .daa file: {exc}") from None
    return parse_daa(text, origin=str(path))


def relative_states(daa: DaaFile) -> tuple[np.ndarray, np.ndarray]:
    """Ownship minus each traffic aircraft, (T, A-1, 3) position m and velocity m/s.

    Geodetic files are projected at the ownship of each time step (as DAIDALUS does);
    nan where an aircraft has no row at a time.
    """
    if not daa.geodetic:
        pos, vel = daa.position, daa.velocity
    else:
        ll = daa.latlon
        e0, n0, _ = _enu_basis(ll[:, 0, 0], ll[:, 0, 1])  # (T, 3): the ownship's axes
        e, n, u = _enu_basis(ll[..., 0], ll[..., 1])  # (T, A, 3)
        p = EARTH_RADIUS_M * u
        w = daa.local_velocity
        v3 = w[..., :1] * e + w[..., 1:2] * n
        pos = np.stack(
            [
                np.einsum("ti,tai->ta", e0, p),
                np.einsum("ti,tai->ta", n0, p),
                daa.position[..., 2],
            ],
            axis=-1,
        )
        vel = np.stack(
            [np.einsum("ti,tai->ta", e0, v3), np.einsum("ti,tai->ta", n0, v3), w[..., 2]],
            axis=-1,
        )
    return pos[:, :1] - pos[:, 1:], vel[:, :1] - vel[:, 1:]


def format_daa(
    names: Sequence[str], times, position, velocity, *, comment: str | None = None
) -> str:
    """`.daa` text of aircraft states: times (T,), position and velocity (T, A, 3) SI.

    The ownship is names[0]. Euclidean columns in m, m/s and s; rows with a nan
    position are left out (an aircraft not present at that time).
    """
    times = np.asarray(times, dtype=float)
    position = np.asarray(position, dtype=float)
    velocity = np.asarray(velocity, dtype=float)
    out = []
    if comment:
        out.extend(f"# {c}" for c in comment.splitlines())
    out.append("NAME, sx, sy, sz, vx, vy, vz, time")
    out.append("[none], [m], [m], [m], [m/s], [m/s], [m/s], [s]")
    for bad in names:
        if not bad or _SPLIT.search(bad):
            raise ValueError(f"aircraft name {bad!r}: must be non-empty, without commas or spaces")
    for i, t in enumerate(times.tolist()):
        for a, name in enumerate(names):
            p, v = position[i, a], velocity[i, a]
            if np.isnan(p).any():
                continue
            out.append(
                f"{name}, {p[0]:.6f}, {p[1]:.6f}, {p[2]:.6f}, "
                f"{v[0]:.6f}, {v[1]:.6f}, {v[2]:.6f}, {t:.6f}"
            )
    return "\n".join(out) + "\n"


def write_daa(path: str | pathlib.Path, names, times, position, velocity, **kw) -> None:
    """Write `format_daa` to `path`."""
    pathlib.Path(path).write_text(format_daa(names, times, position, velocity, **kw))


def scenario_data(
    daa: DaaFile,
    *,
    semi_axes_m: Sequence[float] | None = None,
    step_s: float = 0.01,
    duration_s: float | None = None,
) -> dict:
    """A scenario mapping (the YAML form) that flies the file.

    The ownship is the own UAV from its first state (position and velocity; the model
    flies at that constant speed); each traffic aircraft is a constant-velocity target
    from its first state, placed at the file's first time by extrapolating back, with
    ``appear_s`` its first time in the file. The region is ``semi_axes_m`` (default the
    DO-365 Phase I well clear's sizes: 0.66 nmi, 0.66 nmi, 450 ft). Times are shifted so
    that the file's first time is 0.
    """
    t0 = float(daa.times[0])
    own_p = daa.position[0, 0]
    own_v = daa.velocity[0, 0]
    axes = [0.66 * NMI, 0.66 * NMI, 450.0 * FT] if semi_axes_m is None else list(semi_axes_m)
    targets = []
    for a, name in enumerate(daa.names[1:], start=1):
        have = np.flatnonzero(~np.isnan(daa.position[:, a, 0]))
        if not have.size:
            continue
        i = int(have[0])
        t1 = float(daa.times[i])
        v = daa.velocity[i, a]
        p = daa.position[i, a] - v * (t1 - t0)
        targets.append(
            {
                "name": name,
                "position_m": [float(x) for x in p],
                "velocity_mps": [float(x) for x in v],
                "semi_axes_m": [float(x) for x in axes],
                "appear_s": t1 - t0,
            }
        )
    if duration_s is None:
        span = float(daa.times[-1]) - t0
        duration_s = max(round(span / step_s), 1) * step_s
    return {
        "name": pathlib.Path(daa.path).stem if daa.path else "daa",
        "description": f"flown from the DAIDALUS file {daa.path} (ownship {daa.ownship})",
        "ownship": {
            "position_m": [float(x) for x in own_p],
            "velocity_mps": [float(x) for x in own_v],
        },
        "targets": targets,
        "simulation": {"step_s": step_s, "duration_s": duration_s},
    }


def log_states(log, rate_hz: float = 1.0, *, origin: str = "log"):
    """The ownship and targets of a run log sampled at `rate_hz`: (names, t, pos, vel).

    `log` is a :class:`cosim.log.reader.RunLog` (anything with ``t``, ``own`` and
    ``targets`` in its layout). The samples are the logged steps at the times
    ``t0 + k / rate_hz``; the rate must divide the log's step rate.
    """
    if not (math.isfinite(rate_hz) and rate_hz > 0):
        raise InputError(f"--rate: must be a number of hertz > 0, got {rate_hz!r}")
    t = np.asarray(log.t, dtype=float)
    if t.size == 0:
        raise InputError(f"{origin}: the log has no steps to export")
    if t.size > 1:
        step = float(np.median(np.diff(t)))
        ratio = 1.0 / (rate_hz * step)
        if abs(ratio - round(ratio)) > 1e-6 or round(ratio) < 1:
            raise InputError(
                f"--rate {rate_hz:g} Hz: the log's step is {step:g} s, so the rate must be "
                f"its step rate {1 / step:g} Hz divided by a whole number"
            )
        stride = round(ratio)
    else:
        stride = 1
    pick = np.arange(0, t.size, stride)
    own = log.own
    names = ["ownship", *log.targets]
    pos = np.zeros((pick.size, len(names), 3))
    vel = np.zeros_like(pos)
    pos[:, 0] = np.column_stack([own["x"], own["y"], own["z"]])[pick]
    vel[:, 0] = np.column_stack([own["vx"], own["vy"], own["vz"]])[pick]
    for a, tg in enumerate(log.targets.values(), start=1):
        pos[:, a] = np.column_stack([tg["x"], tg["y"], tg["z"]])[pick]
        vel[:, a] = np.column_stack([tg["vx"], tg["vy"], tg["vz"]])[pick]
    clean = []
    for name in names:
        c = re.sub(r"[,\s]+", "_", name) or "target"
        while c in clean:
            c += "_"
        clean.append(c)
    return clean, t[pick], pos, vel
