"""A study's worker keeps one plant FMU instance per target count and resets it between
cases: the rows must be those of a fresh plant per case, bit for bit."""

from __future__ import annotations

from cosim.margins import scenario_margin
from cosim.scenario import parse_scenario
from cosim.studies.encounters import (
    KINDS,
    EncounterConfig,
    encounter_cases,
    generate_many,
)
from cosim.studies.runner import WorkerOptions, fly, prebuild_plants, run_case
from cosim.studies.table import result_row


def test_a_kept_plant_gives_the_rows_of_a_fresh_one():
    encounters = generate_many(KINDS, 7, 11, EncounterConfig(duration_s=30, step_s=0.05))
    cases = encounter_cases(encounters)
    options = WorkerOptions(fmu_paths=prebuild_plants(cases))
    kept = [run_case(c, options) for c in cases]  # the same instances, reset per case
    for case, row in zip(cases, kept, strict=True):
        scn = parse_scenario(case.scenario, overrides=case.overrides)
        margin = scenario_margin(scn)
        fresh = result_row(case, fly(scn, margin), margin, 0.0)  # loads its own plant
        assert row["status"] == "ok", row
        for key, value in fresh.items():
            if key != "wall_time_s":
                assert row[key] == value, (case.index, key)


def test_large_studies_default_to_parquet():
    from cosim.studies.table import PARQUET_FROM_CASES, default_table_path

    small = default_table_path("s", n_cases=PARQUET_FROM_CASES - 1)
    large = default_table_path("s", prefix="encounters", n_cases=PARQUET_FROM_CASES)
    assert small.suffix == ".csv" and large.suffix == ".parquet"
    assert large.name.startswith("encounters-s-")
    assert default_table_path("s", suffix=".csv", n_cases=10**6).suffix == ".csv"
