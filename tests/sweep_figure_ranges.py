"""What the sweep figures draw: the discharge-rate and period axes from zero (two damping points
whose rates differ by 0.2 %, within the fit's scatter, must not fill the panel as a trend), and each
axial COV profile up to the lowest free surface of its window, the whole axis where none is known.
Prints the y limits of both panels and the top of each profile drawn. Run by
tests/analysis_figures_test.cpp with analysis/plots on PYTHONPATH."""
import matplotlib
matplotlib.use("Agg")
import numpy as np  # noqa: E402
import sweep_figures  # noqa: E402


def summary(rate, period):
    return {"discharge_rate": rate, "velocity_mean": 0.6, "velocity_std": 0.2, "velocity_cov": 0.33,
            "coordination_mean": 3.8, "coordination_std": 0.3, "coordination_cov": 0.08,
            "max_autocorrelation_velocity": 0.8, "period_velocity": period, "peak_lag_velocity": period}


figures = []
sweep_figures.save = lambda fig, out, name: figures.append(fig)  # keep the figure instead of writing it
sweep_figures.four_panels([(0.1, summary(330.7, 0.679)), (0.2, summary(331.3, 0.643))], "contact.damping_ratio", "-")
rate_axis, period_axis = figures[0].axes[0], figures[0].axes[-1]
print("rate %g %g" % rate_axis.get_ylim())
print("period %.5g %.5g" % period_axis.get_ylim())

# Profiles as summary.json keeps them: one with its surface, one without (a summary of before it).
z = np.linspace(0.0, 10.0, 21).tolist()
kept = {"z": z, "speed": [0.1] * len(z), "coordination": [0.05] * len(z)}
with_surface = {"config": {"contact.friction": "0.4"}, "surface_min": 5.5, "axis_cov_profiles": kept}
without = {"config": {"contact.friction": "0.6"}, "axis_cov_profiles": kept}
sweep_figures.cov_profiles([sweep_figures.summary_profiles(s, "contact.friction") for s in (with_surface, without)], "-")
for axis in figures[1].axes:
    print("profile tops", " ".join("%g" % max(line.get_ydata()) for line in axis.get_lines()))
