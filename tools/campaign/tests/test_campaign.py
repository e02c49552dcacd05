"""sil_campaign as a user runs it, with a fake sil_run (fake_sil_run.py)
whose results follow from the seed: run, resume, a failed run, Ctrl-C,
another campaign's folder, bad parameters, summary and figures."""
import csv
import json
import os
import signal
import subprocess
import sys
import tempfile
import textwrap
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SIL_CAMPAIGN = os.path.join(os.path.dirname(HERE), "sil_campaign")
FAKE = os.path.join(HERE, "fake_sil_run.py")


class CampaignTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.d = self.tmp.name
        with open(os.path.join(self.d, "exp.yaml"), "w") as f:
            f.write("arena: {width: 4, height: 3}\n")
        self.log = os.path.join(self.d, "fake.log")
        self.env = dict(os.environ, FAKE_LOG=self.log)

    def tearDown(self):
        self.tmp.cleanup()

    def campaign(self, text):
        path = os.path.join(self.d, "camp.yaml")
        with open(path, "w") as f:
            f.write(textwrap.dedent(text))
        return path

    def sil_campaign(self, *args, env=None):
        return subprocess.run([SIL_CAMPAIGN] + list(args) +
                              (["--sil-run", FAKE] if args[0] == "run"
                               else []),
                              capture_output=True, text=True,
                              env=env or self.env, timeout=120)

    def seeds_run(self):
        with open(self.log) as f:
            return sorted(int(x) for x in f.read().split())

    def test_run_resume_summary(self):
        camp = self.campaign("""\
            scenarios: [exp.yaml]
            robots: [2, 4]
            seeds: 1-3
            until: 250
            variants:
              - {name: ours}
              - {name: wide, firmware: {guide_spacing_m: 5}}
            """)
        out = os.path.join(self.d, "out")
        p = self.sil_campaign("run", camp, "--out", out, "-j", "2")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("12 of 12 runs done, 4 successes", p.stdout)
        self.assertEqual(len(self.seeds_run()), 12)
        self.assertIn("[12/12]", p.stderr)  # one line per run, no TTY
        # Resume: nothing to redo.
        p = self.sil_campaign("run", camp, "--out", out)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("12 of 12 runs already done, 0 to run", p.stderr)
        self.assertEqual(len(self.seeds_run()), 12)
        # A removed result is redone, and only it.
        os.unlink(os.path.join(out, "runs", "exp-r4-wide-s2", "result.json"))
        p = self.sil_campaign("run", camp, "--out", out)
        self.assertEqual(self.seeds_run().count(2), 5)
        self.assertEqual(len(self.seeds_run()), 13)

        p = self.sil_campaign("summary", out)
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(os.path.join(out, "summary.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual([(r["robots"], r["variant"]) for r in rows],
                         [("2", "ours"), ("2", "wide"), ("4", "ours"),
                          ("4", "wide")])
        # Seeds 1..3 until 250: seed 1 succeeds at 100 s, seed 3 would
        # need 300 s; seed 2 never does.
        self.assertEqual(rows[0]["successes"], "1")
        self.assertEqual(rows[0]["done"], "3")
        self.assertEqual(rows[0]["time_median_s"], "100.0")
        self.assertEqual(rows[0]["time_best_s"], "100.0")
        self.assertAlmostEqual(float(rows[0]["success_rate"]), 1 / 3)
        self.assertAlmostEqual(float(rows[0]["success_ci_lo"]), 0.0615,
                               places=4)
        self.assertEqual(rows[0]["guide_phase_median_s"], "20.0")
        with open(os.path.join(out, "runs.csv")) as f:
            runs = list(csv.DictReader(f))
        self.assertEqual(len(runs), 12)
        wide = [r for r in runs if r["variant"] == "wide"][0]
        self.assertEqual(wide["fw.guide_spacing_m"], "5")
        self.assertEqual(wide["fw.cruise_pwm"], "440")
        for name in ("time_to_home.png", "success_rate.png",
                     "guide_phase.png", "endings.png"):
            with open(os.path.join(out, "figures", name), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        with open(os.path.join(out, "summary.md")) as f:
            md = f.read()
        self.assertIn("| exp | 2 | ours | 3 | 1 | 33 % (6–79 %) | 1:40 |",
                      md)
        # Seed 2 never reaches Home: its replay is one click away.
        self.assertIn("- [`exp-r2-ours-s2`](runs/exp-r2-ours-s2/replay.html)"
                      ": stopped at 250.0 s; the object pushed 2.8 m, left "
                      "against a wall at (3.78, 1.00)", md)
        # Seed 2 left the object against the arena's side, seed 3 in the
        # open (fake_sil_run.py).
        self.assertIn("| exp | 2 | ours | 2 | 0 | 1 | 1 | 0 |", md)
        self.assertEqual((rows[0]["left_in_the_open"],
                          rows[0]["left_against_a_wall"]), ("1", "1"))
        s1 = [r for r in runs if r["run"] == "exp-r2-ours-s1"][0]
        self.assertEqual(s1["object_end"], "home")
        self.assertEqual(s1["object_first_moved_s"], "100.0")
        p = self.sil_campaign("status", out)
        self.assertIn("done        12 (4 successes)", p.stdout)

    def test_faults_split_by_a_guide_struck(self):
        # fake_sil_run.py with FAKE_FAULTS: robot 0 dies standing as a
        # guide in seeds 3 and 6; odd seeds reach Home. So of the runs
        # whose guide was struck 1 of 2 reaches Home (3), of the others
        # 2 of 4 (1, 5).
        camp = self.campaign("scenarios: [exp.yaml]\nseeds: 1-6\n")
        out = os.path.join(self.d, "out")
        env = dict(self.env, FAKE_FAULTS="1")
        p = self.sil_campaign("run", camp, "--out", out, env=env)
        self.assertEqual(p.returncode, 0, p.stderr)
        p = self.sil_campaign("summary", out, "--no-figures")
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(os.path.join(out, "summary.csv")) as f:
            row = list(csv.DictReader(f))[0]
        self.assertEqual((row["runs_with_faults"], row["runs_guide_struck"],
                          row["successes_guide_struck"],
                          row["runs_no_guide_struck"],
                          row["successes_no_guide_struck"]),
                         ("6", "2", "1", "4", "2"))
        with open(os.path.join(out, "runs.csv")) as f:
            runs = {r["seed"]: r for r in csv.DictReader(f)}
        self.assertEqual([runs[s]["faults_on_guides"] for s in "123456"],
                         ["0", "0", "1", "0", "0", "1"])
        self.assertEqual(runs["1"]["faults"], "1")
        with open(os.path.join(out, "summary.md")) as f:
            md = f.read()
        self.assertIn("| exp | default | default | 6 | 1 of 2, 50 % (9–91 %) "
                      "| 2 of 4, 50 % (15–85 %) |", md)
        self.assertNotIn("in neither column", md)
        # A result.json of an older sil_run says nothing of the robots
        # struck: that run is in neither column, and the summary says so.
        path = os.path.join(out, "runs", "exp-rS-default-s6", "result.json")
        with open(path) as f:
            res = json.load(f)
        del res["faults"][0]["guide"], res["faults"][0]["state"]
        with open(path, "w") as f:
            json.dump(res, f)
        self.sil_campaign("summary", out, "--no-figures")
        with open(os.path.join(out, "runs.csv")) as f:
            runs = {r["seed"]: r for r in csv.DictReader(f)}
        self.assertEqual(runs["6"]["faults_on_guides"], "")
        with open(os.path.join(out, "summary.md")) as f:
            md = f.read()
        self.assertIn("| exp | default | default | 6 | 1 of 1, 100 % "
                      "(21–100 %) | 2 of 4, 50 % (15–85 %) |", md)
        self.assertIn("1 runs with faults are in neither column", md)

    def test_compare_splits_runs_with_faults(self):
        # fake_sil_run.py with FAKE_FAULTS: a standing guide dies in
        # seeds 3 and 6, and the odd seeds reach Home at 100 s a seed.
        camp = self.campaign("""\
            scenarios: [exp.yaml]
            seeds: 1-6
            variants:
              - {name: x}
              - {name: y, firmware: {guide_spacing_m: 5}}
            """)
        out = os.path.join(self.d, "out")
        env = dict(self.env, FAKE_FAULTS="1")
        self.assertEqual(self.sil_campaign("run", camp, "--out", out,
                                           env=env).returncode, 0)
        p = self.sil_campaign("compare", out, out, "--variant-a", "x",
                              "--variant-b", "y")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("## Runs with faults", p.stdout)
        self.assertIn("| a guide struck in A's run |  | 2 | 1 | 1 | 0 | 0 "
                      "| 1 | 5:00 | 5:00 | 0:00 (1) |", p.stdout)
        self.assertIn("| no guide struck in A's run |  | 4 | 2 | 2 | 0 | 0 "
                      "| 1 | 5:00 | 5:00 | 0:00 (2) |", p.stdout)

    def test_no_faults_no_faults_section(self):
        camp = self.campaign("scenarios: [exp.yaml]\nseeds: 1-2\n")
        out = os.path.join(self.d, "out")
        self.assertEqual(self.sil_campaign("run", camp, "--out",
                                           out).returncode, 0)
        self.sil_campaign("summary", out, "--no-figures")
        with open(os.path.join(out, "summary.md")) as f:
            self.assertNotIn("Runs with faults", f.read())
        p = self.sil_campaign("compare", out, out)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertNotIn("Runs with faults", p.stdout)
        with open(os.path.join(out, "summary.csv")) as f:
            self.assertEqual(list(csv.DictReader(f))[0]["runs_with_faults"],
                             "0")

    def test_failed_run_is_recorded_with_its_log(self):
        camp = self.campaign("scenarios: [exp.yaml]\nseeds: 1-3\n")
        out = os.path.join(self.d, "out")
        env = dict(self.env, FAKE_FAIL_SEED="2")
        p = self.sil_campaign("run", camp, "--out", out, env=env)
        self.assertEqual(p.returncode, 1)
        self.assertIn("1 FAILED", p.stdout)
        p = self.sil_campaign("summary", out, "--no-figures")
        self.assertEqual(p.returncode, 1)
        with open(os.path.join(out, "summary.csv")) as f:
            row = list(csv.DictReader(f))[0]
        self.assertEqual((row["runs"], row["done"], row["failed"],
                          row["successes"]), ("3", "2", "1", "2"))
        with open(os.path.join(out, "summary.md")) as f:
            md = f.read()
        self.assertIn("`exp-rS-default-s2`: exit status 3, log "
                      "`runs/exp-rS-default-s2/run.log`", md)
        with open(os.path.join(out, "runs", "exp-rS-default-s2",
                               "run.log")) as f:
            self.assertIn("fake: the camera failed", f.read())
        p = self.sil_campaign("status", out)
        self.assertIn("failed      1", p.stdout)
        # Resume redoes the failed run only.
        p = self.sil_campaign("run", camp, "--out", out)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(self.seeds_run(), [1, 2, 2, 3])

    def test_interrupt_then_resume(self):
        camp = self.campaign("scenarios: [exp.yaml]\nseeds: 1-4\n")
        out = os.path.join(self.d, "out")
        env = dict(self.env, FAKE_HANG_SEED="3")
        proc = subprocess.Popen([SIL_CAMPAIGN, "run", camp, "--out", out,
                                 "-j", "1", "--sil-run", FAKE], env=env,
                                stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True)
        hang = os.path.join(out, "runs", "exp-rS-default-s3", "hanging")
        deadline = time.monotonic() + 60
        while not os.path.exists(hang) and time.monotonic() < deadline:
            time.sleep(0.05)
        self.assertTrue(os.path.exists(hang), "seed 3 never started")
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=60)
        self.assertEqual(proc.returncode, 130, err)
        self.assertIn("interrupted; the same command resumes", err)
        self.assertEqual(self.seeds_run(), [1, 2, 3])
        p = self.sil_campaign("run", camp, "--out", out)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("2 of 4 runs already done, 2 to run", p.stderr)
        self.assertEqual(self.seeds_run(), [1, 2, 3, 3, 4])

    def test_folder_of_another_campaign_is_refused(self):
        out = os.path.join(self.d, "out")
        camp = self.campaign("scenarios: [exp.yaml]\nseeds: 1\n")
        self.assertEqual(self.sil_campaign("run", camp, "--out",
                                           out).returncode, 0)
        other = os.path.join(self.d, "other.yaml")
        with open(other, "w") as f:
            f.write("scenarios: [exp.yaml]\nseeds: 2\n")
        p = self.sil_campaign("run", other, "--out", out)
        self.assertEqual(p.returncode, 2)
        self.assertIn("holds another campaign (made from %s)" % camp,
                      p.stderr)
        self.campaign("scenarios: [exp.yaml]\nseeds: 1-2\n")
        p = self.sil_campaign("run", camp, "--out", out)
        self.assertEqual(p.returncode, 2)
        self.assertIn("made from an earlier version of", p.stderr)

    def test_bad_parameter_points_into_the_campaign_file(self):
        camp = self.campaign("""\
            scenarios: [exp.yaml]
            seeds: 1
            variants:
              - name: typo
                firmware: {cruise_pwm: 300, guide_spacin: 2}
            """)
        p = self.sil_campaign("run", camp, "--out",
                              os.path.join(self.d, "out"))
        self.assertEqual(p.returncode, 2)
        self.assertEqual(p.stderr.strip(),
                         "%s:5:33: variant 'typo': unknown firmware "
                         "parameter 'guide_spacin'" % camp)
        self.assertFalse(os.path.exists(os.path.join(self.d, "out")))

    def test_compare_pairs_runs_by_seed(self):
        # The fake brings odd seeds Home at 100 * seed s within `until`:
        # until 250, seed 1 alone; until 600, seeds 1, 3 and 5.
        short = self.campaign("""\
            scenarios: [exp.yaml]
            robots: [2]
            seeds: 1-5
            until: 250
            """)
        out_a = os.path.join(self.d, "a")
        self.assertEqual(self.sil_campaign("run", short, "--out",
                                           out_a).returncode, 0)
        long = self.campaign("""\
            scenarios: [exp.yaml]
            robots: [2]
            seeds: 1-6
            until: 600
            variants:
              - {name: x}
              - {name: y, firmware: {guide_spacing_m: 5}}
            """)
        out_b = os.path.join(self.d, "b")
        self.assertEqual(self.sil_campaign("run", long, "--out",
                                           out_b).returncode, 0)
        table = os.path.join(self.d, "cmp.md")
        figure = os.path.join(self.d, "cmp.png")
        p = self.sil_campaign("compare", out_a, out_b, "--variant-b", "y",
                              "--out", table, "--figure", figure)
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(figure, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        # Seeds 1-5 pair (B's seed 6 has no partner): A 1, B 3, only B
        # 2, only A 0, p = 2 / 4; medians 1:40 and 5:00; seed 1 alone
        # both: 0:00.
        self.assertIn("| exp | 2 | 5 | 1 | 3 | 2 | 0 | 0.5 | 1:40 | 5:00 | "
                      "0:00 (1) |", p.stdout)
        self.assertNotIn("**all**", p.stdout)  # one group only
        with open(table) as f:
            self.assertEqual(f.read(), p.stdout)
        # Swapped, B's wins are A's.
        p = self.sil_campaign("compare", out_b, out_a, "--variant-a", "x")
        self.assertIn("| exp | 2 | 5 | 3 | 1 | 0 | 2 | 0.5 | 5:00 | 1:40 | "
                      "0:00 (1) |", p.stdout)
        # Two variants and none named; one that is not there; nothing
        # in common.
        p = self.sil_campaign("compare", out_a, out_b)
        self.assertEqual(p.returncode, 2)
        self.assertIn("holds the variants x, y: name one with --variant-b",
                      p.stderr)
        p = self.sil_campaign("compare", out_a, out_b, "--variant-b", "z")
        self.assertEqual(p.returncode, 2)
        self.assertIn("has no variant 'z' (it holds x, y)", p.stderr)
        # A figure that cannot be written: an error, not a traceback.
        p = self.sil_campaign("compare", out_a, out_b, "--variant-b", "y",
                              "--figure", os.path.join(self.d, "no", "x.png"))
        self.assertEqual(p.returncode, 2)
        self.assertIn("x.png", p.stderr)
        self.assertNotIn("Traceback", p.stderr)
        other = self.campaign("""\
            scenarios: [exp.yaml]
            robots: [4]
            seeds: 1
            until: 250
            """)
        out_c = os.path.join(self.d, "c")
        self.sil_campaign("run", other, "--out", out_c)
        p = self.sil_campaign("compare", out_a, out_c)
        self.assertEqual(p.returncode, 2)
        self.assertIn("no run of", p.stderr)
        # A's seeds in two folders: c's 4-robot seed 1 joins a's 2-robot
        # seeds, and pairs with nothing of b's (which ran 2 robots only).
        p = self.sil_campaign("compare", out_a, out_b, "--variant-b", "y",
                              "--with-a", out_c)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("# %s (y) against %s + %s (default)"
                      % (out_b, out_a, out_c), p.stdout)
        self.assertIn("| exp | 2 | 5 | 1 | 3 | 2 | 0 | 0.5 |", p.stdout)
        # The same run in both of a side's folders is an error.
        p = self.sil_campaign("compare", out_a, out_b, "--variant-b", "y",
                              "--with-a", out_a)
        self.assertEqual(p.returncode, 2)
        self.assertIn("exp with 2 robots, seed 1, is in both", p.stderr)
        # Seed 7 run apart on both sides: B's (variant y, until 800) in
        # folder d, A's (until 250) in folder e.
        more_b = self.campaign("""\
            scenarios: [exp.yaml]
            robots: [2]
            seeds: 7
            until: 800
            variants:
              - {name: y, firmware: {guide_spacing_m: 5}}
            """)
        out_d = os.path.join(self.d, "d")
        self.sil_campaign("run", more_b, "--out", out_d)
        long_a = self.campaign("""\
            scenarios: [exp.yaml]
            robots: [2]
            seeds: 7
            until: 250
            """)
        out_e = os.path.join(self.d, "e")
        self.sil_campaign("run", long_a, "--out", out_e)
        # Seed 7 now pairs too: B brings it Home at 700 s, A not.
        p = self.sil_campaign("compare", out_a, out_b, "--variant-b", "y",
                              "--with-a", out_e, "--with-b", out_d)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("| exp | 2 | 6 | 1 | 4 | 3 | 0 | 0.25 |", p.stdout)

    def test_compare_by_map_family(self):
        for name in ("maze-s301", "maze-s302"):
            with open(os.path.join(self.d, name + ".yaml"), "w") as f:
                f.write("arena: {width: 4, height: 3}\n")
        camp = self.campaign("""\
            scenarios: [maze-s301.yaml, maze-s302.yaml]
            robots: [2]
            seeds: 1-3
            until: 600
            """)
        out = os.path.join(self.d, "maps")
        self.assertEqual(self.sil_campaign("run", camp, "--out",
                                           out).returncode, 0)
        # By map: two rows and all; by family: one row of 6 pairs
        # (seeds 1 and 3 of each map Home, at 1:40 and 5:00).
        p = self.sil_campaign("compare", out, out)
        self.assertIn("| maze-s301 | 2 | 3 |", p.stdout)
        self.assertIn("| **all** |  | 6 |", p.stdout)
        p = self.sil_campaign("compare", out, out, "--families")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("| maze | 2 | 6 | 4 | 4 | 0 | 0 | 1 | 3:20 | 3:20 | "
                      "0:00 (4) |", p.stdout)
        self.assertNotIn("maze-s301", p.stdout)

    def test_ablation_sets_each_variant_against_the_baseline(self):
        # The fake brings odd seeds Home at 100 * seed * 440 / cruise_pwm
        # s within `until` (400 s): the default seeds 1 and 3 (at 100 and
        # 300 s), fast (880) seeds 1, 3 and 5 (at 50, 150 and 250 s),
        # slow (220) seed 1 alone (at 200 s).
        camp = self.campaign("""\
            scenarios: [exp.yaml]
            robots: [2]
            seeds: 1-6
            until: 400
            variants:
              - {name: fast, firmware: {cruise_pwm: 880}}
              - {name: default}
              - {name: slow, firmware: {cruise_pwm: 220}}
            """)
        out = os.path.join(self.d, "abl")
        self.assertEqual(self.sil_campaign("run", camp, "--out",
                                           out).returncode, 0)
        table = os.path.join(self.d, "abl.md")
        figure = os.path.join(self.d, "abl.png")
        p = self.sil_campaign("ablation", out, "--out", table, "--figure",
                              figure)
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(figure, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        with open(table) as f:
            self.assertEqual(f.read(), p.stdout)
        rows = [line for line in p.stdout.splitlines()
                if line.startswith("| fast") or line.startswith("| slow")]
        # In the campaign's order, the baseline left out. fast wins seed
        # 5 and is 50 and 150 s sooner on seeds 1 and 3: median -1:40;
        # slow loses seed 3 and is 100 s later on seed 1.
        self.assertEqual(len(rows), 2)
        self.assertTrue(rows[0].startswith("| fast | 6 | 2/6, 33 % ("),
                        rows[0])
        self.assertIn("| 3/6, 50 % (", rows[0])
        self.assertTrue(rows[0].endswith(
            "| 1 | 0 | 1 | 3:20 | 2:30 | −1:40 (2) |"), rows[0])
        self.assertTrue(rows[1].startswith("| slow | 6 | 2/6, 33 % ("),
                        rows[1])
        self.assertIn("| 1/6, 17 % (", rows[1])
        self.assertTrue(rows[1].endswith(
            "| 0 | 1 | 1 | 3:20 | 3:20 | 1:40 (1) |"), rows[1])
        # Another baseline: default and slow against fast.
        p = self.sil_campaign("ablation", out, "--baseline", "fast")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("| default | 6 | 3/6, 50 % (", p.stdout)
        self.assertIn("| 0 | 1 | 1 | 2:30 | 3:20 | 1:40 (2) |", p.stdout)
        # A baseline that is not there names those that are.
        p = self.sil_campaign("ablation", out, "--baseline", "nope")
        self.assertEqual(p.returncode, 2)
        self.assertIn("holds no variant 'nope' (it holds fast, default, "
                      "slow)", p.stderr)
        # A variant run in another folder joins; the same runs twice are
        # an error.
        more = self.campaign("""\
            scenarios: [exp.yaml]
            robots: [2]
            seeds: 1-6
            until: 400
            variants:
              - {name: faster, firmware: {cruise_pwm: 1760}}
            """)
        out_more = os.path.join(self.d, "more")
        self.assertEqual(self.sil_campaign("run", more, "--out",
                                           out_more).returncode, 0)
        p = self.sil_campaign("ablation", out, "--with", out_more)
        self.assertEqual(p.returncode, 0, p.stderr)
        # faster: 25 * seed s, all odd seeds Home: won seed 5.
        self.assertIn("| faster | 6 | 2/6, 33 % (", p.stdout)
        p = self.sil_campaign("ablation", out, "--with", out)
        self.assertEqual(p.returncode, 2)
        self.assertIn("is in both", p.stderr)
        # A folder of one variant has nothing to set against it.
        p = self.sil_campaign("ablation", out_more, "--baseline", "faster")
        self.assertEqual(p.returncode, 2)
        self.assertIn("holds only the variant 'faster'", p.stderr)

    def test_help_everywhere(self):
        for verb in ([], ["run"], ["summary"], ["compare"],
                     ["ablation"], ["pushes"], ["states"], ["status"]):
            p = subprocess.run([SIL_CAMPAIGN] + verb + ["--help"],
                               capture_output=True, text=True)
            self.assertEqual(p.returncode, 0)
            self.assertIn("usage: sil_campaign", p.stdout)

    def test_not_a_campaign_folder(self):
        p = self.sil_campaign("summary", self.d)
        self.assertEqual(p.returncode, 2)
        self.assertIn("is not a campaign folder", p.stderr)


@unittest.skipUnless(os.environ.get("SIL_RUN"), "SIL_RUN not set (CTest "
                     "sets it to the built sil_run)")
class RealSilRunTest(unittest.TestCase):
    """Against the real sil_run: its parameters reach result.json, and a
    bad --set value comes back as the campaign file's position."""

    def test_short_campaign(self):
        scen = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(
            HERE))), "scenarios", "exp1.yaml")
        with tempfile.TemporaryDirectory() as d:
            camp = os.path.join(d, "camp.yaml")
            with open(camp, "w") as f:
                f.write("scenarios: [%s]\nrobots: [2]\nseeds: 1\nuntil: 1\n"
                        "variants:\n  - {name: thesis, preset: thesis}\n"
                        "  - {name: bad, firmware: {cruise_pwm: 5000}}\n"
                        % scen)
            p = subprocess.run([SIL_CAMPAIGN, "run", camp, "--out",
                                os.path.join(d, "out")],
                               capture_output=True, text=True, timeout=120)
            self.assertEqual(p.returncode, 2)
            self.assertIn("%s:7:28: variant 'bad': firmware.cruise_pwm must "
                          "be >= 0 and <= 1000, not 5000" % camp, p.stderr)
            with open(camp, "w") as f:
                f.write("scenarios: [%s]\nrobots: [2]\nseeds: 1\nuntil: 1\n"
                        "variants:\n  - {name: thesis, preset: thesis}\n"
                        % scen)
            p = subprocess.run([SIL_CAMPAIGN, "run", camp, "--out",
                                os.path.join(d, "out")],
                               capture_output=True, text=True, timeout=120)
            self.assertEqual(p.returncode, 0, p.stderr)
            import json
            with open(os.path.join(d, "out", "runs", "exp1-r2-thesis-s1",
                                   "result.json")) as f:
                r = json.load(f)
            self.assertEqual(r["firmware_preset"], "thesis")
            self.assertEqual(r["firmware"]["abandon_on_any_robot"], 1)
            self.assertEqual(r["time_limit_s"], 1)
            # pushes reads the real trajectories' columns: the run is
            # read (no "(0 read)"), its one second holds no pushing.
            p = subprocess.run([SIL_CAMPAIGN, "pushes",
                                os.path.join(d, "out")],
                               capture_output=True, text=True, timeout=120)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("| exp1 | 2 | thesis | not Home | 1 | 0.0 |",
                          p.stdout)
            # so does states: two robots sampled at 0, 0.5 and 1 s, 3
            # robot-seconds (0.05 robot-min), all of them in the first
            # check for Home and the object; the object never moved.
            p = subprocess.run([SIL_CAMPAIGN, "states",
                                os.path.join(d, "out")],
                               capture_output=True, text=True, timeout=120)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("| check-home-object | other |", p.stdout)
            self.assertIn("| exp1 | 2 | thesis | not Home | 1 | 0.1 | "
                          "100 % | 0 % |", p.stdout)
            self.assertIn("| exp1 | 2 | thesis | not Home | 0 of 1 |  |  |",
                          p.stdout)
            # --variant keeps only the named variant's runs: this one is
            # all of them; a name the folder does not hold is an error.
            only = subprocess.run([SIL_CAMPAIGN, "states", "--variant",
                                   "thesis", os.path.join(d, "out")],
                                  capture_output=True, text=True,
                                  timeout=120)
            self.assertEqual(only.stdout, p.stdout)
            p = subprocess.run([SIL_CAMPAIGN, "pushes", "--variant",
                                "default", os.path.join(d, "out")],
                               capture_output=True, text=True, timeout=120)
            self.assertEqual(p.returncode, 2)
            self.assertIn("has no variant 'default' (it has thesis)",
                          p.stderr)


if __name__ == "__main__":
    unittest.main()


class ServedCampaignTest(CampaignTest):
    """Every test above again, with the runs served by a (fake) sil_run
    --serve, as sil_campaign does when sil_run has it."""

    def setUp(self):
        super().setUp()
        self.served = os.path.join(self.d, "served.log")
        self.env = dict(self.env, FAKE_SERVE="1", FAKE_SERVE_LOG=self.served)

    def served_runs(self):
        try:
            with open(self.served) as f:
                return len(f.read().splitlines())
        except FileNotFoundError:
            return 0

    def test_runs_go_through_the_server(self):
        camp = self.campaign("scenarios: [exp.yaml]\nseeds: 1-4\n")
        out = os.path.join(self.d, "out")
        p = self.sil_campaign("run", camp, "--out", out, "-j", "2")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(self.served_runs(), 4)
        with open(os.path.join(out, "runs", "exp-rS-default-s1",
                               "run.log")) as f:
            log = f.read()
        self.assertTrue(log.startswith("$ "), log)
        self.assertIn("fake: done", log)

    def test_no_serve_starts_each_run_afresh(self):
        camp = self.campaign("scenarios: [exp.yaml]\nseeds: 1-2\n")
        out = os.path.join(self.d, "out")
        p = self.sil_campaign("run", camp, "--out", out, "--no-serve")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(self.served_runs(), 0)
        self.assertEqual(self.seeds_run(), [1, 2])

    def test_a_path_with_a_tab_runs_afresh(self):
        # A request line cannot carry a tab: such a run starts its own
        # sil_run, with the same result.
        with open(os.path.join(self.d, "e\tx.yaml"), "w") as f:
            f.write("arena: {width: 4, height: 3}\n")
        camp = self.campaign('scenarios: ["e\\tx.yaml"]\nseeds: 1-2\n')
        out = os.path.join(self.d, "out")
        p = self.sil_campaign("run", camp, "--out", out)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("2 of 2 runs done, 1 successes", p.stdout)
        self.assertEqual(self.served_runs(), 0)
