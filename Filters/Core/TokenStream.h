// Reading text files token by token, for the mesh readers of the core (OFF, ASCII PLY).
#pragma once

#include "Error.h"

#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <istream>
#include <sstream>
#include <string>
#include <vector>

namespace pqmesh
{

/// Whitespace-separated tokens across lines, skipping '#' comments and blank lines, with each
/// token's line number for messages. OFF is free-format (some files split a face over several
/// lines), but optional values (colours, normals) follow on the same line, so readers skip the
/// rest of the line after the values they need.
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
    while (Position >= Tokens.size())
    {
      if (!ReadLine())
      {
        return false;
      }
    }
    token = Tokens[Position++];
    return true;
  }

  /// Whether the current line has more tokens.
  bool MoreOnLine() const { return Position < Tokens.size(); }
  void SkipRestOfLine() { Position = Tokens.size(); }

  [[noreturn]] void Fail(const std::string& defect) const
  {
    throw FileError(Name, "line " + std::to_string(LineNumber) + ": " + defect);
  }

  std::size_t Line() const { return LineNumber; }

private:
  bool ReadLine()
  {
    std::string line;
    if (!std::getline(In, line))
    {
      return false;
    }
    ++LineNumber;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos)
    {
      line.erase(hash);
    }
    Tokens.clear();
    Position = 0;
    std::istringstream words(line);
    for (std::string word; words >> word;)
    {
      Tokens.push_back(word);
    }
    return true;
  }

  std::istream& In;
  const std::string& Name;
  std::vector<std::string> Tokens;
  std::size_t Position = 0;
  std::size_t LineNumber = 0;
};

/// Parses a whole token as a double ("nan" and "inf" included); false if it is not a number.
inline bool ParseDouble(const std::string& token, double& value)
{
  // strtod accepts "nan" and "inf", which validation then reports as non-finite coordinates.
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  value = std::strtod(begin, &end);
  return end == begin + token.size() && errno != ERANGE;
}

template<class Integer>
bool ParseInteger(const std::string& token, Integer& value)
{
  const char* end = token.data() + token.size();
  const auto [ptr, error] = std::from_chars(token.data(), end, value);
  return error == std::errc() && ptr == end;
}

} // namespace pqmesh
