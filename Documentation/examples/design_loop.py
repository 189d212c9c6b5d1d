"""The thesis' interactive design loop as a script: turn the relative sphere R, watch the umbilics move.

The relative curvature lines of a surface depend on the relative sphere R, here an ellipsoid: a
designer changes R until the lines and their umbilics suit the surface. This script turns R about
an axis in N steps and after each turn updates the relative curvature and the umbilics (with
--lines also the relative curvature lines), timing the update. Only the filters after R run
again: the surface's curvature tensor is estimated once. All steps go into one comparison PNG,
one view per angle, seen from above: the umbilics as red wedges and blue trisectors on the
surface coloured by the angle between the two relative directions (RelativeAngle, degrees), or,
with --lines, on the plain surface with the lines (family 1 orange, family 2 blue).

Run from the repository, with the package built:

    PYTHONPATH=build/release/lib/python3/dist-packages xvfb-run -a -s "-screen 0 1280x1024x24" \\
        /usr/bin/python3 Documentation/examples/design_loop.py -o design.png --lines

The surface is the embedded default surface (vtkPQDefaultSurfaceSource) unless a mesh file is
given. Prints one line per step: the angle, the umbilics (and lines), the update time. On failure
prints the reason and exits with 3 (bad input), 4 (numerical failure) or 1 (rendering, writing,
--check), as the pqmesh program does.
"""
import argparse
import collections
import math
import sys
import time

from vtkmodules.vtkCommonDataModel import vtkPolyData

from picture_check import CheckError, check_png
from pqmesh import names
from pqmesh import (vtkPQCurvatureLineTracer, vtkPQCurvatureTensor, vtkPQDefaultSurfaceSource,
                    vtkPQErrorCode, vtkPQMeshReader, vtkPQMeshValidator, vtkPQMessageCollector,
                    vtkPQRelativeCurvature, vtkPQRelativeSphere, vtkPQScene, vtkPQUmbilicDetector)

VIEW_SIZE = (640, 560)  # leaves room below the surface (seen from above) for the titles
AXES = "xyz"
Step = collections.namedtuple("Step", "angle wedges trisectors surface umbilics lines")


class PipelineError(Exception):
    def __init__(self, message, exit_code):
        super().__init__(message)
        self.exit_code = exit_code


def update(algorithm, messages):
    """Updates `algorithm` (and what is upstream); raises the first error `messages` collected."""
    messages.Watch(algorithm)
    algorithm.Update()
    if messages.GetNumberOfErrors() > 0:
        code = 3 if vtkPQErrorCode.IsBadInput(algorithm.GetErrorCode()) else 4
        raise PipelineError(messages.GetError(0), code)


def count(data, name):
    return int(data.GetFieldData().GetArray(name).GetValue(0))


def snapshot(data):
    """A copy of a filter's output, which the filter overwrites at its next update."""
    copy = vtkPolyData()
    copy.DeepCopy(data)
    return copy


def design_loop(args):
    """Turns R in `args.steps` steps, printing a line per step; returns the Steps."""
    messages = vtkPQMessageCollector()  # errors as text, instead of VTK's output window
    # The surface, validated and with its normals, and its curvature tensor: computed once.
    if args.mesh:
        source = vtkPQMeshReader()
        source.SetFileName(args.mesh)
    else:
        source = vtkPQDefaultSurfaceSource()
    validator = vtkPQMeshValidator()
    validator.SetInputConnection(source.GetOutputPort())
    curvature = vtkPQCurvatureTensor()
    curvature.SetInputConnection(validator.GetOutputPort())
    for algorithm in (source, validator, curvature):
        update(algorithm, messages)
    # R and what depends on it: the relative curvature, its umbilics and lines.
    sphere = vtkPQRelativeSphere()
    sphere.SetRepresentationToEllipsoid()
    sphere.SetAxes(*args.axes)
    relative = vtkPQRelativeCurvature()
    relative.SetInputConnection(curvature.GetOutputPort())
    relative.SetRelativeSphere(sphere)
    detector = vtkPQUmbilicDetector()  # Field AUTOMATIC: the relative field, since there is one
    detector.SetInputConnection(relative.GetOutputPort())
    tracer = vtkPQCurvatureLineTracer()
    tracer.SetInputConnection(relative.GetOutputPort())
    tracer.SetUmbilicsConnection(detector.GetOutputPort(0))
    stages = (relative, detector, tracer) if args.lines else (relative, detector)

    steps = []
    for step in range(args.steps):
        angle = 180.0 * step / args.steps  # an ellipsoid is the same after a half turn
        rotation = [0.0, 0.0, 0.0]
        rotation[AXES.index(args.axis)] = angle
        sphere.SetRotationAngles(rotation)  # R is modified: the filters after it are out of date
        start = time.perf_counter()
        for algorithm in stages:
            update(algorithm, messages)
        milliseconds = 1000 * (time.perf_counter() - start)
        umbilics = detector.GetOutput(0)
        wedges, trisectors = count(umbilics, names.NumberOfWedges), count(umbilics, names.NumberOfTrisectors)
        figures = f"{angle:5.1f}°: {wedges} wedges, {trisectors} trisectors"
        lines = tracer.GetOutput() if args.lines else None
        if lines is not None:
            figures += (f", {count(lines, 'NumberOfFamily1Lines')} + "
                        f"{count(lines, 'NumberOfFamily2Lines')} lines")
        print(f"{figures}; update {milliseconds:.0f} ms")
        steps.append(Step(angle, wedges, trisectors, snapshot(relative.GetOutput()), snapshot(umbilics),
                          snapshot(lines) if lines is not None else None))
    return steps


def render(steps, args):
    """All steps in one PNG, in rows of up to √N views."""
    columns = math.ceil(math.sqrt(len(steps)))
    rows = math.ceil(len(steps) / columns)
    size = (columns * VIEW_SIZE[0], rows * VIEW_SIZE[1])
    messages = vtkPQMessageCollector()
    scene = vtkPQScene()
    messages.Watch(scene)
    scene.SetImageSize(*size)
    scene.SetColumns(columns)
    a, b, c = args.axes
    for view, step in enumerate(steps):
        scene.AddView(f"R = ellipsoid {a:g}, {b:g}, {c:g} turned {step.angle:g}° about {args.axis}\n"
                      f"{step.wedges + step.trisectors} umbilics: {step.wedges} wedges, "
                      f"{step.trisectors} trisectors")
        scene.SetViewCamera(view, vtkPQScene.CAMERA_TOP)
        diagonal = step.surface.GetLength()
        if step.lines is None:
            scene.AddSurface(step.surface, names.RelativeAngle, False)
        else:
            scene.AddSurface(step.surface, None, False)
            scene.AddCurvatureLines(step.lines, 0.002 * diagonal)
        scene.AddUmbilics(step.umbilics, None, 0.008 * diagonal)
    if not scene.WritePNG(args.output):
        raise PipelineError(messages.GetErrorText(), 1)
    if args.check:
        check_png(args.output, size)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mesh", nargs="?", help="a surface to read instead of the embedded default surface")
    parser.add_argument("-o", "--output", required=True, metavar="OUT.png", help="the picture to write")
    parser.add_argument("--steps", type=int, default=4, help="turns of R, evenly over 180° (default: 4)")
    parser.add_argument("--axis", choices=AXES, default="z", help="the axis R turns about (default: z)")
    parser.add_argument("--axes", type=float, nargs=3, default=(2.0, 1.0, 0.7), metavar=("A", "B", "C"),
                        help="semi-axes of the ellipsoid R (default: 2 1 0.7)")
    parser.add_argument("--lines", action="store_true", help="also trace the relative curvature lines")
    parser.add_argument("--check", action="store_true",
                        help="read the PNG back; fail if its size is wrong or it is (nearly) one colour")
    args = parser.parse_args(argv)
    if args.steps < 1:
        parser.error("--steps must be at least 1")
    try:
        render(design_loop(args), args)
    except PipelineError as error:
        print(f"design_loop: {error}", file=sys.stderr)
        return error.exit_code
    except CheckError as error:
        print(f"design_loop: {error}", file=sys.stderr)
        return 1
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
