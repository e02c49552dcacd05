"""When a run counts as complete: a whole result.json that records the
run's own scenario, seed, robots, time limit and every parameter."""
import json
import os
import tempfile
import unittest

from campaign import runs

RUN = {"id": "exp-r2-ours-s7", "scenario": "/s/exp.yaml", "robots": 2,
       "seed": 7, "until": 60.0, "firmware_preset": "default",
       "firmware": {"cruise_pwm": 440, "guide_spacing_m": 3.5}}


def result(**changes):
    r = {"scenario": "/s/exp.yaml", "seed": 7, "robots": 2,
         "success": False, "interrupted": False, "sim_time_s": 60,
         "time_to_home_s": None, "guide_phase_s": None,
         "guides": {"count": 0, "positions": []}, "wall_time_s": 1,
         "real_time_factor": 60, "robots_final": [], "time_limit_s": 60,
         "firmware_preset": "default",
         "firmware": {"cruise_pwm": 440, "guide_spacing_m": 3.5}}
    r.update(changes)
    return r


class CompleteTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = os.path.join(self.tmp.name, "runs", RUN["id"])
        os.makedirs(self.dir)

    def tearDown(self):
        self.tmp.cleanup()

    def write(self, text):
        with open(os.path.join(self.dir, "result.json"), "w") as f:
            f.write(text)

    def state(self):
        return runs.state_of(self.tmp.name, RUN)[0]

    def test_matching_result_is_done(self):
        self.write(json.dumps(result()))
        self.assertEqual(self.state(), "done")

    def test_anything_else_is_not(self):
        for changes in ({"seed": 8}, {"robots": 3}, {"time_limit_s": 30},
                        {"interrupted": True}, {"scenario": "/s/other.yaml"},
                        {"firmware_preset": "thesis"},
                        {"firmware": {"cruise_pwm": 300,
                                      "guide_spacing_m": 3.5}}):
            self.write(json.dumps(result(**changes)))
            self.assertEqual(self.state(), "missing", changes)
        r = result()
        del r["firmware"]
        self.write(json.dumps(r))
        self.assertEqual(self.state(), "missing")
        self.write(json.dumps(result())[:-20])  # cut short
        self.assertEqual(self.state(), "missing")

    def test_status_says_failed_or_interrupted(self):
        runs.write_json(os.path.join(self.dir, "status.json"),
                        {"state": "failed", "exit_code": 3})
        self.assertEqual(self.state(), "failed")
        runs.write_json(os.path.join(self.dir, "status.json"),
                        {"state": "done", "exit_code": 0})
        # "done" but its result.json is gone: to be done again.
        self.assertEqual(self.state(), "missing")



class FaultsOnGuidesTest(unittest.TestCase):
    def test_counts_the_faults_that_struck_a_standing_guide(self):
        death = {"kind": "death", "robot": 1, "from_s": 5, "until_s": None}
        self.assertEqual(runs.faults_on_guides(result()), 0)
        self.assertEqual(runs.faults_on_guides(result(faults=[
            dict(death, state="guide/light-and-turn", guide=True),
            dict(death, state="push/push-object", guide=False),
            dict(death, state=None, guide=None)])), 1)
        # An older sil_run's result does not say: None, not 0.
        self.assertIsNone(runs.faults_on_guides(result(faults=[death])))


if __name__ == "__main__":
    unittest.main()
