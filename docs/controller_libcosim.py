"""Fly a scenario in libcosim: uav-cosim's plant FMU and its controller FMU, connected.

    python docs/controller_libcosim.py scenarios/pairwise.yaml [OSP_DIR]

Builds the plant FMU (FMI 2.0: libcosimpy 0.0.6 runs FMI 2 only) and the scenario's
controller FMU (``cosim controller build``), connects every plant output the controller
reads to the input of the same name and the commands back, steps both with libcosim's
fixed-step algorithm at the scenario's step (so the controller runs with its default
``delay_steps = 1``), records the own and target positions every step and prints the
minimum miss distance of each target (``guidance.miss_distance``). Every target is
reported from the start (``target<k>_known = true``): the data-link options of the
scenario (appear_s, range, latency) are not modelled here. With ``OSP_DIR`` the same
system is written there as an OSP system-structure file, ``OspSystemStructure.xml``
beside copies of the two FMUs, and libcosim builds the execution from that file.
"""

from __future__ import annotations

import pathlib
import shutil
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

__all__ = ["connections", "fly", "initial_values", "osp_system_structure"]


def connections(scn):
    """``(source, variable, sink, variable)`` of every connection: the own state and each
    target's state from the plant to the controller (same names), the commands back."""
    names = list(OWN_OUTPUTS)
    for k in range(1, len(scn.targets) + 1):
        names += target_output_names(k)
    out = [("plant", n, "controller", n) for n in names]
    return out + [("controller", n, "plant", n) for n in ("phi_com", "theta_com")]


def initial_values(scn):
    """``{simulator: {variable: value}}``: the plant starts where the scenario does, with
    its targets; the controller knows every target from the start."""
    known = {f"target{k}_known": True for k in range(1, len(scn.targets) + 1)}
    return {"plant": builtin_parameters(scn), "controller": known}


def osp_system_structure(scn, plant_source, controller_source):
    """The same system as an OSP system-structure file (libcosim reads it), as text."""
    lines = [
        '<?xml version="1.0" encoding="utf-8"?>',
        '<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure"'
        ' version="0.1">',
        f"  <StartTime>{scn.start_s!r}</StartTime>",
        f"  <BaseStepSize>{scn.step_s!r}</BaseStepSize>",
        "  <Algorithm>fixedStep</Algorithm>",
        "  <Simulators>",
    ]
    values = initial_values(scn)
    for name, source in (("plant", plant_source), ("controller", controller_source)):
        lines.append(f'    <Simulator name="{name}" source="{source}">')
        lines.append("      <InitialValues>")
        for var, value in values[name].items():
            if isinstance(value, bool):
                typed = f'<Boolean value="{str(value).lower()}"/>'
            else:
                typed = f'<Real value="{float(value)!r}"/>'
            lines.append(f'        <InitialValue variable="{var}">{typed}</InitialValue>')
        lines += ["      </InitialValues>", "    </Simulator>"]
    lines += ["  </Simulators>", "  <Connections>"]
    for src, out, dst, inp in connections(scn):
        lines += [
            "    <VariableConnection>",
            f'      <Variable simulator="{src}" name="{out}"/>',
            f'      <Variable simulator="{dst}" name="{inp}"/>',
            "    </VariableConnection>",
        ]
    lines += ["  </Connections>", "</OspSystemStructure>", ""]
    return "\n".join(lines)


def fly(scenario_path, plant_fmu=None, controller_fmu=None, osp_dir=None):
    """Run the scenario in libcosim; return ``(t, own_xyz, target_xyz)`` per step, s and m.

    ``t`` (K,), ``own_xyz`` (K, 3), ``target_xyz`` (K, N, 3) for the steps 0 .. n. With
    ``osp_dir`` the system is written there as ``OspSystemStructure.xml`` (beside copies
    of the two FMUs) and libcosim builds it from that file; else through the API.
    """
    scn = cosim.load_scenario(scenario_path)
    plant_fmu = pathlib.Path(plant_fmu or build_fmu(fmi_version=2))
    controller_fmu = pathlib.Path(controller_fmu or build_controller_fmu(scn).path)
    step_ns = round(scn.step_s * 1e9)  # libcosim's time is integer nanoseconds
    n = scn.n_steps
    fmus = {"plant": plant_fmu, "controller": controller_fmu}
    md = {k: fmpy.read_model_description(str(p)) for k, p in fmus.items()}
    vr = {k: {v.name: v.valueReference for v in m.modelVariables} for k, m in md.items()}

    log_output_level(CosimLogLevel.ERROR)
    if osp_dir is not None:
        osp_dir = pathlib.Path(osp_dir)
        osp_dir.mkdir(parents=True, exist_ok=True)
        for path in fmus.values():
            shutil.copyfile(path, osp_dir / path.name)
        xml = osp_system_structure(scn, plant_fmu.name, controller_fmu.name)
        (osp_dir / "OspSystemStructure.xml").write_text(xml, encoding="utf-8")
        execution = CosimExecution.from_osp_config_file(str(osp_dir / "OspSystemStructure.xml"))
        index = {k: execution.slave_index_from_instance_name(k) for k in fmus}
    else:
        execution = CosimExecution.from_step_size(step_size=step_ns)
        index = {
            k: execution.add_local_slave(CosimLocalSlave(fmu_path=str(p), instance_name=k))
            for k, p in fmus.items()
        }
        for sim, values in initial_values(scn).items():
            for var, value in values.items():
                ref = vr[sim][var]
                if isinstance(value, bool):
                    assert execution.boolean_initial_value(index[sim], ref, value)
                else:
                    assert execution.real_initial_value(index[sim], ref, float(value))
        for src, out, dst, inp in connections(scn):
            status = execution.connect_real_variables(
                index[src], vr[src][out], index[dst], vr[dst][inp]
            )
            assert status == 0, f"cannot connect {src}.{out} to {dst}.{inp}"
    plant, vr_p = index["plant"], vr["plant"]

    observer = CosimObserver.create_time_series(buffer_size=n + 10)
    assert execution.add_observer(observer=observer)
    recorded = ["x", "y", "z"]
    for k in range(1, len(scn.targets) + 1):
        recorded += [f"target{k}_x", f"target{k}_y", f"target{k}_z"]
    for name in recorded:
        assert observer.start_time_series(plant, vr_p[name], CosimVariableType.REAL)
    assert execution.simulate_until(target_time=step_ns * n)

    columns = []
    for name in recorded:
        # from step 1: libcosimpy 0.0.6 trims a sample off a request that starts at step 0
        t_ns, steps, values = observer.time_series_real_samples(
            plant, vr_p[name], from_step=1, sample_count=n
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
    osp_dir = argv[2] if len(argv) > 2 else None  # also write and fly OspSystemStructure.xml
    t, own, targets = fly(argv[1], osp_dir=osp_dir)
    for i, tgt in enumerate(scn.targets):
        d = guidance.miss_distance(own, targets[:, i], tgt.semi_axes)
        j = int(np.argmin(d))
        verdict = "intruded" if d[j] < 0 else "no intrusion"
        print(f"{tgt.name}: min miss distance {d[j]:.4f} m at {t[j]:.2f} s ({verdict})")


if __name__ == "__main__":
    main(sys.argv)
