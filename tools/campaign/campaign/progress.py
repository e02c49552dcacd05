"""The progress of a campaign: a bar redrawn in place on a terminal, one
line per finished run elsewhere (a log, a pipe, a batch job)."""

import sys
import time


def fmt_duration(seconds):
    if seconds is None:
        return "estimating"
    seconds = int(round(seconds))
    h, rest = divmod(seconds, 3600)
    m, s = divmod(rest, 60)
    return "%d:%02d:%02d" % (h, m, s)


class Progress:
    """done/total, successes, failures and the time left, estimated from
    the wall time of the runs finished in this session and the number of
    runs going at once."""

    WIDTH = 30

    def __init__(self, total, already_done, already_ok, jobs, out=None,
                 clock=time.monotonic):
        self.out = out or sys.stderr
        self.tty = hasattr(self.out, "isatty") and self.out.isatty()
        self.total = total
        self.done = already_done
        self.ok = already_ok
        self.failed = 0
        self.jobs = max(1, jobs)
        self.clock = clock
        self.start = clock()
        self.finished_here = 0
        self.last_draw = 0.0

    def time_left(self):
        """Seconds, or None before the first run of this session ends."""
        if self.finished_here == 0:
            return None
        per_run = (self.clock() - self.start) / self.finished_here
        return per_run * (self.total - self.done - self.failed)

    def line(self):
        n = self.done + self.failed
        filled = int(self.WIDTH * n / self.total) if self.total else \
            self.WIDTH
        bar = "#" * filled + "." * (self.WIDTH - filled)
        text = "[%s] %d/%d runs, %d successes" % (bar, n, self.total,
                                                   self.ok)
        if self.failed:
            text += ", %d FAILED" % self.failed
        return text + ", time left %s" % fmt_duration(self.time_left())

    def finished(self, run_id, state, result):
        """Count one run that ended (state done / failed / interrupted)."""
        if state == "done":
            self.done += 1
            self.ok += 1 if result and result.get("success") else 0
        elif state == "failed":
            self.failed += 1
        if state in ("done", "failed"):
            self.finished_here += 1
        if self.tty:
            self.draw(force=True)
            return
        what = state
        if state == "done":
            what = ("success at %.1f s" % result["time_to_home_s"]
                    if result.get("success") else
                    "time limit at %.1f s" % result["sim_time_s"])
        self.out.write("[%d/%d] %s: %s (%d successes%s, time left %s)\n"
                       % (self.done + self.failed, self.total, run_id, what,
                          self.ok, ", %d failed" % self.failed
                          if self.failed else "",
                          fmt_duration(self.time_left())))
        self.out.flush()

    def draw(self, force=False):
        """Redraw the bar (a terminal only), at most twice a second."""
        now = self.clock()
        if not self.tty or (not force and now - self.last_draw < 0.5):
            return
        self.last_draw = now
        self.out.write("\r\033[K" + self.line())
        self.out.flush()

    def end(self):
        if self.tty:
            self.out.write("\r\033[K" + self.line() + "\n")
            self.out.flush()
