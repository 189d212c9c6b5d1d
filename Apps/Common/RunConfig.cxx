#include "RunConfig.h"

#include "CommandSupport.h"
#include "StageOptions.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

namespace pqmesh
{
namespace cli
{

nlohmann::json ReadRunConfig(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw CommandError(kBadInput, path + ": cannot open the config file");
  }
  nlohmann::json config;
  try
  {
    config = nlohmann::json::parse(in);
  }
  catch (const nlohmann::json::exception& error)
  {
    throw CommandError(kBadInput, path + ": not a JSON config: " + error.what());
  }
  if (!config.is_object())
  {
    throw CommandError(kBadInput, path + ": a config is a JSON object of option names and values");
  }
  return config;
}

std::string RunConfigKey(const CLI::Option* option)
{
  if (!option->get_lnames().empty())
  {
    return option->get_lnames().front();
  }
  std::string name = option->get_name();
  for (char& c : name)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return name;
}

CLI::Option* RunConfigOption(CLI::App* run, const std::string& key)
{
  if (key.empty() || key == "help" || key == "config")
  {
    return nullptr;
  }
  CLI::Option* option = run->get_option_no_throw("--" + key);
  if (!option)
  {
    // Positionals are named in capitals ("INPUT").
    std::string upper = key;
    for (char& c : upper)
    {
      c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
    option = run->get_option_no_throw(upper);
    option =
      option && option->get_lnames().empty() && option->get_snames().empty() ? option : nullptr;
  }
  return option;
}

std::string RunConfigSpelling(const nlohmann::json& value, const std::string& where)
{
  if (value.is_array() && !value.empty() &&
      std::all_of(
        value.begin(), value.end(), [](const nlohmann::json& x) { return x.is_number(); }))
  {
    std::string point;
    for (const nlohmann::json& x : value)
    {
      point += (point.empty() ? "" : ",") + RunConfigSpelling(x, where);
    }
    return point;
  }
  if (value.is_string())
  {
    return value.get<std::string>();
  }
  if (value.is_boolean())
  {
    return value.get<bool>() ? "true" : "false";
  }
  if (value.is_number_integer() || value.is_number_unsigned())
  {
    return value.dump();
  }
  if (value.is_number_float())
  {
    std::ostringstream out;
    out.precision(17);
    out << value.get<double>();
    return out.str();
  }
  throw CommandError(kUsage, where + ": takes a number, a string or a boolean");
}

void ApplyRunConfig(CLI::App* run, const nlohmann::json& config, const std::string& source)
{
  std::vector<const CLI::Option*> applied; // by this file (two keys naming one option: error)
  for (const auto& [key, value] : config.items())
  {
    const std::string where = source + ": \"" + key + "\"";
    CLI::Option* option = RunConfigOption(run, key);
    if (!option)
    {
      throw CommandError(kUsage, where + ": no such option of pqmesh run (pqmesh run --help)");
    }
    if (std::find(applied.begin(), applied.end(), option) != applied.end())
    {
      throw CommandError(kUsage, where + ": names " + option->get_name() + " again");
    }
    applied.push_back(option);
    if (option->count() > 0)
    {
      continue; // the command line wins
    }
    const bool flag = option->get_expected_min() == 0;
    if (flag && !value.is_boolean())
    {
      throw CommandError(kUsage, where + ": a flag takes true or false");
    }
    if (flag && !value.get<bool>())
    {
      continue; // flags are off unless given
    }
    // A repeatable option (POINTS) takes any number of values, one per repetition.
    const bool repeatable = IsPointsOption(option);
    if (repeatable && value.is_array() && value.empty())
    {
      option->clear(); // no points
      continue;
    }
    std::vector<std::string> inputs;
    if (repeatable && value.is_array() && !value.empty() && value[0].is_number())
    {
      inputs.push_back(RunConfigSpelling(value, where)); // one point, [X, Y, Z]
    }
    else if (value.is_array())
    {
      for (const nlohmann::json& item : value)
      {
        inputs.push_back(RunConfigSpelling(item, where));
      }
    }
    else
    {
      inputs.push_back(RunConfigSpelling(value, where));
    }
    if (!flag && (static_cast<int>(inputs.size()) < option->get_expected_min() ||
                   (!repeatable && static_cast<int>(inputs.size()) > option->get_expected_max())))
    {
      throw CommandError(kUsage, where + ": takes " + std::to_string(option->get_expected_min()) +
                                   " value" + (option->get_expected_min() == 1 ? "" : "s"));
    }
    try
    {
      option->clear();
      for (const std::string& input : inputs)
      {
        option->add_result(input);
      }
      option->run_callback();
    }
    catch (const CLI::Error& error)
    {
      throw CommandError(kUsage, where + ": " + error.what());
    }
  }
}

} // namespace cli
} // namespace pqmesh
