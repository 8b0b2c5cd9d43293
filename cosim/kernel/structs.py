"""The step kernel's structs, declared once: the C header and the ctypes view come from here.

Each struct is a table of ``(name, kind)``. `c_header` writes the C declarations
(:mod:`cosim.kernel.build` generates ``cosim_structs.h`` from it when it compiles
``stepper.c``), `ctypes_struct` makes the matching ``ctypes.Structure``; the library
reports each struct's ``sizeof`` and :mod:`cosim.kernel.binding` refuses a library whose
sizes differ. The tracker's two structs are `guidance.tracker.TRACKER_CONSTANTS` and
`guidance.tracker.TRACKER_STATE`, field for field, so the law's constants and state
are written down once, in the Python tracker.

Kinds: ``f64`` (double), ``i64`` (int64_t), ``f64[N]`` / ``i64[N]`` (arrays of ``N``
elements, ``N`` a number or ``MAX_DELAY``), ``atomic i64``, and pointers: ``void*``,
``fn`` (an FMI function), ``u32*`` (value references), ``f64*``, ``i64*``, ``u8*``,
``f64**`` (an array of addresses of doubles: a gather) and ``Fmu*`` (an array of
``Fmu``, declared before the struct that points to it).
"""

from __future__ import annotations

import ctypes

from guidance.tracker import TRACKER_CONSTANTS, TRACKER_STATE

__all__ = ["MAX_DELAY", "STRUCTS", "c_header", "ctypes_struct"]

MAX_DELAY = 16  # stored commands the kernel's tracker holds
N_PHASES = 6  # read, datalink, guidance, tracker, fmu, observers (cosim.observers.PHASES)

_FROM_TRACKER = {"float": "f64", "int": "i64", "bool": "i64", "floats": "f64[MAX_DELAY]"}

STRUCTS: dict[str, tuple[tuple[str, str], ...]] = {
    # guidance.tracker.Tracker.law_constants
    "TrackerConfig": tuple((name, _FROM_TRACKER[kind]) for name, kind in TRACKER_CONSTANTS),
    # guidance.tracker.Tracker.snapshot
    "TrackerState": tuple((name, _FROM_TRACKER[kind]) for name, kind in TRACKER_STATE),
    # one FMU as the kernel calls it (cosim.slaves.fmu.FMUSlave.c_interface)
    "Fmu": (
        ("fmi_version", "i64"),
        ("component", "void*"),
        ("get_real", "fn"),
        ("set_real", "fn"),
        ("do_step", "fn"),
        ("out_vr", "u32*"),
        ("in_vr", "u32*"),
        ("n_out", "i64"),
        ("n_in", "i64"),  # 2 (the commands) for the own UAV's FMU, 0 for a target FMU
        ("y", "f64*"),  # its output buffer (the slave's): each read fills it
    ),
    # the plant: its FMUs in stepping order and how the roles come from their outputs
    # (cosim.slaves.system.SystemPlant.kernel_plan: a gather, a scale and an offset)
    "Plant": (
        ("fmus", "Fmu*"),  # the own UAV's FMU first (it takes the commands), then the others
        ("n_fmu", "i64"),
        ("n_targets", "i64"),
        ("output_bound", "f64"),  # cosim.slaves.base.OUTPUT_BOUND, on every FMU output
        ("timeout_s", "f64"),  # the doStep watchdog's limit, each doStep; inf: none
        ("mapped", "i64"),  # 0: the roles are the first FMU's outputs (10 own, 6 a target)
        ("own", "f64*"),  # the roles, SI and ENU: 10 own (x .. V_H), then 6 per target
        ("targets", "f64*"),
        ("own_src", "f64**"),  # own[i] = *own_src[i] * own_scale[i] + own_offset[i], i < 9
        ("own_scale", "f64*"),
        ("own_offset", "f64*"),
        ("polar", "i64"),  # own[3], own[4]: flight-path angle and speed (velocity derived)
        ("has_heading", "i64"),  # else the heading is atan2(vy, vx)
        ("target_src", "f64**"),  # targets[j] = *target_src[j] * target_scale[j]
        ("target_scale", "f64*"),
        ("cmd_scale", "f64[2]"),  # the FMU's commands = cmd_scale * the master's
    ),
    # step k is at t0 + k h (never summed)
    "Timing": (("t0", "f64"), ("h", "f64")),
    # where the steps go: the rows of a cosim.observers.Trace
    "Rows": (
        ("t", "f64*"),
        ("own", "f64*"),
        ("targets", "f64*"),
        ("cmd", "f64*"),
        ("timing_ns", "i64*"),
        ("known_now", "u8*"),  # the data link's known flags, one byte a target
        ("known", "u8*"),
    ),
    # one run of held steps
    "Run": (
        ("k_from", "i64"),
        ("k_to", "i64"),
        ("k_row0", "i64"),  # the step of the trace's first row
        ("psi_ref", "f64"),  # the held reference, rad
        ("gamma_ref", "f64"),
        ("vertical", "i64"),  # the held direction has no horizontal part
        ("hold", "i64"),  # command (hold_phi, hold_theta) instead of the tracker's
        ("hold_phi", "f64"),
        ("hold_theta", "f64"),
        ("first_ns", "i64[4]"),  # the first row's read, datalink, guidance, observers times
    ),
    # the guard (cosim.kernel.loop.CompiledSteps.arm_guard): the guidance steps the
    # kernel decides itself on the roles read, as guidance.resolve's fast paths do
    # (stepper.c's guard_step)
    "Guard": (
        ("on", "i64"),  # 0: every guidance step goes back to Python
        ("check_first", "i64"),  # k_from is a guidance step still to test (a new trace)
        ("every", "i64"),  # guidance steps: k % every == 0
        ("dead_reckon", "i64"),  # positions as the link's p + v * 0.0 (else p as read)
        ("V", "f64"),  # own speed, m/s
        ("n", "f64[3]"),  # the unit nominal direction
        ("n_known", "i64"),  # the targets guidance knows: their slots in `known`
        ("known", "i64*"),
        ("m", "f64*"),  # 3 per known target: 1 / s**2 of the margined semi-axes
        ("look", "f64"),  # the look-ahead, s
        ("rounding", "f64"),  # guidance.detection.DISCRIMINANT_ROUNDING
        # per step: k, kind (0 clear, 1 avoiding), u[3], then per target its entry time,
        # the conflicts by entry time (-1 after the last), considered, active (1 or 0)
        ("rec", "f64*"),
        ("cap", "i64"),  # records rec holds
        ("count", "i64"),  # records written (the caller zeroes it)
        # the nominal direction's reference angles (guidance.tracker.reference_angles)
        ("psi_n", "f64"),
        ("gamma_n", "f64"),
        ("vertical_n", "i64"),  # the nominal has no horizontal part
        # avoiding steps: guidance.single.one_target (one target) or the compiled
        # resolution (cosim_resolve_exact, more) in C
        ("avoid", "i64"),  # 1: conflicts on the nominal line are resolved here too
        ("s", "f64*"),  # 3 per known target: the margined semi-axes
        ("g_max", "f64"),  # the flight-path envelope, rad (guidance.envelope)
        ("exact_in", "f64*"),  # resolve.c's IN_* slots and room for the targets' rows
        ("circle", "f64*"),  # its sample angles (cosim_circle)
        ("work", "f64*"),  # its workspace
        ("work_n", "i64"),  # doubles in work
        ("work_need", "i64"),  # doubles a step needed and work lacked (0: none)
    ),
    # the doStep in progress as the watchdog thread (cosim.watchdog) sees it
    "Watch": (
        # 2 (k n_fmu + m) + 1 during FMU m's doStep of step k, even between, -1 taken over
        ("seq", "atomic i64"),
        ("since", "f64"),  # CLOCK_MONOTONIC, s
        ("t", "f64"),
        ("stop", "atomic i64"),  # a signal: end the run of steps
    ),
    # where a run of steps stopped, and why
    "Stop": (
        ("k", "i64"),  # the step it stopped at (k_to when DONE)
        ("fmu", "i64"),  # the FMU whose call failed (its index in Plant.fmus)
        ("status", "i64"),  # the FMI status of the failed call
        ("took_s", "f64"),  # TIMED_OUT: how long the doStep took
        ("phi_com", "f64"),  # the last commands written
        ("theta_com", "f64"),
        ("read_ns", "i64"),  # DONE: how long the read of the outputs at k_to took
    ),
}

_C_SCALAR = {
    "f64": "double",
    "i64": "int64_t",
    "atomic i64": "_Atomic int64_t",
    "void*": "void *",
    "fn": "fmi_function",
    "u32*": "const unsigned int *",
    "f64*": "double *",
    "i64*": "int64_t *",
    "u8*": "uint8_t *",
    "f64**": "const double *const *",
    "Fmu*": "const Fmu *",
}
_CTYPES = {
    "f64": ctypes.c_double,
    "i64": ctypes.c_int64,
    "atomic i64": ctypes.c_int64,  # the same size and alignment on the platforms built for
}
_POINTERS = ("void*", "fn", "u32*", "f64*", "i64*", "u8*", "f64**", "Fmu*")


def _split(kind: str) -> tuple[str, str | None]:
    """``"f64[MAX_DELAY]"`` -> ``("f64", "MAX_DELAY")``; a scalar -> ``(kind, None)``."""
    if kind.endswith("]"):
        base, n = kind[:-1].split("[")
        return base, n
    return kind, None


def c_header() -> str:
    """The C declarations of every struct of `STRUCTS` (``cosim_structs.h``)."""
    lines = [
        "/* Generated by cosim.kernel.structs from its tables (and guidance.tracker's):",
        " * do not edit; the build writes it next to stepper.c's compilation. */",
        "#ifndef COSIM_STRUCTS_H",
        "#define COSIM_STRUCTS_H",
        "#include <stdatomic.h>",
        "#include <stdint.h>",
        "",
        f"#define MAX_DELAY {MAX_DELAY}",
        f"#define N_PHASES {N_PHASES}",
        "typedef void (*fmi_function)(void); /* any FMI function; cast to its type to call */",
        "",
    ]
    for struct, fields in STRUCTS.items():
        lines.append("typedef struct {")
        for name, kind in fields:
            base, n = _split(kind)
            ctype = _C_SCALAR[base]
            sep = "" if ctype.endswith("*") else " "
            lines.append(f"    {ctype}{sep}{name}{'' if n is None else f'[{n}]'};")
        lines.append(f"}} {struct};")
        lines.append("")
    names = " ".join(f"X({s})" for s in STRUCTS)
    lines += [f"#define COSIM_STRUCTS {names}", "", "#endif", ""]
    return "\n".join(lines)


def _ctype(kind: str):
    base, n = _split(kind)
    t = ctypes.c_void_p if base in _POINTERS else _CTYPES[base]
    if n is None:
        return t
    return t * (MAX_DELAY if n == "MAX_DELAY" else int(n))


def ctypes_struct(name: str) -> type[ctypes.Structure]:
    """The ``ctypes.Structure`` of struct ``name`` of `STRUCTS` (pointers as addresses)."""
    fields = [(field, _ctype(kind)) for field, kind in STRUCTS[name]]
    return type(name, (ctypes.Structure,), {"_fields_": fields})
