"""UavController: the project's guidance and tracker as an FMI 2.0 co-simulation FMU.

This file is the pythonfmu model script of ``cosim controller build``
(:mod:`cosim.controller.export`); it is not imported by the toolchain. The FMU carries
it in ``resources/`` with a copy of the ``guidance`` package and of pythonfmu, and the
scenario's settings in ``resources/controller.json``: it needs a Python 3 with numpy
where it runs, not uav-cosim. Only the standard library, numpy, pythonfmu and the
bundled ``guidance`` are imported here.

Variables (SI; names as the built-in plant's, so the plant's outputs connect by name):

- inputs: the own state ``x, y, z`` [m], ``vx, vy, vz`` [m/s], ``psi, theta, phi``
  [rad], ``V_H`` [m/s]; per target slot ``k``: the report ``target<k>_x/y/z`` [m],
  ``target<k>_vx/vy/vz`` [m/s] and the Boolean ``target<k>_known`` (guidance uses a slot
  only while it is true);
- outputs: ``phi_com, theta_com`` [rad]; ``status`` (Integer: 0 clear, 1 avoiding,
  2 recovering, 3 infeasible, 4 blind: no target known yet, 5 off); the desired unit
  direction ``dir_x, dir_y, dir_z`` (ENU);
- parameters: ``delay_steps`` (0 or 1: which designed tracker runs, below), ``margin``,
  ``look_ahead`` [s], ``bank_limit``, ``pitch_limit`` [rad], ``speed`` [m/s],
  ``guidance_mode`` (0 off, 1 exact, 2 paper, 3 bands), ``guidance_every`` (steps),
  ``target<k>_a/b/c`` [m], the nominal direction ``nominal_x/y/z``, the goal
  ``has_goal``, ``goal_x/y/z`` [m], ``goal_capture`` [m], ``seed``;
- calculated parameters (what the gains were designed for): ``design_step`` [s],
  ``design_tau_phi``, ``design_tau_theta`` [s].

Timing. Every ``doStep(t_k, h)`` takes the inputs at ``t_k`` (``k = round((t_k - t0) /
h)``, ``t0`` from setupExperiment; ``h`` must be ``design_step``, and steps must come one
after the other), runs guidance on the steps ``k % guidance_every == 0`` and the tracker
every step, and sets the outputs. ``delay_steps`` says when the master applies them:
0 when it steps this FMU before the plant and hands the plant the new commands for the
same step ``[t_k, t_k + h)`` (cosim's master); 1 when both step together from the values
exchanged after the previous step, so the plant flies the commands over
``[t_{k+1}, t_{k+2})`` (libcosim, ecos: any Jacobi master). Until the first step the
commands are the current bank and pitch inputs (hold the attitude).
"""

import json
import math
import os
from xml.etree.ElementTree import Element, SubElement

import numpy as np
from pythonfmu import Boolean, Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real
from pythonfmu.default_experiment import DefaultExperiment
from pythonfmu.enums import Fmi2Initial

from guidance.flight import STATUS_CODES, FlightComputer
from guidance.gains import TrackerGains

__all__ = ["CONFIG_FILE", "DESCRIPTION", "MODE_CODES", "UavController"]

CONFIG_FILE = "controller.json"
MODE_CODES = {"off": 0, "exact": 1, "paper": 2, "bands": 3}
OWN = ("x", "y", "z", "vx", "vy", "vz", "psi", "theta", "phi", "V_H")
OWN_UNITS = ("m", "m", "m", "m/s", "m/s", "m/s", "rad", "rad", "rad", "m/s")
FIELDS = ("x", "y", "z", "vx", "vy", "vz")
FIELD_UNITS = ("m", "m", "m", "m/s", "m/s", "m/s")
# unit name: SI base-unit exponents
UNITS = {"m": {"m": 1}, "m/s": {"m": 1, "s": -1}, "rad": {"rad": 1}, "s": {"s": 1}}


DESCRIPTION = "UAV collision-avoidance guidance and bank/pitch tracker (uav-cosim)"


class UavController(Fmi2Slave):
    author = "uav-cosim"  # (no class-level description: pythonfmu would prefer it)

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.units = {}
        cfg = self._config()
        self.cfg = cfg
        n = len(cfg["semi_axes"])
        self.n_slots = n
        self.description = (
            f"{DESCRIPTION}: scenario {cfg['scenario']}, designed for a fixed "
            f"communication step of {cfg['step_s']:g} s (delay_steps 0: stepped before the "
            "plant, as cosim's master does; 1: stepped with the plant, as libcosim does)"
        )
        self.default_experiment = DefaultExperiment(
            start_time=cfg["start_s"],
            stop_time=cfg["start_s"] + cfg["duration_s"],
            step_size=cfg["step_s"],
        )
        cont, fixed = Fmi2Variability.continuous, Fmi2Variability.fixed
        # inputs: the own state and each slot's report
        for name, unit in zip(OWN, OWN_UNITS, strict=True):
            setattr(self, name, 0.0)
            self._real(name, Fmi2Causality.input, cont, unit)
        for k in range(1, n + 1):
            for f, unit in zip(FIELDS, FIELD_UNITS, strict=True):
                setattr(self, f"target{k}_{f}", 0.0)
                self._real(f"target{k}_{f}", Fmi2Causality.input, cont, unit)
            setattr(self, f"target{k}_known", False)
            self.register_variable(
                Boolean(
                    f"target{k}_known",
                    causality=Fmi2Causality.input,
                    variability=Fmi2Variability.discrete,
                    description=f"guidance may use slot {k}'s report",
                )
            )
        # outputs
        self._started = False
        self._cmd = (0.0, 0.0)
        self.register_variable(
            Real(
                "phi_com",
                causality=Fmi2Causality.output,
                variability=cont,
                getter=lambda: self._cmd[0] if self._started else self.phi,
                description="bank command",
            )
        )
        self.units["phi_com"] = "rad"
        self.register_variable(
            Real(
                "theta_com",
                causality=Fmi2Causality.output,
                variability=cont,
                getter=lambda: self._cmd[1] if self._started else self.theta,
                description="pitch (flight-path) command",
            )
        )
        self.units["theta_com"] = "rad"
        self.status = STATUS_CODES["blind"] if n else STATUS_CODES["clear"]
        if cfg["mode"] == "off":
            self.status = STATUS_CODES["off"]
        self.register_variable(
            Integer(
                "status",
                causality=Fmi2Causality.output,
                variability=Fmi2Variability.discrete,
                description="guidance status: "
                + ", ".join(f"{c} {s}" for s, c in STATUS_CODES.items()),
            )
        )
        v0 = cfg["start_velocity"]
        speed = math.sqrt(sum(c * c for c in v0))
        self.dir_x, self.dir_y, self.dir_z = (c / speed for c in v0)
        for name in ("dir_x", "dir_y", "dir_z"):
            self.register_variable(
                Real(
                    name,
                    causality=Fmi2Causality.output,
                    variability=cont,
                    description="desired unit direction (ENU)",
                )
            )
        # parameters
        self.delay_steps = int(cfg["default_delay_steps"])
        self._integer("delay_steps", "0: stepped before the plant; 1: with the plant")
        self.margin = float(cfg["margin"][str(self.delay_steps)])
        self._real("margin", Fmi2Causality.parameter, fixed, None, "semi-axes scale factor")
        self.look_ahead = float(cfg["look_ahead_s"])
        self._real("look_ahead", Fmi2Causality.parameter, fixed, "s")
        self.bank_limit = float(cfg["bank_limit_rad"])
        self._real("bank_limit", Fmi2Causality.parameter, fixed, "rad")
        self.pitch_limit = float(cfg["pitch_limit_rad"])
        self._real("pitch_limit", Fmi2Causality.parameter, fixed, "rad")
        self.speed = float(cfg["speed_mps"])
        self._real("speed", Fmi2Causality.parameter, fixed, "m/s", "own constant speed")
        self.guidance_mode = MODE_CODES[cfg["mode"]]
        self._integer("guidance_mode", "0 off, 1 exact, 2 paper, 3 bands")
        self.guidance_every = int(cfg["guidance_every"])
        self._integer("guidance_every", "guidance runs every this many steps")
        for k, axes in enumerate(cfg["semi_axes"], start=1):
            for name, value in zip(("a", "b", "c"), axes, strict=True):
                setattr(self, f"target{k}_{name}", float(value))
                self._real(f"target{k}_{name}", Fmi2Causality.parameter, fixed, "m")
        for name, value in zip(("x", "y", "z"), cfg["nominal_direction"], strict=True):
            setattr(self, f"nominal_{name}", float(value))
            self._real(f"nominal_{name}", Fmi2Causality.parameter, fixed, None)
        goal = cfg["goal"]
        self.has_goal = goal is not None
        self.register_variable(
            Boolean("has_goal", causality=Fmi2Causality.parameter, variability=fixed)
        )
        for name, value in zip(("x", "y", "z"), goal or (0.0, 0.0, 0.0), strict=True):
            setattr(self, f"goal_{name}", float(value))
            self._real(f"goal_{name}", Fmi2Causality.parameter, fixed, "m")
        self.goal_capture = float(cfg["goal_capture_m"] or 0.0)
        self._real("goal_capture", Fmi2Causality.parameter, fixed, "m")
        self.seed = int(cfg["seed"])
        self._integer("seed", "seed of the paper mode's perturbation")
        # what the gains were designed for (read-only)
        g = cfg["gains"]["0"]
        for name, value in (
            ("design_step", cfg["step_s"]),
            ("design_tau_phi", g["tau_phi_s"]),
            ("design_tau_theta", g["tau_theta_s"]),
        ):
            setattr(self, name, float(value))
            self.register_variable(
                Real(
                    name,
                    causality=Fmi2Causality.calculatedParameter,
                    variability=fixed,
                    initial=Fmi2Initial.calculated,
                )
            )
            self.units[name] = "s"
        self._t0 = float(cfg["start_s"])
        self._k = -1
        self.fc = None

    # -- set-up ----------------------------------------------------------------------

    def _config(self):
        path = os.path.join(self.resources or "", CONFIG_FILE)
        with open(path, encoding="utf-8") as fh:
            return json.load(fh)

    def _real(self, name, causality, variability, unit, description=None):
        if unit is not None:
            self.units[name] = unit
        self.register_variable(
            Real(name, causality=causality, variability=variability, description=description)
        )

    def _integer(self, name, description):
        self.register_variable(
            Integer(
                name,
                causality=Fmi2Causality.parameter,
                variability=Fmi2Variability.fixed,
                description=description,
            )
        )

    def to_xml(self, model_options=None):
        root = super().to_xml(model_options or {})
        defs = Element("UnitDefinitions")
        for name, exponents in UNITS.items():
            unit = SubElement(defs, "Unit", {"name": name})
            SubElement(unit, "BaseUnit", {k: str(v) for k, v in exponents.items()})
        root.insert(list(root).index(root.find("CoSimulation")) + 1, defs)
        for sv in root.iter("ScalarVariable"):
            unit = self.units.get(sv.get("name"))
            if unit is not None:
                sv.find("Real").set("unit", unit)
        return root

    def setup_experiment(self, start_time, stop_time, tolerance):
        self._t0 = float(start_time)

    def exit_initialization_mode(self):
        cfg = self.cfg
        problems = []
        if self.delay_steps not in (0, 1):
            problems.append(f"delay_steps = {self.delay_steps}: accepted 0 or 1")
        modes = {c: m for m, c in MODE_CODES.items()}
        if self.guidance_mode not in modes:
            problems.append(
                f"guidance_mode = {self.guidance_mode}: accepted 0 off, 1 exact, 2 paper, 3 bands"
            )
        if self.guidance_every < 1:
            problems.append(f"guidance_every = {self.guidance_every}: accepted an integer >= 1")
        if not 1.0 <= self.margin < math.inf:
            problems.append(f"margin = {self.margin}: accepted a finite factor >= 1")
        if problems:
            raise ValueError("UavController: bad parameters: " + "; ".join(problems))
        n = self.n_slots
        axes = [[getattr(self, f"target{k}_{a}") for a in "abc"] for k in range(1, n + 1)]
        nominal = np.array([self.nominal_x, self.nominal_y, self.nominal_z], float)
        norm = float(np.linalg.norm(nominal))
        if abs(norm - 1.0) > 1e-12:  # changed by the master: make it a unit vector
            nominal = nominal / norm
        goal = None
        if self.has_goal:
            goal = np.array([self.goal_x, self.goal_y, self.goal_z], float)
        self.fc = FlightComputer(
            TrackerGains.from_dict(cfg["gains"][str(self.delay_steps)]),
            speed_mps=self.speed,
            semi_axes=np.array(axes, float).reshape(-1, 3),
            margin=self.margin,
            mode=modes[self.guidance_mode],
            guidance_every=self.guidance_every,
            look_ahead_s=self.look_ahead,
            bank_limit_rad=self.bank_limit,
            pitch_limit_rad=self.pitch_limit,
            nominal_direction=nominal,
            start_velocity=np.array(cfg["start_velocity"], float),
            goal=goal,
            goal_capture_m=self.goal_capture if self.has_goal else None,
            seed=self.seed,
            # the regions' orientations built in (absent from an FMU built before them)
            orientations=cfg.get("orientations"),
        )
        self.status = STATUS_CODES[self.fc.status]
        # until the first step: hold the attitude the inputs show now
        self._cmd = (float(self.phi), float(self.theta))
        self._started = True
        if self.delay_steps:
            self.fc.tracker.prime(*self._cmd)
        self._reports = np.zeros((n, 6))
        self._known = np.zeros(n, bool)
        self._k = -1

    # -- per step ----------------------------------------------------------------------

    def do_step(self, current_time, step_size):
        h = self.design_step
        if abs(step_size - h) > 1e-9 * h:
            raise ValueError(
                f"UavController: communication step {step_size!r} s at t = {current_time!r} s; "
                f"the tracker was designed for {h!r} s (rebuild with "
                "`cosim controller build` for this step)"
            )
        k = round((current_time - self._t0) / h)
        if k != self._k + 1 or abs(current_time - (self._t0 + k * h)) > 1e-6 * h:
            raise ValueError(
                f"UavController: doStep at t = {current_time!r} s is not the next step "
                f"(expected t = {self._t0 + (self._k + 1) * h!r} s: steps of {h!r} s from "
                f"{self._t0!r} s, one after the other)"
            )
        self._k = k
        own = np.array([getattr(self, name) for name in OWN], float)
        rep = self._reports
        for i in range(self.n_slots):
            p = f"target{i + 1}_"
            for j, f in enumerate(FIELDS):
                rep[i, j] = getattr(self, p + f)
            self._known[i] = bool(getattr(self, p + "known"))
        if not np.isfinite(own).all() or not np.isfinite(rep[self._known]).all():
            bad = [n for n, v in zip(OWN, own.tolist(), strict=True) if not math.isfinite(v)]
            raise ValueError(
                f"UavController: non-finite inputs at t = {current_time!r} s: "
                + (", ".join(bad) or "a known target's report")
            )
        fc = self.fc
        if fc.guide(k, own, rep, self._known):
            self.status = STATUS_CODES[fc.status]
            self.dir_x, self.dir_y, self.dir_z = fc.direction.tolist()
        self._cmd = fc.command(own[6], own[7], own[8], own[9])
        return True
