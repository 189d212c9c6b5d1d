#include "Support/Text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace pqmesh
{

std::string FormatNumber(double value, int digits)
{
  if (std::isnan(value))
  {
    return "nan";
  }
  if (std::isinf(value))
  {
    return value > 0 ? "inf" : "-inf";
  }
  char text[64];
  std::snprintf(text, sizeof(text), "%.*g", digits < 1 ? 1 : (digits > 17 ? 17 : digits), value);
  return text;
}

std::string PrintableText(const std::string& bytes, std::size_t maximum)
{
  std::string text;
  for (std::size_t i = 0; i < bytes.size(); ++i)
  {
    if (i == maximum)
    {
      text += "...";
      break;
    }
    const auto c = static_cast<unsigned char>(bytes[i]);
    if (c >= 32 && c < 127)
    {
      text += static_cast<char>(c);
    }
    else
    {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\x%02X", c);
      text += escaped;
    }
  }
  return text;
}

bool ParseNumberList(const std::string& text, std::vector<double>& numbers, std::string& problem)
{
  numbers.clear();
  problem.clear();
  std::size_t begin = 0;
  for (;;)
  {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, end - begin);
    const char* first = item.data();
    const char* last = item.data() + item.size();
    if (item.size() > 1 && item[0] == '+' && item[1] != '-' && item[1] != '+')
    {
      ++first; // from_chars does not take a leading '+'
    }
    double value = 0;
    const auto [ptr, error] = std::from_chars(first, last, value);
    if (item.empty())
    {
      problem = "a number is missing";
    }
    else if (error == std::errc::result_out_of_range && ptr == last)
    {
      problem =
        "'" + PrintableText(item) + "' does not fit a double (too large, or too close to 0)";
    }
    else if (error != std::errc() || ptr != last)
    {
      problem = "'" + PrintableText(item) + "' is not a number";
    }
    else if (!std::isfinite(value))
    {
      problem = "'" + PrintableText(item) + "' is not a finite number";
    }
    if (!problem.empty())
    {
      numbers.clear();
      return false;
    }
    numbers.push_back(value);
    if (end == text.size())
    {
      return true;
    }
    begin = end + 1;
  }
}

std::string WithoutControlCharacters(const std::string& text)
{
  std::string out;
  out.reserve(text.size());
  for (const char c : text)
  {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 32 || byte == 127)
    {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\x%02X", byte);
      out += escaped;
    }
    else
    {
      out += c;
    }
  }
  return out;
}

} // namespace pqmesh
