"""pqmesh: planar quad meshes from relative principal curvature lines, as VTK filters.

    from pqmesh import vtkPQMeshReader, vtkPQMeshValidator

The classes work in pipelines with Debian's `vtkmodules` classes; `pqmesh.names` holds the
names of the arrays the stages write and read (`names.PrincipalCurvatures`, ...).
"""
from .PQMeshFilters import *  # noqa: F401,F403
from .PQMeshRendering import *  # noqa: F401,F403
from . import names  # noqa: F401
