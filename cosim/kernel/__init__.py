"""The master's step loop: events in Python, the runs of held steps between them in Python or C.

Wing of the master (:mod:`cosim.master`). :mod:`cosim.kernel.loop` holds the loop, written
once (`event_loop`, which the plant-verified look-ahead's fly-ahead flies too), and its
two implementations of a run of held steps: `PythonSteps` (any plant, controller and
observer) and `CompiledSteps` (the C kernel). ``stepper.c`` is the C run of held steps
with a C copy of `guidance.tracker.Tracker.command_angles`; :mod:`cosim.kernel.structs`
declares its structs once (the tracker's from `guidance.tracker.TRACKER_CONSTANTS` and
``TRACKER_STATE``), :mod:`cosim.kernel.build` generates their C header and compiles the
kernel on first use, :mod:`cosim.kernel.binding` is its ctypes view. The kernel steps
any plant made of FMU slaves: one FMU with the built-in names, or a port-mapped one with
any target FMUs, whose outputs it converts into the roles as
:mod:`cosim.slaves.system` does. Runs the kernel cannot serve use the Python runs: a
controller FMU, a plant that is not FMUs, a per-step observer (pacer, live view), gains
storing more than 16 commands, no C compiler, or ``COSIM_KERNEL=0``. The plant-verified
look-ahead (``guidance.verify: plant | model``) does not force them: its fly-aheads step
the plant from Python at a guidance decision, and the kernel flies the run, escape
commands included. The provenance's ``step_loop`` says which ran.
"""

__all__: list[str] = []
