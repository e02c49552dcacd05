"""The Slurm backend's bookkeeping without a cluster: squeue's array task
ids, and what submit hands to sbatch (fake sbatch and squeue scripts)."""
import json
import os
import stat
import tempfile
import unittest

from campaign import runs, slurm


def script(path, body):
    with open(path, "w") as f:
        f.write("#!/bin/sh\n" + body)
    os.chmod(path, os.stat(path).st_mode | stat.S_IXUSR)


class SlurmTest(unittest.TestCase):
    def test_task_ids(self):
        self.assertEqual(slurm._expand("3"), {3})
        self.assertEqual(slurm._expand("[0-2,7]"), {0, 1, 2, 7})
        self.assertEqual(slurm._expand("[4-6%2]"), {4, 5, 6})

    def test_time_format(self):
        for ok in ("01:00:00", "30", "10:00", "2-00:00:00"):
            self.assertTrue(slurm.TIME_RE.match(ok), ok)
        for bad in ("1h", "01:00:00:00", ""):
            self.assertFalse(slurm.TIME_RE.match(bad), bad)

    def test_submit_only_what_is_missing(self):
        with tempfile.TemporaryDirectory() as d:
            root = os.path.join(d, "camp")
            plan = [{"id": "x-s%d" % i, "scenario": "/x.yaml", "robots": None,
                     "seed": i, "until": None, "firmware_preset": "default",
                     "firmware": {}} for i in range(5)]
            os.makedirs(os.path.join(root, "runs", "x-s0"))
            with open(os.path.join(root, "runs", "x-s0", "result.json"),
                      "w") as f:
                json.dump({k: None for k in runs.RESULT_KEYS} | {
                    "scenario": "/x.yaml", "seed": 0, "interrupted": False,
                    "firmware_preset": "default", "firmware": {}}, f)
            args = os.path.join(d, "sbatch.args")
            script(os.path.join(d, "sbatch"),
                   'echo "$@" > %s\necho "41;cluster"\n' % args)
            # Job 40 (submitted before) still runs task 1 = run x-s1.
            script(os.path.join(d, "squeue"), 'echo "40_1|RUNNING"\n')
            os.makedirs(os.path.join(root, "slurm", "b0"))
            runs.write_json(os.path.join(root, "slurm", "b0", "tasks.json"),
                            [["x-s0"], ["x-s1"]])
            runs.write_json(os.path.join(root, "slurm", "jobs.json"),
                            [{"job": "40", "batch": "b0", "tasks": 2,
                              "runs": 2}])
            job, n, tasks = slurm.submit(
                root, plan, "/bin/sil_campaign", "short", "00:30:00",
                ["--account=lab"], 2, sbatch=os.path.join(d, "sbatch"),
                squeue=os.path.join(d, "squeue"))
            self.assertEqual((job, n, tasks), ("41", 3, 2))
            with open(args) as f:
                a = f.read().split()
            self.assertIn("--array=0-1", a)
            self.assertIn("--partition=short", a)
            self.assertIn("--time=00:30:00", a)
            self.assertIn("--account=lab", a)
            batch = slurm.jobs(root)[-1]["batch"]
            with open(os.path.join(root, "slurm", batch, "tasks.json")) as f:
                self.assertEqual(json.load(f), [["x-s2", "x-s3"], ["x-s4"]])


if __name__ == "__main__":
    unittest.main()
