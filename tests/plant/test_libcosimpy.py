"""The FMU runs unchanged in a second, independent master (libcosim via libcosimpy).

libcosimpy 0.0.6 bundles a libcosim without FMI 3 support (an FMI 3 FMU makes
``CosimLocalSlave`` fail and ``add_local_slave`` crash the process), so only the FMI 2
build is run there. Times are integer nanoseconds in libcosim.
"""

from __future__ import annotations

import numpy as np
from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

STEP_NS = 20_000_000  # 20 ms
N_STEPS = 1000  # 20 s
INPUTS = {"phi_com": 0.6, "theta_com": -0.15}
PARAMS = {"tau_phi": 0.8, "target1_vx0": 30.0, "target1_y0": -500.0}
NAMES = ("x", "y", "z", "psi", "phi", "theta", "vx", "target1_x", "target1_y")


def _libcosim_run(fmu_path, md):
    vr = {v.name: v.valueReference for v in md.modelVariables}
    log_output_level(CosimLogLevel.ERROR)
    execution = CosimExecution.from_step_size(step_size=STEP_NS)
    slave = CosimLocalSlave(fmu_path=str(fmu_path), instance_name="plant")
    index = execution.add_local_slave(local_slave=slave)
    assert index == 0
    for name, value in {**PARAMS, **INPUTS}.items():
        assert execution.real_initial_value(index, vr[name], value)
    observer = CosimObserver.create_time_series()
    assert execution.add_observer(observer=observer)
    for name in NAMES:
        assert observer.start_time_series(index, vr[name], CosimVariableType.REAL)
    assert execution.simulate_until(target_time=STEP_NS * N_STEPS)
    columns, time_ns = [], None
    for name in NAMES:
        # from step 1: libcosimpy 0.0.6 counts step-number-0 entries as unused and so
        # trims one sample off the end of any request that starts at step 0
        t, steps, values = observer.time_series_real_samples(
            index, vr[name], from_step=1, sample_count=N_STEPS
        )
        assert list(steps) == list(range(1, N_STEPS + 1))
        time_ns = np.array(t) if time_ns is None else time_ns
        columns.append(values)
    return time_ns, np.column_stack(columns)


def test_libcosim_and_fmpy_give_the_same_trajectory(plant_fmu2, plant_dirs, make_plant, capfd):
    time_ns, cosim = _libcosim_run(plant_fmu2, plant_dirs[2][1])
    np.testing.assert_array_equal(time_ns, STEP_NS * np.arange(1, N_STEPS + 1))
    log = capfd.readouterr()
    assert "[error]" not in log.out + log.err  # FMI Library parsed the XML without complaint

    times, fmpy_out = make_plant(2, PARAMS, INPUTS).run(STEP_NS * 1e-9, N_STEPS, NAMES)
    times, fmpy_out = times[1:], fmpy_out[1:]
    np.testing.assert_allclose(time_ns * 1e-9, times, rtol=1e-15, atol=0)
    # libcosim hands the FMU ns / 1e9 for time and step; fmpy t0 + k h: ulps apart only
    np.testing.assert_allclose(cosim, fmpy_out, rtol=1e-12, atol=1e-9)
    assert np.ptp(np.unwrap(cosim[:, 3])) > 0.5  # the comparison covers a real turn
