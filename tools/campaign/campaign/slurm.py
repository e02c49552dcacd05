"""The Slurm backend: the runs a campaign still misses as one job array
(sbatch --array), each task running its chunk of runs with the same code
as the local backend, into the campaign folder on the shared filesystem."""

import json
import math
import os
import re
import subprocess
import sys
import time

from . import runs as runs_mod

# Slurm's default MaxArraySize is 1001: task ids 0..1000.
MAX_TASKS = 1000
TIME_RE = re.compile(r"^([0-9]+-)?[0-9]+(:[0-9]{1,2}){0,2}$")


class SlurmError(Exception):
    pass


def _slurm_dir(root):
    return os.path.join(root, "slurm")


def jobs(root):
    """The jobs submitted for this folder: [{job, batch, tasks, ...}]."""
    try:
        with open(os.path.join(_slurm_dir(root), "jobs.json"),
                  encoding="utf-8") as f:
            return json.load(f)
    except FileNotFoundError:
        return []


def _expand(spec):
    """"3", "[0-4,7]", "[2-9%4]" -> task ids."""
    spec = spec.strip("[]").split("%")[0]
    out = set()
    for part in spec.split(","):
        if "-" in part:
            a, b = part.split("-", 1)
            out.update(range(int(a), int(b) + 1))
        elif part:
            out.add(int(part))
    return out


def active_tasks(job_ids, squeue="squeue"):
    """{(job, task): state} of the given array jobs still queued or
    running. Raises SlurmError when squeue fails."""
    if not job_ids:
        return {}
    try:
        p = subprocess.run([squeue, "-h", "-r", "-o", "%i|%T"],
                           capture_output=True, text=True, timeout=120)
    except OSError as e:
        raise SlurmError("cannot run %s: %s" % (squeue, e.strerror))
    if p.returncode != 0:
        raise SlurmError("squeue failed: %s" % p.stderr.strip())
    wanted = set(str(j) for j in job_ids)
    out = {}
    for line in p.stdout.splitlines():
        ident, _, state = line.strip().partition("|")
        job, _, task = ident.partition("_")
        if job in wanted and task:
            for t in _expand(task):
                out[(job, t)] = state
    return out


def _active_runs(root, squeue):
    """{run id: slurm state} of the runs in tasks still queued/running."""
    known = jobs(root)
    tasks = active_tasks([j["job"] for j in known], squeue)
    out = {}
    for j in known:
        with open(os.path.join(_slurm_dir(root), j["batch"], "tasks.json"),
                  encoding="utf-8") as f:
            chunks = json.load(f)
        for t, chunk in enumerate(chunks):
            state = tasks.get((str(j["job"]), t))
            if state:
                for rid in chunk:
                    out[rid] = state
    return out


def submit(root, runs, sil_campaign, partition=None, time_limit=None,
           sbatch_args=(), runs_per_task=1, sbatch="sbatch",
           squeue="squeue"):
    """Submit every run neither done nor queued/running as one job array.
    Returns (job id or None when nothing is missing, runs submitted,
    tasks)."""
    active = _active_runs(root, squeue)
    missing = [r for r in runs if r["id"] not in active and
               runs_mod.state_of(root, r)[0] != "done"]
    if not missing:
        return None, 0, 0
    per = max(runs_per_task, int(math.ceil(len(missing) / MAX_TASKS)))
    chunks = [[r["id"] for r in missing[i:i + per]]
              for i in range(0, len(missing), per)]
    batch = time.strftime("%Y%m%d-%H%M%S") + "-%d" % os.getpid()
    bdir = os.path.join(_slurm_dir(root), batch)
    os.makedirs(bdir)
    runs_mod.write_json(os.path.join(bdir, "tasks.json"), chunks)
    script = os.path.join(bdir, "job.sh")
    with open(script, "w", encoding="utf-8") as f:
        f.write("#!/bin/sh\n"
                "# One task of a sil_campaign job array: its chunk of runs.\n"
                "exec %s %s _task %s %s \"$SLURM_ARRAY_TASK_ID\"\n"
                % (sys.executable, _q(sil_campaign), _q(os.path.abspath(root)),
                   _q(batch)))
    os.chmod(script, 0o755)
    cmd = [sbatch, "--parsable", "--array=0-%d" % (len(chunks) - 1),
           "--job-name=sil_campaign",
           "--output=" + os.path.join(bdir, "task-%A_%a.out")]
    if partition:
        cmd.append("--partition=" + partition)
    if time_limit:
        cmd.append("--time=" + time_limit)
    cmd += list(sbatch_args)
    cmd.append(script)
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    except OSError as e:
        raise SlurmError("cannot run %s: %s" % (sbatch, e.strerror))
    if p.returncode != 0:
        raise SlurmError("sbatch failed: %s" % (p.stderr.strip() or
                                                p.stdout.strip()))
    job = p.stdout.strip().split(";")[0]
    if not job.isdigit():
        raise SlurmError("sbatch printed no job id: %r" % p.stdout)
    known = jobs(root)
    known.append({"job": job, "batch": batch, "tasks": len(chunks),
                  "runs": len(missing), "submitted": time.time(),
                  "command": cmd})
    runs_mod.write_json(os.path.join(_slurm_dir(root), "jobs.json"), known)
    return job, len(missing), len(chunks)


def _q(s):
    return "'" + s.replace("'", "'\\''") + "'"


def run_task(root, batch, task):
    """The body of one array task: run its chunk, one run after another.
    Returns the exit status (0, or 1 when a run failed)."""
    doc = runs_mod.load_folder(root)
    by_id = {r["id"]: r for r in doc["runs"]}
    with open(os.path.join(_slurm_dir(root), batch, "tasks.json"),
              encoding="utf-8") as f:
        chunk = json.load(f)[task]
    rc = 0
    todo = [by_id[rid] for rid in chunk
            if runs_mod.state_of(root, by_id[rid])[0] != "done"]
    # Several runs in a task: one sil_run --serve pays the start-up once.
    server = None
    if len(todo) > 1 and runs_mod.can_serve(doc["sil_run"]):
        server = runs_mod.Server(doc["sil_run"])
    try:
        for run in todo:
            if server is not None and not server.alive():
                server = runs_mod.Server(doc["sil_run"])
            state, result, code = runs_mod.run_one(
                root, run, doc["sil_run"], server=server)
            print("%s: %s (exit status %s)" % (run["id"], state, code),
                  flush=True)
            if state == "interrupted":
                return 130
            if state != "done":
                rc = 1
    finally:
        if server is not None:
            server.close()
    return rc


def status_counts(root, runs, squeue="squeue"):
    """{state: count} with running/pending from Slurm, and failed runs."""
    try:
        active = _active_runs(root, squeue) if jobs(root) else {}
        slurm_ok = True
    except SlurmError:
        active, slurm_ok = {}, False
    counts, failed = {}, []
    for r in runs:
        state = runs_mod.state_of(root, r)[0]
        if state != "done" and r["id"] in active:
            state = "running" if active[r["id"]] == "RUNNING" and \
                state == "started" else "queued"
        elif state == "started":
            state = "missing" if slurm_ok and jobs(root) else "started"
        counts[state] = counts.get(state, 0) + 1
        if state == "failed":
            failed.append(r)
    return counts, failed, slurm_ok
