"""pqmesh: planar quad meshes from relative principal curvature lines, as VTK filters.

    from pqmesh import vtkPQMeshReader, vtkPQMeshValidator

The classes work in pipelines with Debian's `vtkmodules` classes.
"""
from .PQMeshFilters import *  # noqa: F401,F403
from .PQMeshRendering import *  # noqa: F401,F403
