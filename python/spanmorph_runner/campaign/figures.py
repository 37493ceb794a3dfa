"""A campaign's summary figures, from its rows of runs.parquet: the carpet (heat map) of maximum
altitude loss over the first two swept keys (a line over one swept key), and the Monte Carlo
distributions (the loss's histogram and the loss against each drawn field).

A cell holds the worst loss of the flights flown within their bounds there (over the draws and
any further swept key); a flight that departed or failed is counted in its cell, not coloured:
its loss up to the stop is not the loss of the manoeuvre."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import polars as pl  # noqa: E402

LOSS = "max_altitude_loss_ft"


def write(frame: pl.DataFrame, camp, out: Path) -> list[Path]:
    """The figures of `camp`'s flights in `frame` (rows of other campaigns left out)."""
    rows = frame.filter(pl.col("run_id").is_in([f.run_id for f in camp.flights]))
    written = []
    if len(camp.swept) >= 2:
        written.append(carpet(rows, camp, out / "altitude_loss_carpet.png"))
    elif len(camp.swept) == 1:
        written.append(line(rows, camp, out / "altitude_loss.png"))
    if camp.draws:
        written.append(monte_carlo(rows, camp, out / "monte_carlo.png"))
    return written


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _title(camp, rows: pl.DataFrame) -> str:
    n = rows.height
    ok = int((rows["status"] == "ok").sum())
    return f"{camp.name}: {n} flights, {ok} ok, {n - ok} departed or failed"


def carpet(rows: pl.DataFrame, camp, path: Path) -> Path:
    kx, ky = camp.swept[:2]
    xs, ys = camp.sweep_values[kx], camp.sweep_values[ky]
    xs = sorted({_value(rows, kx, x) for x in xs})
    ys = sorted({_value(rows, ky, y) for y in ys})
    worst = np.full((len(ys), len(xs)), np.nan)
    bad = np.zeros((len(ys), len(xs)), dtype=int)
    total = np.zeros((len(ys), len(xs)), dtype=int)
    for r in rows.iter_rows(named=True):
        i, j = ys.index(r[ky]), xs.index(r[kx])
        total[i, j] += 1
        if r["status"] == "ok":
            worst[i, j] = np.nanmax([worst[i, j], r[LOSS]])
        else:
            bad[i, j] += 1
    fig, ax = plt.subplots(figsize=(1.1 * len(xs) + 3.2, 0.7 * len(ys) + 2.2))
    cmap = plt.get_cmap("viridis").with_extremes(bad="lightgrey")  # no flight ok in the cell
    im = ax.imshow(np.ma.masked_invalid(worst), cmap=cmap, origin="lower", aspect="auto")
    fig.colorbar(im, ax=ax, label="maximum altitude loss, ft (worst of the cell)")
    for i in range(len(ys)):
        for j in range(len(xs)):
            text = (
                "-" if total[i, j] == 0 else ("" if np.isnan(worst[i, j]) else f"{worst[i, j]:.1f}")
            )
            if bad[i, j]:
                text += f"\n{bad[i, j]} of {total[i, j]} out"
            light = not np.isnan(worst[i, j]) and worst[i, j] < np.nanmean(worst)
            ax.text(j, i, text, ha="center", va="center", fontsize=8, color="w" if light else "k")
    ax.set_xticks(range(len(xs)), [f"{x:g}" if isinstance(x, float) else str(x) for x in xs])
    ax.set_yticks(range(len(ys)), [f"{y:g}" if isinstance(y, float) else str(y) for y in ys])
    ax.set_xlabel(kx)
    ax.set_ylabel(ky)
    per_cell = rows.height // max(1, len(xs) * len(ys))
    ax.set_title(
        f"{_title(camp, rows)}\n{per_cell} flights per cell; 'out': departed or failed", fontsize=9
    )
    return _save(fig, path)


def _value(rows: pl.DataFrame, key: str, x):
    """A swept value as the rows hold it (a sweep's 40 is the scenario's 40.0)."""
    dtype = rows.schema.get(key)
    return float(x) if dtype is not None and dtype.is_float() else x


def line(rows: pl.DataFrame, camp, path: Path) -> Path:
    (k,) = camp.swept
    ok = rows.filter(pl.col("status") == "ok")
    g = (
        ok.group_by(k)
        .agg(pl.col(LOSS).max().alias("worst"), pl.col(LOSS).median().alias("median"))
        .sort(k)
    )
    out = rows.filter(pl.col("status") != "ok")
    fig, ax = plt.subplots(figsize=(6.5, 4.0))
    ax.plot(g[k], g["worst"], "o-", label="worst")
    if camp.draws:
        ax.plot(g[k], g["median"], "s--", label=f"median of {camp.n} draws")
    if out.height:
        top = float(ok[LOSS].max()) if ok.height else 1.0
        ax.plot(out[k], np.full(out.height, top), "rx", label="departed or failed")
    ax.set_xlabel(k)
    ax.set_ylabel("maximum altitude loss, ft")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(_title(camp, rows), fontsize=9)
    return _save(fig, path)


def monte_carlo(rows: pl.DataFrame, camp, path: Path) -> Path:
    ok = rows.filter(pl.col("status") == "ok")
    out = rows.filter(pl.col("status") != "ok")
    n = 1 + len(camp.draws)
    fig, axes = plt.subplots(1, n, figsize=(4.2 * n, 3.8), squeeze=False)
    ax = axes[0][0]
    ax.hist(ok[LOSS].to_numpy(), bins=max(5, min(40, ok.height // 3)), color="tab:blue")
    ax.set_xlabel("maximum altitude loss, ft")
    ax.set_ylabel("flights")
    ax.set_title(f"{ok.height} flights ok, {out.height} departed or failed", fontsize=9)
    top = float(ok[LOSS].max()) if ok.height else 1.0
    for ax, d in zip(axes[0][1:], camp.draws, strict=True):
        ax.plot(ok[d.key], ok[LOSS], ".", color="tab:blue", alpha=0.7, label="ok")
        if out.height:
            ax.plot(out[d.key], np.full(out.height, top), "rx", label="departed or failed")
            ax.legend(fontsize=7)
        ax.set_xlabel(f"{(d.key)} ({d.kind} {d.lo:g} to {d.hi:g})")
        ax.set_ylabel("maximum altitude loss, ft")
        ax.grid(True, alpha=0.3)
    fig.suptitle(
        f"{_title(camp, rows)} ({camp.n} draws per sweep point, seed {camp.seed})", fontsize=9
    )
    return _save(fig, path)
