"""Every campaign file shipped in campaigns/ loads, and sil_run accepts
every variant's preset and parameters: docs/experiments.md tells users
to run them as they are."""
import glob
import os
import shutil
import tempfile
import unittest

import yaml

from campaign import runs, spec

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "..",
                                     ".."))
SHIPPED = sorted(glob.glob(os.path.join(ROOT, "campaigns", "*.yaml")))


def lay_out(tmp, path):
    """A copy of the campaign file at path in tmp/campaigns/, beside the
    real scenarios/ and a stand-in for each generated map it names
    (campaigns/maps/ is made by make-maps.sh, not kept in git)."""
    camp_dir = os.path.join(tmp, "campaigns")
    os.makedirs(os.path.join(camp_dir, "maps"))
    os.symlink(os.path.join(ROOT, "scenarios"), os.path.join(tmp,
                                                             "scenarios"))
    with open(path, encoding="utf-8") as f:
        listed = yaml.safe_load(f)["scenarios"]
    for p in listed if isinstance(listed, list) else [listed]:
        if p.startswith("maps/"):
            with open(os.path.join(camp_dir, p), "w") as f:
                f.write("arena: {}\n")
    copy = os.path.join(camp_dir, os.path.basename(path))
    shutil.copyfile(path, copy)
    return copy


class ShippedCampaignsTest(unittest.TestCase):
    def test_there_are_campaigns(self):
        names = [os.path.basename(p) for p in SHIPPED]
        for name in ("exp1.yaml", "exp2.yaml", "sixteen.yaml",
                     "faults.yaml", "generated.yaml", "ablation.yaml",
                     "thesis.yaml", "thesis-sixteen.yaml",
                     "thesis-generated.yaml"):
            self.assertIn(name, names)

    def test_each_loads(self):
        for path in SHIPPED:
            with self.subTest(campaign=os.path.basename(path)), \
                    tempfile.TemporaryDirectory() as tmp:
                camp = spec.load(lay_out(tmp, path))
                self.assertTrue(camp.scenarios)
                self.assertTrue(camp.seeds)

    @unittest.skipUnless(os.environ.get("SIL_RUN"), "SIL_RUN not set (CTest "
                         "sets it to the built sil_run)")
    def test_sil_run_takes_every_variant(self):
        exp1 = os.path.join(ROOT, "scenarios", "exp1.yaml")
        for path in SHIPPED:
            with tempfile.TemporaryDirectory() as tmp:
                copy = lay_out(tmp, path)
                camp = spec.load(copy)
                for v in camp.variants:
                    with self.subTest(campaign=os.path.basename(path),
                                      variant=v.name):
                        params = runs.expected_params(os.environ["SIL_RUN"],
                                                      exp1, v, copy)
                        fw = params["firmware"]
                        if v.preset is not None:
                            self.assertEqual(params["firmware_preset"],
                                             v.preset)
                        for name, text, _ in v.sets:
                            self.assertAlmostEqual(fw[name], float(text),
                                                   places=5)


if __name__ == "__main__":
    unittest.main()
