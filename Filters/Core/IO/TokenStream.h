// Reading text files token by token, for the mesh readers of the core (OFF, ASCII PLY).
#pragma once

#include "Support/Error.h"

#include <charconv>
#include <istream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace pqmesh
{

/// Whitespace-separated tokens across lines, skipping '#' comments and blank lines, with each
/// token's line number for messages. OFF is free-format (some files split a face over several
/// lines), but optional values (colours, normals) follow on the same line, so readers skip the
/// rest of the line after the values they need. Lines are split lazily: a huge line costs its
/// own size, not a vector of strings.
class TokenStream
{
public:
  TokenStream(std::istream& in, const std::string& name)
    : In(in)
    , Name(name)
  {
  }

  /// The next token, across lines; false at the end of the file.
  bool Next(std::string& token)
  {
    while (!SkipSpaces())
    {
      if (!ReadLine())
      {
        return false;
      }
    }
    const std::size_t begin = Position;
    while (Position < Text.size() && !IsSpace(Text[Position]))
    {
      ++Position;
    }
    token.assign(Text, begin, Position - begin);
    return true;
  }

  /// Whether the current line has more tokens.
  bool MoreOnLine() { return SkipSpaces(); }
  void SkipRestOfLine() { Position = Text.size(); }

  [[noreturn]] void Fail(const std::string& defect) const
  {
    throw FileError(Name, "line " + std::to_string(LineNumber) + ": " + defect);
  }

  /// The line of the last token read.
  std::size_t Line() const { return LineNumber; }

private:
  static bool IsSpace(char c)
  {
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
  }

  // Moves to the next token on the current line; false if there is none.
  bool SkipSpaces()
  {
    while (Position < Text.size() && IsSpace(Text[Position]))
    {
      ++Position;
    }
    return Position < Text.size();
  }

  bool ReadLine()
  {
    if (!std::getline(In, Text))
    {
      Text.clear();
      Position = 0;
      return false;
    }
    ++LineNumber;
    const std::size_t hash = Text.find('#');
    if (hash != std::string::npos)
    {
      Text.erase(hash);
    }
    Position = 0;
    return true;
  }

  std::istream& In;
  const std::string& Name;
  std::string Text;
  std::size_t Position = 0;
  std::size_t LineNumber = 0;
};

namespace detail
{
// from_chars does not take a leading '+'.
inline const char* SkipPlus(const std::string& token)
{
  return token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+'
           ? token.data() + 1
           : token.data();
}
} // namespace detail

/// Parses a whole token as a double: locale-independent, "nan" and "inf" included, a leading
/// '+' allowed; a value too small for a double reads as 0 and one too large as infinity (which
/// validation then reports). False if the token is not a number.
inline bool ParseDouble(const std::string& token, double& value)
{
  const char* end = token.data() + token.size();
  const char* begin = detail::SkipPlus(token);
  const auto [ptr, error] = std::from_chars(begin, end, value);
  if (ptr != end || token.empty())
  {
    return false;
  }
  if (error == std::errc::result_out_of_range)
  {
    // The exponent's sign says which way it left the range.
    const std::size_t e = token.find_first_of("eE");
    const bool negative = token[0] == '-';
    const std::size_t digits = negative || token[0] == '+' ? 1 : 0;
    const bool tiny = e != std::string::npos ? (e + 1 < token.size() && token[e + 1] == '-')
                                             : (token.compare(digits, 1, "0") == 0 ||
                                                 token.compare(digits, 1, ".") == 0);
    value = tiny ? (negative ? -0.0 : 0.0)
                 : (negative ? -std::numeric_limits<double>::infinity()
                             : std::numeric_limits<double>::infinity());
    return true;
  }
  return error == std::errc();
}

/// Parses a whole token as an integer (a leading '+' allowed); false if it is not one or does
/// not fit.
template<class Integer>
bool ParseInteger(const std::string& token, Integer& value)
{
  const char* end = token.data() + token.size();
  const auto [ptr, error] = std::from_chars(detail::SkipPlus(token), end, value);
  return error == std::errc() && ptr == end && !token.empty();
}

} // namespace pqmesh
