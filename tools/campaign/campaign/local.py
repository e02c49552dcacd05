"""The local backend: every missing run with sil_run, N at a time."""

import os
import queue
import signal
import sys
import threading
from concurrent import futures

from . import runs as runs_mod
from .progress import Progress


class Interrupted(Exception):
    pass


class _Servers:
    """A sil_run --serve per job slot, started when first needed; a
    server that broke is replaced for the next run."""

    def __init__(self, sil_run):
        self.sil_run = sil_run
        self.idle = queue.Queue()
        self.all = []
        self.lock = threading.Lock()

    def take(self):
        try:
            s = self.idle.get_nowait()
        except queue.Empty:
            s = None
        if s is None or not s.alive():
            s = runs_mod.Server(self.sil_run)
            with self.lock:
                self.all.append(s)
        return s

    def give_back(self, s):
        self.idle.put(s)

    def close(self):
        with self.lock:
            for s in self.all:
                s.close()


def run_missing(root, runs, sil_run, jobs, out=None, serve=False):
    """Run every run that is not done, jobs at a time, with a progress
    display. Returns (done, successes, failed). serve: each job slot runs
    its runs through one sil_run --serve (runs_mod.Server), with the same
    results. On Ctrl-C (SIGINT) or SIGTERM the running sil_runs are
    stopped (they write their results, marked interrupted) and
    Interrupted is raised: a rerun resumes."""
    out = out or sys.stderr
    todo, done, ok = [], 0, 0
    for run in runs:
        state, result = runs_mod.state_of(root, run)
        if state == "done":
            done += 1
            ok += 1 if result["success"] else 0
        else:
            todo.append(run)
    prog = Progress(len(runs), done, ok, jobs, out)
    if done:
        out.write("%d of %d runs already done, %d to run\n"
                  % (done, len(runs), len(todo)))
    stopping = threading.Event()
    procs, lock = set(), threading.Lock()

    def on_start(proc):
        with lock:
            procs.add(proc)
            if stopping.is_set():
                proc.send_signal(signal.SIGINT)

    servers = _Servers(sil_run) if serve else None

    def one(run):
        if stopping.is_set():
            return run, "skipped", None
        server = servers.take() if servers else None
        try:
            state, result, _ = runs_mod.run_one(root, run, sil_run,
                                                on_start, server)
        finally:
            if server:
                servers.give_back(server)
        return run, state, result

    def on_term(signum, frame):
        raise KeyboardInterrupt

    old_term = signal.signal(signal.SIGTERM, on_term)
    # Started in the background by a shell, SIGINT comes ignored: Ctrl-C
    # and kill -INT must still stop the campaign cleanly.
    old_int = signal.signal(signal.SIGINT, signal.default_int_handler)
    pool = futures.ThreadPoolExecutor(max_workers=max(1, jobs))
    pending = {pool.submit(one, run) for run in todo}
    failed = 0
    try:
        while pending:
            finished, pending = futures.wait(
                pending, timeout=0.5, return_when=futures.FIRST_COMPLETED)
            for f in finished:
                run, state, result = f.result()
                if state == "failed":
                    failed += 1
                prog.finished(run["id"], state, result)
            prog.draw()
    except KeyboardInterrupt:
        stopping.set()
        with lock:
            for p in procs:
                if p.poll() is None:
                    p.send_signal(signal.SIGINT)
        futures.wait(pending)
        pool.shutdown(wait=True)
        if servers:
            servers.close()
        prog.end()
        signal.signal(signal.SIGTERM, old_term)
        signal.signal(signal.SIGINT, old_int)
        raise Interrupted()
    pool.shutdown(wait=True)
    if servers:
        servers.close()
    prog.end()
    signal.signal(signal.SIGTERM, old_term)
    signal.signal(signal.SIGINT, old_int)
    return prog.done, prog.ok, failed


def default_jobs():
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1
