"""Tandem's outputs as pandas DataFrames (docs/python.md).

    import tandem_results as t
    run = t.load_run("out/paper/predicted")        # steps, packets, hops, timing, summary
    cmp = t.load_compare("out/paper/compare")      # every method's run, and the table
    camp = t.load_campaign("out/campaigns/channel")  # runs, run_params, vehicle_costs

Columns keep the names of the files (units in their suffix: _m, _mps, _mps2,
_s, _steps, _ms); docs/outputs.md and docs/campaigns.md say what each means.
"""

from tandem_results.loaders import (
    SCHEMA_VERSIONS,
    Campaign,
    Compare,
    Run,
    load_campaign,
    load_compare,
    load_run,
)

__all__ = ["SCHEMA_VERSIONS", "Campaign", "Compare", "Run", "load_campaign", "load_compare", "load_run"]
