"""Figures of Documentation/lines.md. Run from the build tree:

    PYTHONPATH=build/release/lib/python3/dist-packages xvfb-run -a -s "-screen 0 1280x1024x24" \
        /usr/bin/python3 Documentation/images/lines_figures.py Documentation/images
"""
import os
import sys

from pqmesh import (vtkPQCurvatureLineTracer, vtkPQCurvatureTensor, vtkPQDefaultSurfaceSource,
                    vtkPQMeshReader, vtkPQRelativeCurvature, vtkPQRelativeSphere, vtkPQScene,
                    vtkPQUmbilicDetector)

folder = sys.argv[1] if len(sys.argv) > 1 else "."
data = os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../../shared/data")


def network(source, sphere=None, **settings):
    """Surface (with its tensors), umbilics and lines of `source` (an algorithm)."""
    curvature = vtkPQCurvatureTensor()
    curvature.SetInputConnection(source.GetOutputPort())
    last = curvature
    if sphere is not None:
        relative = vtkPQRelativeCurvature()
        relative.SetInputConnection(curvature.GetOutputPort())
        relative.SetRelativeSphere(sphere)
        last = relative
    detector = vtkPQUmbilicDetector()
    detector.SetInputConnection(last.GetOutputPort())
    tracer = vtkPQCurvatureLineTracer()
    tracer.SetInputConnection(last.GetOutputPort())
    tracer.SetUmbilicsConnection(detector.GetOutputPort(0))
    for key, value in settings.items():
        getattr(tracer, "Set" + key)(value)
    tracer.Update()
    assert curvature.GetErrorCode() == 0 and tracer.GetErrorCode() == 0
    return last.GetOutput(), detector.GetOutput(0), tracer.GetOutput()


def summary(lines):
    fd = lines.GetFieldData()
    value = lambda name: fd.GetArray(name).GetValue(0)
    return (f"{int(value('NumberOfFamily1Lines'))} + {int(value('NumberOfFamily2Lines'))} lines,"
            f" uncovered {100 * value('UncoveredFraction1'):.2f}% / "
            f"{100 * value('UncoveredFraction2'):.2f}%")


def picture(name, views, size=(1400, 560), top=False):
    scene = vtkPQScene()
    scene.SetImageSize(*size)
    for i, (title, (surface, umbilics, lines)) in enumerate(views):
        scene.AddView(f"{title}\n{summary(lines)}")
        if top:
            scene.SetViewCamera(i, vtkPQScene.CAMERA_TOP)
        scene.AddSurface(surface, None, False)
        length = surface.GetLength()
        scene.AddCurvatureLines(lines, 0.0012 * length)
        scene.AddUmbilics(umbilics, None, 0.006 * length)
    if not scene.WritePNG(f"{folder}/{name}"):
        sys.exit(f"cannot write {name}")


roof = vtkPQDefaultSurfaceSource()
stretched = vtkPQRelativeSphere()
stretched.SetRepresentationToEllipsoid()
stretched.SetAxes(1.0, 1.0, 0.6)
picture("lines-default-surface.png", [
    ("classical curvature lines", network(roof)),
    ("relative to the ellipsoid 1, 1, 0.6", network(roof, sphere=stretched)),
], top=True)

torus = vtkPQMeshReader()
torus.SetFileName(os.path.join(data, "torus.obj"))
picture("lines-torus-segments.png", [
    ("torus.obj, 4th-order Runge-Kutta (default)", network(torus)),
    ("torus.obj, the thesis' face segments", network(torus, Integration=1)),
])

views = []
for name in ("aqua-center.off", "botanic-garden-bubble-0.obj"):
    reader = vtkPQMeshReader()
    reader.SetFileName(os.path.join(data, name))
    views.append((name, network(reader)))
picture("lines-shared-data.png", views)
