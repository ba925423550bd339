"""Tests of ggemtools' readers on files in the formats the solver writes."""

import os
import tempfile
import textwrap
import unittest

import numpy as np

from ggemtools import foam, readers


class Scratch(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def write(self, name, text):
        path = os.path.join(self.dir, name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write(textwrap.dedent(text).lstrip("\n"))
        return path


class TimeSeries(Scratch):
    HEADER = ("# capsule c0: one row per time step\n"
              "# Time cx cy cz ux uy uz D\n")

    def test_columns_by_name(self):
        self.write("case/postProcessing/capsules/0.25/c0.dat",
                   self.HEADER + "0.25 1 2 3 4 5 6 0.1\n0.5 1.5 2 3 4 5 6 0.2\n"
                   "# SI columns: a comment line between rows is skipped\n")
        s = readers.read_series(os.path.join(self.dir, "case"), "c0", "0.25")
        self.assertEqual(list(s), ["Time", "cx", "cy", "cz", "ux", "uy", "uz", "D"])
        np.testing.assert_array_equal(s["Time"], [0.25, 0.5])
        np.testing.assert_array_equal(s["D"], [0.1, 0.2])

    def test_single_row(self):
        path = self.write("c0.dat", self.HEADER + "0 0 0 0 0 0 0 0.3\n")
        self.assertEqual(readers.read_time_series(path)["D"].shape, (1,))

    def test_header_and_rows_disagree(self):
        path = self.write("c0.dat", self.HEADER + "0 1 2 3\n")
        with self.assertRaises(ValueError):
            readers.read_time_series(path)

    def test_no_header(self):
        path = self.write("c0.dat", "0 1 2 3\n")
        with self.assertRaises(ValueError):
            readers.read_time_series(path)


class Membranes(Scratch):
    VTP = """
        <?xml version="1.0"?>
        <VTKFile type="PolyData" version="1.0" byte_order="LittleEndian">
          <PolyData>
            <FieldData>
              <DataArray type="Float64" Name="TimeValue" NumberOfTuples="1" format="ascii">0.5</DataArray>
            </FieldData>
            <Piece NumberOfPoints="3" NumberOfPolys="1">
              <PointData>
                <DataArray type="Float64" Name="forceDensity" NumberOfComponents="3" format="ascii">
                  1 0 0  0 2 0  0 0 3
                </DataArray>
                <DataArray type="Float64" Name="dilation" format="ascii">
                  1 1.5 2
                </DataArray>
              </PointData>
              <Points>
                <DataArray type="Float64" NumberOfComponents="3" format="ascii">
                  0 0 0  1 0 0  0 1 0
                </DataArray>
              </Points>
              <Polys>
                <DataArray type="Int32" Name="connectivity" format="ascii">0 1 2</DataArray>
                <DataArray type="Int32" Name="offsets" format="ascii">3</DataArray>
              </Polys>
            </Piece>
          </PolyData>
        </VTKFile>
        """

    def test_points_and_point_data(self):
        path = self.write("VTK/c0_0.5.vtp", self.VTP)
        pts, data = readers.read_vtp(path)
        np.testing.assert_array_equal(pts, [[0, 0, 0], [1, 0, 0], [0, 1, 0]])
        np.testing.assert_array_equal(np.linalg.norm(data["forceDensity"], axis=1), [1, 2, 3])
        np.testing.assert_array_equal(data["dilation"], [1, 1.5, 2])
        self.assertEqual(float(data["TimeValue"]), 0.5)

    def test_series_in_time_order(self):
        path = self.write("VTK/c0.vtp.series", """
            {
              "file-series-version" : "1.0",
              "files" : [
                { "name" : "c0_1.vtp", "time" : 1 },
                { "name" : "c0_0.5.vtp", "time" : 0.5 }
              ]
            }
            """)
        got = readers.read_vtp_series(path)
        self.assertEqual([t for t, _ in got], [0.5, 1.0])
        self.assertEqual(got[0][1], os.path.join(self.dir, "VTK", "c0_0.5.vtp"))


class State(Scratch):
    def test_coefficients_of_each_capsule(self):
        path = self.write("0.5/uniform/capsules", """
            FoamFile { version 2.0; format ascii; class capsuleCloud; object capsules; }
            timeIndex 12;
            upper
            {
                N 2;
                coefficients 12(1 2 3 4 5 6 7 8 9 10 11 -1.5e-3);
                targetVolume 4.18879;
                volumeCorrected 0;
                periodShift (0 0 0);
                hasVelocity0 true;
                velocity0 8((0 0 0) (0 0 0) (0 0 0) (0 0 0) (0 0 0) (0 0 0) (0 0 0) (0 0 0));
            }
            lower
            {
                N 2;
                coefficients 12{0.5};
                hasVelocity0 false;
            }
            """)
        s = readers.read_state(path)
        self.assertEqual(sorted(s), ["upper"])   # a uniform list is not read
        self.assertEqual(s["upper"]["N"], 2)
        self.assertEqual(s["upper"]["coefficients"][-1], -1.5e-3)
        self.assertAlmostEqual(s["upper"]["targetVolume"], 4.18879)
        self.assertTrue(s["upper"]["hasVelocity0"])

    def test_short_list(self):
        path = self.write("capsules", "c0 { N 2; coefficients 12(1 2 3); }\n")
        with self.assertRaises(ValueError):
            readers.read_state(path)


class Fields(Scratch):
    def test_uniform_and_nonuniform(self):
        path = self.write("0/U", """
            FoamFile { version 2.0; format ascii; class volVectorField; object U; }
            dimensions [0 1 -1 0 0 0 0];
            internalField nonuniform List<vector> 2((1 2 3) (4 5 6));
            boundaryField
            {
                top { type ggemVelocity; value uniform (1 0 0); }
            }
            """)
        np.testing.assert_array_equal(foam.read_internal_field(path), [[1, 2, 3], [4, 5, 6]])
        np.testing.assert_array_equal(foam.read_patch_field(path, "top", 2), [[1, 0, 0], [1, 0, 0]])


if __name__ == "__main__":
    unittest.main()
