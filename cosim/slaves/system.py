"""A plant made of several FMU instances, each mapped to roles (see cosim.slaves.portmap).

:class:`SystemPlant` implements the :class:`cosim.slaves.base.Plant` protocol over any
number of :class:`Member` slaves: exactly one provides the own UAV and takes the
commands, and any of them provide rows of the target array. Each step every slave's
outputs are read once and converted with a gather, a scale and an offset into
preallocated role buffers; the derived quantities (heading from the velocity, the
velocity from heading, flight-path angle and speed, ``V_H``) are a few scalar
operations. The slaves step in a fixed order: the own UAV's first, then the others in
the map's order. Nothing here allocates per step.

The own buffer layout is the master's: ``x, y, z, vx, vy, vz, psi, theta, phi, V_H``.
"""

from __future__ import annotations

import math
import pathlib
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from cosim.errors import InputError
from cosim.portschema import Frame, Scalar, Vector, factors, frame_of, resolve_fmu
from cosim.scenario import Scenario
from cosim.slaves.base import (
    Slave,
    builtin_fmu,
    builtin_parameters,
    sha256_of,
    target_output_names,
)
from cosim.slaves.fmu import FMUSlave
from cosim.slaves.portmap import (
    DynamicsPorts,
    InitialPorts,
    OwnPorts,
    PortMap,
    TargetPorts,
    TargetSource,
    replace_targets,
)

__all__ = [
    "START_TOL_M",
    "START_TOL_MPS",
    "START_TOL_REL",
    "TAU",
    "Member",
    "OwnConversion",
    "SystemPlant",
    "TargetConversion",
    "build_system",
]


TAU = 2.0 * math.pi

#: tolerances of the start-state check (absolute + relative to the norm)
START_TOL_M = 1.0
START_TOL_MPS = 0.1
START_TOL_REL = 1e-6


@dataclass
class OwnConversion:
    """How the own state comes from one slave's output buffer.

    ``own[:9] = y[idx] * scale + offset``; then, with ``polar``, entries 3 and 4 hold the
    flight-path angle and the speed, and the velocity is computed from them and the
    heading; otherwise entries 3..5 are the velocity and, without ``has_heading``, the
    heading is ``atan2(vy, vx)``. ``V_H`` is always derived.
    """

    idx: np.ndarray  # (9,) intp
    scale: np.ndarray  # (9,)
    offset: np.ndarray  # (9,)
    polar: bool
    has_heading: bool
    cmd_scale: tuple[float, float]  # FMU command = scale * master command


@dataclass
class TargetConversion:
    """Rows ``first .. first + count - 1`` of the target array from one slave's outputs."""

    first: int
    count: int
    idx: np.ndarray  # (6 count,) intp
    scale: np.ndarray  # (6 count,)


@dataclass
class Member:
    """One FMU instance in the system.

    ``parameters(scn)`` gives the values set before initialisation (the map's fixed
    parameters and the scenario's start state, converted to the FMU's units).
    """

    slave: Slave
    inputs: Sequence[str]
    outputs: Sequence[str]
    parameters: Callable[[Scenario], Mapping[str, float | bool | int]]
    own: OwnConversion | None = None
    targets: list[TargetConversion] = field(default_factory=list)
    label: str = ""
    check_start: bool = True
    # the map keys that set the start state: own (position, velocity) and per target row
    start_keys: tuple[str, str] = ("initial.position", "initial.velocity")
    target_keys: dict[int, tuple[str, str]] = field(default_factory=dict)


class SystemPlant:
    """A Plant composed of several slaves, each mapped to roles.

    Parameters
    ----------
    members : sequence of Member
        Exactly one member has ``own``; the target conversions of all members must
        cover rows ``0 .. n_targets - 1`` once each.
    n_targets : int
        Number of scenario targets.
    provenance : mapping
        Strings stored in the log (FMU paths, hashes, the map).
    """

    def __init__(
        self,
        members: Sequence[Member],
        n_targets: int,
        provenance: Mapping[str, str],
        origin: str = "the port map",
    ) -> None:
        self.origin = origin
        owners = [m for m in members if m.own is not None]
        if len(owners) != 1:
            raise ValueError(f"exactly one member must provide the own UAV, got {len(owners)}")
        rows = sorted(
            r for m in members for t in m.targets for r in range(t.first, t.first + t.count)
        )
        if rows != list(range(n_targets)):
            raise ValueError(f"target rows {rows} do not cover 0..{n_targets - 1} once each")
        # own member first: it takes the commands and steps first
        self.members = [owners[0]] + [m for m in members if m is not owners[0]]
        self.n_targets = n_targets
        self.provenance = dict(provenance)
        for m in self.members:
            m.slave.configure(list(m.inputs), list(m.outputs))
        own = owners[0]
        self._own_member = own
        self._own_slave = own.slave
        self._conv: OwnConversion = own.own  # type: ignore[assignment]
        self._own = np.zeros(10)
        self._own9 = self._own[:9]
        self._targets = np.zeros((n_targets, 6))
        flat = self._targets.reshape(-1)
        # per member: (slave, own?, [(view into the flat target buffer, idx, scale)])
        self._plan = []
        for m in self.members:
            views = [
                (flat[6 * t.first : 6 * (t.first + t.count)], t.idx, t.scale) for t in m.targets
            ]
            self._plan.append((m.slave, m.own is not None, views))
        self._slaves = [m.slave for m in self.members]
        self._cmd = [0.0, 0.0]
        self._cmd_scale = self._conv.cmd_scale

    # -- set-up ----------------------------------------------------------------------

    def setup(self, scenario: Scenario) -> None:
        """Set every member's parameters, initialise, and check the start state."""
        for m in self.members:
            m.slave.setup(scenario.start_s, dict(m.parameters(scenario)))
        self._check_start(scenario)

    def _check_start(self, scn: Scenario) -> None:
        own, targets = self.read()
        problems = []
        m = self._own_member
        if m.check_start:
            problems += _compare(
                "own UAV", m.label, own[:3], scn.position, own[3:6], scn.velocity, m.start_keys
            )
        # a target FMU may read its start position as the one at t = 0 (the built-in
        # plant takes it at the start time): compared only when the two agree
        if scn.start_s == 0.0:
            for m in self.members:
                if not m.check_start:
                    continue
                for t in m.targets:
                    for r in range(t.first, t.first + t.count):
                        tgt = scn.targets[r]
                        problems += _compare(
                            f"target '{tgt.name}'",
                            m.label,
                            targets[r, :3],
                            tgt.position,
                            targets[r, 3:],
                            tgt.velocity,
                            m.target_keys.get(r, (f"targets (row {r})",) * 2),
                        )
        if problems:
            raise InputError(
                f"{self.origin}: the plant does not start where the scenario does (map the "
                "start state under the keys named below, set the FMU's parameters to it, or "
                "give check_start: false):\n" + "\n".join(f"  - {p}" for p in problems)
            )

    # -- per step ----------------------------------------------------------------------

    def read(self) -> tuple[np.ndarray, np.ndarray]:
        """Own state (10,) and targets (N, 6), SI and ENU (buffers reused every call)."""
        own9 = self._own9
        for slave, has_own, views in self._plan:
            y = slave.read()
            if has_own:
                c = self._conv
                np.take(y, c.idx, out=own9)
                np.multiply(own9, c.scale, out=own9)
                np.add(own9, c.offset, out=own9)
                self._finish_own()
            for view, idx, scale in views:
                np.take(y, idx, out=view)
                np.multiply(view, scale, out=view)
        return self._own, self._targets

    def last_read(self) -> tuple[np.ndarray, np.ndarray]:
        """The role buffers `read` fills (the compiled loop, cosim.kernel, fills and checks
        them itself between its reads)."""
        return self._own, self._targets

    def kernel_plan(self) -> dict:
        """How the roles come from the slaves' outputs, for a compiled loop that reads them
        itself (cosim.kernel.binding.StepKernel): for each of the nine own roles before
        ``V_H`` and each target component, ``(slave, output)`` with ``slave`` an index
        into `slaves` (the stepping order), its scale (and the own roles' offsets); the
        derived quantities (``polar``, ``has_heading``), the command scales, and the role
        buffers `read` fills."""
        c = self._conv
        n_t = self.n_targets
        target_src: list[tuple[int, int]] = [(0, 0)] * (6 * n_t)
        target_scale = [0.0] * (6 * n_t)
        for m, member in enumerate(self.members):
            for t in member.targets:
                for j, (i, s) in enumerate(zip(t.idx.tolist(), t.scale.tolist(), strict=True)):
                    target_src[6 * t.first + j] = (m, i)
                    target_scale[6 * t.first + j] = s
        return {
            "own_src": [(0, i) for i in c.idx.tolist()],  # the own member steps first
            "own_scale": c.scale.tolist(),
            "own_offset": c.offset.tolist(),
            "polar": c.polar,
            "has_heading": c.has_heading,
            "target_src": target_src,
            "target_scale": target_scale,
            "cmd_scale": tuple(c.cmd_scale),
            "own_buf": self._own,
            "targets_buf": self._targets,
        }

    def _finish_own(self) -> None:
        o = self._own
        c = self._conv
        if c.polar:
            psi = _wrap(float(o[6]))
            gamma = float(o[3])
            speed = float(o[4])
            vh = speed * math.cos(gamma)
            o[3] = vh * math.cos(psi)
            o[4] = vh * math.sin(psi)
            o[5] = speed * math.sin(gamma)
            o[6] = psi
            o[9] = vh
            return
        vx = float(o[3])
        vy = float(o[4])
        o[6] = _wrap(float(o[6])) if c.has_heading else math.atan2(vy, vx)
        o[9] = math.hypot(vx, vy)

    def write(self, phi_com: float, theta_com: float) -> None:
        """Send the commands to the own UAV's FMU, in its units and sign convention."""
        cmd = self._cmd
        s = self._cmd_scale
        cmd[0] = phi_com * s[0]
        cmd[1] = theta_com * s[1]
        self._own_slave.write(cmd)

    def do_step(self, t: float, h: float) -> None:
        """Step every slave from ``t`` to ``t + h`` in the fixed order."""
        for slave in self._slaves:
            slave.do_step(t, h)

    @property
    def slaves(self) -> tuple[Slave, ...]:
        """The slaves this plant steps, in stepping order."""
        return tuple(self._slaves)

    @property
    def can_save_state(self) -> bool:
        """Whether every member can save and restore its state (cosim.lookahead.verify)."""
        return all(getattr(s, "can_save_state", False) for s in self._slaves)

    def save_state(self) -> None:
        """Save every member's state."""
        for slave in self._slaves:
            slave.save_state()

    def restore_state(self) -> None:
        """Restore every member's saved state."""
        for slave in self._slaves:
            slave.restore_state()

    def terminate(self) -> None:
        """Terminate every slave, even if one of them fails to."""
        errors = []
        for slave in self._slaves:
            try:
                slave.terminate()
            except Exception as exc:  # keep going: free the others
                errors.append(exc)
        if errors:
            raise errors[0]


def _wrap(psi: float) -> float:
    """Heading in (-pi, pi], as the built-in plant reports it."""
    w = math.remainder(psi, TAU)
    return w + TAU if w <= -math.pi else w


def _compare(
    what: str,
    label: str,
    p: np.ndarray,
    p_want: np.ndarray,
    v: np.ndarray,
    v_want: np.ndarray,
    keys: tuple[str, str] = ("initial.position", "initial.velocity"),
) -> list[str]:
    """Start-state problems, each led by the map key that sets that part of the state."""
    out = []
    where = f" ({label})" if label else ""
    dp = float(np.linalg.norm(p - p_want))
    if not dp <= START_TOL_M + START_TOL_REL * float(np.linalg.norm(p_want)):
        out.append(
            f"{keys[0]}: {what}{where}: starts at {_fmt(p)} m, the scenario at "
            f"{_fmt(p_want)} m ({dp:.3g} m apart)"
        )
    dv = float(np.linalg.norm(v - v_want))
    if not dv <= START_TOL_MPS + START_TOL_REL * float(np.linalg.norm(v_want)):
        out.append(
            f"{keys[1]}: {what}{where}: starts with velocity {_fmt(v)} m/s, the scenario "
            f"with {_fmt(v_want)} m/s ({dv:.3g} m/s apart)"
        )
    return out


def _start_key(section: object, role: str, key: str) -> str:
    """``initial.position`` (or ``... (not mapped)`` when the map leaves it out)."""
    mapped = section is not None and getattr(section, role, None) is not None
    return key if mapped else f"{key} (not mapped)"


def _fmt(x: np.ndarray) -> str:
    return "[" + ", ".join(f"{float(v):.6g}" for v in x) + "]"


# --------------------------------------------------------------------------- from a map


def build_system(
    path: pathlib.Path, pmap: PortMap, scn: Scenario, counts: Sequence[int]
) -> SystemPlant:
    """The SystemPlant a checked port map describes, for scenario ``scn``.

    ``counts[i]``: how many scenario targets target source ``i`` carries
    (:func:`cosim.slaves.portmap.target_counts`).
    """

    spec = pmap.spec
    frame = frame_of(spec.frame, spec.heading_convention)
    own_slave = FMUSlave(path, name="plant")
    own_out = _Outputs()
    own_conv = _own_conversion(spec.ownship, frame, own_out)
    inputs = [spec.ownship.bank_cmd.var, spec.ownship.pitch_cmd.var]
    fixed = dict(spec.parameters)

    def own_parameters(s: Scenario) -> dict[str, float | bool | int]:
        values: dict[str, float | bool | int] = dict(fixed)
        values.update(_initial_values(spec.initial, spec.dynamics, frame, s))
        return values

    prov = {
        "fmu_path": str(path),
        "fmu_sha256": sha256_of(path),
        "fmu_guid": own_slave.guid,
        "fmi_version": str(own_slave.fmi_version),
        "generator": str(own_slave.model_description.generationTool),
        "port_map": pmap.origin,
        "port_map_sha256": pmap.sha256(),
        "port_map_yaml": pmap.source,
    }
    ini = spec.initial
    if ini is not None and ini.velocity is None and ini.heading is not None:
        vel_key = "initial.heading, initial.flight_path, initial.speed"
    else:
        vel_key = _start_key(ini, "velocity", "initial.velocity")
    own_member = Member(
        own_slave,
        inputs,
        own_out.names,
        own_parameters,
        own=own_conv,
        label=path.name,
        check_start=spec.check_start,
        start_keys=(_start_key(ini, "position", "initial.position"), vel_key),
    )
    members = [own_member]
    own_extra: list[Callable[[Scenario], Mapping[str, float | bool | int]]] = []
    first = 0
    for i, (src, count) in enumerate(zip(spec.targets, counts, strict=True)):
        key = f"targets_{i + 1}"
        if count == 0:
            continue
        if src.fmu == "builtin":
            members.append(_builtin_member(src, scn, first, count, prov, i + 1))
        elif src.fmu == "same":
            conv = _target_conversion(src.slots, frame, own_out, first)
            own_member.targets.append(conv)
            own_member.target_keys.update(_slot_keys(src, i, first))
            own_extra.append(_target_initial(src.slots, frame, first))
        else:
            tpath = _resolve(src.fmu, pmap.base)
            tframe = frame_of(
                src.frame or spec.frame, src.heading_convention or spec.heading_convention
            )
            slave = FMUSlave(tpath, name=f"targets{i + 1}")
            outs = _Outputs()
            conv = _target_conversion(src.slots, tframe, outs, first)
            init = _target_initial(src.slots, tframe, first)
            tfixed = dict(src.parameters)

            def params(s: Scenario, init=init, tfixed=tfixed) -> dict[str, float | bool | int]:
                values: dict[str, float | bool | int] = dict(tfixed)
                values.update(init(s))
                return values

            members.append(
                Member(
                    slave,
                    [],
                    outs.names,
                    params,
                    targets=[conv],
                    label=tpath.name,
                    target_keys=_slot_keys(src, i, first),
                )
            )
            prov[f"{key}_fmu_path"] = str(tpath)
            prov[f"{key}_fmu_sha256"] = sha256_of(tpath)
        first += count
    if own_extra:
        base_params = own_member.parameters

        def with_targets(s: Scenario) -> dict[str, float | bool | int]:
            values = dict(base_params(s))
            for f in own_extra:
                values.update(f(s))
            return values

        own_member.parameters = with_targets
    own_member.outputs = own_out.names
    return SystemPlant(members, len(scn.targets), prov, origin=pmap.origin)


def _slot_keys(src: TargetSource, i: int, first: int) -> dict[int, tuple[str, str]]:
    """Target row -> the map keys of its slot's start position and velocity."""
    out = {}
    for k, slot in enumerate(src.slots):
        base = f"targets[{i}].slots[{k}].initial"
        out[first + k] = (
            _start_key(slot.initial, "position", f"{base}.position"),
            _start_key(slot.initial, "velocity", f"{base}.velocity"),
        )
    return out


def _resolve(ref: str, base: pathlib.Path) -> pathlib.Path:

    return resolve_fmu(ref, base)


class _Outputs:
    """The output variables a slave is configured with, each once, in first-use order."""

    def __init__(self) -> None:
        self._index: dict[str, int] = {}

    def __call__(self, name: str) -> int:
        return self._index.setdefault(name, len(self._index))

    @property
    def names(self) -> list[str]:
        return list(self._index)


def _vector(
    port: Scalar | Vector, dim: str, frame: Frame, out: _Outputs
) -> tuple[list[int], list[float]]:
    """Indices and scales that give the ENU components of a vector port."""

    f = factors(port, dim)
    idx = [out(port.vars[frame.perm[i]]) for i in range(3)]
    scale = [frame.sign[i] * f[frame.perm[i]] for i in range(3)]
    return idx, scale


def _own_conversion(ports: OwnPorts, frame: Frame, out: _Outputs) -> OwnConversion:

    idx = [0] * 9
    scale = [0.0] * 9
    offset = [0.0] * 9
    idx[0:3], scale[0:3] = _vector(ports.position, "length", frame, out)
    polar = ports.velocity is None
    if polar:
        idx[3] = out(ports.flight_path.var)
        scale[3] = factors(ports.flight_path, "angle")[0]
        idx[4] = out(ports.speed.var)
        scale[4] = factors(ports.speed, "speed")[0]
    else:
        idx[3:6], scale[3:6] = _vector(ports.velocity, "speed", frame, out)
    has_heading = ports.heading is not None
    if has_heading:
        idx[6] = out(ports.heading.var)
        scale[6] = frame.heading_sign * factors(ports.heading, "angle")[0]
        offset[6] = frame.heading_offset
    idx[7] = out(ports.pitch.var)
    scale[7] = factors(ports.pitch, "angle")[0]
    idx[8] = out(ports.bank.var)
    scale[8] = frame.heading_sign * factors(ports.bank, "angle")[0]
    cmd_scale = (
        frame.heading_sign / factors(ports.bank_cmd, "angle")[0],
        1.0 / factors(ports.pitch_cmd, "angle")[0],
    )
    return OwnConversion(
        idx=np.array(idx, dtype=np.intp),
        scale=np.array(scale),
        offset=np.array(offset),
        polar=polar,
        has_heading=has_heading,
        cmd_scale=cmd_scale,
    )


def _target_conversion(
    slots: Sequence[TargetPorts], frame: Frame, out: _Outputs, first: int
) -> TargetConversion:
    idx: list[int] = []
    scale: list[float] = []
    for slot in slots:
        for port, dim in ((slot.position, "length"), (slot.velocity, "speed")):
            i, s = _vector(port, dim, frame, out)
            idx += i
            scale += s
    return TargetConversion(
        first=first,
        count=len(slots),
        idx=np.array(idx, dtype=np.intp),
        scale=np.array(scale),
    )


def _to_fmu_vector(
    port: Scalar | Vector, dim: str, frame: Frame, enu: np.ndarray
) -> dict[str, float]:
    """Parameter values of a vector port for an ENU vector (inverse of _vector)."""

    f = factors(port, dim)
    out = {}
    for i in range(3):  # ENU axis i is FMU component perm[i]
        j = frame.perm[i]
        out[port.vars[j]] = frame.sign[i] * float(enu[i]) / f[j]
    return out


def _initial_values(
    initial: InitialPorts | None, dynamics: DynamicsPorts | None, frame: Frame, scn: Scenario
) -> dict[str, float]:
    """The scenario's start state and lags as FMU parameter values."""

    values: dict[str, float] = {}
    if initial is not None:
        v = np.asarray(scn.velocity, float)
        speed = float(np.linalg.norm(v))
        psi = math.atan2(v[1], v[0])
        gamma = math.asin(max(-1.0, min(1.0, v[2] / speed)))
        if initial.position is not None:
            values.update(_to_fmu_vector(initial.position, "length", frame, scn.position))
        if initial.velocity is not None:
            values.update(_to_fmu_vector(initial.velocity, "speed", frame, v))
        scalars = (
            (initial.heading, "angle", frame.heading_to_fmu(psi)),
            (initial.flight_path, "angle", gamma),
            (initial.pitch, "angle", gamma),
            (initial.speed, "speed", speed),
            (initial.bank, "angle", 0.0),
        )
        for port, dim, value in scalars:
            if port is not None:
                values[port.var] = value / factors(port, dim)[0]
    if dynamics is not None:
        for port, value in (
            (dynamics.tau_bank, scn.tau_phi_s),
            (dynamics.tau_pitch, scn.tau_theta_s),
            (dynamics.max_substep, scn.max_substep_s),
        ):
            if port is not None:
                values[port.var] = value / factors(port, "time")[0]
    return values


def _target_initial(
    slots: Sequence[TargetPorts], frame: Frame, first: int
) -> Callable[[Scenario], dict[str, float]]:
    def values(scn: Scenario) -> dict[str, float]:
        out: dict[str, float] = {}
        for k, slot in enumerate(slots):
            if slot.initial is None:
                continue
            tgt = scn.targets[first + k]
            if slot.initial.position is not None:
                out.update(_to_fmu_vector(slot.initial.position, "length", frame, tgt.position))
            if slot.initial.velocity is not None:
                out.update(_to_fmu_vector(slot.initial.velocity, "speed", frame, tgt.velocity))
        return out

    return values


def _builtin_member(
    src: TargetSource, scn: Scenario, first: int, count: int, prov: dict[str, str], number: int
) -> Member:
    """A built-in plant instance with its own UAV disabled, carrying ``count`` targets."""

    version = src.fmi_version or scn.fmi_version
    path = builtin_fmu(version)
    key = f"targets_{number}"
    slave = FMUSlave(path, name=f"targets{number}")
    outputs: list[str] = []
    for k in range(1, count + 1):
        outputs.extend(target_output_names(k))
    conv = TargetConversion(
        first=first,
        count=count,
        idx=np.arange(6 * count, dtype=np.intp),
        scale=np.ones(6 * count),
    )

    def params(s: Scenario) -> dict[str, float | bool | int]:
        values = builtin_parameters(replace_targets(s, first, count))
        values["ownship_active"] = False
        return values

    prov[f"{key}_fmu_path"] = str(path)
    prov[f"{key}_fmu_sha256"] = sha256_of(path)
    prov[f"{key}_fmi_version"] = str(version)
    return Member(
        slave, [], outputs, params, targets=[conv], label=f"built-in targets ({path.name})"
    )
