"""sil_campaign summary: runs.csv, summary.csv, summary.md and the
figures of a campaign folder."""

import csv
import json
import math
import os

from . import outcome
from . import runs as runs_mod
from . import stats
from .timefmt import clock

RUN_COLUMNS = ["run", "scenario", "scenario_path", "robots", "variant",
               "seed", "until", "state", "exit_code", "log", "success",
               "time_to_home_s", "sim_time_s", "guide_phase_s", "guides",
               "guide_positions", "interrupted", "time_limit_s",
               "physics_step_s", "wall_time_s", "real_time_factor", "robots_final",
               "firmware_preset", "object_moved_m", "object_first_moved_s",
               "object_end_x", "object_end_y", "object_gap_m",
               "object_end", "faults", "faults_on_guides"]
GROUP_COLUMNS = ["scenario", "robots", "variant", "runs", "done", "failed",
                 "missing", "successes", "success_rate", "success_ci_lo",
                 "success_ci_hi", "time_median_s", "time_median_ci_lo_s",
                 "time_median_ci_hi_s", "time_q1_s",
                 "time_q3_s", "time_best_s", "guide_phase_median_s",
                 "guides_median", "left_never_moved", "left_in_the_open",
                 "left_against_a_wall", "left_in_a_corner",
                 "runs_with_faults", "runs_guide_struck",
                 "successes_guide_struck", "runs_no_guide_struck",
                 "successes_no_guide_struck"]


def _cell(v):
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return "" if math.isnan(v) else repr(v)
    if isinstance(v, (list, dict)):
        return json.dumps(v, separators=(",", ":"))
    return str(v)


def collect(root):
    """One row (dict) per planned run, with its state and result."""
    doc = runs_mod.load_folder(root)
    rows = []
    scenarios = {}
    for run in doc["runs"]:
        state, result = runs_mod.state_of(root, run)
        status = runs_mod.read_status(root, run) or {}
        row = {"run": run["id"], "scenario": run["label"],
               "scenario_path": run["scenario"], "robots": run["robots"],
               "variant": run["variant"], "seed": run["seed"],
               "until": run["until"], "state": state,
               "exit_code": status.get("exit_code") if state != "done"
               else None,
               "log": status.get("log") if state in ("failed",
                                                    "interrupted") else None,
               "firmware_preset": run["firmware_preset"],
               "planned_robots": run["robots"]}
        if result is not None:
            row.update({
                "robots": result["robots"],
                "success": result["success"],
                "time_to_home_s": result["time_to_home_s"],
                "sim_time_s": result["sim_time_s"],
                "guide_phase_s": result["guide_phase_s"],
                "guides": result["guides"]["count"],
                "guide_positions": result["guides"]["positions"],
                "interrupted": result["interrupted"],
                "time_limit_s": result["time_limit_s"],
                # Not in the result.json of sil_run before 2026-12-22.
                "physics_step_s": result.get("physics_step_s"),
                "wall_time_s": result["wall_time_s"],
                "real_time_factor": result["real_time_factor"],
                "robots_final": result["robots_final"]})
            row.update(_faults_of(result))
            row.update(outcome.of_run(
                os.path.join(runs_mod.run_dir(root, run), "object.csv"),
                outcome.load_scenario(run["scenario"], scenarios),
                result["success"]))
        for name, value in run["firmware"].items():
            row["fw." + name] = value
        rows.append(row)
    return doc, rows


def _faults_of(result):
    """How many faults the run had, and how many struck a standing guide
    (None: its result.json does not say)."""
    return {"faults": len(result.get("faults") or []),
            "faults_on_guides": runs_mod.faults_on_guides(result)}


def group_key(row):
    return (row["scenario"], row["planned_robots"], row["variant"])


def groups(rows):
    """Rows by (scenario, robots, variant), in campaign order. Robots is
    the planned count (the scenario's own when the campaign gives none)."""
    out = {}
    for row in rows:
        out.setdefault(group_key(row), []).append(row)
    return out


def group_stats(key, members):
    done = [r for r in members if r["state"] == "done"]
    ok = [r for r in done if r["success"]]
    times = [r["time_to_home_s"] for r in ok]
    phases = [r["guide_phase_s"] for r in done
              if r["guide_phase_s"] is not None]
    q1, med, q3 = stats.quartiles(times)
    med_lo, med_hi = stats.median_ci(times)
    lo, hi = stats.wilson(len(ok), len(done))
    left = [r.get("object_end") for r in done if not r["success"]]
    struck = [r for r in done if r.get("faults_on_guides")]
    spared = [r for r in done if r.get("faults") and
              r.get("faults_on_guides") == 0]
    return {
        "scenario": key[0], "robots": key[1], "variant": key[2],
        "runs": len(members), "done": len(done),
        "failed": sum(1 for r in members if r["state"] == "failed"),
        "missing": sum(1 for r in members
                       if r["state"] not in ("done", "failed")),
        "successes": len(ok),
        "success_rate": len(ok) / len(done) if done else float("nan"),
        "success_ci_lo": lo, "success_ci_hi": hi,
        "time_median_s": med, "time_median_ci_lo_s": med_lo,
        "time_median_ci_hi_s": med_hi, "time_q1_s": q1, "time_q3_s": q3,
        "time_best_s": min(times) if times else float("nan"),
        "guide_phase_median_s": stats.median(phases),
        "guides_median": stats.median([r["guides"] for r in done]),
        "left_never_moved": left.count("never moved"),
        "left_in_the_open": left.count("in the open"),
        "left_against_a_wall": left.count("against a wall"),
        "left_in_a_corner": left.count("in a corner"),
        "runs_with_faults": sum(1 for r in done if r.get("faults")),
        "runs_guide_struck": len(struck),
        "successes_guide_struck": sum(1 for r in struck if r["success"]),
        "runs_no_guide_struck": len(spared),
        "successes_no_guide_struck": sum(1 for r in spared
                                         if r["success"]),
        "times": times, "phases": phases}


def _write_csv(path, columns, rows):
    tmp = path + ".tmp.%d" % os.getpid()
    with open(tmp, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(columns)
        for row in rows:
            w.writerow([_cell(row.get(c)) for c in columns])
    os.replace(tmp, path)


def _num(v, fmt="%.1f"):
    return "–" if v is None or (isinstance(v, float) and math.isnan(v)) \
        else fmt % v


def _span(lo, hi):
    return "–" if lo is None or math.isnan(lo) else "%s–%s" % (clock(lo),
                                                              clock(hi))


def markdown(doc, table, rows, figures):
    out = ["# Campaign summary", "",
           "Campaign file: `%s`; %d runs planned." % (
               doc.get("campaign_file", "?"), len(rows)), "",
           "Success rate over the runs that finished (time limit or Home), "
           "with its Wilson 95 % interval; times to Home over the "
           "successful runs (median with its distribution-free 95 % "
           "interval, none below 6 runs; quartiles Q1–Q3; best); guide "
           "phase "
           "(simulated time the last guide took its place) over the runs "
           "with guides.", "",
           "| scenario | robots | variant | runs | successes | success "
           "rate (95 % CI) | median time to Home | median's 95 % CI "
           "| Q1–Q3 | best | median guide phase | median guides |",
           "|---|---:|---|---:|---:|---|---:|---|---|---:|---:|---:|"]
    for g in table:
        rate = "–" if not g["done"] else "%.0f %% (%.0f–%.0f %%)" % (
            100 * g["success_rate"], 100 * g["success_ci_lo"],
            100 * g["success_ci_hi"])
        runs_cell = "%d" % g["done"]
        if g["done"] != g["runs"]:
            runs_cell = "%d of %d" % (g["done"], g["runs"])
        out.append("| %s | %s | %s | %s | %d | %s | %s | %s | %s | %s | %s "
                   "| %s |"
                   % (g["scenario"], "default" if g["robots"] is None
                      else g["robots"], g["variant"], runs_cell,
                      g["successes"], rate, clock(g["time_median_s"]),
                      _span(g["time_median_ci_lo_s"],
                            g["time_median_ci_hi_s"]),
                      _span(g["time_q1_s"], g["time_q3_s"]),
                      clock(g["time_best_s"]),
                      clock(g["guide_phase_median_s"]),
                      _num(g["guides_median"], "%g")))
    failed = [r for r in rows if r["state"] == "failed"]
    missing = [r for r in rows if r["state"] not in ("done", "failed")]
    if failed:
        out += ["", "## Failed runs (not counted as \"no success\")", ""]
        for r in failed:
            out.append("- `%s`: %s, log `%s`"
                       % (r["run"], "exit status %s" % r["exit_code"]
                          if r["exit_code"] is not None
                          else "sil_run did not start", r["log"]))
    unsuccessful = [r for r in rows
                    if r["state"] == "done" and not r["success"]]
    if unsuccessful:
        out += ["", "## Where the object was left", "",
                "In the runs that did not reach Home: never moved (never "
                "pushed %g m from its start), or its rim left within "
                "%g m of one wall or block, of two at an angle (a corner), "
                "or of none." % (outcome.MOVED_M, outcome.TOUCH_M), "",
                "| scenario | robots | variant | not Home | never moved | "
                "in the open | against a wall | in a corner |",
                "|---|---:|---|---:|---:|---:|---:|---:|"]
        for g in table:
            lost = g["done"] - g["successes"]
            if lost:
                out.append("| %s | %s | %s | %d | %d | %d | %d | %d |" % (
                    g["scenario"], "default" if g["robots"] is None
                    else g["robots"], g["variant"], lost,
                    g["left_never_moved"], g["left_in_the_open"],
                    g["left_against_a_wall"], g["left_in_a_corner"]))
        out += ["", "## Runs that did not reach Home", "",
                "Each links its replay: open it in a browser to watch the "
                "run (docs/replay.md).", ""]
        for r in unsuccessful:
            where = ""
            if r.get("object_end"):
                where = "; the object pushed %.1f m, left %s at " \
                        "(%.2f, %.2f)" % (r["object_moved_m"],
                                          r["object_end"],
                                          r["object_end_x"],
                                          r["object_end_y"])
            out.append("- [`%s`](runs/%s/replay.html): stopped at %s s%s"
                       % (r["run"], r["run"], _num(r["sim_time_s"]),
                          where))
    out += _faults_section(table)
    if rows:
        out += ["", "Every run's replay is `runs/<run>/replay.html`."]
    if missing:
        out += ["", "%d runs are not done yet (missing or interrupted): "
                "`sil_campaign run` again resumes them." % len(missing)]
    if figures:
        out += ["", "## Figures", ""]
        for title, rel in figures:
            out.append("![%s](%s)" % (title, rel))
            out.append("")
    return "\n".join(out).rstrip() + "\n"


def _share(k, n):
    """k of n, the rate and its Wilson 95 % interval."""
    if not n:
        return "–"
    lo, hi = stats.wilson(k, n)
    return "%d of %d, %.0f %% (%.0f–%.0f %%)" % (k, n, 100.0 * k / n,
                                                 100 * lo, 100 * hi)


def _faults_section(table):
    """Runs with faults, split by whether one struck a standing guide: a
    dead guide stays orange where it stopped, so it is the fault most
    likely to cost a run (docs/experiments.md, robots that die)."""
    with_faults = [g for g in table if g["runs_with_faults"]]
    if not with_faults:
        return []
    out = ["", "## Runs with faults", "",
           "Split by whether a fault struck a robot standing as a guide "
           "(result.json's `faults[].guide`, as the fault began); each "
           "share with its Wilson 95 % interval.", "",
           "| scenario | robots | variant | runs with faults | a guide "
           "struck: reached Home | no guide struck: reached Home |",
           "|---|---:|---|---:|---|---|"]
    unknown = 0
    for g in with_faults:
        unknown += g["runs_with_faults"] - g["runs_guide_struck"] - \
            g["runs_no_guide_struck"]
        out.append("| %s | %s | %s | %d | %s | %s |" % (
            g["scenario"], "default" if g["robots"] is None
            else g["robots"], g["variant"], g["runs_with_faults"],
            _share(g["successes_guide_struck"], g["runs_guide_struck"]),
            _share(g["successes_no_guide_struck"],
                   g["runs_no_guide_struck"])))
    if unknown:
        out += ["", "%d runs with faults are in neither column: their "
                "result.json, from a sil_run older than 2026-12-22, does "
                "not say what the robots struck were doing." % unknown]
    return out


def summarize(root, with_figures=True):
    """Write the CSVs, the Markdown and the figures; return the group
    table (list of dicts)."""
    doc, rows = collect(root)
    fw_columns = []
    for row in rows:
        for k in row:
            if k.startswith("fw.") and k not in fw_columns:
                fw_columns.append(k)
    _write_csv(os.path.join(root, "runs.csv"), RUN_COLUMNS + fw_columns,
               rows)
    table = [group_stats(k, m) for k, m in groups(rows).items()]
    _write_csv(os.path.join(root, "summary.csv"), GROUP_COLUMNS, table)
    figures = []
    if with_figures:
        from . import figures as fig_mod
        figures = fig_mod.draw_all(root, table)
    text = markdown(doc, table, rows, figures)
    tmp = os.path.join(root, "summary.md.tmp.%d" % os.getpid())
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, os.path.join(root, "summary.md"))
    return table
