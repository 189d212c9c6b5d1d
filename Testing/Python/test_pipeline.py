"""pqmesh's VTK classes from Python, in pipelines mixed with Debian's vtkmodules."""
import math
import os
import tempfile
import unittest

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersCore import vtkElevationFilter, vtkPolyDataNormals
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersSources import vtkSphereSource

import pqmesh
from pqmesh import names
from pqmesh import (vtkPQCurvatureLineTracer, vtkPQCurvatureTensor, vtkPQDefaultSurfaceSource, vtkPQErrorCode,
                    vtkPQMeshReader, vtkPQMeshValidator, vtkPQMeshWriter, vtkPQMessageCollector,
                    vtkPQPlanarizer, vtkPQQuadExtractor, vtkPQRelativeCurvature, vtkPQRelativeSphere, vtkPQScene,
                    vtkPQUmbilicDetector)


def ellipsoid(a, b, c, resolution=30):
    sphere = vtkSphereSource()
    sphere.SetRadius(1.0)
    sphere.SetThetaResolution(2 * resolution)
    sphere.SetPhiResolution(resolution)
    transform = vtkTransform()
    transform.Scale(a, b, c)
    scaled = vtkTransformPolyDataFilter()
    scaled.SetInputConnection(sphere.GetOutputPort())
    scaled.SetTransform(transform)
    scaled.Update()
    return scaled.GetOutput()  # the data: the filters go out of scope with this function


class PipelineTest(unittest.TestCase):
    def test_validator_in_a_vtkmodules_pipeline(self):
        a, b, c = 3.0, 2.0, 1.0
        validator = vtkPQMeshValidator()
        validator.SetInputData(ellipsoid(a, b, c))
        elevation = vtkElevationFilter()  # a vtkmodules filter downstream of ours
        elevation.SetInputConnection(validator.GetOutputPort())
        elevation.Update()
        out = elevation.GetOutput()
        points = numpy_support.vtk_to_numpy(out.GetPoints().GetData())
        normals = numpy_support.vtk_to_numpy(out.GetPointData().GetArray(names.Normals))
        exact = points / np.array([a * a, b * b, c * c])
        exact /= np.linalg.norm(exact, axis=1)[:, None]
        angle = np.degrees(np.arccos(np.clip((normals * exact).sum(1), -1, 1)))
        self.assertLess(np.median(angle), 2.0)
        self.assertTrue(np.all((normals * points).sum(1) > 0), "outward normals")
        self.assertIsNotNone(out.GetPointData().GetArray("Elevation"))
        fd = out.GetFieldData()
        self.assertEqual(fd.GetArray(names.EulerCharacteristic).GetValue(0), 2)
        self.assertEqual(validator.GetNumberOfIssues(), 0)

    def test_curvature_of_an_ellipsoid(self):
        a, b, c = 3.0, 2.0, 1.0
        errors = []
        for resolution in (30, 60):
            curvature = vtkPQCurvatureTensor()  # fed by vtkmodules filters
            curvature.SetInputData(ellipsoid(a, b, c, resolution))
            curvature.Update()
            self.assertEqual(curvature.GetErrorCode(), 0)
            out = curvature.GetOutput()
            points = numpy_support.vtk_to_numpy(out.GetPoints().GetData())
            k = numpy_support.vtk_to_numpy(out.GetPointData().GetArray(names.PrincipalCurvatures))
            self.assertEqual(k.shape, (out.GetNumberOfPoints(), 2))
            self.assertTrue(np.all(k[:, 0] >= k[:, 1]))
            self.assertTrue(np.all(k[:, 1] > 0), "outward normals: positive curvatures")
            # Against the exact Gauss curvature of the ellipsoid.
            q = ((points / np.array([a * a, b * b, c * c])) ** 2).sum(1)
            gauss = 1.0 / (a * a * b * b * c * c * q * q)
            errors.append(np.median(np.abs(k[:, 0] * k[:, 1] - gauss) / gauss))
            method = out.GetFieldData().GetAbstractArray(names.CurvatureMethod).GetValue(0)
            self.assertEqual(method, "jet")
            self.assertEqual(out.GetPointData().GetArray(names.CurvatureTensor).GetNumberOfComponents(), 6)
        # Measured: 5.8 % and 1.5 % (second order in the edge length).
        self.assertLess(errors[1], 0.02)
        self.assertLess(errors[1], errors[0] / 3)

    def test_relative_curvature_follows_the_sphere(self):
        # S = 2 R for R the ellipsoid (3, 2, 1): relative curvature 1/2; changing R re-runs the
        # relative filter only.
        curvature = vtkPQCurvatureTensor()
        curvature.SetInputData(ellipsoid(6.0, 4.0, 2.0, 60))
        sphere = vtkPQRelativeSphere()
        sphere.SetRepresentationToEllipsoid()
        sphere.SetAxes(3.0, 2.0, 1.0)
        relative = vtkPQRelativeCurvature()
        relative.SetInputConnection(curvature.GetOutputPort())
        relative.SetRelativeSphere(sphere)
        relative.Update()
        self.assertEqual(relative.GetErrorCode(), 0)
        pd = relative.GetOutput().GetPointData()
        k = numpy_support.vtk_to_numpy(pd.GetArray(names.RelativeCurvatures))
        self.assertLess(np.median(np.abs(k * 2.0 - 1.0)), 0.02)
        self.assertEqual(sphere.Describe(), "ellipsoid 3, 2, 1")
        runs = curvature.GetOutput().GetMTime()
        sphere.SetRotationAngles(0.0, 0.0, 30.0)
        relative.Update()
        self.assertEqual(curvature.GetOutput().GetMTime(), runs)
        angles = numpy_support.vtk_to_numpy(relative.GetOutput().GetPointData().GetArray(names.RelativeAngle))
        self.assertLess(angles.min(), 89.0)

    def test_umbilics_of_an_ellipsoid_with_a_manual_one(self):
        # Four wedges on an ellipsoid with three axes; a point added by hand on the second port.
        curvature = vtkPQCurvatureTensor()
        curvature.SetInputData(ellipsoid(3.0, 2.0, 1.0, 80))
        points = vtkPoints()
        points.InsertNextPoint(0.0, 0.0, 1.0)
        manual = vtkPolyData()
        manual.SetPoints(points)
        detector = vtkPQUmbilicDetector()
        detector.SetInputConnection(curvature.GetOutputPort())
        detector.SetManualUmbilicsData(manual)
        detector.Update()
        self.assertEqual(detector.GetErrorCode(), 0)
        out = detector.GetOutput(0)
        kinds = numpy_support.vtk_to_numpy(out.GetPointData().GetArray(names.UmbilicType))
        by_hand = numpy_support.vtk_to_numpy(out.GetPointData().GetArray(names.Manual))
        self.assertEqual(list(kinds[by_hand == 0]), [1, 1, 1, 1])
        self.assertEqual(int(by_hand.sum()), 1)
        where = numpy_support.vtk_to_numpy(out.GetPoints().GetData())[by_hand == 0]
        # Analytic: (+-3 sqrt(5/8), 0, +-sqrt(3/8)); the mesh is a coarse UV sphere, so loosely.
        self.assertLess(np.abs(np.abs(where[:, 0]) - 3 * np.sqrt(5 / 8)).max(), 0.1)
        self.assertLess(np.abs(np.abs(where[:, 2]) - np.sqrt(3 / 8)).max(), 0.1)
        self.assertEqual(out.GetFieldData().GetArray(names.IndexSum).GetValue(0), 2.0)

    def test_curvature_lines_of_the_default_surface(self):
        # Both families of lines, started on the umbilics the detector found; numpy views of
        # the cell arrays; FaceId names triangles of the input.
        source = vtkPQDefaultSurfaceSource()
        source.SetEdgeLength(0.4)
        curvature = vtkPQCurvatureTensor()
        curvature.SetInputConnection(source.GetOutputPort())
        detector = vtkPQUmbilicDetector()
        detector.SetInputConnection(curvature.GetOutputPort())
        tracer = vtkPQCurvatureLineTracer()
        tracer.SetInputConnection(curvature.GetOutputPort())
        tracer.SetUmbilicsConnection(detector.GetOutputPort(0))
        tracer.Update()
        self.assertEqual(tracer.GetErrorCode(), 0)
        lines = tracer.GetOutput()
        family = numpy_support.vtk_to_numpy(lines.GetCellData().GetArray(names.Family))
        self.assertGreater((family == 1).sum(), 10)
        self.assertGreater((family == 2).sum(), 10)
        termination = numpy_support.vtk_to_numpy(lines.GetCellData().GetArray(names.Termination))
        self.assertTrue(((termination >= 1) & (termination <= 8)).all())
        faces = numpy_support.vtk_to_numpy(lines.GetPointData().GetArray(names.FaceId))
        self.assertGreaterEqual(faces.min(), 0)
        self.assertLess(faces.max(), curvature.GetOutput().GetNumberOfPolys())
        self.assertLess(lines.GetFieldData().GetArray(names.UncoveredFraction1).GetValue(0), 0.02)

        # Stage 5 on that network: a quad-dominant mesh with the surface's topology.
        extractor = vtkPQQuadExtractor()
        extractor.SetInputConnection(curvature.GetOutputPort())
        extractor.SetLinesConnection(tracer.GetOutputPort())
        extractor.SetUmbilicsConnection(detector.GetOutputPort(0))
        extractor.Update()
        self.assertEqual(extractor.GetErrorCode(), 0)
        quads = extractor.GetOutput()
        fd = quads.GetFieldData()
        self.assertEqual(fd.GetArray(names.TopologyMatches).GetValue(0), 1)
        self.assertGreater(fd.GetArray(names.QuadFraction).GetValue(0), 0.8)
        planarity = numpy_support.vtk_to_numpy(quads.GetCellData().GetArray(names.Planarity))
        self.assertEqual(len(planarity), quads.GetNumberOfPolys())
        self.assertTrue(np.isfinite(planarity).all())
        kinds = numpy_support.vtk_to_numpy(quads.GetPointData().GetArray(names.VertexKind))
        self.assertTrue(((kinds >= 1) & (kinds <= 6)).all())

        # Stage 6: planar faces near the ellipsoid, the history in field data.
        planarizer = vtkPQPlanarizer()
        planarizer.SetInputConnection(extractor.GetOutputPort())
        planarizer.SetReferenceConnection(curvature.GetOutputPort())
        planarizer.SetSolverToPenalty()
        planarizer.Update()
        self.assertEqual(planarizer.GetErrorCode(), 0)
        pq = planarizer.GetOutput()
        fd = pq.GetFieldData()
        self.assertEqual(fd.GetArray(names.Converged).GetValue(0), 1)
        planarity = numpy_support.vtk_to_numpy(pq.GetCellData().GetArray(names.Planarity))
        self.assertLessEqual(planarity.max(), 1e-3)
        closeness = numpy_support.vtk_to_numpy(pq.GetPointData().GetArray(names.Closeness))
        self.assertLess(closeness.max(), 5e-3 * fd.GetArray(names.ReferenceDiagonal).GetValue(0))
        history = numpy_support.vtk_to_numpy(fd.GetArray(names.HistoryMaxPlanarity))
        self.assertEqual(len(history), fd.GetArray(names.Iterations).GetValue(0) + 1)

    def test_spherical_harmonic_sphere_from_numpy(self):
        # R as coefficients from numpy: h_0^0 = r sqrt(4 pi) is the sphere of radius r, so the
        # relative curvatures of a sphere of radius 2 are r / 2.
        curvature = vtkPQCurvatureTensor()
        curvature.SetInputData(ellipsoid(2.0, 2.0, 2.0, 40))
        coefficients = np.zeros(16)
        coefficients[0] = 3.0 * np.sqrt(4.0 * np.pi)
        sphere = vtkPQRelativeSphere()
        sphere.SetRepresentationToSphericalHarmonics()
        sphere.SetCoefficients(numpy_support.numpy_to_vtk(coefficients, deep=1))
        relative = vtkPQRelativeCurvature()
        relative.SetInputConnection(curvature.GetOutputPort())
        relative.SetRelativeSphere(sphere)
        relative.Update()
        self.assertEqual(relative.GetErrorCode(), 0)
        k = numpy_support.vtk_to_numpy(relative.GetOutput().GetPointData().GetArray(names.RelativeCurvatures))
        self.assertLess(np.median(np.abs(k - 1.5)), 0.02)
        self.assertEqual(sphere.Describe(), "spherical harmonics (16 coefficients)")
        fd = relative.GetOutput().GetFieldData()
        self.assertAlmostEqual(fd.GetArray(names.MinimumPrincipalRadius).GetValue(0), 3.0, places=9)

    def test_default_surface_write_and_read_back(self):
        source = vtkPQDefaultSurfaceSource()
        source.SetEdgeLength(0.8)
        validator = vtkPQMeshValidator()
        validator.SetInputConnection(source.GetOutputPort())
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "roof.vtp")
            writer = vtkPQMeshWriter()
            writer.SetInputConnection(validator.GetOutputPort())
            writer.SetFileName(path)
            self.assertEqual(writer.Write(), 1)
            reader = vtkPQMeshReader()
            reader.SetFileName(path)
            smooth = vtkPolyDataNormals()  # vtkmodules again, fed by our reader
            smooth.SetInputConnection(reader.GetOutputPort())
            smooth.Update()
            self.assertEqual(reader.GetFormat(), "vtp")
            self.assertEqual(smooth.GetOutput().GetNumberOfPolys(),
                             validator.GetOutput().GetNumberOfPolys())

    def test_errors_are_observed_not_printed(self):
        reader = vtkPQMeshReader()
        messages = vtkPQMessageCollector()
        messages.Watch(reader)
        reader.SetFileName("/no/such/mesh.off")
        reader.Update()
        self.assertEqual(messages.GetNumberOfErrors(), 1)
        self.assertIn("no such file", messages.GetError(0))
        self.assertEqual(reader.GetOutput().GetNumberOfPoints(), 0)
        self.assertTrue(vtkPQErrorCode.IsBadInput(reader.GetErrorCode()))

    def test_sphere_spec_and_prescribed_umbilics(self):
        # vtkPQRelativeSphere owns the --sphere grammar and thesis 5.3's prescription.
        sphere = vtkPQRelativeSphere()
        self.assertEqual(sphere.SetFromSpec("superellipsoid:2,0.7,1.4,2.5"), vtkPQRelativeSphere.SUCCESS)
        self.assertEqual(sphere.GetRepresentation(), vtkPQRelativeSphere.SUPERELLIPSOID)
        self.assertEqual(sphere.GetSpec(), "superellipsoid:2,0.7,1.4,2.5")
        self.assertEqual(sphere.SetFromSpec("cube:1"), vtkPQRelativeSphere.MALFORMED_SPEC)
        self.assertIn("cube:1", sphere.GetErrorMessage())
        self.assertEqual(sphere.GetSpec(), "superellipsoid:2,0.7,1.4,2.5", "unchanged by a bad SPEC")
        self.assertEqual(sphere.SetFromSpec("mesh:/no/such/file.off"), vtkPQRelativeSphere.BAD_INPUT)
        self.assertIn("/no/such/file.off", sphere.GetErrorMessage())
        # The pole of an ellipsoid made a relative umbilic: R becomes spherical harmonics.
        curvature = vtkPQCurvatureTensor()
        curvature.SetInputData(ellipsoid(3.0, 2.0, 1.0, 40))
        curvature.Update()
        points = vtkPolyData()
        where = vtkPoints()
        where.InsertNextPoint(0.0, 0.0, 1.0)
        points.SetPoints(where)
        self.assertEqual(sphere.PrescribeUmbilics(curvature.GetOutput(), points, 3), vtkPQRelativeSphere.SUCCESS,
                         sphere.GetErrorMessage())
        self.assertEqual(sphere.GetRepresentation(), vtkPQRelativeSphere.SPHERICAL_HARMONICS)
        self.assertEqual(sphere.GetCoefficients().GetNumberOfValues(), 16)
        self.assertIn("1 prescribed umbilic at degree 3", sphere.GetPrescriptionSummary())
        self.assertEqual(sphere.PrescribeUmbilics(curvature.GetOutput(), points, 40), vtkPQRelativeSphere.BAD_INPUT)

    def test_package_exposes_the_classes(self):
        for name in ("vtkPQMeshReader", "vtkPQMeshWriter", "vtkPQMeshValidator", "vtkPQCurvatureTensor",
                     "vtkPQDefaultSurfaceSource", "vtkPQMessageCollector", "vtkPQScene",
                     "vtkPQRelativeSphere", "vtkPQRelativeCurvature", "vtkPQUmbilicDetector",
                     "vtkPQCurvatureLineTracer"):
            self.assertTrue(hasattr(pqmesh, name), name)
        scene = vtkPQScene()
        scene.SetImageSize(320, 200)
        self.assertEqual(scene.GetImageSize(), (320, 200))
        self.assertEqual(scene.AddView("view"), 0)


if __name__ == "__main__":
    unittest.main()
