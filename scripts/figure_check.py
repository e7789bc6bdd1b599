"""Checks a matplotlib figure for the faults a reader would be misled by, before it is saved.

    problems(fig) -> list of one-line strings (empty: the figure passes)

Checked on every axes that shows data (colorbars: their long axis only):
  * tick labels: at least two visible, non-empty and distinct on each axis that shows labels
    (an axis whose labels are hidden must share its limits with one that shows them), and no two
    of them overlapping;
  * series: every labelled line, marker set or bar set has at least one finite point in view;
  * bars: not on a log axis, and not all clipped at the top of the view;
  * legend: no two entries drawing identical data, unless both artists have gid "same-data"
    (the caption then says so).
plot_figures.save() calls it for every figure; tests/figure_check_test.py feeds it the faults.
"""

import math

SAME_DATA_GID = "same-data"


def _visible_labels(axis, renderer):
    out = []
    lo, hi = sorted(axis.get_view_interval())
    for tick in axis.get_major_ticks():
        loc = tick.get_loc()
        if not (lo - 1e-12 * max(1.0, abs(lo)) <= loc <= hi + 1e-12 * max(1.0, abs(hi))):
            continue
        for lab in (tick.label1, tick.label2):
            if lab.get_visible() and lab.get_text().strip():
                out.append((lab.get_text().strip(), lab.get_window_extent(renderer), lab))
    return out


def _shares_with_labels(ax, which, fig, renderer):
    group = ax.get_shared_x_axes() if which == "x" else ax.get_shared_y_axes()
    for other in fig.axes:
        if other is not ax and group.joined(ax, other):
            axis = other.xaxis if which == "x" else other.yaxis
            if len(_visible_labels(axis, renderer)) >= 2:
                return True
    return False


def _overlap(a, b, ta, tb):
    """Bounding boxes a, b of texts ta, tb overlap. Rotated texts (e.g. 35° x labels) have
    boxes wider than their glyphs: they overlap when their anchors are closer than a line."""
    rot = ta.get_rotation() % 180
    if rot not in (0.0, 90.0):
        import math as _m
        ax_, ay_ = a.x1 if ta.get_ha() == "right" else a.x0, a.y1
        bx_, by_ = b.x1 if tb.get_ha() == "right" else b.x0, b.y1
        line = ta.get_fontsize() * ta.figure.dpi / 72.0
        return _m.hypot(ax_ - bx_, ay_ - by_) * _m.sin(_m.radians(rot)) < line
    return a.x0 < b.x1 - 0.5 and b.x0 < a.x1 - 0.5 and a.y0 < b.y1 - 0.5 and b.y0 < a.y1 - 0.5


def _in_view(ax, line):
    """Some finite point of the line falls inside the axes (display coordinates, so that
    axhline/axvline, which are half in axes coordinates, count too)."""
    import numpy as np
    try:
        xy = np.column_stack([np.asarray(line.get_xdata(orig=False), float),
                              np.asarray(line.get_ydata(orig=False), float)])
    except (TypeError, ValueError):
        return False
    xy = xy[np.all(np.isfinite(xy), axis=1)]
    if not len(xy):
        return False
    d = line.get_transform().transform(xy)
    bb = ax.bbox
    eps = 0.5
    inside = ((d[:, 0] >= bb.x0 - eps) & (d[:, 0] <= bb.x1 + eps)
              & (d[:, 1] >= bb.y0 - eps) & (d[:, 1] <= bb.y1 + eps))
    return bool(inside.any())


def _line_data(line):
    return (tuple(map(float, line.get_xdata(orig=False))), tuple(map(float, line.get_ydata(orig=False))))


def problems(fig):
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    out = []
    for n, ax in enumerate(fig.axes):
        name = "axes %d (%s)" % (n + 1, ax.get_title() or ax.get_label() or "untitled")
        is_cbar = ax.get_label() == "<colorbar>"
        if not ax.get_visible() or not (ax.has_data() or is_cbar):
            continue
        out += _tick_problems(ax, name, is_cbar, fig, renderer)
        if is_cbar:
            continue
        out += _series_problems(ax, name)
        out += _bar_problems(ax, name)
        out += _legend_problems(ax, name)
    return out


def _tick_problems(ax, name, is_cbar, fig, renderer):
    """Missing, single, repeated or overlapping tick labels (of a colour bar: its long axis only)."""
    out = []
    axes_to_check = ("x", "y")
    if is_cbar:
        x0, x1 = ax.get_xlim()
        y0, y1 = ax.get_ylim()
        axes_to_check = ("y",) if abs(y1 - y0) * ax.bbox.height >= abs(x1 - x0) * ax.bbox.width else ("x",)
    for which in axes_to_check:
        axis = ax.xaxis if which == "x" else ax.yaxis
        labels = _visible_labels(axis, renderer)
        if not labels:
            if not is_cbar and not _shares_with_labels(ax, which, fig, renderer):
                out.append("%s: %s axis has no tick labels" % (name, which))
            continue
        texts = [lb[0] for lb in labels]
        if len(texts) < 2:
            out.append("%s: %s axis has only one tick label (%s)" % (name, which, texts[0]))
        if len(set(texts)) != len(texts):
            out.append("%s: %s axis repeats tick labels %s" % (name, which, texts))
        for i in range(len(labels)):
            for j in range(i + 1, len(labels)):
                if _overlap(labels[i][1], labels[j][1], labels[i][2], labels[j][2]):
                    out.append("%s: %s tick labels %r and %r overlap"
                               % (name, which, labels[i][0], labels[j][0]))
    return out


def _series_problems(ax, name):
    """Labelled lines with no finite point in view."""
    out = []
    for line in ax.get_lines():
        lab = line.get_label()
        if lab.startswith("_"):
            continue
        if not _in_view(ax, line):
            out.append("%s: series %r has no finite point in view" % (name, lab))
    return out


def _bar_problems(ax, name):
    """Bars on a log axis, all empty, or every one past the top of the view."""
    import matplotlib.container as mcontainer
    out = []
    for cont in ax.containers:
        if not isinstance(cont, mcontainer.BarContainer):
            continue
        lab = cont.get_label() or "bars"
        if ax.get_yscale() == "log":
            out.append("%s: bars %r on a log axis" % (name, lab))
        tops = [p.get_y() + p.get_height() for p in cont.patches]
        fin = [t for t in tops if math.isfinite(t)]
        if not fin:
            out.append("%s: bars %r are all empty" % (name, lab))
        elif min(fin) >= max(ax.get_ylim()):
            out.append("%s: every bar of %r reaches the top of the view" % (name, lab))
    return out


def _legend_problems(ax, name):
    """Legend entries whose lines draw identical data (unless both are marked SAME_DATA_GID)."""
    import matplotlib.lines as mlines
    out = []
    leg = ax.get_legend()
    if leg is not None:
        seen = {}
        texts = [t.get_text() for t in leg.get_texts()]
        artists = {l.get_label(): l for l in ax.get_lines()}
        for text in texts:
            line = artists.get(text)
            if not isinstance(line, mlines.Line2D):
                continue
            key = _line_data(line)
            if not key[0]:
                continue
            if key in seen and not (line.get_gid() == SAME_DATA_GID
                                    and seen[key].get_gid() == SAME_DATA_GID):
                out.append("%s: legend entries %r and %r draw identical data"
                           % (name, seen[key].get_label(), text))
            seen.setdefault(key, line)
    return out
