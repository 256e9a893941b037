"""The three loaders. Only pandas and the standard library are needed."""

from __future__ import annotations

import json
import sqlite3
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, Optional, Union

import pandas as pd

PathLike = Union[str, Path]

# The campaign database layouts this package reads (docs/campaigns.md).
SCHEMA_VERSIONS = (2,)

# steps.csv: the columns that are not plain floats. Steps and ages are
# nullable integers (empty where a column does not apply); ids are text.
_STEPS_TYPES = {
    "k": "int64",
    "vehicle": "string",
    "platoon": "string",
    "method": "string",
    "lane": "string",
    "info_age_used_steps": "Int64",
    "predicted_age_head_steps": "Int64",
    "tau_out_steps": "Int64",
    "stage1_status": "string",
    "stage2_status": "string",
    "prediction_failed": "boolean",
    "length_m": "float64",
}
_PACKETS_TYPES = {
    "flow": "string",
    "origin": "string",
    "destination": "string",
    "outcome": "string",
    "predicted_arrival_step": "Int64",
    "arrival_step": "Int64",
    "delay_steps": "Int64",
    "on_time": "boolean",
    "forced": "boolean",
    "pinned": "boolean",
}
_HOPS_TYPES = {"link": "string", "groups": "string", "success_step": "Int64", "best_effort": "boolean"}
# A corridor of cells (docs/outputs.md): `from` is empty on a first attachment.
_HANDOVERS_TYPES = {"step": "int64", "vehicle": "string", "from": "string", "to": "string"}
_CELLS_TYPES = {"step": "int64", "cell": "string", "attached": "int64", "interrupted": "int64"}


def _folder(path: PathLike, what: str, marker: str) -> Path:
    folder = Path(path)
    if not folder.is_dir():
        raise FileNotFoundError(f"{folder}: not a folder (expected a Tandem {what} folder)")
    if not (folder / marker).is_file():
        raise FileNotFoundError(f"{folder}: has no {marker} (expected a Tandem {what} folder)")
    return folder


def _typed_csv(file: Path, types: Dict[str, str]) -> pd.DataFrame:
    # Text columns are read as text, so that an id such as "1" stays "1".
    text = [column for column, kind in types.items() if kind == "string"]
    frame = pd.read_csv(file, dtype={column: str for column in text}, keep_default_na=False, na_values=[""])
    for column in frame.columns:
        if column in types:
            frame[column] = frame[column].astype(types[column])
    return frame


def _optional_csv(file: Path, types: Dict[str, str]) -> Optional[pd.DataFrame]:
    return _typed_csv(file, types) if file.is_file() else None


@dataclass
class Run:
    """One run folder (`tandem run`, or one method of a compare or campaign)."""

    folder: Path
    summary: dict
    steps: pd.DataFrame
    timing: Optional[pd.DataFrame] = None
    packets: Optional[pd.DataFrame] = None
    hops: Optional[pd.DataFrame] = None
    handovers: Optional[pd.DataFrame] = None  # a corridor of cells only
    cells: Optional[pd.DataFrame] = None

    @property
    def method(self) -> str:
        return self.summary.get("method", "")

    @property
    def vehicles(self) -> pd.DataFrame:
        """summary.json's per-vehicle measures, one row per vehicle."""
        return pd.DataFrame(self.summary.get("vehicles", []))


def load_run(path: PathLike) -> Run:
    folder = _folder(path, "run", "summary.json")
    summary = json.loads((folder / "summary.json").read_text())
    steps_file = folder / "steps.csv"
    steps = _typed_csv(steps_file, _STEPS_TYPES) if steps_file.is_file() else pd.DataFrame()
    return Run(
        folder=folder,
        summary=summary,
        steps=steps,
        timing=_optional_csv(folder / "timing.csv", {"k": "int64", "vehicle": "string"}),
        packets=_optional_csv(folder / "packets.csv", _PACKETS_TYPES),
        hops=_optional_csv(folder / "hops.csv", _HOPS_TYPES),
        handovers=_optional_csv(folder / "handovers.csv", _HANDOVERS_TYPES),
        cells=_optional_csv(folder / "cells.csv", _CELLS_TYPES),
    )


@dataclass
class Compare:
    """A compare folder: every method's run on the same seed."""

    folder: Path
    comparison: dict
    runs: Dict[str, Run] = field(default_factory=dict)

    @property
    def table(self) -> pd.DataFrame:
        """One row per method: its total cost, state cost and collisions."""
        rows = []
        for method, run in self.runs.items():
            s = run.summary
            rows.append(
                {
                    "method": method,
                    "total_cost": s.get("total_cost"),
                    "state_cost": s.get("total_state_cost"),
                    "collisions": s.get("collisions"),
                    "health_clean": s.get("health", {}).get("clean"),
                }
            )
        frame = pd.DataFrame(rows)
        if not frame.empty:
            frame["method"] = frame["method"].astype("string")
        return frame

    @property
    def steps(self) -> pd.DataFrame:
        """Every method's steps.csv, stacked (the `method` column tells them apart)."""
        return pd.concat([run.steps for run in self.runs.values()], ignore_index=True)


def load_compare(path: PathLike) -> Compare:
    folder = _folder(path, "compare", "comparison.json")
    comparison = json.loads((folder / "comparison.json").read_text())
    runs = {}
    for child in sorted(folder.iterdir()):
        if (child / "summary.json").is_file():
            run = load_run(child)
            runs[run.method or child.name] = run
    return Compare(folder=folder, comparison=comparison, runs=runs)


@dataclass
class Campaign:
    """A campaign folder's database: the wide `runs` table and the long tables."""

    folder: Path
    name: str
    schema_version: int
    runs: pd.DataFrame
    run_params: pd.DataFrame
    vehicle_costs: pd.DataFrame
    variants: pd.DataFrame

    def run(self, run_id: str) -> Run:
        """A run's own folder, loaded."""
        row = self.runs.loc[self.runs["run_id"] == run_id]
        if row.empty:
            raise KeyError(f"{self.folder}: no run {run_id!r}")
        return load_run(self.folder / row["run_dir"].iloc[0])


def load_campaign(path: PathLike) -> Campaign:
    folder = _folder(path, "campaign", "campaign.sqlite")
    # Read-only, so that loading never changes a campaign (nor waits on its writer).
    with sqlite3.connect((folder / "campaign.sqlite").resolve().as_uri() + "?mode=ro", uri=True) as db:
        meta = dict(db.execute("SELECT key, value FROM campaign").fetchall())
        version = int(meta.get("schema_version", 1))
        if version not in SCHEMA_VERSIONS:
            raise ValueError(
                f"{folder / 'campaign.sqlite'}: schema version {version}; this tandem_results reads "
                f"{', '.join(map(str, SCHEMA_VERSIONS))} (run the campaign again with this Tandem)"
            )
        runs = pd.read_sql_query("SELECT * FROM runs ORDER BY run_id", db)
        run_params = pd.read_sql_query("SELECT * FROM run_params ORDER BY run_id, path", db)
        vehicle_costs = pd.read_sql_query("SELECT * FROM vehicle_costs ORDER BY run_id, vehicle", db)
        variants = pd.read_sql_query("SELECT * FROM variants ORDER BY variant", db)
    for frame, text in (
        (runs, ("run_id", "variant", "method", "status", "reason", "host", "run_dir")),
        (run_params, ("run_id", "path")),
        (vehicle_costs, ("run_id", "vehicle", "role")),
        (variants, ("variant", "label")),
    ):
        for column in text:
            if column in frame.columns:
                frame[column] = frame[column].astype("string")
    for column in ("completed", "health_clean"):
        if column in runs.columns:
            runs[column] = runs[column].astype("boolean")
    # Every table says which campaign it is from: run ids repeat across
    # campaigns, so stacked tables are keyed by (campaign, run_id).
    name = str(meta.get("name", folder.name))
    for frame in (runs, run_params, vehicle_costs):
        frame.insert(0, "campaign", pd.Series([name] * len(frame), dtype="string"))
    keys = runs[["campaign", "run_id", "variant", "seed", "method"]]
    vehicle_costs = vehicle_costs.merge(keys, on=["campaign", "run_id"], how="left")
    return Campaign(
        folder=folder,
        name=name,
        schema_version=version,
        runs=runs,
        run_params=run_params,
        vehicle_costs=vehicle_costs,
        variants=variants,
    )
