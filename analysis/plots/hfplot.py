"""Shared helpers of the hopperflow figure scripts: reading analysis.h5, half-plane maps, saving."""
import json
import os

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

LABELS = {
    "speed": ("velocity magnitude |v|", "D/time"),
    "vertical_velocity": ("vertical velocity $v_z$", "D/time"),
    "radial_velocity": ("radial velocity $v_r$", "D/time"),
    "coordination": ("coordination number Z", "contacts"),
    "solid_fraction": ("solid fraction $\\phi$", "-"),
}


def label(q, what=""):
    name, unit = LABELS[q]
    return f"{what}{name} [{unit}]" if unit != "-" else f"{what}{name} [-]"


class Analysis:
    """An analysis.h5 opened read-only; arrays by path, summary scalars, config and geometry."""

    def __init__(self, path):
        self.path = path
        self.f = h5py.File(path, "r")
        self.summary = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in self.f["/summary"].attrs.items()}
        self.config = {k: (v.decode() if isinstance(v, bytes) else str(v)) for k, v in self.f["/config"].attrs.items()}
        self.r = self["/grid/halfplane/r"]
        self.z = self["/grid/halfplane/z"]
        self.ir = self["/grid/halfplane/ir"].astype(int)
        self.iz = self["/grid/halfplane/iz"].astype(int)
        self.spacing = float(self.summary["grid_spacing"])
        self.L = float(self.summary["hopper_outlet_diameter"])
        self.angle = float(self.summary["hopper_angle"])
        self.H = float(self.summary["hopper_height"])

    def __getitem__(self, path):
        return np.asarray(self.f[path][...], dtype=float)

    def has(self, path):
        return path in self.f

    def s(self, key):
        v = self.summary.get(key, float("nan"))
        try:
            return float(v)
        except (TypeError, ValueError):
            return v

    def wall_radius(self, z):
        if self.angle >= 90:
            return np.full_like(z, self.L / 2)
        return self.L / 2 + z / np.tan(np.radians(self.angle))

    def to_map(self, values):
        """Half-plane point values -> 2-D array [iz][ir] (NaN outside the cone) and cell edges."""
        m = np.full((self.iz.max() + 1, self.ir.max() + 1), np.nan)
        m[self.iz, self.ir] = values
        h = self.spacing
        r_edges = (np.arange(m.shape[1] + 1) - 0.5) * h
        z_edges = np.arange(m.shape[0] + 1) * h
        return m, r_edges, z_edges

    def draw_map(self, ax, values, cmap="viridis", title=None, clabel=None, vmin=None, vmax=None, norm=None):
        m, re, ze = self.to_map(values)
        kw = dict(cmap=cmap, shading="flat")
        if norm is not None:
            kw["norm"] = norm
        else:
            kw.update(vmin=vmin, vmax=vmax)
        pc = ax.pcolormesh(np.clip(re, 0, None), ze, np.ma.masked_invalid(m), **kw)
        zz = np.linspace(0, self.H, 100)
        ax.plot(self.wall_radius(zz), zz, "k-", lw=1)
        ax.set_xlim(0, self.wall_radius(np.array([self.H]))[0] * 1.02)
        ax.set_ylim(0, self.H)
        ax.set_aspect("equal")
        ax.set_xlabel("r [D]")
        ax.set_ylabel("z [D]")
        if title:
            ax.set_title(title, fontsize=9)
        cb = plt.colorbar(pc, ax=ax, shrink=0.85)
        if clabel:
            cb.set_label(clabel, fontsize=8)
        return pc


FORMATS = ["png", "pdf"]


def save(fig, out_dir, name):
    os.makedirs(out_dir, exist_ok=True)
    paths = []
    for ext in FORMATS:
        p = os.path.join(out_dir, f"{name}.{ext}")
        fig.savefig(p, dpi=130, bbox_inches="tight")
        paths.append(p)
    plt.close(fig)
    return paths


def load_summary(path):
    with open(path) as fh:
        return json.load(fh)


def finite_range(a, lo=1, hi=99):
    a = np.asarray(a, dtype=float)
    a = a[np.isfinite(a)]
    if a.size == 0:
        return None, None
    return np.percentile(a, lo), np.percentile(a, hi)


def log_scale_fits(x):
    """A varied value spanning more than a decade (k_n: 2.5e4..1.6e6) reads on a log axis, else crowds."""
    x = np.asarray(x, dtype=float)
    x = x[np.isfinite(x)]
    return x.size > 1 and x.min() > 0 and x.max() / x.min() > 10


def axis_from_zero(ax, *values):
    """Autoscaled, two periods (or discharge rates) 1 % apart would fill the axis and read as a
    trend: draw the quantity from zero."""
    longest = np.nanmax(np.concatenate([np.asarray(v, dtype=float).ravel() for v in values]), initial=0.0)
    if longest > 0:
        ax.set_ylim(0.0, 1.15 * longest)
