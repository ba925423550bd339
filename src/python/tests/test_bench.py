"""Tests of the benchmarks' run cache: a record is reused only for the same
tutorial inputs, settings and build."""

import json
import os
import tempfile
import unittest
from unittest import mock

from ggemtools import bench


class RunCache(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        root = self.tmp.name
        self.lib = os.path.join(root, "platforms", "linux64Test", "lib")
        self.bin = os.path.join(root, "platforms", "linux64Test", "bin")
        os.makedirs(self.lib)
        os.makedirs(self.bin)
        self.write(os.path.join(self.lib, "libcapsuleCloud.so"), b"build one")
        self.write(os.path.join(self.bin, "ggemCapsuleFoam"), b"solver")
        tut = os.path.join(root, "tutorials", "scene")
        os.makedirs(os.path.join(tut, "system"))
        self.write(os.path.join(tut, "system", "controlDict"), b"endTime 1;")
        self.case = os.path.join(root, "case")
        os.makedirs(self.case)
        self.patches = [mock.patch.object(bench, "project", return_value=root),
                        mock.patch.dict(os.environ, {"WM_OPTIONS": "linux64Test"})]
        for p in self.patches:
            p.start()
        bench._build_digest.clear()

    def tearDown(self):
        for p in self.patches:
            p.stop()
        bench._build_digest.clear()
        self.tmp.cleanup()

    @staticmethod
    def write(path, data):
        with open(path, "wb") as f:
            f.write(data)

    def record(self, key):
        with open(os.path.join(self.case, "benchmark.json"), "w") as f:
            json.dump({"key": key, "seconds": 1.0}, f)

    def test_reused_for_the_same_build_and_settings(self):
        key = bench.variant_key("scene", "L 8;")
        self.record(key)
        self.assertIsNotNone(bench.cached_record(self.case, bench.variant_key("scene", "L 8;")))
        self.assertIsNone(bench.cached_record(self.case, bench.variant_key("scene", "L 12;")))
        self.assertIsNone(bench.cached_record(self.case, bench.variant_key("scene", "L 8;", np_ranks=2)))

    def test_not_reused_after_a_rebuild(self):
        self.record(bench.variant_key("scene", "L 8;"))
        self.write(os.path.join(self.lib, "libcapsuleCloud.so"), b"build two")
        bench._build_digest.clear()
        self.assertIsNone(bench.cached_record(self.case, bench.variant_key("scene", "L 8;")))

    def test_not_reused_after_the_tutorial_changed(self):
        self.record(bench.variant_key("scene", "L 8;"))
        self.write(os.path.join(self.tmp.name, "tutorials", "scene", "system", "controlDict"),
                   b"endTime 2;")
        self.assertIsNone(bench.cached_record(self.case, bench.variant_key("scene", "L 8;")))

    def test_the_unit_tests_binary_is_not_part_of_the_build(self):
        before = bench.build_digest()
        self.write(os.path.join(self.bin, "ggemUnitTests"), b"tests")
        bench._build_digest.clear()
        self.assertEqual(bench.build_digest(), before)
        self.write(os.path.join(self.bin, "seedCapsules"), b"utility")
        bench._build_digest.clear()
        self.assertNotEqual(bench.build_digest(), before)



class LeadingOptions(unittest.TestCase):
    options = {"-lambda": (float, 1.0), "-repeat": (int, 0)}

    def test_pairs_in_any_order_then_the_positional_arguments(self):
        self.assertEqual(bench.leading_options(["-repeat", "3", "-lambda", "5", "32"],
                                               self.options),
                         ({"-lambda": 5.0, "-repeat": 3}, ["32"]))
        self.assertEqual(bench.leading_options([], self.options),
                         ({"-lambda": 1.0, "-repeat": 0}, []))

    def test_unknown_option_or_bad_value_exits_naming_it(self):
        for args, word in ((["-lamda", "5"], "-lamda"), (["-lambda"], "-lambda"),
                           (["-repeat", "x"], "-repeat")):
            with self.assertRaises(SystemExit) as e:
                bench.leading_options(args, self.options)
            self.assertIn(word, str(e.exception.code))

if __name__ == "__main__":
    unittest.main()
