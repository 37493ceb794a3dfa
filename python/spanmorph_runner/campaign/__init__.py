"""Campaigns: sweeps and Monte Carlo draws over a scenario file's keys, flown on dask.distributed
(a LocalCluster of worker processes, or any cluster through its scheduler's address).

Modules: `definition` (the campaign file, checked, expanded into flights with their run ids),
`task` (one flight in a worker: the row of runs.parquet), `store` (runs.parquet, written atomically
as results arrive), `figures` (the carpet of altitude loss, the Monte Carlo distributions),
`command` (`python -m spanmorph_runner campaign`). docs/campaigns.md describes the whole."""
