#include "Support/AtomicFile.h"

#include "Support/Error.h"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace pqmesh
{

namespace fs = std::filesystem;

AtomicFile::AtomicFile(std::string target)
  : Target(std::move(target))
{
  const fs::path path = Target;
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code error;
  if (!fs::is_directory(folder, error))
  {
    throw FileError(Target, "cannot write: the folder '" + folder.string() + "' does not exist");
  }
  if (fs::is_directory(path, error))
  {
    throw FileError(Target, "cannot write: it is a folder");
  }
  // Unique per process and per call, so concurrent writers never share a temporary file. It ends
  // in the target's extension: some writers (vtkPLYWriter) append theirs otherwise.
  static std::atomic<unsigned> counter{ 0 };
  Temporary = (folder / ("." + path.filename().string() + ".tmp-" + std::to_string(::getpid()) +
                          "-" + std::to_string(counter++) + path.extension().string()))
                .string();
}

AtomicFile::~AtomicFile()
{
  if (!Committed)
  {
    std::error_code ignored;
    fs::remove(Temporary, ignored);
  }
}

void AtomicFile::Commit()
{
  std::error_code error;
  if (!fs::is_regular_file(Temporary, error))
  {
    throw FileError(Target, "cannot write: nothing was written");
  }
  fs::rename(Temporary, Target, error);
  if (error)
  {
    throw FileError(Target, "cannot write: " + error.message());
  }
  Committed = true;
}

void WriteFileAtomically(const std::string& path, const std::string& content)
{
  AtomicFile file(path);
  {
    std::ofstream out(file.TemporaryPath(), std::ios::binary);
    out << content;
    out.flush();
    if (!out)
    {
      throw FileError(path, "cannot write (disk full or no permission?)");
    }
  }
  file.Commit();
}

} // namespace pqmesh
