# IO: the mesh file readers Core owns (OBJ, OFF, PLY) and what they share.
pqmesh_core_folder(IO
  DEPENDS Support Mesh
  HEADERS
    InputFile.h
    ObjReader.h
    OffReader.h
    PlyReader.h
    TokenStream.h
  SOURCES
    InputFile.cxx
    ObjReader.cxx
    OffReader.cxx
    PlyReader.cxx
)
