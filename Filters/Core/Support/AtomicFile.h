// Atomic file output: a failure leaves no partial file and never touches an existing one.
#pragma once

#include <string>

namespace pqmesh
{

/// Content is written to a hidden temporary sibling of the target (same folder, so the final
/// rename is atomic); Commit() renames it over the target. Without Commit() the destructor
/// removes the temporary file.
class AtomicFile
{
public:
  /// Throws FileError when the target's folder does not exist or the target is a folder.
  explicit AtomicFile(std::string target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& TargetPath() const { return Target; }
  /// Where to write the content.
  const std::string& TemporaryPath() const { return Temporary; }
  /// Renames the temporary file over the target. Throws FileError if the temporary file is
  /// missing or the rename fails.
  void Commit();

private:
  std::string Target;
  std::string Temporary;
  bool Committed = false;
};

/// Writes `content` to `path` atomically. Throws FileError.
void WriteFileAtomically(const std::string& path, const std::string& content);

} // namespace pqmesh
