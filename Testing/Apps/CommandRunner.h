// Runs the pqmesh programs and captures its exit code, standard output and standard error.
#pragma once

#include "BadMeshes.h"

#include <cstdlib>
#include <string>
#include <sys/wait.h>

namespace pqmesh
{
namespace testing
{

struct CommandResult
{
  int Code = -1;
  std::string Out;
  std::string Err;
};

/// Runs `program` with `arguments` appended as shell words (quote paths with spaces);
/// `environment` is put before the command, e.g. "env -u DISPLAY".
inline CommandResult RunProgram(
  const std::string& program, const std::string& arguments, const std::string& environment = "")
{
  const TemporaryFolder folder("pqmesh-run");
  const std::string out = folder.File("out.txt");
  const std::string err = folder.File("err.txt");
  const std::string command =
    environment + " '" + program + "' " + arguments + " >'" + out + "' 2>'" + err + "'";
  const int status = std::system(command.c_str());
  CommandResult result;
  result.Code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.Out = ReadBytes(out);
  result.Err = ReadBytes(err);
  return result;
}

/// Runs the pqmesh program (RunProgram).
inline CommandResult RunPqmesh(const std::string& arguments, const std::string& environment = "")
{
  return RunProgram(PQMESH_EXECUTABLE, arguments, environment);
}

} // namespace testing
} // namespace pqmesh
