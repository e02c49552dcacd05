"""The figures of sil_campaign summary, drawn with matplotlib (Agg):
time to Home and guide-phase time as box plots per robot count (one panel
per scenario, one colour per variant), success rate with its Wilson 95 %
interval, and how each run ended (Home, or where the object was left);
and compare's figure: each pair of runs as one point, A's time against
B's."""

import math
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

COLOURS = plt.get_cmap("tab10").colors


def _layout(table):
    scenarios, robots, variants = [], {}, []
    for g in table:
        if g["scenario"] not in scenarios:
            scenarios.append(g["scenario"])
        robots.setdefault(g["scenario"], [])
        if g["robots"] not in robots[g["scenario"]]:
            robots[g["scenario"]].append(g["robots"])
        if g["variant"] not in variants:
            variants.append(g["variant"])
    return scenarios, robots, variants


def _robot_label(n):
    return "scenario's" if n is None else str(n)


def _panels(count, title):
    cols = min(count, 3)
    rows = int(math.ceil(count / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(5.2 * cols, 4.2 * rows),
                             squeeze=False)
    fig.suptitle(title)
    for ax in axes.flat[count:]:
        ax.set_visible(False)
    return fig, list(axes.flat[:count])


def _offsets(nvariants, width=0.8):
    step = width / nvariants
    return [(i - (nvariants - 1) / 2) * step for i in range(nvariants)], \
        step * 0.85


def _boxes(table, field, title, ylabel, empty_text, path):
    scenarios, robots, variants = _layout(table)
    by = {(g["scenario"], g["robots"], g["variant"]): g for g in table}
    fig, axes = _panels(len(scenarios), title)
    offs, width = _offsets(len(variants))
    for ax, scen in zip(axes, scenarios):
        xs = robots[scen]
        any_data = False
        for vi, var in enumerate(variants):
            data, pos, counts = [], [], []
            for xi, n in enumerate(xs):
                g = by.get((scen, n, var))
                if g is None:
                    continue
                values = g[field]
                counts.append((xi + offs[vi], len(values), g["done"]))
                if values:
                    data.append(values)
                    pos.append(xi + offs[vi])
            if data:
                any_data = True
                colour = COLOURS[vi % len(COLOURS)]
                ax.boxplot(data, positions=pos, widths=width,
                           patch_artist=True, manage_ticks=False,
                           boxprops={"facecolor": colour, "alpha": 0.45},
                           medianprops={"color": "black"},
                           flierprops={"marker": "o", "markersize": 3})
                for p, values in zip(pos, data):
                    ax.plot([p] * len(values), values, ".", color=colour,
                            markersize=4, alpha=0.8)
            for x, k, n in counts:
                ax.annotate("%d/%d" % (k, n), (x, 0), xycoords=(
                    "data", "axes fraction"), xytext=(0, 3),
                    textcoords="offset points", ha="center", fontsize=7)
        ax.set_xticks(range(len(xs)))
        ax.set_xticklabels([_robot_label(n) for n in xs])
        ax.set_xlim(-0.6, len(xs) - 0.4)
        ax.set_xlabel("robots")
        ax.set_ylabel(ylabel)
        ax.set_title(scen)
        ax.grid(axis="y", alpha=0.3)
        if any_data:
            lo, hi = ax.get_ylim()
            ax.set_ylim(min(0, lo) - 0.08 * (hi - min(0, lo)), hi)
        else:
            ax.set_yticks([])
            ax.text(0.5, 0.5, empty_text, transform=ax.transAxes,
                    ha="center", va="center", color="grey")
    handles = [Patch(facecolor=COLOURS[i % len(COLOURS)], alpha=0.45,
                     edgecolor="black", label=v)
               for i, v in enumerate(variants)]
    fig.legend(handles=handles, title="variant (k/n: runs shown / "
               "finished)", loc="lower center", ncol=min(len(variants), 4),
               fontsize=8, title_fontsize=8)
    fig.tight_layout(rect=(0, 0.1, 1, 0.95))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _success(table, path):
    scenarios, robots, variants = _layout(table)
    by = {(g["scenario"], g["robots"], g["variant"]): g for g in table}
    fig, axes = _panels(len(scenarios),
                        "Success rate with its Wilson 95 % interval")
    offs, _ = _offsets(len(variants), 0.5)
    for ax, scen in zip(axes, scenarios):
        xs = robots[scen]
        for vi, var in enumerate(variants):
            colour = COLOURS[vi % len(COLOURS)]
            for xi, n in enumerate(xs):
                g = by.get((scen, n, var))
                if g is None or not g["done"]:
                    continue
                x = xi + offs[vi]
                rate = 100 * g["success_rate"]
                ax.errorbar([x], [rate],
                            yerr=[[max(0.0, rate - 100 * g["success_ci_lo"])],
                                  [max(0.0,
                                       100 * g["success_ci_hi"] - rate)]],
                            fmt="o", color=colour, capsize=4,
                            label=var if xi == 0 else None)
                ax.annotate("%d/%d" % (g["successes"], g["done"]), (x, rate),
                            xytext=(5, 0), textcoords="offset points",
                            fontsize=7, va="center")
        ax.set_xticks(range(len(xs)))
        ax.set_xticklabels([_robot_label(n) for n in xs])
        ax.set_xlim(-0.6, len(xs) - 0.4)
        ax.set_ylim(-5, 105)
        ax.set_xlabel("robots")
        ax.set_ylabel("success rate (%)")
        ax.set_title(scen)
        ax.grid(axis="y", alpha=0.3)
    handles = [plt.Line2D([], [], marker="o", linestyle="",
                          color=COLOURS[i % len(COLOURS)], label=v)
               for i, v in enumerate(variants)]
    fig.legend(handles=handles, title="variant (successes/finished runs)",
               loc="lower center", ncol=min(len(variants), 4), fontsize=8,
               title_fontsize=8)
    fig.tight_layout(rect=(0, 0.1, 1, 0.95))
    fig.savefig(path, dpi=110)
    plt.close(fig)


# How a run ended, bottom to top: summary.group_stats()'s counts.
ENDINGS = (("successes", "Home", "#2ca02c"),
           ("left_never_moved", "never moved", "#7f7f7f"),
           ("left_in_the_open", "left in the open", "#1f77b4"),
           ("left_against_a_wall", "left against a wall", "#ff7f0e"),
           ("left_in_a_corner", "left in a corner", "#d62728"))


def _endings(table, path):
    scenarios, robots, variants = _layout(table)
    by = {(g["scenario"], g["robots"], g["variant"]): g for g in table}
    fig, axes = _panels(len(scenarios), "How the runs ended: Home, or "
                        "where the object was left")
    for ax, scen in zip(axes, scenarios):
        bars = [(n, v) for n in robots[scen] for v in variants
                if (scen, n, v) in by and by[(scen, n, v)]["done"]]
        bottom = [0.0] * len(bars)
        for field, label, colour in ENDINGS:
            shares = [100.0 * by[(scen, n, v)][field] /
                      by[(scen, n, v)]["done"] for n, v in bars]
            ax.bar(range(len(bars)), shares, bottom=bottom, color=colour,
                   label=label, width=0.7)
            bottom = [b + x for b, x in zip(bottom, shares)]
        ax.set_xticks(range(len(bars)))
        ax.set_xticklabels(["%s\n%s" % (_robot_label(n), v)
                            for n, v in bars], fontsize=7)
        for i, (n, v) in enumerate(bars):
            ax.annotate("n=%d" % by[(scen, n, v)]["done"], (i, 100),
                        xytext=(0, 2), textcoords="offset points",
                        ha="center", fontsize=7)
        ax.set_ylim(0, 108)
        ax.set_xlabel("robots / variant")
        ax.set_ylabel("share of finished runs (%)")
        ax.set_title(scen)
    handles = [Patch(facecolor=c, label=label) for _, label, c in ENDINGS]
    fig.legend(handles=handles, loc="lower center", ncol=len(ENDINGS),
               fontsize=8)
    fig.tight_layout(rect=(0, 0.08, 1, 0.95))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def draw_all(root, table):
    """Write DIR/figures/*.png; return [(title, path relative to root)]."""
    d = os.path.join(root, "figures")
    os.makedirs(d, exist_ok=True)
    out = []
    p = os.path.join(d, "time_to_home.png")
    _boxes(table, "times", "Simulated time to Home (successful runs)",
           "time to Home (s)", "no successful run", p)
    out.append(("Time to Home per robot count", os.path.relpath(p, root)))
    p = os.path.join(d, "success_rate.png")
    _success(table, p)
    out.append(("Success rate with Wilson 95 % interval",
                os.path.relpath(p, root)))
    p = os.path.join(d, "guide_phase.png")
    _boxes(table, "phases", "Guide phase: simulated time the last guide "
           "took its place", "guide phase (s)", "no run with guides", p)
    out.append(("Guide-phase time per robot count",
                os.path.relpath(p, root)))
    p = os.path.join(d, "endings.png")
    _endings(table, p)
    out.append(("How the runs ended", os.path.relpath(p, root)))
    return out


# compare's figure: at most this many panels, else one of all pairs.
COMPARE_PANELS = 9


def _time_min(result):
    return result["time_to_home_s"] / 60.0


def _pair_panel(ax, row, name_a, name_b):
    pairs = row["pairs_list"]
    both = [(_time_min(a), _time_min(b)) for a, b in pairs
            if a["success"] and b["success"]]
    only_b = [_time_min(b) for a, b in pairs
              if b["success"] and not a["success"]]
    only_a = [_time_min(a) for a, b in pairs
              if a["success"] and not b["success"]]
    neither = sum(1 for a, b in pairs
                  if not a["success"] and not b["success"])
    times = [t for xy in both for t in xy] + only_a + only_b
    top = max(times) * 1.05 if times else 1.0
    strip = top * 1.08  # where "not Home" is drawn
    ax.plot([0, top], [0, top], color="grey", linewidth=0.8,
            label="same time")
    if both:
        ax.plot([x for x, _ in both], [y for _, y in both], "o",
                color=COLOURS[0], markersize=4, alpha=0.8,
                label="both Home (%d)" % len(both))
    if only_b:
        ax.plot([strip] * len(only_b), only_b, ">", color="#2ca02c",
                markersize=6, label="only %s Home (%d)" % (name_b,
                                                           len(only_b)))
    if only_a:
        ax.plot(only_a, [strip] * len(only_a), "^", color="#d62728",
                markersize=6, label="only %s Home (%d)" % (name_a,
                                                           len(only_a)))
    ax.axvline(top, color="grey", linewidth=0.5, linestyle=":")
    ax.axhline(top, color="grey", linewidth=0.5, linestyle=":")
    ax.set_xlim(0, strip * 1.04)
    ax.set_ylim(0, strip * 1.04)
    ax.set_aspect("equal")
    ax.set_xlabel("%s: time to Home (min); right: not Home" % name_a,
                  fontsize=8)
    ax.set_ylabel("%s: time to Home (min); top: not Home" % name_b,
                  fontsize=8)
    title = "all pairs" if row["scenario"] == "all" else \
        "%s, %s robots" % (row["scenario"], row["robots"])
    ax.set_title("%s: %d pairs, A %d, B %d, p %.3g; neither %d"
                 % (title, row["pairs"], row["a"], row["b"], row["p"],
                    neither), fontsize=8)
    ax.legend(fontsize=7, loc="lower right")
    ax.grid(alpha=0.3)


def compare_figure(rows, label_a, label_b, path):
    """Write compare's figure to path (PNG): one panel per scenario x
    robots (at most COMPARE_PANELS, else one of all pairs), each pair of
    runs a point, A's time to Home across, B's up; below the diagonal B
    was faster. A pair only one side brought Home sits on the far edge of
    the other side's axis."""
    panels = [r for r in rows if r["scenario"] != "all"]
    if len(panels) > COMPARE_PANELS:
        panels = [r for r in rows if r["scenario"] == "all"]
    fig, axes = _panels(len(panels), "B: %s against A: %s, run by run"
                        % (label_b, label_a))
    for ax, row in zip(axes, panels):
        _pair_panel(ax, row, "A", "B")
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def ablation_figure(rows, baseline, title, path):
    """Write ablation's figure to path (PNG): one line per variant, top to
    bottom in campaign order. Left, its success rate over the pairs with
    its Wilson 95 % interval, against the baseline's rate over the same
    pairs (a grey tick on each line); right, the median of its time to
    Home less the baseline's over the pairs both brought Home, with that
    median's 95 % interval (none below 6 pairs). Left, a variant whose
    split of won and lost pairs has p < 0.05 is drawn red (worse) or
    green (better); right, one whose interval leaves out 0 is red
    (slower) or green (sooner)."""
    rows = [r for r in rows if r["pairs"]]
    height = 1.6 + 0.35 * len(rows)
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, height),
                                      sharey=True)
    fig.suptitle(title, fontsize=9)
    ys = list(range(len(rows)))[::-1]
    for y, r in zip(ys, rows):
        colour = COLOURS[0]
        if r["p"] < 0.05:
            colour = "#2ca02c" if r["b_only"] > r["a_only"] else "#d62728"
        rate = 100.0 * r["b"] / r["pairs"]
        lo, hi = (100.0 * v for v in r["b_ci"])
        left.plot([lo, hi], [y, y], color=colour, linewidth=2)
        left.plot([rate], [y], "o", color=colour, markersize=5)
        left.plot([100.0 * r["a"] / r["pairs"]], [y], "|", color="grey",
                  markersize=12, markeredgewidth=2)
        left.text(104, y, "%d/%d, won %d, lost %d, p %.2g"
                  % (r["b"], r["pairs"], r["b_only"], r["a_only"], r["p"]),
                  va="center", fontsize=7)
        d = r["diff_median_s"]
        if d == d:
            dlo, dhi = r["diff_ci_s"]
            colour = COLOURS[0]
            if dlo == dlo:
                if dlo > 0 or dhi < 0:
                    colour = "#d62728" if dlo > 0 else "#2ca02c"
                right.plot([dlo / 60.0, dhi / 60.0], [y, y], color=colour,
                           linewidth=2)
            right.plot([d / 60.0], [y], "o", color=colour, markersize=5)
    left.set_yticks(ys)
    left.set_yticklabels([r["variant"] for r in rows], fontsize=8)
    left.set_xlim(0, 160)
    left.set_xticks([0, 20, 40, 60, 80, 100])
    left.set_xlabel("reached Home (%%), 95 %% interval;\ngrey: %s on the "
                    "same seeds" % baseline, fontsize=8)
    left.grid(axis="x", alpha=0.3)
    right.axvline(0.0, color="grey", linewidth=0.8)
    right.margins(x=0.08)
    right.set_xlabel("time to Home less %s's (min): median over the pairs "
                     "both brought Home,\n95 %% interval" % baseline,
                     fontsize=8)
    right.grid(axis="x", alpha=0.3)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def pushes_figure(rows, title, path):
    """Write pushes' figure to path (PNG): one horizontal bar per row of
    its table, top to bottom in its order, split into the reasons' shares
    of the robot-time spent pushing (OBP's premise first, in green)."""
    from .pushes import REASONS
    rows = [r for r in rows if r["push_min_per_run"]]
    colours = ["#2ca02c", "#1f77b4", "#7f7f7f", "#ff7f0e", "#d62728"]
    fig, ax = plt.subplots(figsize=(9, 1.6 + 0.3 * len(rows)))
    fig.suptitle(title, fontsize=9)
    ys = list(range(len(rows)))[::-1]
    for y, r in zip(ys, rows):
        left = 0.0
        for k, colour in zip(REASONS, colours):
            w = 100.0 * r["shares"][k]
            ax.barh(y, w, left=left, color=colour, height=0.7)
            left += w
    ax.set_yticks(ys)
    ax.set_yticklabels(["%s, %s robots, %s, %s (%d)" % (
        r["scenario"], r["robots"], r["variant"], r["outcome"], r["runs"])
        for r in rows], fontsize=7)
    ax.set_xlim(0, 100)
    ax.set_xlabel("share of the robot-time spent pushing (%)", fontsize=8)
    ax.legend(handles=[Patch(color=c, label=k)
                       for k, c in zip(REASONS, colours)], fontsize=7,
              loc="lower center", bbox_to_anchor=(0.5, 1.0),
              ncol=len(REASONS), frameon=False)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)


def states_figure(rows, title, path):
    """Write states' figure to path (PNG): per row of its tables, top to
    bottom in their order, one bar of the robot-time's shares by state
    (the table's columns, then other) and, beside it, one bar of the time
    from the object's first move by how many robots pushed at once, with
    the share the object moved marked on it."""
    from .states import AT_ONCE, columns
    rows = [r for r in rows if r["states"]]
    cols = columns(rows)
    colours = plt.get_cmap("tab20").colors
    at_once_colours = ["#bbbbbb", "#ff7f0e", "#2ca02c", "#1a5e1a"]
    fig, (left, right) = plt.subplots(
        1, 2, figsize=(13, 1.8 + 0.3 * len(rows)), sharey=True,
        gridspec_kw={"width_ratios": [3, 2]})
    fig.suptitle(title, fontsize=9)
    ys = list(range(len(rows)))[::-1]
    for y, r in zip(ys, rows):
        x = 0.0
        shares = [r["states"].get(k, 0.0) for k in cols]
        shares.append(1.0 - sum(shares))
        for i, w in enumerate(shares):
            left.barh(y, 100.0 * w, left=x, height=0.7,
                      color="#eeeeee" if i == len(cols)
                      else colours[i % len(colours)])
            x += 100.0 * w
        if r["at_once"]:
            x = 0.0
            for w, c in zip(r["at_once"], at_once_colours):
                right.barh(y, 100.0 * w, left=x, color=c, height=0.7)
                x += 100.0 * w
            right.plot([100.0 * r["moving"]], [y], marker="|", color="k",
                       markersize=12, mew=2)
    left.set_yticks(ys)
    left.set_yticklabels(["%s, %s robots, %s, %s (%d)" % (
        r["scenario"], r["robots"], r["variant"], r["outcome"], r["runs"])
        for r in rows], fontsize=7)
    for ax in (left, right):
        ax.set_xlim(0, 100)
    left.set_xlabel("share of the robots' time by state (%)", fontsize=8)
    right.set_xlabel("from the object's first move: share of the time with "
                     "so many robots pushing (%);\n| the share the object "
                     "moved", fontsize=8)
    left.legend(handles=[Patch(color=colours[i % len(colours)], label=k)
                         for i, k in enumerate(cols)] +
                [Patch(color="#eeeeee", label="other")], fontsize=6,
                loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=4,
                frameon=False)
    right.legend(handles=[Patch(color=c, label=k) for k, c in
                          zip(AT_ONCE, at_once_colours)], fontsize=7,
                 loc="lower center", bbox_to_anchor=(0.5, 1.0),
                 ncol=len(AT_ONCE), frameon=False)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
