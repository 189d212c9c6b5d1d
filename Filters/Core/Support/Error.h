// The exceptions pqmesh's algorithms throw. Every algorithm documents which ones.
#pragma once

#include <stdexcept>
#include <string>

namespace pqmesh
{

/// Base of every pqmesh error: catch this to handle them all.
class Error : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// The input (a file, a mesh, an option value) cannot be used; the message says what and where.
/// The command line maps it to exit code 3.
class InputError : public Error
{
public:
  using Error::Error;
};

/// A file cannot be read: missing, unreadable, or not in the format its name says.
class FileError : public InputError
{
public:
  FileError(const std::string& path, const std::string& defect)
    : InputError(path + ": " + defect)
    , Path(path)
  {
  }
  const std::string& GetPath() const { return Path; }

private:
  std::string Path;
};

/// A computation failed for numerical reasons (a singular system, a relative sphere that is not
/// strictly convex). The command line maps it to exit code 4.
class NumericalError : public Error
{
public:
  using Error::Error;
};

/// The progress callback asked the algorithm to stop.
class CancelledError : public Error
{
public:
  CancelledError()
    : Error("cancelled")
  {
  }
};

} // namespace pqmesh
