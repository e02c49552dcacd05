"""sil_campaign compare: two campaigns (or two variants of one), run by
run on the same scenarios, robot counts and seeds."""

import re

from . import runs as runs_mod
from . import stats
from .timefmt import clock

# sil_mapgen names a map <family>-s<seed> (docs/mapgen.md).
MAP_SEED_RE = re.compile(r"-s\d+$")


class CompareError(ValueError):
    pass


def _variant(root, runs, wanted, side):
    names = sorted({r["variant"] for r in runs})
    if wanted is None:
        if len(names) == 1:
            return names[0]
        raise CompareError("%s holds the variants %s: name one with "
                           "--variant-%s" % (root, ", ".join(names), side))
    if wanted not in names:
        raise CompareError("%s has no variant '%s' (it holds %s)"
                           % (root, wanted, ", ".join(names)))
    return wanted


def done_runs(root, variant, side):
    """{(scenario, robots, seed): result} of the variant's finished runs,
    and the variant's name."""
    doc = runs_mod.load_folder(root)
    variant = _variant(root, doc["runs"], variant, side)
    out = {}
    for run in doc["runs"]:
        if run["variant"] != variant:
            continue
        state, result = runs_mod.state_of(root, run)
        if state == "done":
            out[(run["label"], run["robots"], run["seed"])] = result
    return out, variant


def pair_stats(name, robots, pairs):
    """The statistics of a list of (result_a, result_b) pairs, as a row
    of compare's table named name (a scenario) and robots."""
    a_ok = [a for a, _ in pairs if a["success"]]
    b_ok = [b for _, b in pairs if b["success"]]
    wins = sum(1 for a, b in pairs if b["success"] and not a["success"])
    losses = sum(1 for a, b in pairs if a["success"] and not b["success"])
    both = [b["time_to_home_s"] - a["time_to_home_s"] for a, b in pairs
            if a["success"] and b["success"]]
    return {"scenario": name, "robots": robots, "pairs": len(pairs),
            "a": len(a_ok), "b": len(b_ok), "b_only": wins,
            "a_only": losses, "p": stats.sign_test_p(wins, losses),
            "a_median_s": stats.median([a["time_to_home_s"] for a in a_ok]),
            "b_median_s": stats.median([b["time_to_home_s"] for b in b_ok]),
            "both": len(both), "diff_median_s": stats.median(both),
            "diff_ci_s": stats.median_ci(both),
            "pairs_list": pairs}


def side_runs(roots, variant, side):
    """done_runs() of several folders of one side (seeds run in batches),
    joined; the variant is named in the first folder's terms, and a run
    (scenario, robots, seed) finished in two folders is an error."""
    out, name = done_runs(roots[0], variant, side)
    where = dict.fromkeys(out, roots[0])
    for root in roots[1:]:
        more, _ = done_runs(root, name, side)
        for k, result in more.items():
            if k in out:
                raise CompareError(
                    "%s with %s robots, seed %s, is in both %s and %s: "
                    "a side's folders must hold different runs"
                    % (k[0], k[1], k[2], where[k], root))
            out[k] = result
            where[k] = root
    return out, name


def compare(root_a, root_b, variant_a=None, variant_b=None, families=False,
            more_a=(), more_b=()):
    """Rows per (scenario, robots) in A's order (with families, per map
    family: scenario names less a trailing -s<seed>), then one of all
    pairs when there is more than one row, and the variants' names.
    more_a and more_b are further folders of each side (the same
    variant). Raises CompareError when nothing pairs."""
    a, name_a = side_runs([root_a] + list(more_a), variant_a, "a")
    b, name_b = side_runs([root_b] + list(more_b), variant_b, "b")
    keys = [k for k in a if k in b]
    if not keys:
        raise CompareError("no run of %s (%s) has a finished run of the "
                           "same scenario, robots and seed in %s (%s)"
                           % (root_a, name_a, root_b, name_b))
    groups = {}
    for k in keys:
        name = MAP_SEED_RE.sub("", k[0]) if families else k[0]
        groups.setdefault((name, k[1]), []).append((a[k], b[k]))
    rows = [pair_stats(s, r, p) for (s, r), p in groups.items()]
    if len(rows) > 1:
        rows.append(pair_stats("all", "", [(a[k], b[k]) for k in keys]))
    return rows, name_a, name_b


def fault_rows(rows):
    """The pairs of all rows, split by whether a fault struck a standing
    guide in A's run (a dead guide stays orange where it stopped: the
    fault that costs the most, docs/experiments.md): a row for each
    split that has pairs, none when no pair had faults."""
    split = {True: [], False: []}
    for a, b in rows[-1]["pairs_list"]:
        struck = runs_mod.faults_on_guides(a)
        if a.get("faults") and struck is not None:
            split[struck > 0].append((a, b))
    return [pair_stats(label, "", split[flag])
            for flag, label in ((True, "a guide struck in A's run"),
                                (False, "no guide struck in A's run"))
            if split[flag]]


def markdown(rows, root_a, name_a, root_b, name_b):
    lines = [
        "# %s (%s) against %s (%s)" % (root_b, name_b, root_a, name_a), "",
        "Runs paired by scenario, robots and seed (finished in both). "
        "Successes of A and of B; the pairs only B brought Home and only A "
        "did; p: the two-sided exact sign test (McNemar) on those pairs, "
        "the chance of a split at least this uneven if A and B were alike; "
        "median times to Home (m:ss) over each side's successes, and the "
        "median of B's time less A's over the pairs both brought Home, "
        "with how many there were and, from 6 pairs, that median's "
        "distribution-free 95 % interval.", "",
    ] + _table(rows)
    faults = fault_rows(rows)
    if faults:
        lines += ["", "## Runs with faults", "",
                  "The same pairs, split by whether a fault struck a robot "
                  "standing as a guide in A's run (result.json's "
                  "`faults[].guide`; B's run of a seed has the same "
                  "faults, but its robots may have been doing other "
                  "things).", ""] + _table(faults, "runs")
    return "\n".join(lines) + "\n"


def _table(rows, first="scenario"):
    lines = [
        "| %s | robots | pairs | A | B | only B | only A | p | "
        "median A | median B | B − A (pairs) |" % first,
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(
            "| %s | %s | %d | %d | %d | %d | %d | %.3g | %s | %s | %s |"
            % ("**all**" if r["scenario"] == "all" else r["scenario"],
               r["robots"], r["pairs"], r["a"], r["b"], r["b_only"],
               r["a_only"], r["p"], clock(r["a_median_s"]),
               clock(r["b_median_s"]), diff_cell(r)))
    return lines


def diff_cell(row):
    """A pair_stats() row's paired time difference as a table cell: the
    median, then how many pairs and, from 6, its 95 % interval:
    `8:18 (13; −15:31 to 18:41)`."""
    lo, hi = row["diff_ci_s"]
    ci = "" if lo != lo else "; %s to %s" % (clock(lo), clock(hi))
    return "%s (%d%s)" % (clock(row["diff_median_s"]), row["both"], ci)
