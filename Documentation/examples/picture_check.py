"""What CTest's runs of the examples check (--check): the picture they wrote is real.

Not part of what the examples show; shared so that both check the same way.
"""
import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkIOImage import vtkPNGReader


class CheckError(Exception):
    """The picture is not what was asked for."""


def check_png(path, size):
    """Fails unless `path` is a PNG of `size` pixels with something drawn on its background."""
    reader = vtkPNGReader()
    if not reader.CanReadFile(path):
        raise CheckError(f"{path}: not a PNG file")
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    if (width, height) != tuple(size):
        raise CheckError(f"{path}: {width} x {height} pixels, expected {size[0]} x {size[1]}")
    pixels = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())
    _, counts = np.unique(pixels, axis=0, return_counts=True)
    if counts.max() > 0.99 * len(pixels):
        raise CheckError(f"{path}: the picture is (nearly) one colour")
