#!/usr/bin/python3
"""Figures of the whole study from its table and period fit (`hopperflow study` writes both).

usage: /usr/bin/python3 analysis/plots/study_figures.py --table OUT/study_table.csv
                        --fit OUT/period_fit.json --out DIR

regime_<series>: per series, the maximum autocorrelation of velocity at the probe against the
varied value, with the noise band (Bartlett's 95 %, a grey bar) at that peak's lag; a filled marker where the
table's regime is periodic, hollow where it is aperiodic. The regime is the table's column (the
analysis' own significance test), never a threshold of this script. Below it, the period T of
the periodic points (the dominant peak's lag, hollow, of the others).
period_fit: T against k_n with the height series collapsed by H^b (T H^-b), and T against H
with the stiffness series collapsed by k_n^a (T k_n^-a), the fitted lines c k_n^a and c H^b
through them. Not drawn when the fit was refused (the reason is printed). PNG and PDF.
"""
import argparse
import csv
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

from hfplot import log_scale_fits, axis_from_zero, save  # noqa: E402

REQUIRED = ("series", "key", "value", "regime", "max_autocorrelation_velocity", "band_velocity",
            "period_velocity", "peak_lag_velocity")
REGIMES = ("periodic", "aperiodic")
FIT_STATUSES = ("fitted", "refused")


def refuse(why):
    sys.exit(f"study_figures.py: {why}")


def number(text, where):
    if text in ("", "nan", "NaN"):
        return math.nan
    try:
        return float(text)
    except ValueError:
        refuse(f"{where}: '{text}' is not a number")


def read_table(path):
    """The table's rows grouped by series: {series: (key, [(value, row), ...])}."""
    try:
        with open(path, newline="") as fh:
            rows = list(csv.DictReader(fh))
            columns = rows[0].keys() if rows else []
    except OSError as e:
        refuse(f"{path}: cannot be read ({e.strerror})")
    if not rows:
        refuse(f"{path}: no rows (the study table of a study with no analysed point)")
    missing = [c for c in REQUIRED if c not in columns]
    if missing:
        refuse(f"{path}: no column {', '.join(repr(c) for c in missing)} (columns: {', '.join(columns)})")
    series = {}
    for i, r in enumerate(rows, start=2):  # line 1 is the header
        where = f"{path} line {i}"
        if r["regime"] not in REGIMES:
            refuse(f"{where}: regime '{r['regime']}'; accepted: {', '.join(REGIMES)}")
        key, points = series.setdefault(r["series"], (r["key"], []))
        if r["key"] != key:
            refuse(f"{where}: series '{r['series']}' varies '{r['key']}' here and '{key}' above")
        points.append((number(r["value"], f"{where} value"), r))
    return series


def read_fit(path):
    try:
        with open(path) as fh:
            fit = json.load(fh)
    except OSError as e:
        refuse(f"{path}: cannot be read ({e.strerror})")
    except json.JSONDecodeError as e:
        refuse(f"{path}: not JSON ({e})")
    if fit.get("status") not in FIT_STATUSES:
        refuse(f"{path}: status '{fit.get('status')}'; accepted: {', '.join(FIT_STATUSES)}")
    if fit["status"] == "fitted":
        for k in ("a", "b", "c", "used"):
            if fit.get(k) is None:
                refuse(f"{path}: a fitted period_fit.json without '{k}'")
    return fit


def regime_figure(name, key, points, out):
    points = sorted(points, key=lambda p: p[0])
    x = np.array([p[0] for p in points])
    col = lambda c: np.array([number(p[1][c], f"series {name} {c}") for p in points])  # noqa: E731
    periodic = np.array([p[1]["regime"] == "periodic" for p in points])
    peak, band = col("max_autocorrelation_velocity"), col("band_velocity")
    fig, (ax, axT) = plt.subplots(2, 1, figsize=(6.5, 6.5), sharex=True, gridspec_kw={"height_ratios": [3, 2]})
    # Each point's own band (at its own peak's lag): bars, not a band drawn between the points.
    ax.vlines(x, -band, band, color="0.8", lw=8, label="95 % noise band at the peak's lag")
    ax.axhline(0, color="0.5", lw=0.5)
    ax.plot(x[periodic], peak[periodic], "ko", ms=7, label="periodic")
    ax.plot(x[~periodic], peak[~periodic], "ko", mfc="none", ms=7, label="aperiodic")
    ax.set_ylabel("max autocorrelation of velocity at the probe [-]")
    fig.suptitle(f"series {name}: regime against {key} (from the study table)", fontsize=9)
    # Above the plot: inside it, a legend hides a noise bar wherever the bars are long
    # (matplotlib's "best" does not see the bars).
    ax.legend(fontsize=8, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=3, frameon=False)
    T, lag = col("period_velocity"), col("peak_lag_velocity")
    axT.plot(x[periodic], T[periodic], "bs", label="period T (periodic)")
    axT.plot(x[~periodic], lag[~periodic], "bs", mfc="none", label="dominant peak's lag (aperiodic)")
    axT.set_ylabel("T [time units]")
    axis_from_zero(axT, T[periodic], lag[~periodic])
    axT.set_xlabel(key)
    axT.legend(fontsize=8)
    if log_scale_fits(x):
        axT.set_xscale("log")
    for a in (ax, axT):
        a.grid(alpha=0.3)
    fig.tight_layout()
    return save(fig, out, f"regime_{name}")


def fit_figure(fit, out):
    used = fit["used"]
    kn = np.array([u["k_n"] for u in used])
    H = np.array([u["H"] for u in used])
    T = np.array([u["T"] for u in used])
    from_h = np.array(["hopper.height=" in u["label"] for u in used])  # the height series' points
    a, b, c = fit["a"], fit["b"], fit["c"]
    se = "" if fit.get("se_a") is None else f" $\\pm$ {fit['se_a']:.2g}"
    seb = "" if fit.get("se_b") is None else f" $\\pm$ {fit['se_b']:.2g}"
    fig, (ak, ah) = plt.subplots(1, 2, figsize=(11, 4.8))
    for ax, x, y, xl, yl, other in ((ak, kn, T * H ** -b, "contact stiffness $k_n$", "$T\\,H^{-b}$", from_h),
                                    (ah, H, T * kn ** -a, "pile height H [D]", "$T\\,k_n^{-a}$", ~from_h)):
        ax.loglog(x[~other], y[~other], "ko", label="series varying this axis")
        ax.loglog(x[other], y[other], "o", color="tab:orange", mfc="none", label="the other series, collapsed")
        xs = np.geomspace(x.min() / 1.2, x.max() * 1.2, 50)
        ax.loglog(xs, c * xs ** (a if ax is ak else b), "r-", label="fit")
        # At least a factor 2 in height: a near-flat dependence must look flat, not fill the panel.
        mid = np.sqrt(y.min() * y.max())
        ax.set_ylim(min(y.min() / 1.1, mid / np.sqrt(2)), max(y.max() * 1.1, mid * np.sqrt(2)))
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    dof = fit.get("degrees_of_freedom")
    fig.suptitle(f"T = c k_n^a H^b: a = {a:.3g}{se}, b = {b:.3g}{seb}, c = {c:.3g} "
                 f"({len(used)} periodic points, {dof} degrees of freedom; {fit.get('uncertainty')})", fontsize=9)
    fig.tight_layout()
    return save(fig, out, "period_fit")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--table", required=True, help="the study's study_table.csv")
    ap.add_argument("--fit", required=True, help="the study's period_fit.json")
    ap.add_argument("--out", required=True, help="directory for the PNG and PDF files")
    args = ap.parse_args(argv)
    series = read_table(args.table)
    fit = read_fit(args.fit)  # both read before anything is drawn: bad input writes nothing
    written = []
    for name, (key, points) in sorted(series.items()):
        written += regime_figure(name, key, points, args.out)
    if fit["status"] == "fitted":
        written += fit_figure(fit, args.out)
    else:
        print(f"study_figures.py: period fit refused ({fit.get('refusal')}): no period_fit figure", file=sys.stderr)
    for p in written:
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
