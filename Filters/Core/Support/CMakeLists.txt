# Support: errors, progress and cancellation, threads, the index types, atomic file writes,
# memory figures.
pqmesh_core_folder(Support
  HEADERS
    AtomicFile.h
    Error.h
    Index.h
    LeakCheckExemption.h
    OptionRange.h
    Parallel.h
    ProcessMemory.h
    Progress.h
    Types.h
  SOURCES
    AtomicFile.cxx
    Parallel.cxx
    ProcessMemory.cxx
)
