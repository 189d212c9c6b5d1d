"""Figures of Documentation/umbilics.md. Run from the build tree:

    PYTHONPATH=build/release/lib/python3/dist-packages xvfb-run -a -s "-screen 0 1280x1024x24" \
        /usr/bin/python3 Documentation/images/umbilics_figures.py Documentation/images
"""
import sys

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersCore import vtkTriangleFilter
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkFiltersModeling import vtkLoopSubdivisionFilter
from vtkmodules.vtkFiltersSources import vtkPlaneSource, vtkPlatonicSolidSource

from pqmesh import (vtkPQCurvatureTensor, vtkPQRelativeCurvature, vtkPQRelativeSphere,
                    vtkPQScene, vtkPQUmbilicDetector)

folder = sys.argv[1] if len(sys.argv) > 1 else "."


def ellipsoid(a, b, c, levels=5, noise=0.0, seed=1):
    """An icosphere (irregular enough: valence 5 and 6) mapped onto the ellipsoid, with normal
    noise of `noise` mean edge lengths."""
    ico = vtkPlatonicSolidSource()
    ico.SetSolidTypeToIcosahedron()
    loop = vtkLoopSubdivisionFilter()
    loop.SetInputConnection(ico.GetOutputPort())
    loop.SetNumberOfSubdivisions(levels)
    loop.Update()
    mesh = loop.GetOutput()
    p = numpy_support.vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    p /= np.linalg.norm(p, axis=1)[:, None]
    p *= np.array([a, b, c])
    if noise > 0:
        n = p / np.array([a, b, c]) ** 2
        n /= np.linalg.norm(n, axis=1)[:, None]
        edge = np.sqrt(4 * np.pi * (a * b * c) ** (2 / 3) / mesh.GetNumberOfPolys() * 4 / np.sqrt(3))
        p += np.random.default_rng(seed).normal(0, noise * edge, len(p))[:, None] * n
    mesh.GetPoints().SetData(numpy_support.numpy_to_vtk(p, deep=True))
    return mesh


def umbilics(surface, **settings):
    curvature = vtkPQCurvatureTensor()
    curvature.SetInputData(surface)
    for key, value in settings.get("curvature", {}).items():
        getattr(curvature, "Set" + key)(value)
    last = curvature
    if "sphere" in settings:
        relative = vtkPQRelativeCurvature()
        relative.SetInputConnection(curvature.GetOutputPort())
        relative.SetRelativeSphere(settings["sphere"])
        last = relative
    detector = vtkPQUmbilicDetector()
    detector.SetInputConnection(last.GetOutputPort())
    detector.Update()
    return last.GetOutput(), detector.GetOutput(0), detector.GetOutput(1)


def summary(points):
    fd = points.GetFieldData()
    value = lambda name: int(fd.GetArray(name).GetValue(0))
    return (f"{points.GetNumberOfPoints()} umbilics ({value('NumberOfWedges')} wedges, "
            f"{value('NumberOfTrisectors')} trisectors), {value('NumberOfRegions')} regions, "
            f"{value('NumberOfCancelledPairs')} cancelled pairs")


def picture(name, views, radius):
    scene = vtkPQScene()
    scene.SetImageSize(1400, 560)
    for title, (surface, points, regions) in views:
        scene.AddView(f"{title}\n{summary(points)}")
        scene.AddSurface(surface, None, False)
        scene.AddUmbilics(points, regions, radius)
    if not scene.WritePNG(f"{folder}/{name}"):
        sys.exit(f"cannot write {name}")


rounder = vtkPQRelativeSphere()
rounder.SetRepresentationToEllipsoid()
rounder.SetAxes(1.2, 1.0, 0.9)
picture("umbilics-ellipsoid.png", [
    ("classical", umbilics(ellipsoid(3, 2, 1))),
    ("relative to the ellipsoid 1.2, 1, 0.9", umbilics(ellipsoid(3, 2, 1), sphere=rounder)),
], 0.06)

noisy = ellipsoid(3, 2, 1, noise=0.1, seed=7)
picture("umbilics-noise.png", [
    ("noise 0.1 h, jet fit", umbilics(noisy)),
    ("noise 0.1 h, integral invariants 12 h", umbilics(noisy, curvature={
        "Method": vtkPQCurvatureTensor.INTEGRAL_INVARIANTS, "RadiusFactor": 12.0,
        "PatchDegree": 4, "SmoothingIterations": 2})),
], 0.04)

plane = vtkPlaneSource()
plane.SetResolution(60, 60)
plane.SetOrigin(-1, -1, 0)
plane.SetPoint1(1, -1, 0)
plane.SetPoint2(-1, 1, 0)
triangles = vtkTriangleFilter()
triangles.SetInputConnection(plane.GetOutputPort())
triangles.Update()
saddle = triangles.GetOutput()
q = numpy_support.vtk_to_numpy(saddle.GetPoints().GetData()).astype(float)
q[:, 0] += 0.3 * (2.0 / 60) * np.sin(17.0 * q[:, 1])  # not a regular grid
q[:, 2] = 0.3 * (q[:, 0] ** 3 - 3 * q[:, 0] * q[:, 1] ** 2)
saddle.GetPoints().SetData(numpy_support.numpy_to_vtk(q, deep=True))
picture("umbilics-saddle-sphere.png", [
    ("monkey saddle", umbilics(saddle)),
    ("sphere", umbilics(ellipsoid(1, 1, 1, levels=4))),
], 0.04)
