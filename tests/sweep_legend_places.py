"""Cases for sweep_figures' legend placement: prints one chosen place a line, then whether a legend
placed end to end (measured, after tight_layout) leaves every data point of both axes clear.
Run by tests/analysis_figures_test.cpp with analysis/plots on PYTHONPATH."""
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from sweep_figures import emptiest_place, legend_in_emptiest_place  # noqa: E402


def twins():
    fig, ax = plt.subplots()
    return fig, ax, ax.twinx()


def place(a, b, draw_a="plot"):
    """a, b: (x, y, style) on the axis and its twin, both axes 0..2 x 0..1; a box of 0.45 x 0.3."""
    fig, ax, ax2 = twins()
    if draw_a == "errorbar":
        ax.errorbar(a[0], a[1], yerr=a[2], fmt="none", capsize=0)
    else:
        ax.plot(a[0], a[1], a[2])
    ax2.plot(*b)
    for x in (ax, ax2):
        x.set_xlim(0, 2)
        x.set_ylim(0, 1)
    where = emptiest_place((ax, ax2), 0.45, 0.3)
    plt.close(fig)
    return where


high = ([0, 1, 2], [0.9, 0.95, 0.9], "ko-")
corners = ([0.1, 1.9], [0.1, 0.9], "ko")
# Nothing low.
print(place(high, ([0, 1, 2], [0.6, 0.6, 0.6], "bs--")))
# The twin's lone marker at lower right.
print(place(high, ([1.0, 1.9], [0.6, 0.05], "bs")))
# A line crossing lower right between its ends (one outside the plot); a marker at lower left.
print(place(([0, 2], [0.5, -0.3], "ko-"), ([0.1], [0.1], "bs")))
# A marker in every corner: the centred places, their boxes centred (one marker just above the
# right one's box).
print(place(corners, ([0.1, 1.9, 1.9], [0.9, 0.1, 0.68], "bs")))
# A marker everywhere but lower right, where a line passes: a point weighs more than a line.
print(place(([1.6, 2.1], [0.1, 0.1], "k-"),
            ([0.1, 0.1, 1.9, 0.1, 1.9, 1.0, 1.0], [0.1, 0.9, 0.9, 0.5, 0.5, 0.1, 0.9], "bs")))
# An error bar alone at lower right.
print(place(([1.9], [0.15], [0.12]), ([1.0], [0.5], "bs"), draw_a="errorbar"))
# A line broken by a NaN draws nothing between its ends.
print(place(high, ([0.1, 1.0, 1.9], [0.1, np.nan, 0.1], "b--")))

# End to end, autoscaled, after tight_layout: markers of both axes at lower right and lower left.
fig, ax, ax2 = twins()
ax.plot([0, 1, 2, 3], [0.0, 1.0, 1.0, 0.05], "ko-", label="a")
ax2.plot([0, 3], [5.0, 4.9], "bs", label="b")
ax2.set_ylim(4.8, 9)
fig.tight_layout()
legend = legend_in_emptiest_place((ax, ax2))
fig.canvas.draw()
box = legend.get_window_extent(fig.canvas.get_renderer())
hidden = [(x, y) for a in (ax, ax2) for line in a.get_lines() for x, y in a.transData.transform(np.column_stack(line.get_data()))
          if box.x0 <= x <= box.x1 and box.y0 <= y <= box.y1]
print("clear" if not hidden else f"hides {len(hidden)} points")
