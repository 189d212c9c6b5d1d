// Runs the pqmesh programs and captures its exit code, standard output and standard error.
#pragma once

#include "BadMeshes.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <spawn.h>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace pqmesh
{
namespace testing
{

/// `path` quoted for the shell words RunProgram takes.
inline std::string Quote(const std::string& path)
{
  return "'" + path + "'";
}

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

/// True once process `pid` catches `signal` (Linux: the SigCgt mask of /proc/PID/status).
inline bool CatchesSignal(pid_t pid, int signal)
{
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.rfind("SigCgt:", 0) == 0)
    {
      unsigned long long mask = 0;
      std::istringstream(line.substr(7)) >> std::hex >> mask;
      return (mask >> (signal - 1)) & 1ULL;
    }
  }
  return false;
}

struct InterruptResult : CommandResult
{
  bool Ready = false;       ///< the handler was installed before the signal was sent
  double SecondsToStop = 0; ///< from the signal to the process' exit
};

/// Runs `program` with `arguments` (no shell), waits until it has installed its SIGINT
/// handler, lets it work `settle` seconds more, sends SIGINT and waits for it to end. A process
/// that is not ready within `readyTimeout` seconds, or still runs `stopTimeout` seconds after
/// the signal, is killed (then Code is 128 + SIGKILL).
inline InterruptResult InterruptWhenReady(const std::string& program,
  const std::vector<std::string>& arguments, double settle = 0.5, double readyTimeout = 60,
  double stopTimeout = 30)
{
  using Clock = std::chrono::steady_clock;
  const TemporaryFolder folder("pqmesh-interrupt");
  const std::string out = folder.File("out.txt");
  const std::string err = folder.File("err.txt");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> words{ program };
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& word : words)
  {
    argv.push_back(word.data());
  }
  argv.push_back(nullptr);
  InterruptResult result;
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0)
  {
    result.Err = "cannot start " + program;
    return result;
  }
  const auto waitFor = [pid](double seconds, int* status)
  {
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < end)
    {
      const pid_t reaped = waitpid(pid, status, WNOHANG);
      if (reaped == pid || (reaped < 0 && errno != EINTR)) // reaped, or no such child any more
      {
        return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  };
  int status = 0;
  bool ended = false;
  const auto readyBy = Clock::now() + std::chrono::duration<double>(readyTimeout);
  while (!ended && !result.Ready && Clock::now() < readyBy)
  {
    result.Ready = CatchesSignal(pid, SIGINT);
    ended = !result.Ready && waitFor(0.01, &status);
  }
  if (result.Ready)
  {
    ended = waitFor(settle, &status);
  }
  if (!ended)
  {
    const auto signalled = Clock::now();
    kill(pid, result.Ready ? SIGINT : SIGKILL);
    if (!waitFor(stopTimeout, &status))
    {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
    }
    result.SecondsToStop = std::chrono::duration<double>(Clock::now() - signalled).count();
  }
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
