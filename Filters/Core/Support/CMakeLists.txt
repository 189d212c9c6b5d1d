# Support: errors, progress and cancellation, threads, the index types, atomic file writes,
# memory figures, text for messages.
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
    Text.h
    Types.h
  SOURCES
    AtomicFile.cxx
    Parallel.cxx
    ProcessMemory.cxx
    Text.cxx
)
