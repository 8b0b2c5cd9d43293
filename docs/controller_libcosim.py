"""Fly a scenario in libcosim: uav-cosim's plant FMU and its controller FMU, connected.

    python docs/controller_libcosim.py scenarios/pairwise.yaml

Builds the plant FMU (FMI 2.0: libcosimpy 0.0.6 runs FMI 2 only) and the scenario's
controller FMU (``cosim controller build``), connects every plant output the controller
reads to the input of the same name and the commands back, steps both with libcosim's
fixed-step algorithm at the scenario's step (so the controller runs with its default
``delay_steps = 1``), records the own and target positions every step and prints the
minimum miss distance of each target (``guidance.miss_distance``). Every target is
reported from the start (``target<k>_known = true``): the data-link options of the
scenario (appear_s, range, latency) are not modelled here.
"""

from __future__ import annotations

import sys

import fmpy
import numpy as np
from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

import cosim
import guidance
from cosim.controller.export import build_controller_fmu
from cosim.slaves.base import OWN_OUTPUTS, builtin_parameters, target_output_names
from plant.build import build_fmu

__all__ = ["fly"]


def fly(scenario_path, plant_fmu=None, controller_fmu=None):
    """Run the scenario in libcosim; return ``(t, own_xyz, target_xyz)`` per step, s and m.

    ``t`` (K,), ``own_xyz`` (K, 3), ``target_xyz`` (K, N, 3) for the steps 0 .. n.
    """
    scn = cosim.load_scenario(scenario_path)
    plant_fmu = plant_fmu or build_fmu(fmi_version=2)
    controller_fmu = controller_fmu or build_controller_fmu(scn).path
    step_ns = round(scn.step_s * 1e9)  # libcosim's time is integer nanoseconds
    n = scn.n_steps

    log_output_level(CosimLogLevel.ERROR)
    execution = CosimExecution.from_step_size(step_size=step_ns)
    plant = execution.add_local_slave(
        CosimLocalSlave(fmu_path=str(plant_fmu), instance_name="plant")
    )
    ctrl = execution.add_local_slave(
        CosimLocalSlave(fmu_path=str(controller_fmu), instance_name="controller")
    )
    vr_p = {v.name: v for v in fmpy.read_model_description(str(plant_fmu)).modelVariables}
    vr_c = {v.name: v for v in fmpy.read_model_description(str(controller_fmu)).modelVariables}

    # the plant starts where the scenario does, with its targets
    for name, value in builtin_parameters(scn).items():
        ref = vr_p[name].valueReference
        if isinstance(value, bool):
            assert execution.boolean_initial_value(plant, ref, value)
        else:
            assert execution.real_initial_value(plant, ref, float(value))
    # plant -> controller: the own state and every target's state, by name
    names = list(OWN_OUTPUTS)
    for k in range(1, len(scn.targets) + 1):
        names += target_output_names(k)
        assert execution.boolean_initial_value(ctrl, vr_c[f"target{k}_known"].valueReference, True)
    for name in names:
        status = execution.connect_real_variables(
            plant, vr_p[name].valueReference, ctrl, vr_c[name].valueReference
        )
        assert status == 0, f"cannot connect plant.{name} to controller.{name}"
    # controller -> plant: the commands
    for name in ("phi_com", "theta_com"):
        status = execution.connect_real_variables(
            ctrl, vr_c[name].valueReference, plant, vr_p[name].valueReference
        )
        assert status == 0, f"cannot connect controller.{name} to plant.{name}"

    observer = CosimObserver.create_time_series(buffer_size=n + 10)
    assert execution.add_observer(observer=observer)
    recorded = ["x", "y", "z"]
    for k in range(1, len(scn.targets) + 1):
        recorded += [f"target{k}_x", f"target{k}_y", f"target{k}_z"]
    for name in recorded:
        assert observer.start_time_series(plant, vr_p[name].valueReference, CosimVariableType.REAL)
    assert execution.simulate_until(target_time=step_ns * n)

    columns = []
    for name in recorded:
        # from step 1: libcosimpy 0.0.6 trims a sample off a request that starts at step 0
        t_ns, steps, values = observer.time_series_real_samples(
            plant, vr_p[name].valueReference, from_step=1, sample_count=n
        )
        assert list(steps) == list(range(1, n + 1)), "libcosim dropped samples"
        assert t_ns[-1] == step_ns * n
        columns.append(values)
    data = np.column_stack(columns)  # steps 1 .. n
    start = [*scn.position] + [c for t in scn.targets for c in t.position]
    data = np.vstack([start, data])  # step 0: where the scenario starts
    t = scn.start_s + np.arange(n + 1) * scn.step_s
    return t, data[:, :3], data[:, 3:].reshape(n + 1, -1, 3)


def main(argv):
    scn = cosim.load_scenario(argv[1])
    t, own, targets = fly(argv[1])
    for i, tgt in enumerate(scn.targets):
        d = guidance.miss_distance(own, targets[:, i], tgt.semi_axes)
        j = int(np.argmin(d))
        verdict = "intruded" if d[j] < 0 else "no intrusion"
        print(f"{tgt.name}: min miss distance {d[j]:.4f} m at {t[j]:.2f} s ({verdict})")


if __name__ == "__main__":
    main(sys.argv)
