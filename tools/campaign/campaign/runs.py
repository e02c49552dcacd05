"""Runs of a campaign: what each is, where it lives, whether it is done,
and running one with sil_run. Shared by the local and Slurm backends, so
both leave the same files."""

import json
import os
import signal
import subprocess
import time

from . import spec as spec_mod

CAMPAIGN_JSON = "campaign.json"
RESULT_KEYS = ("scenario", "seed", "robots", "success", "interrupted",
               "sim_time_s", "time_to_home_s", "guide_phase_s", "guides",
               "wall_time_s", "real_time_factor", "robots_final",
               "time_limit_s", "firmware_preset", "firmware")


class ParamsError(Exception):
    """sil_run refused a variant's parameters; str() names the place in
    the campaign file."""


def run_id(label, robots, variant, seed):
    r = "rS" if robots is None else "r%d" % robots
    return "%s-%s-%s-s%d" % (label, r, variant, seed)


def expected_params(sil_run, scenario, variant, campaign_path):
    """The whole parameter set sil_run will run with for this scenario and
    variant (sil_run --print-params). Raises ParamsError with the campaign
    file's position of the bad preset or --set."""
    cmd = [sil_run, scenario, "--print-params"] + variant.sil_run_args()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    except OSError as e:
        raise ParamsError("%s: cannot run %s: %s" % (campaign_path, sil_run,
                                                    e.strerror))
    if p.returncode == 0:
        return json.loads(p.stdout)
    msg = p.stderr.strip().splitlines()[-1] if p.stderr.strip() else \
        "exit status %d" % p.returncode
    node = variant.node
    for name, text, key in variant.sets:
        prefix = "--set %s=%s: " % (name, text)
        if msg.startswith(prefix):
            node, msg = key, msg[len(prefix):]
            break
    else:
        if msg.startswith("--preset: ") and variant.preset_node is not None:
            node, msg = variant.preset_node, msg[len("--preset: "):]
        elif variant.node is None:
            raise ParamsError(msg)
    err = spec_mod.CampaignError(campaign_path, node.start_mark,
                                 "variant '%s': %s" % (variant.name, msg))
    raise ParamsError(str(err))


def plan(camp, sil_run):
    """Every run of the campaign's product, in order, as dicts (the run
    list campaign.json keeps). Raises ParamsError."""
    params = {}
    for scen in camp.scenarios:
        for v in camp.variants:
            params[(scen, v.name)] = expected_params(sil_run, scen, v,
                                                     camp.path)
    runs = []
    for scen in camp.scenarios:
        label = spec_mod.scenario_label(scen, camp.scenarios)
        for robots in camp.robots:
            for v in camp.variants:
                p = params[(scen, v.name)]
                for seed in camp.seeds:
                    args = [scen, "--seed", str(seed), "--quiet"]
                    if robots is not None:
                        args += ["--robots", str(robots)]
                    if camp.until is not None:
                        args += ["--until", repr(camp.until)]
                    args += v.sil_run_args()
                    runs.append({
                        "id": run_id(label, robots, v.name, seed),
                        "scenario": scen, "label": label, "robots": robots,
                        "variant": v.name, "seed": seed,
                        "until": camp.until, "args": args,
                        "firmware_preset": p["firmware_preset"],
                        "firmware": p["firmware"]})
    return runs


def run_dir(root, run):
    return os.path.join(root, "runs", run["id"])


def read_result(root, run):
    """result.json of the run if it is whole and records this run's
    scenario, seed, robots, time limit and every parameter; else None."""
    path = os.path.join(run_dir(root, run), "result.json")
    try:
        with open(path, encoding="utf-8") as f:
            r = json.load(f)
    except (OSError, ValueError):
        return None
    if not isinstance(r, dict) or any(k not in r for k in RESULT_KEYS):
        return None
    if r["interrupted"] or r["scenario"] != run["scenario"] or \
            r["seed"] != run["seed"]:
        return None
    if run["robots"] is not None and r["robots"] != run["robots"]:
        return None
    if run["until"] is not None and r["time_limit_s"] != run["until"]:
        return None
    if r["firmware_preset"] != run["firmware_preset"] or \
            r["firmware"] != run["firmware"]:
        return None
    return r


def faults_on_guides(result):
    """How many of a result's faults struck a robot standing as a guide
    (result.json's faults[].guide, written by sil_run since 2026-12-22);
    None when a fault does not say (an older sil_run's result)."""
    faults = result.get("faults") or []
    if not all("guide" in f for f in faults):
        return None
    return sum(1 for f in faults if f["guide"] is True)


def read_status(root, run):
    try:
        with open(os.path.join(run_dir(root, run), "status.json"),
                  encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def write_json(path, doc):
    """Write doc whole (a temporary file renamed over path)."""
    tmp = "%s.tmp.%d" % (path, os.getpid())
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(doc, f, indent=2, sort_keys=True)
        f.write("\n")
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def state_of(root, run):
    """done, failed, interrupted, started or missing, and the result."""
    r = read_result(root, run)
    if r is not None:
        return "done", r
    st = read_status(root, run)
    # "done" without a matching result.json: removed, or from other
    # parameters; either way the run is to be done again.
    if st is None or st.get("state") not in ("failed", "interrupted",
                                             "started"):
        return "missing", None
    return st["state"], None


def can_serve(sil_run):
    """Whether this sil_run has --serve (older builds do not)."""
    try:
        p = subprocess.run([sil_run, "--help"], capture_output=True,
                           text=True, timeout=60)
    except (OSError, subprocess.SubprocessError):
        return False
    return p.returncode == 0 and "--serve" in p.stdout


class Server:
    """One sil_run --serve (docs/campaigns.md, "Warm start"): runs one run
    at a time, each in a child forked from a process that loaded OSMesa
    and compiled its shaders once, with the result sil_run gives alone.
    Not shared between threads."""

    def __init__(self, sil_run):
        self.proc = subprocess.Popen(
            [sil_run, "--serve"], stdin=subprocess.PIPE,
            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
            bufsize=1)

    def alive(self):
        return self.proc.poll() is None

    @staticmethod
    def can_take(args, log_path):
        """A request line cannot hold a tab or a newline."""
        return not any("\t" in f or "\n" in f for f in [log_path] + args)

    def run(self, args, log_path):
        """Run sil_run ARGS with its output appended to log_path (see
        can_take()). Returns its exit status (minus a signal's number),
        or None when the server is gone (stopped, or it failed)."""
        fields = [log_path] + list(args)
        try:
            self.proc.stdin.write("\t".join(fields) + "\n")
            self.proc.stdin.flush()
            line = self.proc.stdout.readline()
        except (OSError, ValueError):
            return None
        try:
            return int(line)
        except ValueError:
            return None

    def stopped(self):
        """Whether the server, gone, ended because it was told to stop
        (it may still be exiting: give it a moment)."""
        try:
            rc = self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            return False
        return rc in (130, -signal.SIGINT, -signal.SIGTERM)

    def close(self):
        try:
            self.proc.stdin.close()
        except OSError:
            pass
        self.proc.wait()


def _run_fresh(cmd, log_path, on_start):
    """sil_run as a process of its own; its exit status, None when it
    cannot start."""
    with open(log_path, "a", encoding="utf-8") as log:
        try:
            proc = subprocess.Popen(cmd, stdout=log, stderr=log,
                                    stdin=subprocess.DEVNULL)
        except OSError as e:
            log.write("cannot start %s: %s\n" % (cmd[0], e.strerror))
            return None
        if on_start:
            on_start(proc)
        return proc.wait()


def _run_served(server, args, log_path, on_start):
    """The run as server's next; its exit status, 130 when the server was
    stopped before it ended, None when the server broke."""
    if on_start:
        on_start(server.proc)
    rc = server.run(args, log_path)
    if rc is None:
        with open(log_path, "a", encoding="utf-8") as log:
            log.write("sil_run --serve ended before the run did\n")
        rc = 130 if server.stopped() else None
    return rc


# sil_run's exit status: 0 Home, 1 time limit (both a finished run),
# 2 usage, 3 run failed, 130 interrupted.
def run_one(root, run, sil_run, on_start=None, server=None):
    """Run one run into its folder with its log; write status.json. Returns
    (state, result or None, exit code). A run that ends without a whole
    result.json is "failed" with its log; one stopped by a signal is
    "interrupted" (redone on resume). With server (a Server of this
    sil_run) the run is its next, with the same files and result."""
    d = run_dir(root, run)
    os.makedirs(d, exist_ok=True)
    try:
        os.unlink(os.path.join(d, "status.json"))
    except FileNotFoundError:
        pass
    cmd = [sil_run] + run["args"] + ["--out", d]
    log_path = os.path.join(d, "run.log")
    write_json(os.path.join(d, "status.json"),
               {"state": "started", "command": cmd, "host": os.uname()[1],
                "started": time.time()})
    with open(log_path, "w", encoding="utf-8") as log:
        log.write("$ %s\n" % " ".join(cmd))
    if server is not None and Server.can_take(cmd[1:], log_path):
        rc = _run_served(server, cmd[1:], log_path, on_start)
    else:
        rc = _run_fresh(cmd, log_path, on_start)
    result = read_result(root, run)
    if result is not None and rc in (0, 1):
        state = "done"
    elif rc == 130 or (rc is not None and rc < 0 and
                       -rc in (signal.SIGINT, signal.SIGTERM)):
        state = "interrupted"
    else:
        state = "failed"
    write_json(os.path.join(d, "status.json"),
               {"state": state, "exit_code": rc, "command": cmd,
                "log": os.path.relpath(log_path, root),
                "host": os.uname()[1], "finished": time.time()})
    return state, result, rc


def open_folder(root, camp, runs, sil_run):
    """Make the campaign folder, or check that an existing one is this
    campaign's, and record the run list (planned afresh: a rebuilt sil_run
    with other defaults makes old results stale, so they are redone).
    Returns the run list. Raises ValueError when root holds
    another campaign."""
    path = os.path.join(root, CAMPAIGN_JSON)
    ident = camp.identity()
    if os.path.exists(path):
        old = load_folder(root)
        if old.get("identity") != ident:
            if old.get("campaign_file") == camp.path:
                raise ValueError(
                    "%s was made from an earlier version of %s (other "
                    "scenarios, robots, seeds, until or variants); use "
                    "another --out folder, or undo the change"
                    % (root, camp.path))
            raise ValueError(
                "%s holds another campaign (made from %s); use another "
                "--out folder, or the same campaign file unchanged"
                % (root, old.get("campaign_file", "an unknown file")))
    os.makedirs(os.path.join(root, "runs"), exist_ok=True)
    with open(camp.path, encoding="utf-8") as f:
        text = f.read()
    with open(os.path.join(root, "campaign.yaml"), "w",
              encoding="utf-8") as f:
        f.write(text)
    write_json(path, {"identity": ident, "campaign_file": camp.path,
                      "sil_run": os.path.abspath(sil_run), "runs": runs})
    return runs


def load_folder(root):
    """campaign.json of a campaign folder. Raises ValueError."""
    path = os.path.join(root, CAMPAIGN_JSON)
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
    except FileNotFoundError:
        raise ValueError("%s is not a campaign folder (no %s; make one "
                         "with sil_campaign run)" % (root, CAMPAIGN_JSON))
    except (OSError, ValueError) as e:
        raise ValueError("%s: unreadable: %s" % (path, e))
    if not isinstance(doc, dict) or "runs" not in doc:
        raise ValueError("%s: not a campaign record" % path)
    return doc
