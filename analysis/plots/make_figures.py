#!/usr/bin/python3
"""Draw the study's figures of one run from its analysis.h5 (written by `hopperflow analyze`).

usage: /usr/bin/python3 analysis/plots/make_figures.py ANALYSIS.h5 --out DIR

Writes PNG and PDF of: the discharge curve with the observation window; mean and standard-deviation
half-plane maps; raw and normalised axis space-time diagrams; autocorrelation maps and profiles (A(T, z)
and A(dt) at the probe with their 95% noise bands, the period marked where there is one); the
half-plane signals at the stacking point and the stacked waveforms over two periods; stacked cycle
snapshots; stacked vertical and radial signals and the arrival-time maps with propagation arrows;
the COV profiles along the axis.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import TwoSlopeNorm  # noqa: E402

import hfplot  # noqa: E402
from hfplot import Analysis, label, save, finite_range, LABELS  # noqa: E402

MAP_QUANTITIES = ["vertical_velocity", "radial_velocity", "coordination", "solid_fraction"]
AXIS_QUANTITIES = ["speed", "coordination", "solid_fraction"]


def fig_discharge(a, out):
    t, frac = a["/discharge/time"], a["/discharge/fraction_passed"]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(t, frac, "k-", lw=1.2, label="simulation")
    rate, b = a.s("discharge_rate"), a.s("discharge_intercept")
    total = a.s("total_mass")
    if np.isfinite(rate):
        t0, t1 = a.s("discharge_fit_start"), a.s("discharge_fit_end")
        tt = np.linspace(t0, t1, 50)
        ax.plot(tt, (b + rate * tt) / total, "r--", lw=1,
                label=f"linear fit: {rate:.4g} mass/time, $R^2$ = {a.s('discharge_r2'):.4f}")
    ax.axvspan(a.s("window_start"), a.s("window_end"), color="tab:blue", alpha=0.2, label="observation window")
    ax.set_xlabel("time after opening [time units]")
    ax.set_ylabel("proportion of material passed [-]")
    ax.legend(fontsize=8, loc="upper left")
    ax.grid(alpha=0.3)
    return save(fig, out, "discharge")


def fig_maps(a, out, stat):
    fig, axes = plt.subplots(1, 4, figsize=(16, 5))
    for ax, q in zip(axes, MAP_QUANTITIES):
        v = a[f"/halfplane/{stat}/{q}"]
        kw = {}
        if stat == "mean" and q in ("vertical_velocity", "radial_velocity"):
            lo, hi = finite_range(v, 1, 99)
            if lo is not None and lo < 0 < hi:
                kw = dict(cmap="RdBu_r", norm=TwoSlopeNorm(0, lo, hi))
        else:
            lo, hi = finite_range(v, 1, 99)
            kw = dict(vmin=lo, vmax=hi)
        name = "time mean" if stat == "mean" else "time std"
        a.draw_map(ax, v, title=f"{name} of {LABELS[q][0]}", clabel=label(q), **kw)
    fig.suptitle(f"{'Mean' if stat == 'mean' else 'Standard-deviation'} fields, averaged over the half-planes "
                 f"(window {a.s('window_start'):g}-{a.s('window_end'):g})", fontsize=10)
    fig.tight_layout()
    return save(fig, out, f"{stat}_maps")


def fig_spacetime(a, out, kind):
    t = a["/time"]
    z = a["/grid/axis/z"]
    fig, axes = plt.subplots(len(AXIS_QUANTITIES), 1, figsize=(10, 9), sharex=True)
    for ax, q in zip(axes, AXIS_QUANTITIES):
        m = a[f"/axis/{'series' if kind == 'raw' else kind}/{q}"]
        if kind == "normalised":
            kw = dict(cmap="RdBu_r", vmin=-2.5, vmax=2.5)
            cl = f"normalised {LABELS[q][0]} [-]"
        else:
            lo, hi = finite_range(m, 1, 99)
            kw = dict(cmap="viridis", vmin=lo, vmax=hi)
            cl = label(q)
        im = ax.imshow(np.ma.masked_invalid(m.T), origin="lower", aspect="auto",
                       extent=[t[0], t[-1], z[0], z[-1]], interpolation="nearest", **kw)
        ax.axhline(a.s("probe_z"), color="w" if kind == "raw" else "k", lw=0.6, ls=":")
        ax.set_ylabel("height z on the axis [D]")
        cb = plt.colorbar(im, ax=ax)
        cb.set_label(cl, fontsize=8)
        ax.set_title(f"{'raw' if kind == 'raw' else 'normalised'} space-time diagram: {LABELS[q][0]}", fontsize=9)
    axes[-1].set_xlabel("time [time units]")
    fig.tight_layout()
    return save(fig, out, f"spacetime_{kind}")


def summary_key(q):
    """summary.json names the speed "velocity"."""
    return "velocity" if q == "speed" else q


def fig_autocorrelation(a, out):
    lag = a["/autocorrelation/lag"]
    z = a["/grid/axis/z"]
    fig, axes = plt.subplots(1, len(AXIS_QUANTITIES), figsize=(15, 5))
    for ax, q in zip(axes, AXIS_QUANTITIES):
        m = a[f"/autocorrelation/{q}/map"]
        im = ax.imshow(np.ma.masked_invalid(m.T), origin="lower", aspect="auto", cmap="RdBu_r", vmin=-1, vmax=1,
                       extent=[lag[0], lag[-1], z[0], z[-1]], interpolation="nearest")
        T = a.s("period_" + summary_key(q))
        if np.isfinite(T):
            ax.axvline(T, color="k", lw=0.8, ls="--", label=f"T = {T:.4g}")
            ax.legend(fontsize=8, loc="upper right")
        ax.set_xlabel("lag dt [time units]")
        ax.set_ylabel("height z on the axis [D]")
        ax.set_title(f"autocorrelation $A(dt, z)$ of {LABELS[q][0]}", fontsize=9)
        cb = plt.colorbar(im, ax=ax)
        cb.set_label("A [-]", fontsize=8)
    fig.tight_layout()
    p1 = save(fig, out, "autocorrelation_maps")

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.5))
    thr = float(a.f["/settings"].attrs.get("periodic_threshold", b"0.5").decode()
                if isinstance(a.f["/settings"].attrs.get("periodic_threshold", "0.5"), bytes)
                else a.f["/settings"].attrs.get("periodic_threshold", "0.5"))
    for q, c in zip(AXIS_QUANTITIES, ["tab:red", "tab:blue", "tab:green"]):
        key = summary_key(q)
        status = a.summary.get(f"period_{key}_status", "?")
        ax1.plot(a[f"/autocorrelation/{q}/at_period"], z, color=c, lw=1, label=LABELS[q][0])
        if a.has(f"/autocorrelation/{q}/at_period_band"):
            ax1.plot(a[f"/autocorrelation/{q}/at_period_band"], z, color=c, lw=0.8, ls=":")
        ax2.plot(lag, a[f"/autocorrelation/{q}/at_probe"], color=c, lw=1, label=f"{LABELS[q][0]} ({status})")
        if a.has(f"/autocorrelation/{q}/band_at_probe"):
            ax2.plot(lag, a[f"/autocorrelation/{q}/band_at_probe"], color=c, lw=0.8, ls=":")
        # The period where there is one; otherwise the dominant peak that was not one, hollow.
        T, peak, value = a.s(f"period_{key}"), a.s(f"peak_lag_{key}"), a.s(f"max_autocorrelation_{key}")
        if np.isfinite(T):
            ax2.axvline(T, color=c, lw=0.8, ls="--")
            ax2.plot([T], [value], "o", color=c, ms=5)
        elif np.isfinite(peak):
            ax2.plot([peak], [value], "o", mfc="none", color=c, ms=6)
    ax2.plot([], [], "k:", lw=0.8, label="95% noise band (Bartlett)")
    ax2.plot([], [], "ko", ms=5, label="period T")
    ax2.plot([], [], "ko", mfc="none", ms=6, label="dominant peak, not periodic")
    ax2.axhline(thr, color="k", ls="--", lw=0.6)
    ax1.axvline(thr, color="k", ls="--", lw=0.8, label=f"threshold {thr:g}")
    ax1.plot([], [], "k:", lw=0.8, label="noise band at T")
    if not np.isfinite(a["/autocorrelation/speed/at_period"]).any():
        ax1.set_title("no period at the probe: no A(T, z)", fontsize=9)
    ax1.set_xlabel("autocorrelation at the period, A(T, z) [-]")
    ax1.set_ylabel("height z on the axis [D]")
    ax1.set_xlim(-1, 1.05)
    ax1.legend(fontsize=8)
    ax1.grid(alpha=0.3)
    ax2.set_xlabel("lag dt [time units]")
    ax2.set_ylabel("autocorrelation A(dt) [-]")
    ax2.set_title(f"at the probe z = {a.s('probe_z'):.3g} D", fontsize=9)
    ax2.axhline(0, color="k", lw=0.5)
    ax2.legend(fontsize=8)
    ax2.grid(alpha=0.3)
    fig.tight_layout()
    return p1 + save(fig, out, "autocorrelation_profiles")


def two_periods(w, T):
    w = np.asarray(w)
    n = len(w)
    x = np.arange(2 * n + 1) * T / n
    return x, np.concatenate([w, w, w[:1]])


def fig_stacking(a, out):
    t = a["/time"]
    T = a.s("stack_period")
    fig, axes = plt.subplots(2, 2, figsize=(13, 7), gridspec_kw=dict(width_ratios=[2, 1]))
    for row, q in enumerate(["speed", "coordination"]):
        sig = a[f"/stacking/probe_point/signals_{q}"]
        ax = axes[row, 0]
        for p in range(sig.shape[1]):
            ax.plot(t, sig[:, p], lw=0.7, label=f"half-plane {p + 1}")
        ax.set_xlabel("time [time units]")
        ax.set_ylabel(label(q))
        ax.set_title(f"{LABELS[q][0]} in the {sig.shape[1]} half-planes at r = {a.s('stack_point_r'):.3g} D, "
                     f"z = {a.s('stack_point_z'):.3g} D", fontsize=9)
        ax = axes[row, 1]
        if np.isfinite(T):
            x, w = two_periods(a[f"/stacking/probe_point/{q}"], T)
            ax.plot(x / T, w, "k-", lw=1.5, label="stacked, off-axis point")
            xa, wa = two_periods(a[f"/stacking/probe_axis/{q}"], T)
            ax.plot(xa / T, wa, "r--", lw=1.2, label=f"stacked, axis z = {a.s('probe_z'):.3g} D")
            ax.legend(fontsize=7)
        ax.set_xlabel("time within the cycle t / T [-]")
        ax.set_ylabel(label(q))
        ax.set_title(f"stacked over {int(a.s('stack_periods'))} periods, T = {T:.4g}", fontsize=9)
        ax.grid(alpha=0.3)
    lag_text = a.summary.get("lag_velocity_coordination_text", "")
    note = a.summary.get("stack_periods_note", "")
    fig.suptitle(f"{lag_text} (first harmonics); {note}", fontsize=10)
    fig.tight_layout()
    return save(fig, out, "stacking")


def fig_cycle(a, out, q="speed", n_snap=6):
    T = a.s("stack_period")
    cyc = a[f"/stacking/cycle/{q}"]
    if not np.isfinite(T) or not np.isfinite(cyc).any():
        return []
    bins = cyc.shape[0]
    lo, hi = finite_range(cyc, 1, 99)
    fig, axes = plt.subplots(1, n_snap, figsize=(3.2 * n_snap, 5))
    for k, ax in enumerate(axes):
        j = int(round(k * bins / n_snap)) % bins
        a.draw_map(ax, cyc[j], vmin=lo, vmax=hi, title=f"t/T = {j / bins:.2f}", clabel=label(q))
    fig.suptitle(f"stacked {LABELS[q][0]} through one cycle (T = {T:.4g})", fontsize=10)
    fig.tight_layout()
    return save(fig, out, f"cycle_{q}")


def fig_propagation(a, out):
    T = a.s("stack_period")
    if not np.isfinite(T):
        return []
    paths = []
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(13, 5))
    z = a["/propagation/vertical/z"]
    sv = a["/propagation/vertical/stacked_speed"]
    bins = sv.shape[0]
    sv2 = np.concatenate([sv, sv], axis=0)
    lo, hi = finite_range(sv, 1, 99)
    im = ax1.imshow(np.ma.masked_invalid(sv2.T), origin="lower", aspect="auto", extent=[0, 2, z[0], z[-1]],
                    cmap="viridis", vmin=lo, vmax=hi, interpolation="nearest")
    tmax = a["/propagation/vertical/arrival_max"]
    tmin = a["/propagation/vertical/arrival_min"]
    for arr, c, lab in ((tmax, "w", "maximum"), (tmin, "r", "minimum")):
        ph = np.mod(arr / T, 1.0)
        ax1.plot(np.concatenate([ph, ph + 1]), np.concatenate([z, z]), ".", color=c, ms=1,
                 label=f"arrival of the {lab}")
    ax1.set_xlabel("time within the cycle t / T [-]")
    ax1.set_ylabel("height z on the axis [D]")
    ax1.set_title(f"stacked speed along the axis; wave speed {a.s('wave_speed_axis_max'):.3g} D/time "
                  f"({a.summary.get('wave_direction_axis', '')})", fontsize=9)
    ax1.legend(fontsize=7, loc="upper right", markerscale=8)
    plt.colorbar(im, ax=ax1).set_label(label("speed"), fontsize=8)
    r = a["/propagation/radial/r"]
    sr = a["/propagation/radial/stacked_speed"]
    sr2 = np.concatenate([sr, sr], axis=0)
    lo, hi = finite_range(sr, 1, 99)
    im = ax2.imshow(np.ma.masked_invalid(sr2.T), origin="lower", aspect="auto",
                    extent=[0, 2, r[0] - a.spacing / 2, r[-1] + a.spacing / 2], cmap="viridis", vmin=lo, vmax=hi,
                    interpolation="nearest")
    ax2.set_xlabel("time within the cycle t / T [-]")
    ax2.set_ylabel("radius r [D]")
    ax2.set_title(f"stacked speed along the radial line z = {a.s('radial_line_z'):.3g} D", fontsize=9)
    plt.colorbar(im, ax=ax2).set_label(label("speed"), fontsize=8)
    fig.tight_layout()
    paths += save(fig, out, "stacked_lines")

    fig, axes = plt.subplots(1, 2, figsize=(11, 6))
    coh = a["/stacking/coherence"]
    thr = 0.5
    i_ref = int(a.s("stack_point_index"))
    for ax, which in zip(axes, ("max", "min")):
        t = a[f"/propagation/arrival_{which}"].copy()
        # Relative to the stacking point and wrapped to [-T/2, T/2): no artificial jump at t = 0 = T.
        t = (t - t[i_ref] + T / 2) % T - T / 2
        t[~(coh >= thr)] = np.nan
        lim = np.nanmax(np.abs(t)) if np.isfinite(t).any() else T / 2
        a.draw_map(ax, t, cmap="coolwarm", vmin=-lim, vmax=lim,
                   clabel="arrival time relative to the stacking point [time units]",
                   title=f"arrival of the velocity {which}imum")
        ax.plot([a.s("stack_point_r")], [a.s("stack_point_z")], "k*", ms=8)
        m, re, ze = a.to_map(t)
        rc = 0.5 * (re[:-1] + re[1:])
        zc = 0.5 * (ze[:-1] + ze[1:])
        if np.isfinite(m).sum() > 4:
            levels = np.arange(-T / 2, T / 2 + 1e-12, 0.0005)
            if len(levels) > 400:  # keep the contour count drawable for long periods
                levels = np.linspace(-T / 2, T / 2, 101)
            ax.contour(np.clip(rc, 0, None), zc, np.ma.masked_invalid(m), levels=levels, colors="k", linewidths=0.3)
        vr = a[f"/propagation/arrival_{which}_velocity_r"]
        vz = a[f"/propagation/arrival_{which}_velocity_z"]
        ok = (coh >= thr) & np.isfinite(vr) & np.isfinite(vz) & (a.ir % 2 == 0) & (a.iz % 2 == 0)
        if ok.any():
            norm = np.hypot(vr[ok], vz[ok])
            ax.quiver(a.r[ok], a.z[ok], vr[ok] / norm, vz[ok] / norm, color="k", scale=25, width=0.004)
        sp = a.s(f"wave_{which}_halfplane_speed")
        ax.set_xlabel(f"r [D]   (mean propagation speed {sp:.3g} D/time)")
    fig.suptitle("arrival-time maps (contours every 0.0005 time units; arrows: propagation direction)", fontsize=10)
    fig.tight_layout()
    paths += save(fig, out, "arrival_maps")
    return paths


def fig_cov(a, out):
    z = a["/grid/axis/z"]
    fig, axes = plt.subplots(1, 2, figsize=(10, 5), sharey=True)
    for ax, q in zip(axes, ["speed", "coordination"]):
        ax.plot(a[f"/axis/cov/{q}"], z, "k-", lw=1, label="COV = std / mean")
        # Above it a point is in the material only part of the window: its COV is the surface passing.
        # A window without any surface found reports the hopper's height: nothing to mark.
        if np.isfinite(a.s("surface_min")) and a.s("surface_min") < a.H:
            ax.axhline(a.s("surface_min"), color="0.5", ls=":", lw=1, label="lowest free surface of the window")
        ax.set_xlabel(f"COV of {LABELS[q][0]} [-]")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("height z on the axis [D]")
    axes[1].legend(fontsize=8)
    fig.tight_layout()
    return save(fig, out, "cov_profiles")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("analysis", help="analysis.h5 written by `hopperflow analyze`")
    ap.add_argument("--out", required=True, help="directory for the PNG and PDF files")
    ap.add_argument("--formats", default="png,pdf", help="comma-separated file formats (default: png,pdf)")
    args = ap.parse_args(argv)
    hfplot.FORMATS[:] = [f.strip() for f in args.formats.split(",") if f.strip()]
    a = Analysis(args.analysis)
    written = []
    written += fig_discharge(a, args.out)
    written += fig_maps(a, args.out, "mean")
    written += fig_maps(a, args.out, "std")
    written += fig_spacetime(a, args.out, "raw")
    written += fig_spacetime(a, args.out, "normalised")
    written += fig_autocorrelation(a, args.out)
    written += fig_stacking(a, args.out)
    written += fig_cycle(a, args.out, "speed")
    written += fig_cycle(a, args.out, "coordination")
    written += fig_propagation(a, args.out)
    written += fig_cov(a, args.out)
    for p in written:
        print(p)
    if not np.isfinite(a.s("stack_period")):
        # Say what is missing and why, rather than leave a user to count files.
        print(f"no period found at the probe (z = {a.s('probe_z'):.3g}): the cycle snapshots (cycle_speed, "
              "cycle_coordination) and the propagation figures (stacked_lines, arrival_maps) need one and "
              "were not drawn; see summary.json (period_*) and the autocorrelation figures", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
