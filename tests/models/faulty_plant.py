"""FaultyPlant: the built-in plant's interface, exported with pythonfmu, that fails on cue.

It offers the variable names of the built-in UAVPlant FMU (so ``plant.fmu`` can point
at it without a port map): inputs ``phi_com, theta_com``; parameters ``V, tau_phi,
tau_theta, g, x0, y0, z0, psi0, theta0, phi0, max_substep, phi_clamp`` and, for four
target slots, ``target<k>_active, target<k>_{x,y,z}0, target<k>_v{x,y,z}0,
target<k>_{a,b,c}``; outputs ``x, y, z, vx, vy, vz, psi, theta, phi, V_H`` and
``target<k>_{x,y,z,vx,vy,vz}``. The dynamics are the same point mass (constant speed,
coordinated turn, first-order lags, RK4 in ``ceil(h / max_substep)`` sub-steps).

The fault is read from ``resources/fault.json`` when the FMU is instantiated (a test
rewrites that one file in a copy of the built FMU, so one build gives every variant)::

    {"mode": "error" | "discard" | "nan" | "huge" | "sleep" | "construct" | "none",
     "at_s": 1.5, "output": "y", "sleep_s": 30}

- ``error``: ``doStep`` raises from the first step that starts at ``t >= at_s``;
  pythonfmu turns that into ``fmi2Error``.
- ``discard``: ``doStep`` returns False there; pythonfmu turns that into ``fmi2Discard``.
- ``nan``: from the first step that ends at ``t >= at_s``, ``output`` reads NaN.
- ``huge``: from there, ``output`` reads 1e300 (finite, but no physical value).
- ``sleep``: the first step that starts at ``t >= at_s`` sleeps ``sleep_s`` seconds
  first (a stalled doStep), then steps as usual.
- ``construct``: the model's constructor raises, so ``fmi2Instantiate`` fails.
- ``partial_restore``: restoring a saved state (fmi2SetFMUstate) sets the inputs and
  parameters back but neither the outputs nor the integrator's state.

Parameters ``fault_mode`` (0 none, 1 error, 2 discard, 3 nan) and ``fault_at_s`` exist
too, so a caller that can set parameters may choose the fault that way.

Built with ``pythonfmu build -f faulty_plant.py --project-files fault.json``; only the
standard library is used inside the FMU. Its state can be saved and restored (the
integrator's state included) although the default build declares
``canGetAndSetFMUstate="false"``: a test that needs it sets the flag in a copy
(``--handle-state`` at build time does the same).
"""

import json
import math
import os
import time

from pythonfmu import Boolean, Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real

N_SLOTS = 4
OWN_OUTPUTS = ("x", "y", "z", "vx", "vy", "vz", "psi", "theta", "phi", "V_H")
MODES = {"none": 0, "error": 1, "discard": 2, "nan": 3, "huge": 4, "sleep": 5, "construct": 6}
MODES["partial_restore"] = 7


class FaultyPlant(Fmi2Slave):
    author = "uav-cosim tests"
    description = "The built-in plant's interface and equations, with an injected fault"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        # inputs
        self.phi_com = 0.0
        self.theta_com = 0.0
        # parameters (the built-in plant's names and defaults)
        self.V = 187.0
        self.tau_phi = 0.5
        self.tau_theta = 0.5
        self.g = 9.80665
        self.x0 = self.y0 = self.z0 = 0.0
        self.psi0 = self.theta0 = self.phi0 = 0.0
        self.max_substep = 0.01
        self.phi_clamp = math.radians(85.0)
        self.fault_mode = 0
        self.fault_at_s = 1e300  # never (the XML needs a finite start value)
        self.fault_output = "y"
        self.fault_sleep_s = 30.0
        self._slept = False
        self._read_fault_file()
        for name in ("phi_com", "theta_com"):
            self.register_variable(
                Real(name, causality=Fmi2Causality.input, variability=Fmi2Variability.continuous)
            )
        for name in (
            "V",
            "tau_phi",
            "tau_theta",
            "g",
            "x0",
            "y0",
            "z0",
            "psi0",
            "theta0",
            "phi0",
            "max_substep",
            "phi_clamp",
            "fault_at_s",
        ):
            self._param(name)
        self.register_variable(
            Integer(
                "fault_mode", causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed
            )
        )
        # outputs
        self.x = self.y = self.z = self.vx = self.vy = self.vz = 0.0
        self.psi = self.theta = self.phi = self.V_H = 0.0
        for name in OWN_OUTPUTS:
            self.register_variable(
                Real(name, causality=Fmi2Causality.output, variability=Fmi2Variability.continuous)
            )
        for k in range(1, N_SLOTS + 1):
            setattr(self, f"target{k}_active", False)
            self.register_variable(
                Boolean(
                    f"target{k}_active",
                    causality=Fmi2Causality.parameter,
                    variability=Fmi2Variability.fixed,
                )
            )
            for f in ("x0", "y0", "z0", "vx0", "vy0", "vz0"):
                setattr(self, f"target{k}_{f}", 0.0)
                self._param(f"target{k}_{f}")
            for f in ("a", "b", "c"):
                setattr(self, f"target{k}_{f}", 1.0)
                self._param(f"target{k}_{f}")
            for f in ("x", "y", "z", "vx", "vy", "vz"):
                setattr(self, f"target{k}_{f}", 0.0)
                self.register_variable(
                    Real(
                        f"target{k}_{f}",
                        causality=Fmi2Causality.output,
                        variability=Fmi2Variability.continuous,
                    )
                )
        self._s = [0.0] * 6
        self._t = 0.0

    def _get_fmu_state(self):
        # pythonfmu saves the registered variables; the integrator's state is not one
        state = super()._get_fmu_state()
        state["_s"] = list(self._s)
        return state

    def _set_fmu_state(self, state):
        if self.fault_mode == 7:
            keep = set(OWN_OUTPUTS) | {"_s"}
            state = {k: v for k, v in state.items() if k not in keep}
        super()._set_fmu_state(state)

    def _param(self, name):
        self.register_variable(
            Real(name, causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed)
        )

    def _read_fault_file(self):
        if not self.resources:  # at build time
            return
        path = os.path.join(self.resources, "fault.json")
        if not os.path.isfile(path):
            return
        with open(path, encoding="utf-8") as fh:
            cfg = json.load(fh)
        self.fault_mode = MODES[cfg.get("mode", "none")]
        self.fault_at_s = float(cfg.get("at_s", 1e300))
        self.fault_output = str(cfg.get("output", "y"))
        self.fault_sleep_s = float(cfg.get("sleep_s", 30.0))
        if self.fault_mode == MODES["construct"]:
            raise RuntimeError("injected fault: the model cannot be constructed")

    # -- simulation -------------------------------------------------------------------

    def exit_initialization_mode(self):
        self._s = [self.x0, self.y0, self.z0, self.psi0, self.phi0, self.theta0]
        self._outputs(0.0)

    def _f(self, s):
        v, g = self.V, self.g
        psi, phi, theta = s[3], s[4], s[5]
        vh = v * math.cos(theta)
        phi_c = min(max(phi, -self.phi_clamp), self.phi_clamp)
        return (
            vh * math.cos(psi),
            vh * math.sin(psi),
            v * math.sin(theta),
            g * math.tan(phi_c) / vh,
            (self.phi_com - phi) / self.tau_phi,
            (self.theta_com - theta) / self.tau_theta,
        )

    def do_step(self, current_time, step_size):
        if current_time >= self.fault_at_s - 1e-9:
            if self.fault_mode == 1:
                raise RuntimeError(f"injected fault: doStep error at t = {current_time:.6f} s")
            if self.fault_mode == 2:
                return False  # pythonfmu answers fmi2Discard
            if self.fault_mode == 5 and not self._slept:
                self._slept = True
                time.sleep(self.fault_sleep_s)
        n = max(1, math.ceil(step_size / self.max_substep - 1e-9))
        dt = step_size / n
        s = list(self._s)
        f = self._f
        for _ in range(n):
            k1 = f(s)
            k2 = f([s[i] + 0.5 * dt * k1[i] for i in range(6)])
            k3 = f([s[i] + 0.5 * dt * k2[i] for i in range(6)])
            k4 = f([s[i] + dt * k3[i] for i in range(6)])
            s = [s[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]) for i in range(6)]
        self._s = s
        self._outputs(current_time + step_size)
        return True

    def _outputs(self, t):
        x, y, z, psi, phi, theta = self._s
        vh = self.V * math.cos(theta)
        self.x, self.y, self.z = x, y, z
        self.vx, self.vy, self.vz = vh * math.cos(psi), vh * math.sin(psi), self.V * math.sin(theta)
        self.psi = math.remainder(psi, 2 * math.pi)
        self.theta, self.phi, self.V_H = theta, phi, vh
        for k in range(1, N_SLOTS + 1):
            for axis in ("x", "y", "z"):
                p0 = getattr(self, f"target{k}_{axis}0")
                v = getattr(self, f"target{k}_v{axis}0")
                setattr(self, f"target{k}_{axis}", p0 + v * t)
                setattr(self, f"target{k}_v{axis}", v)
        if self.fault_mode == 3 and t >= self.fault_at_s - 1e-9:
            setattr(self, self.fault_output, math.nan)
        if self.fault_mode == 4 and t >= self.fault_at_s - 1e-9:
            setattr(self, self.fault_output, 1e300)
