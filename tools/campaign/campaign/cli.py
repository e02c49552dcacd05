"""sil_campaign's verbs: run, summary, compare, ablation, pushes, states,
status (docs/campaigns.md)."""

import argparse
import os
import shutil
import sys

from . import ablation, compare, figures, local, pushes, runs as runs_mod, \
    slurm, spec, states, summary

EXIT_OK, EXIT_FAILED_RUNS, EXIT_USAGE, EXIT_INTERRUPTED = 0, 1, 2, 130


def find_sil_run(given):
    """--sil-run, $SIL_RUN, ./sil_run beside the sil_campaign typed,
    the build folder of this source tree, or sil_run on PATH."""
    if given:
        return given
    if os.environ.get("SIL_RUN"):
        return os.environ["SIL_RUN"]
    here = os.path.dirname(os.path.abspath(sys.argv[0]))
    source = os.path.dirname(os.path.realpath(sys.argv[0]))
    for candidate in (os.path.join(here, "sil_run"),
                      os.path.join(source, "..", "..", "build", "sil", "run",
                                   "sil_run")):
        if os.access(candidate, os.X_OK):
            return os.path.normpath(candidate)
    return shutil.which("sil_run") or "sil_run"


def _positive(text):
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError("'%s' is not a whole number" % text)
    if v < 1:
        raise argparse.ArgumentTypeError("needs at least 1, not %d" % v)
    return v


def _seconds(text):
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError("'%s' is not a number of seconds"
                                         % text)
    if not v > 0.0 or v != v or v == float("inf"):
        raise argparse.ArgumentTypeError("needs a time above 0 s, not %s"
                                         % text)
    return v


def _trajectory_args(p, until_help):
    """The arguments of the verbs that read runs' trajectories (pushes,
    states): the folder, which rows and runs, and how much of each run."""
    p.add_argument("dir", metavar="DIR")
    p.add_argument("--families", action="store_true",
                   help="one row per map family: scenario names less a "
                   "trailing -s<seed>, as sil_mapgen names its maps")
    p.add_argument("--variant", metavar="NAME", action="append",
                   dest="variants", help="only this variant's runs "
                   "(repeatable; default: all)")
    p.add_argument("--until", type=_seconds, metavar="S", help=until_help)


def _slurm_time(text):
    if not slurm.TIME_RE.match(text):
        raise argparse.ArgumentTypeError(
            "'%s' is not a Slurm time (HH:MM:SS, MM:SS, MM or D-HH:MM:SS)"
            % text)
    return text


def parser():
    p = argparse.ArgumentParser(
        prog="sil_campaign",
        description="Many sil_run runs as one campaign: the product of a "
        "campaign file's scenarios, robot counts, seeds and variants, run "
        "locally or as a Slurm job array, resumable, with statistics and "
        "figures. See docs/campaigns.md.",
        epilog="exit status: 0 all well, 1 some runs failed (their logs "
        "are named), 2 bad usage or a bad campaign file, 130 interrupted "
        "(rerun the same command to resume).")
    sub = p.add_subparsers(dest="verb", metavar="VERB")
    sub.required = True
    r = sub.add_parser(
        "run", help="run (or submit) every run not yet done",
        description="Run every run of CAMPAIGN.yaml that DIR does not hold "
        "complete yet, each into DIR/runs/<run>/. A rerun skips complete "
        "runs (a whole result.json of the same scenario, parameters and "
        "seed) and redoes the rest.")
    r.add_argument("campaign", metavar="CAMPAIGN.yaml")
    r.add_argument("--out", required=True, metavar="DIR",
                   help="the campaign folder (made if missing; one made "
                   "from another campaign is refused)")
    r.add_argument("-j", "--jobs", type=_positive, default=None, metavar="N",
                   help="runs at once (default: the number of cores, %d)"
                   % local.default_jobs())
    r.add_argument("--sil-run", metavar="PATH",
                   help="the sil_run to use (default: $SIL_RUN, ./sil_run "
                   "beside sil_campaign, or the build folder's)")
    r.add_argument("--no-serve", action="store_true",
                   help="start sil_run afresh for every run, instead of "
                   "forking each from a sil_run --serve that loaded "
                   "OSMesa once (the default when sil_run has it; the "
                   "results are the same, bit for bit)")
    r.add_argument("--slurm", action="store_true",
                   help="submit the missing runs as one Slurm job array "
                   "(sbatch --array) and print its job id instead of "
                   "running them here")
    r.add_argument("--partition", metavar="P", help="with --slurm: the "
                   "partition (sbatch --partition)")
    r.add_argument("--time", type=_slurm_time, metavar="HH:MM:SS",
                   help="with --slurm: each task's time limit (sbatch "
                   "--time); a task cut short is redone on resume")
    r.add_argument("--sbatch-arg", action="append", default=[],
                   metavar="ARG", help="with --slurm: one more sbatch "
                   "argument, e.g. --sbatch-arg=--account=lab (repeatable)")
    r.add_argument("--runs-per-task", type=_positive, default=1,
                   metavar="K", help="with --slurm: runs per array task, "
                   "one after another (default 1; raised so that no array "
                   "has more than %d tasks)" % slurm.MAX_TASKS)
    s = sub.add_parser(
        "summary", help="write runs.csv, summary.csv, summary.md, figures",
        description="Write DIR/runs.csv (one row per run), DIR/summary.csv "
        "and DIR/summary.md (per scenario x robots x variant: success rate "
        "with its Wilson 95 % interval, median time to Home with its 95 % "
        "interval, quartiles and best time "
        "to Home, median guide phase and guides) and DIR/figures/*.png.")
    s.add_argument("dir", metavar="DIR")
    s.add_argument("--no-figures", action="store_true",
                   help="only the CSV and Markdown files")
    c = sub.add_parser(
        "compare", help="two campaigns (or variants) run by run",
        description="Pair the finished runs of DIR_A and DIR_B by "
        "scenario, robot count and seed, and print (as Markdown) per "
        "scenario x robots and for all pairs: both sides' successes, the "
        "pairs only one side brought Home, the exact sign test's p-value "
        "on those, both sides' median times and the median of the paired "
        "time differences (with its 95 % interval). DIR_A and DIR_B may "
        "be one folder with "
        "--variant-a and --variant-b naming two of its variants.")
    c.add_argument("dir_a", metavar="DIR_A",
                   help="the campaign folder of the baseline (A)")
    c.add_argument("dir_b", metavar="DIR_B",
                   help="the campaign folder of the change (B)")
    c.add_argument("--variant-a", metavar="NAME", help="DIR_A's variant "
                   "(needed when it holds more than one)")
    c.add_argument("--variant-b", metavar="NAME", help="DIR_B's variant "
                   "(likewise)")
    c.add_argument("--with-a", metavar="DIR", action="append", default=[],
                   help="more finished runs of A in another folder (its "
                   "seeds run apart); repeatable")
    c.add_argument("--with-b", metavar="DIR", action="append", default=[],
                   help="likewise for B")
    c.add_argument("--families", action="store_true",
                   help="one row per map family and robot count: "
                   "scenario names less a trailing -s<seed>, as "
                   "sil_mapgen names its maps")
    c.add_argument("--out", metavar="FILE", help="also write the table "
                   "to FILE")
    c.add_argument("--figure", metavar="FILE.png", help="also draw each "
                   "pair of runs as a point, A's time to Home against "
                   "B's, one panel per scenario x robots (docs/campaigns.md)")
    ab = sub.add_parser(
        "ablation", help="every variant against a baseline, run by run",
        description="Pair each variant's finished runs in DIR (and the "
        "--with folders) with the baseline variant's by scenario, robot "
        "count and seed, and print (as Markdown) one row per variant: both "
        "sides' successes over the pairs with Wilson 95 % intervals, the "
        "pairs only one side brought Home, the exact sign test's p-value "
        "on those, both sides' median times and the median of the paired "
        "time differences (with its 95 % interval).")
    ab.add_argument("dir", metavar="DIR")
    ab.add_argument("--baseline", metavar="NAME", default="default",
                    help="the variant the others are set against (default: "
                    "default)")
    ab.add_argument("--with", metavar="DIR", action="append", default=[],
                    dest="with_dirs", help="more finished runs in another "
                    "folder (more variants, or seeds run apart); "
                    "repeatable")
    ab.add_argument("--out", metavar="FILE", help="also write the table "
                    "to FILE")
    ab.add_argument("--figure", metavar="FILE.png", help="also draw each "
                    "variant's success rate and paired time difference "
                    "against the baseline's (docs/campaigns.md)")
    pu = sub.add_parser(
        "pushes", help="what the pushers could see while they pushed",
        description="For every robot-second spent in push/push-object in "
        "DIR's finished runs, whether OBP's premise held (a goal, Home or "
        "a standing guide, behind the object from where the robot stood) "
        "and if not, why no goal was in view: behind a wall, out of the "
        "camera's range, behind a robot. Prints (as Markdown) the shares "
        "per scenario x robots x variant, for the runs brought Home and "
        "the others apart. Reads every trajectory: about a second a run.")
    _trajectory_args(pu, "only each run's first S simulated seconds (the "
                     "pushing that decided where the object went, not the "
                     "hour it then sat in a corner)")
    pu.add_argument("--out", metavar="FILE", help="also write the table "
                    "to FILE")
    pu.add_argument("--figure", metavar="FILE.png", help="also draw the "
                    "shares as one stacked bar per row")
    sa = sub.add_parser(
        "states", help="where the robots' time went, and how much of it "
        "moved the object",
        description="From DIR's finished runs' trajectories: the share of "
        "the robots' time in each firmware state, and from the object's "
        "first move on, the share of the time it moved and how many "
        "robots pushed at once (the 2 kg object needs two). Prints (as "
        "Markdown) both per scenario x robots x variant, for the runs "
        "brought Home and the others apart. Reads every trajectory: "
        "a few hundredths of a second a run.")
    _trajectory_args(sa, "only each run's first S simulated seconds")
    sa.add_argument("--out", metavar="FILE", help="also write the tables "
                    "to FILE")
    sa.add_argument("--figure", metavar="FILE.png", help="also draw both "
                    "as stacked bars, one row per table row")
    st = sub.add_parser(
        "status", help="how many runs are done, running, failed",
        description="Count the runs of DIR by state: done (successes), "
        "failed (with their logs), queued or running on Slurm, missing.")
    st.add_argument("dir", metavar="DIR")
    return p


def task_parser():
    """The hidden verb a Slurm array task runs: _task DIR BATCH TASK."""
    t = argparse.ArgumentParser(prog="sil_campaign _task",
                                description="one Slurm array task "
                                "(written into job.sh by run --slurm)")
    t.add_argument("dir")
    t.add_argument("batch")
    t.add_argument("task", type=int)
    return t


def cmd_run(a):
    if not a.slurm and (a.partition or a.time or a.sbatch_arg):
        sys.stderr.write("sil_campaign run: --partition, --time and "
                         "--sbatch-arg need --slurm\n")
        return EXIT_USAGE
    sil_run = find_sil_run(a.sil_run)
    if not os.access(sil_run, os.X_OK):
        sys.stderr.write("sil_campaign: no sil_run at '%s' (make sil, or "
                         "give --sil-run)\n" % sil_run)
        return EXIT_USAGE
    sil_run = os.path.abspath(sil_run)
    a.out = os.path.abspath(a.out)
    try:
        camp = spec.load(a.campaign)
        plan = runs_mod.plan(camp, sil_run)
    except (spec.CampaignError, runs_mod.ParamsError) as e:
        sys.stderr.write("%s\n" % e)
        return EXIT_USAGE
    try:
        plan = runs_mod.open_folder(a.out, camp, plan, sil_run)
    except (ValueError, OSError) as e:
        sys.stderr.write("sil_campaign: %s\n" % e)
        return EXIT_USAGE
    if a.slurm:
        try:
            job, n, tasks = slurm.submit(
                a.out, plan, os.path.realpath(sys.argv[0]), a.partition,
                a.time, a.sbatch_arg, a.runs_per_task)
        except slurm.SlurmError as e:
            sys.stderr.write("sil_campaign: %s\n" % e)
            return EXIT_FAILED_RUNS
        if job is None:
            print("nothing to submit: every run is done or already queued "
                  "(sil_campaign status %s)" % a.out)
        else:
            print("submitted job %s: %d runs in %d array tasks "
                  "(sil_campaign status %s)" % (job, n, tasks, a.out))
            print(job)
        return EXIT_OK
    jobs = a.jobs or local.default_jobs()
    try:
        serve = not a.no_serve and runs_mod.can_serve(sil_run)
        done, ok, failed = local.run_missing(a.out, plan, sil_run, jobs,
                                             serve=serve)
    except local.Interrupted:
        sys.stderr.write("sil_campaign: interrupted; the same command "
                         "resumes (finished runs are kept)\n")
        return EXIT_INTERRUPTED
    print("%d of %d runs done, %d successes%s; sil_campaign summary %s"
          % (done, len(plan), ok, ", %d FAILED (see their run.log)" % failed
             if failed else "", a.out))
    return EXIT_FAILED_RUNS if failed else EXIT_OK


def cmd_summary(a):
    try:
        table = summary.summarize(a.dir, with_figures=not a.no_figures)
    except (ValueError, OSError) as e:
        sys.stderr.write("sil_campaign: %s\n" % e)
        return EXIT_USAGE
    failed = sum(g["failed"] for g in table)
    print("wrote %s (%d groups)%s" % (
        ", ".join(os.path.join(a.dir, f) for f in
                  ("runs.csv", "summary.csv", "summary.md") +
                  (() if a.no_figures else ("figures/",))), len(table),
        "; %d runs FAILED, listed in summary.md" % failed if failed else ""))
    return EXIT_FAILED_RUNS if failed else EXIT_OK


def _write_text(path, text):
    try:
        with open(path, "w") as f:
            f.write(text)
    except OSError as e:
        sys.stderr.write("sil_campaign: %s: %s\n" % (path, e.strerror))
        return False
    return True


def _emit(a, text, draw):
    """Print a verb's table, write it to --out and draw --figure with
    draw(path): EXIT_USAGE (the file named) when one cannot be written."""
    sys.stdout.write(text)
    if a.out and not _write_text(a.out, text):
        return EXIT_USAGE
    if a.figure:
        try:
            draw(a.figure)
        except OSError as e:
            sys.stderr.write("sil_campaign: %s: %s\n" % (a.figure,
                                                          e.strerror))
            return EXIT_USAGE
    return EXIT_OK


def _side_label(dirs, variant):
    """'a + b (variant)': the folders' last names, for a figure's title."""
    return "%s (%s)" % (" + ".join(os.path.basename(os.path.normpath(d))
                                   for d in dirs), variant)


def cmd_compare(a):
    try:
        rows, name_a, name_b = compare.compare(a.dir_a, a.dir_b,
                                               a.variant_a, a.variant_b,
                                               a.families, a.with_a,
                                               a.with_b)
    except (ValueError, OSError) as e:
        sys.stderr.write("sil_campaign: %s\n" % e)
        return EXIT_USAGE
    text = compare.markdown(rows, " + ".join([a.dir_a] + a.with_a), name_a,
                            " + ".join([a.dir_b] + a.with_b), name_b)
    return _emit(a, text, lambda path: figures.compare_figure(
        rows, _side_label([a.dir_a] + a.with_a, name_a),
        _side_label([a.dir_b] + a.with_b, name_b), path))


def cmd_ablation(a):
    roots = [a.dir] + a.with_dirs
    try:
        rows = ablation.ablation(roots, a.baseline)
    except (ValueError, OSError) as e:
        sys.stderr.write("sil_campaign: %s\n" % e)
        return EXIT_USAGE
    text = ablation.markdown(rows, roots, a.baseline)
    return _emit(a, text, lambda path: figures.ablation_figure(
        rows, a.baseline, "%s: each variant against %s, run by run"
        % (" + ".join(os.path.basename(os.path.normpath(d))
                      for d in roots), a.baseline), path))


def _trajectory_verb(a, module, draw, what):
    """pushes and states: module's table of DIR's runs, printed (and
    --out) as Markdown, drawn by draw with --figure."""
    try:
        rows = module.table(a.dir, a.families, a.until, a.variants)
    except (ValueError, OSError) as e:
        sys.stderr.write("sil_campaign: %s\n" % e)
        return EXIT_USAGE
    title = "%s: %s%s" % (
        os.path.basename(os.path.normpath(a.dir)), what,
        "" if a.until is None else ", the first %g s of each run" % a.until)
    return _emit(a, module.markdown(rows, a.dir, a.until),
                 lambda path: draw(rows, title, path))


def cmd_pushes(a):
    return _trajectory_verb(a, pushes, figures.pushes_figure,
                            "what the pushers could see")


def cmd_states(a):
    return _trajectory_verb(a, states, figures.states_figure,
                            "where the robots' time went")


def cmd_status(a):
    try:
        doc = runs_mod.load_folder(a.dir)
    except ValueError as e:
        sys.stderr.write("sil_campaign: %s\n" % e)
        return EXIT_USAGE
    counts, failed, slurm_ok = slurm.status_counts(a.dir, doc["runs"])
    ok = sum(1 for r in doc["runs"]
             if (runs_mod.read_result(a.dir, r) or {}).get("success"))
    print("%s: %d runs" % (a.dir, len(doc["runs"])))
    for state in ("done", "running", "queued", "started", "interrupted",
                  "failed", "missing"):
        if counts.get(state):
            extra = " (%d successes)" % ok if state == "done" else ""
            print("  %-11s %d%s" % (state, counts[state], extra))
    for j in slurm.jobs(a.dir):
        print("  slurm job %s: %d runs in %d tasks" % (j["job"], j["runs"],
                                                      j["tasks"]))
    if not slurm_ok:
        print("  (squeue failed: queued/running not known)")
    for r in failed:
        st = runs_mod.read_status(a.dir, r) or {}
        code = st.get("exit_code")
        print("  FAILED %s: %s, log %s"
              % (r["id"], "exit status %s" % code if code is not None
                 else "sil_run did not start",
                 os.path.join(a.dir, st.get("log", "?"))))
    return EXIT_FAILED_RUNS if failed else EXIT_OK


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["_task"]:
        a = task_parser().parse_args(argv[1:])
        return slurm.run_task(a.dir, a.batch, a.task)
    a = parser().parse_args(argv)
    if a.verb == "run":
        return cmd_run(a)
    if a.verb == "summary":
        return cmd_summary(a)
    if a.verb == "status":
        return cmd_status(a)
    if a.verb == "compare":
        return cmd_compare(a)
    if a.verb == "ablation":
        return cmd_ablation(a)
    if a.verb == "pushes":
        return cmd_pushes(a)
    if a.verb == "states":
        return cmd_states(a)
    return EXIT_USAGE
