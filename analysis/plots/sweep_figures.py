#!/usr/bin/python3
"""Figures of a parametric series (a sweep) from the runs' summary.json files.

usage: /usr/bin/python3 analysis/plots/sweep_figures.py SUMMARY_JSON... --param section.key --out DIR
                        [--analysis ANALYSIS_H5...]

Four-panel plot against the varied parameter (its value is read from each summary's copied run
config, key `section.key`): discharge rate (from zero); velocity mean +- std and COV at the probe; coordination
mean +- std and COV at the probe; maximum autocorrelation of velocity and the period where it occurs
(hollow: the dominant peak's lag of a run whose status is not "periodic"). A varied value spanning
more than a decade is drawn on a log axis.
Also the axial COV profiles of velocity and coordination of all runs on one plot, each up to the
lowest free surface of its window (`surface_min`; where no surface is known, the whole axis): from the
analysis.h5 files given with --analysis, else from each run's analysis.h5 beside its summary.json,
else from the profiles its summary.json keeps (`axis_cov_profiles`, every ~0.1 D; a study commits
summaries, not analysis files). Runs with neither are left out of that plot. PNG and PDF.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

from hfplot import Analysis, load_summary, log_scale_fits, axis_from_zero, save  # noqa: E402


def value(summary, key):
    v = summary.get(key)
    return float("nan") if v is None else float(v)


def param_value(summary, param, path):
    cfg = summary.get("config", {})
    if param not in cfg:
        sys.exit(f"sweep_figures.py: {path} has no config key '{param}' (keys: {', '.join(sorted(cfg))})")
    try:
        return float(cfg[param])
    except ValueError:
        sys.exit(f"sweep_figures.py: {path}: config '{param}' = '{cfg[param]}' is not a number")


def sort_key(label):
    """Profiles in the order of the varied value (a label is "key = value")."""
    try:
        return (0, float(label.split(" = ", 1)[1]), label)
    except (IndexError, ValueError):
        return (1, 0.0, label)


# Legend places in the order ties are broken in, each as where its box starts along x and y: 0 at
# the left or bottom edge, 1 flush with the right or top edge, 0.5 centred.
PLACES = {"lower right": (1, 0), "lower left": (0, 0), "upper right": (1, 1), "upper left": (0, 1),
          "center right": (1, 0.5), "center left": (0, 0.5), "lower center": (0.5, 0), "upper center": (0.5, 1)}
# What a legend may hide, by weight: each of a segment's SAMPLES inner points 1, so a data point as
# much as a whole segment of line, an error bar's cap a fifth of that.
SAMPLES = 25
POINT_WEIGHT, CAP_WEIGHT = SAMPLES, SAMPLES / 5
NO_STYLE = ("None", "none", " ", "", None)
LEGEND = dict(fontsize=8)


def emptiest_place(axes, width, height):
    """The place in the shared plot area where a legend of `width` x `height` (fractions of the
    axes) hides least of the lines, markers and error bars of all `axes` (twins of one plot):
    matplotlib's "best" sees only its own axes' artists. Lines are sampled along their segments
    in the axes' fraction coordinates, so a segment that crosses a place between two markers
    counts too, less than a marker; a NaN breaks a line, as it does when drawn."""
    points, weights = [], []
    t = np.linspace(0.0, 1.0, SAMPLES + 2)[1:-1, None, None]
    for ax in axes:
        ax.get_xlim(), ax.get_ylim()  # settle a pending autoscale, or transData maps to stale limits
        to_fraction = ax.transData + ax.transAxes.inverted()
        # (points in data coordinates, joined by segments?, weight of each point): lines, then error bars.
        shapes = [(np.column_stack(line.get_data()), line.get_linestyle() not in NO_STYLE,
                   0 if line.get_marker() in NO_STYLE else CAP_WEIGHT if line.get_marker() in ("_", "|") else POINT_WEIGHT)
                  for line in ax.get_lines()]
        shapes += [(seg, True, 0) for c in ax.collections if isinstance(c, LineCollection) for seg in c.get_segments()]
        for xy, joined, weight in shapes:
            xy = np.asarray(xy, dtype=float).reshape(-1, 2)
            ok = np.isfinite(xy).all(axis=1)
            if not ok.any():
                continue
            f = np.full_like(xy, np.nan)
            f[ok] = to_fraction.transform(xy[ok])
            points.append(f[ok])
            weights.append(np.full(int(ok.sum()), float(weight)))
            drawn = ok[:-1] & ok[1:]  # the segments with both ends finite
            if joined and drawn.any():
                a, b = f[:-1][drawn], f[1:][drawn]
                points.append((a + t * (b - a)).reshape(-1, 2))
                weights.append(np.ones(len(points[-1])))
    if not points:
        return next(iter(PLACES))
    p, w = np.vstack(points), np.concatenate(weights)

    def hidden(place):
        x0, y0 = (start * (1.0 - size) for start, size in zip(PLACES[place], (width, height)))
        inside = (p[:, 0] >= x0) & (p[:, 0] <= x0 + width) & (p[:, 1] >= y0) & (p[:, 1] <= y0 + height)
        return float(np.sum(w[inside]))
    return min(PLACES, key=hidden)  # min keeps the first of equal counts


def legend_in_emptiest_place(pair, pad=0.03):
    """One legend for an axis and its twin, drawn on the twin (above both), where it hides least.
    Its size is measured from a first draft of it in the twin's axes fractions, so call it once
    the scales and the layout (tight_layout sets the axes' sizes) are final; `pad` covers the
    legend's distance from the axes' edge."""
    handles = [h for a in pair for h in a.get_legend_handles_labels()[0]]
    draft = pair[1].legend(handles=handles, **LEGEND)
    box = draft.get_window_extent(pair[1].figure.canvas.get_renderer()).transformed(pair[1].transAxes.inverted())
    draft.remove()
    return pair[1].legend(handles=handles, loc=emptiest_place(pair, box.width + pad, box.height + pad), **LEGEND)


def four_panels(runs, param, out):
    runs = sorted(runs, key=lambda r: r[0])
    x = np.array([r[0] for r in runs])
    s = [r[1] for r in runs]
    g = lambda k: np.array([value(d, k) for d in s])  # noqa: E731
    fig, axes = plt.subplots(2, 2, figsize=(11, 8), sharex=True)
    twins = []  # (axis, its twin): each pair gets one legend once the scales are final
    ax = axes[0, 0]
    ax.plot(x, g("discharge_rate"), "ko-")
    axis_from_zero(ax, g("discharge_rate"))
    ax.set_ylabel("discharge rate [mass/time]")
    ax.set_title("discharge rate", fontsize=9)
    for ax, q, name, unit in ((axes[0, 1], "velocity", "velocity magnitude", "D/time"),
                              (axes[1, 0], "coordination", "coordination number", "contacts")):
        m, sd, cov = g(f"{q}_mean"), g(f"{q}_std"), g(f"{q}_cov")
        ax.errorbar(x, m, yerr=sd, fmt="ko-", capsize=3, label="mean $\\pm$ std")
        ax.set_ylabel(f"{name} at the probe [{unit}]")
        ax2 = ax.twinx()
        ax2.plot(x, cov, "rs--", label="COV")
        ax2.set_ylabel("COV [-]", color="r")
        ax.set_title(f"{name} at the probe", fontsize=9)
        twins.append((ax, ax2))
    ax = axes[1, 1]
    ax.plot(x, g("max_autocorrelation_velocity"), "ko-", label="max autocorrelation")
    ax.set_ylabel("maximum autocorrelation of velocity [-]")
    ax2 = ax.twinx()
    ax2.plot(x, g("period_velocity"), "bs--", label="period")
    # Runs without a period still show where their dominant peak was (hollow), as summary.json keeps it.
    peak = g("peak_lag_velocity")
    other = ~np.isfinite(g("period_velocity")) & np.isfinite(peak)
    if other.any():
        ax2.plot(x[other], peak[other], "bs", mfc="none", label="dominant peak, not periodic")
    ax2.set_ylabel("period T [time units]", color="b")
    ax.set_ylim(min(0.0, np.nanmin(g("max_autocorrelation_velocity"), initial=0.0)), 1.0)
    axis_from_zero(ax2, g("period_velocity"), peak)
    ax.set_title("periodicity of velocity at the probe", fontsize=9)
    for a in axes[1]:
        a.set_xlabel(param)
    if log_scale_fits(x):
        axes[1, 1].set_xscale("log")  # the axes share x
    twins.append((ax, ax2))
    for a in axes.flat:
        a.grid(alpha=0.3)
    fig.tight_layout()
    for pair in twins:  # after the layout: it sets the axes' sizes, hence the legends' fractions
        legend_in_emptiest_place(pair)
    return save(fig, out, "sweep_four_panels")


def analysis_profiles(path, param):
    a = Analysis(path)
    return (f"{param} = {a.config.get(param, '?')}", a["/grid/axis/z"], a["/axis/cov/speed"], a["/axis/cov/coordination"],
            a.s("surface_min"))


def summary_profiles(summary, param):
    """The profiles summary.json keeps (every ~0.1 D) for when analysis.h5 is gone; None if it has none."""
    p = summary.get("axis_cov_profiles")
    if p is None:
        return None
    col = lambda k: np.array([np.nan if v is None else v for v in p[k]], dtype=float)  # noqa: E731
    return (f"{param} = {summary.get('config', {}).get(param, '?')}", col("z"), col("speed"), col("coordination"),
            value(summary, "surface_min"))


def cov_profiles(profiles, out):
    fig, axes = plt.subplots(1, 2, figsize=(10, 5), sharey=True)
    for lab, z, speed, coordination, surface in profiles:
        # Above the lowest free surface of its window a point is in the material only part of the
        # time: its COV measures the surface passing, not the flow's fluctuations.
        below = z <= surface if np.isfinite(surface) else np.ones(len(z), dtype=bool)
        axes[0].plot(speed[below], z[below], lw=1, label=lab)
        axes[1].plot(coordination[below], z[below], lw=1, label=lab)
    axes[0].set_xlabel("COV of velocity magnitude [-]")
    axes[1].set_xlabel("COV of coordination number [-]")
    axes[0].set_ylabel("height z on the axis [D]")
    for ax in axes:
        ax.grid(alpha=0.3)
    axes[1].legend(fontsize=8)
    fig.suptitle("each profile up to the lowest free surface of its window", fontsize=9)
    fig.tight_layout()
    return save(fig, out, "sweep_cov_profiles")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("summaries", nargs="+", help="summary.json of each run")
    ap.add_argument("--param", required=True, help="the varied config key, e.g. hopper.angle")
    ap.add_argument("--out", required=True, help="directory for the PNG and PDF files")
    ap.add_argument("--analysis", nargs="*", default=None,
                    help="analysis.h5 files for the COV profiles (default: analysis.h5 beside each summary, else the "
                         "profiles the summary keeps)")
    args = ap.parse_args(argv)
    summaries = [load_summary(p) for p in args.summaries]
    runs = [(param_value(s, args.param, p), s) for p, s in zip(args.summaries, summaries)]
    written = four_panels(runs, args.param, args.out)
    if args.analysis is not None:
        profiles = [analysis_profiles(f, args.param) for f in args.analysis]
    else:
        # Each run's own analysis.h5 where it is still there, else the profiles of its summary.json.
        profiles = []
        for path, summary in zip(args.summaries, summaries):
            beside = os.path.join(os.path.dirname(os.path.abspath(path)), "analysis.h5")
            p = analysis_profiles(beside, args.param) if os.path.exists(beside) else summary_profiles(summary, args.param)
            if p is not None:
                profiles.append(p)
    if profiles:
        written += cov_profiles(sorted(profiles, key=lambda p: sort_key(p[0])), args.out)
    for p in written:
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
