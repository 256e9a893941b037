"""tandem_results on real outputs: a run, a compare and two campaigns that
Tandem writes here, with the executable in TANDEM_EXE (set by ctest)."""

import os
import shutil
import sqlite3
import subprocess
from pathlib import Path

import pandas as pd
import pytest

import tandem_results as t

SOURCE = Path(os.environ.get("TANDEM_SOURCE_DIR", Path(__file__).resolve().parents[2]))
SCENARIOS = SOURCE / "scenarios"


def tandem(*args):
    exe = os.environ.get("TANDEM_EXE")
    if not exe:
        pytest.fail("TANDEM_EXE is not set: run through ctest, or point it at build/tandem")
    done = subprocess.run([exe, *map(str, args)], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr


@pytest.fixture(scope="module")
def outputs(tmp_path_factory):
    root = tmp_path_factory.mktemp("tandem_results")
    tandem("run", SCENARIOS / "quickstart.yaml", "--quiet", "--no-render", "--out", root / "run")
    tandem("run", SCENARIOS / "corridor_small.yaml", "--quiet", "--no-render", "--max-steps", "60", "--out",
           root / "corridor")
    tandem("compare", SCENARIOS / "quickstart.yaml", "--methods", "predicted,latest,cacc", "--quiet", "--no-render",
           "--out", root / "compare")
    tandem("campaign", SCENARIOS / "campaigns" / "quickstart_seeds.yaml", "--quiet", "--jobs", "2", "--out",
           root / "quick")
    # A second campaign over another scenario, with other vehicle ids and a grid.
    campaign = root / "paper_grid.yaml"
    campaign.write_text(
        "name: paper_grid\n"
        f"scenario: {SCENARIOS / 'paper.yaml'}\n"
        "methods: [predicted, latest]\n"
        "seeds: {first: 1, count: 2}\n"
        "grid:\n  control.weights.input: [0.1, 1]\n"
    )
    tandem("campaign", campaign, "--quiet", "--jobs", "2", "--out", root / "paper_grid")
    yield root
    shutil.rmtree(root, ignore_errors=True)


def test_a_run_loads_with_typed_columns(outputs):
    run = t.load_run(outputs / "run")
    assert run.method == "predicted"
    assert run.summary["completed"] is True
    assert len(run.steps) == run.summary["steps"] * 3
    assert run.steps["k"].dtype == "int64"
    assert run.steps["vehicle"].dtype == "string"
    assert run.steps["tau_out_steps"].dtype == "Int64"
    assert run.steps["speed_mps"].dtype == "float64"
    leader = run.steps[run.steps["vehicle"] == "v1"]
    assert leader["gap_m"].isna().all(), "a leader has no gap"
    assert run.packets is not None and run.packets["on_time"].dtype == "boolean"
    assert list(run.vehicles["id"]) == ["v1", "v2", "v3"]


def test_a_corridor_run_loads_its_handovers_and_cells(outputs):
    run = t.load_run(outputs / "corridor")
    assert run.handovers is not None and run.cells is not None
    first = run.handovers[run.handovers["from"].isna()]
    assert len(first) == 100 and (first["step"] == 0).all(), "every vehicle's first attachment, at step 0"
    handed = run.handovers[run.handovers["from"].notna()]
    assert len(handed) == run.summary["network_cells"]["handovers"] > 0
    assert (handed["from"] != handed["to"]).all()
    per_step = run.cells.groupby("step")[["attached", "interrupted"]].sum().sum(axis=1)
    assert (per_step == 100).all(), "each vehicle is served by one cell at every step"
    assert run.cells["step"].nunique() == 60
    quickstart = t.load_run(outputs / "run")
    assert quickstart.handovers is None and "network_cells" not in quickstart.summary


def test_a_compare_loads_every_method(outputs):
    compare = t.load_compare(outputs / "compare")
    assert sorted(compare.runs) == ["cacc", "latest", "predicted"]
    table = compare.table.set_index("method")
    assert table.loc["predicted", "total_cost"] == pytest.approx(compare.runs["predicted"].summary["total_cost"])
    assert set(compare.steps["method"].unique()) == {"cacc", "latest", "predicted"}
    assert compare.runs["cacc"].steps["tau_out_steps"].isna().all(), "a CACC has no DMPC columns"


def test_a_campaign_loads_and_groups_as_the_readme_shows(outputs):
    campaign = t.load_campaign(outputs / "quick")
    assert campaign.schema_version in t.SCHEMA_VERSIONS
    assert len(campaign.runs) == 15
    medians = campaign.runs.groupby(["variant", "method"]).total_cost.median()
    assert medians.loc[("v00", "predicted")] < medians.loc[("v00", "worst-case")]
    assert campaign.runs["health_clean"].dtype == "boolean"
    assert len(campaign.vehicle_costs) == 15 * 3
    run = campaign.run(campaign.runs["run_id"].iloc[0])
    assert run.summary["total_cost"] == pytest.approx(campaign.runs["total_cost"].iloc[0])


def test_two_campaigns_over_different_scenarios_stack_without_renaming(outputs):
    quick = t.load_campaign(outputs / "quick")
    paper = t.load_campaign(outputs / "paper_grid")
    assert list(quick.vehicle_costs.columns) == list(paper.vehicle_costs.columns)
    stacked = pd.concat([quick.vehicle_costs, paper.vehicle_costs], ignore_index=True)
    assert set(stacked["campaign"]) == {"quickstart_seeds", "paper_grid"}
    assert len(stacked) == 15 * 3 + 8 * 3
    assert set(stacked["role"].dropna()) == {"leader", "follower"}
    # Each vehicle's costs add up to its run's total (run ids repeat across
    # campaigns: the campaign column keeps them apart).
    sums = stacked.groupby(["campaign", "run_id"]).total_cost.sum()
    totals = pd.concat([quick.runs, paper.runs]).set_index(["campaign", "run_id"]).total_cost
    assert (sums - totals.loc[sums.index]).abs().max() < 1e-9
    params = paper.run_params
    assert set(params["path"]) == {"control.weights.input"}
    assert sorted(params["value"].unique()) == [0.1, 1.0]


def test_the_report_marks_methods_whose_seeds_make_no_difference(outputs):
    # paper.yaml's good cell delivers every packet as planned, whatever the
    # seed; quickstart's cell does not.
    paper = pd.read_csv(outputs / "paper_grid" / "report.csv")
    quick = pd.read_csv(outputs / "quick" / "report.csv").set_index("method")
    assert (paper["seeds_identical"] == 1).all()
    assert quick.loc["predicted", "seeds_identical"] == 0


def test_a_database_of_another_schema_version_is_refused(outputs, tmp_path):
    copy = tmp_path / "old"
    shutil.copytree(outputs / "quick", copy)
    with sqlite3.connect(copy / "campaign.sqlite") as db:
        db.execute("UPDATE campaign SET value = '99' WHERE key = 'schema_version'")
    with pytest.raises(ValueError, match="schema version 99"):
        t.load_campaign(copy)


def test_a_folder_that_is_not_tandems_is_named(tmp_path):
    with pytest.raises(FileNotFoundError, match="has no summary.json"):
        t.load_run(tmp_path)
