"""The campaign file: what it reads and every class of bad file, with the
line and column of the error (written out here from the text)."""
import os
import tempfile
import textwrap
import unittest

from campaign import spec


class SpecTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        for name in ("a.yaml", "b.yaml"):
            with open(os.path.join(self.dir.name, name), "w") as f:
                f.write("arena: {}\n")

    def tearDown(self):
        self.dir.cleanup()

    def write(self, text):
        path = os.path.join(self.dir.name, "camp.yaml")
        with open(path, "w") as f:
            f.write(textwrap.dedent(text))
        return path

    def load(self, text):
        return spec.load(self.write(text))

    def error(self, text):
        path = self.write(text)
        with self.assertRaises(spec.CampaignError) as cm:
            spec.load(path)
        return cm.exception

    def assertError(self, text, line, column, needle):
        e = self.error(text)
        self.assertIn(needle, e.message)
        self.assertEqual((e.line, e.column), (line, column), str(e))
        self.assertTrue(str(e).startswith(e.path + ":%d:%d: " % (line,
                                                                  column)))

    def test_full_file(self):
        c = self.load("""\
            scenarios: [a.yaml, b.yaml]
            robots: [6, 8]
            seeds: [1-3, 42]
            until: 3600
            variants:
              - {name: ours}
              - {name: thesis, preset: thesis}
              - {name: strict, firmware: {abandon_on_any_robot: 1}}
              - {name: step25, sim: {physics_step_s: 0.025}}
            """)
        self.assertEqual(c.scenarios, [os.path.join(self.dir.name, "a.yaml"),
                                       os.path.join(self.dir.name, "b.yaml")])
        self.assertEqual(c.robots, [6, 8])
        self.assertEqual(c.seeds, [1, 2, 3, 42])
        self.assertEqual(c.until, 3600.0)
        self.assertEqual([v.name for v in c.variants],
                         ["ours", "thesis", "strict", "step25"])
        self.assertEqual(c.variants[1].sil_run_args(), ["--preset", "thesis"])
        self.assertEqual(c.variants[2].sil_run_args(),
                         ["--set", "abandon_on_any_robot=1"])
        self.assertEqual(c.variants[3].sil_run_args(),
                         ["--physics-step", "0.025"])
        self.assertEqual(c.variants[3].describe()["sim"],
                         {"physics_step_s": 0.025})

    def test_minimal_file_and_single_values(self):
        c = self.load("scenarios: a.yaml\nseeds: 1-50\nrobots: 3\n")
        self.assertEqual(len(c.seeds), 50)
        self.assertEqual(c.robots, [3])
        self.assertIsNone(c.until)
        self.assertEqual([v.name for v in c.variants], ["default"])

    def test_weights_become_a_flow_list(self):
        c = self.load("""\
            scenarios: [a.yaml]
            seeds: 1
            variants:
              - name: w
                firmware:
                  braitenberg_weights: [[1, 2], [3, -4.5]]
                  guide_spacing_m: 3.0
            """)
        self.assertEqual(c.variants[0].sil_run_args(),
                         ["--set", "braitenberg_weights=[[1, 2], [3, -4.5]]",
                          "--set", "guide_spacing_m=3.0"])

    def test_identity_follows_content(self):
        a = self.load("scenarios: [a.yaml]\nseeds: 1-2\n").identity()
        b = self.load("scenarios: [a.yaml]\nseeds: [1, 2]\n").identity()
        c = self.load("scenarios: [a.yaml]\nseeds: 1-3\n").identity()
        self.assertEqual(a, b)
        self.assertNotEqual(a, c)

    def test_bad_files(self):
        self.assertError("scenarios: [a.yaml]\nseeds: 1\nvariants:\n"
                         "  - {name: x, sim: {physics_step: 0.02}}\n", 4, 21,
                         "unknown key 'physics_step' in variants[0].sim "
                         "(did you mean 'physics_step_s'?)")
        self.assertError("scenarios: [a.yaml]\nseeds: 1\nvariants:\n"
                         "  - {name: x, sim: {physics_step_s: -1}}\n", 4,
                         37, "variants[0].sim.physics_step_s must be a "
                         "positive number of seconds, not -1")
        self.assertError("scenarios: [a.yaml]\nseed: 1\n", 2, 1,
                         "unknown key 'seed' in the campaign (did you mean "
                         "'seeds'?)")
        self.assertError("seeds: 1\n", 1, 1, "missing required key "
                         "'scenarios'")
        self.assertError("scenarios: [a.yaml, c.yaml]\nseeds: 1\n", 1, 21,
                         "no such file 'c.yaml'")
        self.assertError("scenarios: [a.yaml]\nseeds: [1, 5-3]\n", 2, 12,
                         "the range 5-3 runs backwards")
        self.assertError("scenarios: [a.yaml]\nseeds: [1-3, 2]\n", 2, 14,
                         "seed 2 is given twice")
        self.assertError("scenarios: [a.yaml]\nseeds: [x]\n", 2, 9,
                         "expected a seed (a whole number) or a range")
        self.assertError("scenarios: [a.yaml]\nseeds: 1\nrobots: [0]\n", 3,
                         10, "robots must be >= 1")
        self.assertError("scenarios: [a.yaml]\nseeds: 1\nrobots: [2.5]\n", 3,
                         10, "robots: expected a whole number")
        self.assertError("scenarios: [a.yaml]\nseeds: 1\nuntil: -5\n", 3, 8,
                         "until must be a positive number")
        self.assertError("scenarios: [a.yaml]\nseeds: 1\nuntil: '5'\n", 3, 8,
                         "until: expected a number")
        self.assertError("scenarios: [a.yaml]\nseeds: 1\nvariants:\n"
                         "  - {preset: thesis}\n", 4, 5,
                         "variants[0]: missing required key 'name'")
        self.assertError("scenarios: [a.yaml]\nseeds: 1\nvariants:\n"
                         "  - {name: a}\n  - {name: a}\n", 5, 12,
                         "variant 'a' is given twice")
        self.assertError("scenarios: [a.yaml]\nseeds: 1\nvariants:\n"
                         "  - {name: 'a b'}\n", 4, 12, "it names folders")
        self.assertError("scenarios: [a.yaml]\nseeds: 1\nvariants:\n"
                         "  - {name: a, firmware: [1]}\n", 4, 25,
                         "variants[0].firmware: expected a mapping")
        self.assertError("scenarios: [a.yaml]\nseeds: 1\nvariants:\n"
                         "  - {name: a, colour: red}\n", 4, 15,
                         "unknown key 'colour' in variants[0]")
        self.assertError("scenarios: [a.yaml]\nseeds: 1\nseeds: 2\n", 3, 1,
                         "duplicate key 'seeds'")
        self.assertError("scenarios: [a.yaml\nseeds: 1\n", 2, 6,
                         "YAML syntax error")
        self.assertError("- 1\n", 1, 1, "the campaign: expected a mapping")
        self.assertError("scenarios: [a.yaml]\nseeds: 1\n---\nx: 1\n", 4, 1,
                         "a second YAML document")
        e = self.error("# nothing\n")
        self.assertIn("holds no campaign", e.message)

    def test_missing_file(self):
        with self.assertRaises(spec.CampaignError) as cm:
            spec.load(os.path.join(self.dir.name, "none.yaml"))
        self.assertIn("cannot read it", str(cm.exception))


if __name__ == "__main__":
    unittest.main()
