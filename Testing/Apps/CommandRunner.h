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
#include <sys/resource.h>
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
  double SecondsToStop = 0; ///< from the signal to the process' exit (wall time: load-dependent)
  /// The processor time (user and system, all threads) the process used from the signal to
  /// its exit: the work it did after being asked to stop, whatever the machine's load.
  double CpuSecondsAfterSignal = 0;
};

/// The processor time (user and system, all threads) process `pid` has used so far, from
/// /proc; negative if it cannot be read.
inline double ProcessCpuSeconds(pid_t pid)
{
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  // The command name (field 2) is in parentheses and may hold spaces: count from after it.
  const std::size_t close = text.rfind(')');
  if (close == std::string::npos)
  {
    return -1;
  }
  std::istringstream fields(text.substr(close + 2));
  std::string field;
  double ticks = 0;
  for (int i = 3; i <= 15 && (fields >> field); ++i)
  {
    if (i == 14 || i == 15) // utime, stime
    {
      ticks += std::stod(field);
    }
  }
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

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
  struct rusage usage = {};
  const auto waitFor = [pid, &usage](double seconds, int* status)
  {
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < end)
    {
      const pid_t reaped = wait4(pid, status, WNOHANG, &usage);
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
    const double cpuAtSignal = ProcessCpuSeconds(pid);
    kill(pid, result.Ready ? SIGINT : SIGKILL);
    if (!waitFor(stopTimeout, &status))
    {
      kill(pid, SIGKILL);
      wait4(pid, &status, 0, &usage);
    }
    result.SecondsToStop = std::chrono::duration<double>(Clock::now() - signalled).count();
    const double cpuAtExit =
      static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
      1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
    result.CpuSecondsAfterSignal = cpuAtSignal >= 0 ? cpuAtExit - cpuAtSignal : cpuAtExit;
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
