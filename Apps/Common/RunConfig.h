// `pqmesh run`'s settings as a JSON object: what `pqmesh run --config FILE` reads and what
// pqmesh-studio saves as its session, so that the command reproduces a session.
//
// Keys are run's long option names without the dashes ("method", "sphere", "spacing",
// "keep-ngons", "image-size"), and "input" for the INPUT argument. Values are JSON numbers,
// strings, booleans (flags) or arrays (options taking several values). Options given on the
// command line win over the file's.
#pragma once

#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <string>

namespace pqmesh
{
namespace cli
{

/// The JSON object in `path`; a file that cannot be read, is not JSON or is not an object is a
/// CommandError(kBadInput) naming the file.
nlohmann::json ReadRunConfig(const std::string& path);

/// Sets every option of `run` (the parsed `run` command) that `config` names and the command
/// line did not give, through the option's own validators. An unknown key or an invalid value
/// is a CommandError(kUsage) naming `source` and the key.
void ApplyRunConfig(CLI::App* run, const nlohmann::json& config, const std::string& source);

/// The option of `run` that the config key `key` names, or null ("input" is INPUT; "config",
/// "help" and unknown keys have none).
CLI::Option* RunConfigOption(CLI::App* run, const std::string& key);

/// A config value as the command line spells it: a string as it is, a number or boolean as
/// text, an array of numbers as one point of a POINTS option ("X,Y,Z"); anything else is a
/// CommandError(kUsage) naming `where`.
std::string RunConfigSpelling(const nlohmann::json& value, const std::string& where);

/// The config key of `option` ("--spacing" → "spacing", INPUT → "input").
std::string RunConfigKey(const CLI::Option* option);

} // namespace cli
} // namespace pqmesh
