"""The compiled step loop: the steps between guidance updates made in C.

Wing of the master (:mod:`cosim.master`). ``stepper.c`` holds the loop and a C copy of
`guidance.tracker.Tracker.command_angles`; :mod:`cosim.kernel.build` compiles it on first
use, :mod:`cosim.kernel.binding` is its ctypes view, :mod:`cosim.kernel.loop` the master's
loop around it. Runs the kernel cannot serve (a controller FMU, the plant-verified
look-ahead, a port-mapped or multi-FMU plant, a per-step observer, no C compiler, or
``COSIM_KERNEL=0``) use the Python loop; the provenance's ``step_loop`` says which ran.
"""

__all__: list[str] = []
