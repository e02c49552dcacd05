"""sil_campaign ablation: every variant of a campaign against one of them
(the baseline, "default" unless named), run by run on the same scenarios,
robot counts and seeds: the ablation table of docs/experiments.md."""

from . import compare
from . import runs as runs_mod
from . import stats
from .timefmt import clock


class AblationError(ValueError):
    pass


def _variants_of(root):
    """{variant: {(scenario, robots, seed): result}} of root's finished
    runs, and the variants in the campaign file's order."""
    doc = runs_mod.load_folder(root)
    order, out = [], {}
    for run in doc["runs"]:
        name = run["variant"]
        if name not in out:
            order.append(name)
            out[name] = {}
        state, result = runs_mod.state_of(root, run)
        if state == "done":
            out[name][(run["label"], run["robots"], run["seed"])] = result
    return out, order


def gather(roots):
    """The finished runs of every variant of the folders roots, joined
    (a variant may be split over folders, seeds run in batches), and the
    variants in order of first appearance. Raises AblationError when one
    run (variant, scenario, robots, seed) is finished in two folders."""
    runs, order, where = {}, [], {}
    for root in roots:
        more, names = _variants_of(root)
        for name in names:
            if name not in runs:
                order.append(name)
                runs[name] = {}
            for key, result in more[name].items():
                if key in runs[name]:
                    raise AblationError(
                        "variant %s of %s with %s robots, seed %s, is in "
                        "both %s and %s: the folders must hold different "
                        "runs" % (name, key[0], key[1], key[2],
                                  where[(name, key)], root))
                runs[name][key] = result
                where[(name, key)] = root
    return runs, order


def ablation(roots, baseline="default"):
    """One row per variant other than the baseline, in campaign order:
    compare's statistics of its runs paired with the baseline's (the
    baseline as A, the variant as B), with both sides' Wilson 95 %
    intervals over the pairs. A variant none of whose runs has a
    finished baseline run of the same seed gets a row of 0 pairs.
    Raises AblationError when the baseline is missing, there is no other
    variant, or no variant has a pair at all."""
    runs, order = gather(roots)
    if baseline not in runs:
        raise AblationError("%s holds no variant '%s' (it holds %s): name "
                            "the baseline with --baseline"
                            % (" + ".join(roots), baseline,
                               ", ".join(order)))
    others = [v for v in order if v != baseline]
    if not others:
        raise AblationError("%s holds only the variant '%s': nothing to "
                            "set against it" % (" + ".join(roots),
                                                baseline))
    base = runs[baseline]
    rows = []
    for name in others:
        keys = [k for k in runs[name] if k in base]
        row = compare.pair_stats(name, "", [(base[k], runs[name][k])
                                            for k in keys])
        row["variant"] = name
        row["a_ci"] = stats.wilson(row["a"], row["pairs"])
        row["b_ci"] = stats.wilson(row["b"], row["pairs"])
        rows.append(row)
    if all(r["pairs"] == 0 for r in rows):
        raise AblationError("no run of %s has a finished run of the same "
                            "scenario, robots and seed in its baseline "
                            "'%s'" % (" + ".join(roots), baseline))
    return rows


def _rate(k, n, ci):
    if n == 0:
        return "–"
    return "%d/%d, %.0f %% (%.0f–%.0f %%)" % (k, n, 100.0 * k / n,
                                             100.0 * ci[0], 100.0 * ci[1])


def markdown(rows, roots, baseline):
    lines = [
        "# Ablation: %s against %s" % (" + ".join(roots), baseline), "",
        "Each variant's runs paired with %s's by scenario, robots and "
        "seed (finished in both). Successes of each over those pairs, with "
        "Wilson 95 %% intervals; won and lost: the pairs only the variant "
        "brought Home and only %s did; p: the two-sided exact sign test "
        "on those; median times to Home (m:ss) over each side's "
        "successes, and the median of the variant's time less %s's over "
        "the pairs both brought Home, with how many there were and, from "
        "6 pairs, its distribution-free 95 %% interval."
        % (baseline, baseline, baseline), "",
        "| variant | pairs | %s | variant | won | lost | p | median %s | "
        "median variant | variant − %s (pairs) |"
        % (baseline, baseline, baseline),
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(
            "| %s | %d | %s | %s | %d | %d | %.3g | %s | %s | %s |"
            % (r["variant"], r["pairs"], _rate(r["a"], r["pairs"],
                                               r["a_ci"]),
               _rate(r["b"], r["pairs"], r["b_ci"]), r["b_only"],
               r["a_only"], r["p"], clock(r["a_median_s"]),
               clock(r["b_median_s"]), compare.diff_cell(r)))
    return "\n".join(lines) + "\n"
