"""From a mesh file to a picture comparing classical and relative curvature lines.

pqmesh's stages 1 to 4 as a Python pipeline: read and validate a triangle mesh, estimate its
curvature tensor, its relative curvature with respect to an ellipsoid R, then the umbilics and
the curvature lines of both fields; write one PNG with two views side by side, the classical
lines (left) and the relative lines (right), family 1 orange, family 2 blue, the umbilics as red
wedges and blue trisectors.

Run from the repository, with the package built:

    PYTHONPATH=build/release/lib/python3/dist-packages xvfb-run -a -s "-screen 0 1280x1024x24" \\
        /usr/bin/python3 Documentation/examples/pipeline_to_png.py -o lines.png

The mesh defaults to ../shared/data/inspired_mesh.obj beside the repository; any file
vtkPQMeshReader reads (.vtp .vtk .obj .ply .stl .off) can be given instead. Prints one line of
figures. On failure prints the reason and exits with 3 (bad input), 4 (numerical failure) or 1
(rendering, writing, --check), as the pqmesh program does.
"""
import argparse
import os
import sys
import time


from picture_check import CheckError, check_png
from pqmesh import (vtkPQCurvatureLineTracer, vtkPQCurvatureTensor, vtkPQErrorCode, vtkPQMeshReader,
                    vtkPQMeshValidator, vtkPQMessageCollector, vtkPQRelativeCurvature, vtkPQRelativeSphere,
                    vtkPQScene, vtkPQUmbilicDetector)

REPOSITORY = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DEFAULT_MESH = os.path.join(REPOSITORY, "..", "shared", "data", "inspired_mesh.obj")
IMAGE_SIZE = (1600, 720)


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


def umbilics_and_lines(relative, field, messages):
    """Stages 3 and 4 for one field (CLASSICAL or RELATIVE) of `relative`'s output, which holds both."""
    detector = vtkPQUmbilicDetector()
    detector.SetInputConnection(relative.GetOutputPort())
    detector.SetField(field)  # the default, AUTOMATIC, takes the relative field when there is one
    tracer = vtkPQCurvatureLineTracer()
    tracer.SetInputConnection(relative.GetOutputPort())
    tracer.SetUmbilicsConnection(detector.GetOutputPort(0))
    tracer.SetField(field)
    update(detector, messages)
    update(tracer, messages)
    return detector.GetOutput(0), tracer.GetOutput()


def count(data, name):
    return int(data.GetFieldData().GetArray(name).GetValue(0))


def summary(umbilics, lines):
    """'74 + 73 lines, 0 wedges, 2 trisectors': lines of family 1 and 2, umbilics by type."""
    return (f"{count(lines, 'NumberOfFamily1Lines')} + {count(lines, 'NumberOfFamily2Lines')} lines, "
            f"{count(umbilics, 'NumberOfWedges')} wedges, {count(umbilics, 'NumberOfTrisectors')} trisectors")


def pipeline_to_png(mesh, axes, output, check):
    """Runs the pipeline on the file `mesh` and writes the picture; returns the line of figures."""
    messages = vtkPQMessageCollector()  # errors as text, instead of VTK's output window
    # The surface, validated and with its normals, and its curvature tensor (stage 1).
    reader = vtkPQMeshReader()
    reader.SetFileName(mesh)
    validator = vtkPQMeshValidator()
    validator.SetInputConnection(reader.GetOutputPort())
    curvature = vtkPQCurvatureTensor()
    curvature.SetInputConnection(validator.GetOutputPort())
    # Relative curvature with respect to the ellipsoid R (stage 2).
    sphere = vtkPQRelativeSphere()
    sphere.SetRepresentationToEllipsoid()
    sphere.SetAxes(*axes)
    relative = vtkPQRelativeCurvature()
    relative.SetInputConnection(curvature.GetOutputPort())
    relative.SetRelativeSphere(sphere)
    for algorithm in (reader, validator, curvature, relative):
        update(algorithm, messages)  # one stage at a time: the first error is the one to report
    classical_network = umbilics_and_lines(relative, vtkPQUmbilicDetector.CLASSICAL, messages)
    relative_network = umbilics_and_lines(relative, vtkPQUmbilicDetector.RELATIVE, messages)

    surface = relative.GetOutput()
    diagonal = surface.GetLength()  # of the bounding box: the sizes of tubes and markers
    scene = vtkPQScene()
    messages.Watch(scene)
    scene.SetImageSize(*IMAGE_SIZE)
    for title, (umbilics, lines) in (
            ("classical curvature lines\n", classical_network),
            (f"relative curvature lines (ellipsoid R)\nR = {sphere.Describe()}: ", relative_network)):
        scene.AddView(title + summary(umbilics, lines))
        scene.AddSurface(surface, None, False)
        scene.AddCurvatureLines(lines, 0.002 * diagonal)
        scene.AddUmbilics(umbilics, None, 0.012 * diagonal)
    if not scene.WritePNG(output):
        raise PipelineError(messages.GetErrorText(), 1)
    if check:
        check_png(output, IMAGE_SIZE)
    return (f"{os.path.basename(mesh)} ({surface.GetNumberOfPolys()} triangles), R = {sphere.Describe()}; "
            f"classical: {summary(*classical_network)}; relative: {summary(*relative_network)}; "
            f"wrote {output}")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mesh", nargs="?", default=DEFAULT_MESH,
                        help="the surface to read (default: ../shared/data/inspired_mesh.obj)")
    parser.add_argument("-o", "--output", required=True, metavar="OUT.png", help="the picture to write")
    parser.add_argument("--axes", type=float, nargs=3, default=(2.0, 1.0, 0.7), metavar=("A", "B", "C"),
                        help="semi-axes of the ellipsoid R (default: 2 1 0.7)")
    parser.add_argument("--check", action="store_true",
                        help="read the PNG back; fail if its size is wrong or it is (nearly) one colour")
    args = parser.parse_args(argv)
    start = time.perf_counter()
    try:
        figures = pipeline_to_png(args.mesh, args.axes, args.output, args.check)
    except PipelineError as error:
        print(f"pipeline_to_png: {error}", file=sys.stderr)
        return error.exit_code
    except CheckError as error:
        print(f"pipeline_to_png: {error}", file=sys.stderr)
        return 1
    print(f"{figures} in {time.perf_counter() - start:.2f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
