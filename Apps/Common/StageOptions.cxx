#include "StageOptions.h"

#include <cmath>

namespace pqmesh
{
namespace cli
{

void RequireFiniteNumbers(CLI::App* app)
{
  static const char* const name = "finite";
  for (CLI::Option* option : app->get_options())
  {
    if (option->get_type_name().rfind("FLOAT", 0) != 0)
    {
      continue;
    }
    try
    {
      option->get_validator(name);
      continue; // checked already
    }
    catch (const CLI::OptionNotFound&)
    {
    }
    CLI::Validator finite(
      [](std::string& value)
      {
        const double number = std::strtod(value.c_str(), nullptr);
        return std::isfinite(number) ? std::string() : "must be a finite number, not " + value;
      },
      "");
    option->check(finite.name(name));
  }
  for (CLI::App* sub : app->get_subcommands({}))
  {
    RequireFiniteNumbers(sub);
  }
}

} // namespace cli
} // namespace pqmesh
