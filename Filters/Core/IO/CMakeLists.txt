# IO: the mesh file readers Core owns (OBJ, OFF, PLY), the check of legacy .vtk files run before
# VTK reads them, and what they share.
pqmesh_core_folder(IO
  DEPENDS Support Mesh
  HEADERS
    InputFile.h
    LegacyVtkCheck.h
    ObjReader.h
    OffReader.h
    PlyReader.h
    TokenStream.h
  SOURCES
    InputFile.cxx
    LegacyVtkCheck.cxx
    ObjReader.cxx
    OffReader.cxx
    PlyReader.cxx
)
