"""benchmarks/turning_study.py: the study's Markdown table from encounter tables."""

from __future__ import annotations

import importlib.util
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[3]


def _module():
    spec = importlib.util.spec_from_file_location(
        "turning_study", ROOT / "benchmarks/turning_study.py"
    )
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


HEADER = "case,status,guidance.mode,guidance.prediction,resolvable,resolvable_straight,"
HEADER += "intruded,nmac,lowc,min_miss_m,path_deviation_m,weight\n"
ROWS = [
    # an unresolvable intrusion whose verdict the manoeuvre changed, weight 3
    "0,ok,exact,constant_velocity,False,True,True,True,True,-5.0,10.0,3.0",
    "1,ok,exact,constant_velocity,True,True,False,False,True,4.0,20.0,1.0",
    "2,ok,off,constant_velocity,True,True,True,True,True,-50.0,0.0,1.0",  # unequipped: left out
    "3,ok,exact,turning,True,True,True,False,False,-1.0,30.0,3.0",
    "4,ok,exact,turning,True,True,False,False,False,6.0,50.0,1.0",
    "5,failed,exact,turning,,,,,,,,1.0",  # not completed: left out
]


def test_counts_and_weighted_probabilities(tmp_path):
    table = tmp_path / "cell.csv"
    table.write_text(HEADER + "\n".join(ROWS) + "\n")
    cv, turning = _module().cell_rows(table)
    cells = [c.strip() for c in cv.strip("|").split("|")]
    # cell, prediction, runs, intrusions, resolvable, intr. resolvable, changed, NMAC, LoWC
    assert cells[:9] == ["cell", "constant_velocity", "2", "1", "1", "0", "1", "1", "2"]
    assert cells[9:] == ["0.75", "1", "-0.5", "15.0"]
    cells = [c.strip() for c in turning.strip("|").split("|")]
    assert cells[:9] == ["cell", "turning", "2", "1", "2", "1", "0", "0", "0"]
    assert cells[9:] == ["0", "0", "2.5", "40.0"]
