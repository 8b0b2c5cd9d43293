"""A controller FMU in the master's loop, through a controller map.

:class:`FMUController` implements the :class:`cosim.controller.base.Controller` seam
over one FMU (FMI 2.0 or 3.0 co-simulation) and a controller map
(:mod:`cosim.portschema`). Each step ``k`` at ``t_k``:

1. the own state and the target reports (SI, ENU) are converted to the map's frame and
   units and written to the FMU's inputs, the known flags to its Boolean inputs;
2. the FMU steps from ``t_k`` to ``t_k + h`` (``doStep``), then its outputs are read:
   the commands (converted back to SI and ENU) go to the plant for the same step
   ``[t_k, t_k + h)``. The master steps the controller before the plant, so a command
   computed from the outputs at ``t_k`` acts from ``t_k`` on: no extra delay (an
   exported UavController is told so with ``delay_steps: 0``, set by its map or, when
   the FMU has that parameter and the map does not set it, by the master);
3. on the scenario's guidance steps (``k % guidance_every == 0``) its status code
   (named by the map's ``status_codes``) and direction become the step's guidance
   update, which the log writes on ``/guidance``. With neither mapped there is no
   ``/guidance`` topic and the log's provenance says so.

In ``/timing`` the FMU exchange (inputs, doStep, outputs) counts as the guidance phase;
the tracker phase is only the write to the plant. A fault of the FMU (an error status,
a non-finite command) is a RunError naming the step and the FMU's last message.
"""

from __future__ import annotations

import json
import math
import pathlib

import numpy as np

import guidance
from cosim.controller.base import GuidanceUpdate
from cosim.errors import InputError, RunError
from cosim.portschema import ControllerMap, factors, frame_of
from cosim.scenario import Scenario
from cosim.slaves.base import sha256_of
from cosim.slaves.fmu import FMUSlave

__all__ = ["FMUController", "delay_parameter"]

_OWN_INDEX = {"position": (0, 1, 2), "velocity": (3, 4, 5), "heading": (6,), "pitch": (7,)}
_OWN_INDEX |= {"bank": (8,), "horizontal_speed": (9,)}


def delay_parameter(slave: FMUSlave, parameters: dict) -> dict:
    """``parameters`` with ``delay_steps: 0`` added when the FMU has an Integer parameter
    of that name the map leaves unset (an exported UavController: cosim's master steps
    the controller before the plant, module notes)."""
    var = slave.variables.get("delay_steps")
    if var is None or "delay_steps" in parameters or var.causality != "parameter":
        return parameters
    if var.type not in ("Integer", "Int32", "Int64"):
        return parameters
    return {**parameters, "delay_steps": 0}


class FMUController:
    """A controller FMU flown through a controller map (module notes).

    Parameters
    ----------
    path : pathlib.Path
        The ``.fmu``.
    cmap : ControllerMap
        Its map, already checked against the FMU (`cosim.slaves.fmucheck.check_fmu`).
    scn : Scenario
        The scenario: its target count, step and guidance rate.
    """

    def __init__(self, path: pathlib.Path, cmap: ControllerMap, scn: Scenario) -> None:
        spec = cmap.spec
        slots = spec.targets
        n_t = len(scn.targets)
        if slots is None:  # a controller that takes no target reports
            slots, n_t = [], 0
        elif len(slots) < n_t:
            raise InputError(
                f"{cmap.origin}: targets: the controller map has {len(slots)} target "
                f"slot(s) but the scenario has {n_t} target(s); map one slot per scenario "
                "target, in the scenario's order"
            )
        extra = [i for i in range(n_t, len(slots)) if slots[i].known is None]
        if extra:
            raise InputError(
                f"{cmap.origin}: targets[{extra[0]}]: the scenario has no target for this "
                "slot and the slot has no 'known' flag to tell the controller so; map a "
                "known flag or remove the slot"
            )
        silent = [i for i in range(n_t) if slots[i].known is None]
        always = scn.datalink_every == 1 and scn.latency_steps == 0 and scn.range_m is None
        always = always and not any(t.appear_s > scn.start_s for t in scn.targets)
        if silent and not always:
            raise InputError(
                f"{cmap.origin}: targets[{silent[0]}]: the slot has no 'known' flag, but the "
                "scenario's data link does not report every target from the start "
                "(appear_s, range_m, latency or rate): map a known flag so the controller "
                "can tell a report from an empty slot"
            )
        self.name = path.name
        self.path = path
        self.cmap = cmap
        self.scn = scn
        # logging on: a pythonfmu controller says why it failed (its exception text)
        self.slave = FMUSlave(path, name="controller", logging_on=True)
        frame = frame_of(spec.frame, spec.heading_convention)
        self._frame = frame
        self._hs = frame.heading_sign
        # Real inputs: (name, source row (-1: own) , index, factor to SI, kind)
        plan: list[tuple[str, int, int, float, str]] = []

        def vector(names, row, index, facs):
            # FMU component perm[i] holds ENU axis i (with its sign)
            comp = [None, None, None]
            for i in range(3):
                comp[frame.perm[i]] = (index[i], frame.sign[i])
            for j in range(3):
                idx, sign = comp[j]
                plan.append((names[j], row, idx, facs[j] * sign, "lin"))

        own_ports = spec.ownship.ports()
        for role, port in own_ports.items():
            idx = _OWN_INDEX[role]
            facs = factors(port, "")
            if role in ("position", "velocity"):
                vector(port.vars, -1, idx, facs)
            elif role == "heading":
                plan.append((port.var, -1, idx[0], facs[0], "heading"))
            elif role == "bank":
                plan.append((port.var, -1, idx[0], facs[0] * self._hs, "lin"))
            else:
                plan.append((port.var, -1, idx[0], facs[0], "lin"))
        for i, slot in enumerate(slots[:n_t]):
            vector(slot.position.vars, i, (0, 1, 2), factors(slot.position, ""))
            vector(slot.velocity.vars, i, (3, 4, 5), factors(slot.velocity, ""))
        self._plan = plan
        self._known_slots = [
            (i, slot.known.var) for i, slot in enumerate(slots) if slot.known is not None
        ]
        cmds = spec.commands
        outputs = [cmds.bank_cmd.var, cmds.pitch_cmd.var]
        self._cmd_scale = (factors(cmds.bank_cmd, "")[0] * self._hs, factors(cmds.pitch_cmd, "")[0])
        gd = spec.guidance
        self._has_dir = gd.direction is not None
        if self._has_dir:
            outputs += list(gd.direction.vars)
            self._dir_names = list(gd.direction.vars)
        self._has_status = gd.status is not None
        self.guidance_note = None
        if not (self._has_dir or self._has_status):
            self.guidance_note = (
                f"the controller FMU {path.name} has no guidance outputs in its map "
                "(guidance.status, guidance.direction): no /guidance topic"
            )
        self.slave.configure(
            [p[0] for p in plan],
            outputs,
            bool_inputs=[name for _, name in self._known_slots],
            int_outputs=[gd.status.var] if self._has_status else [],
        )
        self._in = [0.0] * len(plan)
        self._known = [False] * len(self._known_slots)
        self.status_names = dict(spec.status_codes)
        self.parameters = delay_parameter(self.slave, dict(spec.parameters))
        self.provenance = {
            "controller.fmu_path": str(path),
            "controller.fmu_sha256": sha256_of(path),
            "controller.fmu_guid": self.slave.guid,
            "controller.fmi_version": str(self.slave.fmi_version),
            "controller.generator": str(self.slave.model_description.generationTool),
            "controller.map": cmap.origin,
            "controller.parameters": json.dumps(self.parameters, sort_keys=True),
        }
        self._cmd = (0.0, 0.0)
        self._direction = scn.velocity / scn.speed
        self._every = scn.guidance_every
        self._h = scn.step_s
        self._n = scn.n_steps

    # -- the seam ----------------------------------------------------------------------

    def setup(self, scenario: Scenario) -> None:
        """Set the map's parameters and initialise the FMU at the scenario's start."""
        try:
            self.slave.setup(scenario.start_s, self.parameters)
        except InputError as exc:
            raise InputError(f"controller {exc}") from None
        self._cmd = (0.0, 0.0)
        var = self.slave.variables.get("design_step")  # an exported UavController
        if var is not None and var.type in ("Real", "Float64"):
            (h,) = self.slave.get_reals(["design_step"])
            if abs(h - scenario.step_s) > 1e-9 * scenario.step_s:
                raise InputError(
                    f"{self.path}: the controller FMU's tracker was designed for a "
                    f"communication step of {h:g} s (design_step) but the scenario's "
                    f"simulation.step_s is {scenario.step_s:g} s (rebuild it with "
                    "`cosim controller build` from a scenario with this step)"
                )
            self._check_built_for(scenario)

    def _check_built_for(self, scenario: Scenario) -> None:
        """An exported UavController flies the values it was built with: refuse one
        built for another scenario (semi-axes, targets, lags, limits, guidance)."""
        from cosim.controller.export import BUILT_IN_PARAMETERS, built_for_problems

        names = [n for n in self.slave.variables if BUILT_IN_PARAMETERS.fullmatch(n)]
        values = dict(zip(names, self.slave.get_values(names), strict=True))
        delay = int(values.get("delay_steps", 0))
        problems = built_for_problems(values, scenario, delay)
        if problems:
            where = scenario.path or scenario.name
            raise InputError(
                f"{self.path}: the controller FMU was built for another scenario than "
                f"{where}: " + "; ".join(problems) + " (rebuild it with `cosim controller "
                f"build {where}`, or set the value in the controller map's parameters)"
            )

    def guide(
        self, k: int, t: float, own: np.ndarray, reports: np.ndarray, known: np.ndarray
    ) -> GuidanceUpdate | None:
        x = own.tolist()
        rows = reports.tolist()
        vals = self._in
        for j, (_, row, idx, fac, kind) in enumerate(self._plan):
            v = x[idx] if row < 0 else rows[row][idx]
            if kind == "heading":
                v = self._frame.heading_to_fmu(v)
            vals[j] = v / fac
        slave = self.slave
        kn = known.tolist()
        flags = self._known
        for j, (i, _) in enumerate(self._known_slots):
            flags[j] = kn[i] if i < len(kn) else False
        try:
            slave.write(vals)
            slave.write_bools(flags)
            slave.do_step(t, self._h)
            y = slave.read().tolist()
            codes = slave.read_ints()
        except RunError as exc:
            raise RunError(f"step {k} of {self._n} (t = {t:.6f} s): controller {exc}") from exc
        phi, theta = y[0] * self._cmd_scale[0], y[1] * self._cmd_scale[1]
        if not (math.isfinite(phi) and math.isfinite(theta)):
            raise RunError(
                f"step {k} of {self._n} (t = {t:.6f} s): the controller FMU {self.name} "
                f"returned non-finite commands (bank {y[0]!r}, pitch {y[1]!r})"
            )
        self._cmd = (phi, theta)
        if k % self._every or self.guidance_note is not None:
            return None
        direction = self._direction
        if self._has_dir:
            f = self._frame
            d = [f.sign[i] * y[2 + f.perm[i]] for i in range(3)]
            norm = math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
            if not math.isfinite(norm):
                pairs = zip(self._dir_names, y[2:5], strict=True)
                names = ", ".join(f"{n} = {v!r}" for n, v in pairs)
                raise RunError(
                    f"step {k} of {self._n} (t = {t:.6f} s): the controller FMU {self.name} "
                    f"returned a non-finite direction ({names})"
                )
            if norm > 0:
                direction = np.array(d) / norm
        else:  # the direction flown now stands in for the one asked
            direction = own[3:6] / float(np.linalg.norm(own[3:6]))
        self._direction = direction
        if not self._has_status:
            name, code = "unknown", None
        else:
            code = codes[0]
            name = self.status_names.get(code)
            if name is None:
                known = ", ".join(f"{c} {n}" for c, n in sorted(self.status_names.items()))
                raise RunError(
                    f"step {k} of {self._n} (t = {t:.6f} s): the controller FMU {self.name} "
                    f"returned status {code}, which its map's status_codes do not name "
                    f"({known})"
                )
        if name == "blind":
            return GuidanceUpdate(None, direction)
        dec = guidance.Decision(
            direction=direction,
            status=name,
            mode=self.scn.guidance_mode,
            conflicting=(),
            t_entry_s=np.zeros(0),
            reason=f"controller FMU {self.name}"
            + ("" if code is None else f": status code {code}"),
        )
        return GuidanceUpdate(dec, direction)

    def command(self, own: list[float]) -> tuple[float, float]:
        return self._cmd

    def terminate(self) -> None:
        self.slave.terminate()
