"""How long this machine's OpenGL takes to draw a surface alone: the floor under any view update.

    build/release/bin/pqmesh run -o out   # the default surface, out/surface.vtp
    xvfb-run -a -s "-screen 0 1600x1200x24" /usr/bin/python3 \
        Documentation/examples/render_timing.py out/surface.vtp

Draws the surface with a plain vtkPolyDataMapper at the studio's 3D-view size (610 x 830) and
at half of it, turning the camera a degree per frame, and prints the mean seconds per frame.
"""
import sys
import time

import vtk


def main(path):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputData(reader.GetOutput())
    mapper.ScalarVisibilityOff()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    renderer = vtk.vtkRenderer()
    renderer.AddActor(actor)
    renderer.SetBackground(1, 1, 1)
    window = vtk.vtkRenderWindow()
    window.AddRenderer(renderer)
    renderer.ResetCamera()
    for size in [(610, 830), (305, 415)]:
        window.SetSize(*size)
        window.Render()  # uploads the geometry
        start = time.time()
        frames = 20
        for _ in range(frames):
            renderer.GetActiveCamera().Azimuth(1)
            window.Render()
        print("%d x %d: %.4f s per frame (%d triangles)"
              % (size[0], size[1], (time.time() - start) / frames,
                 reader.GetOutput().GetNumberOfPolys()))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: render_timing.py SURFACE.vtp")
    main(sys.argv[1])
