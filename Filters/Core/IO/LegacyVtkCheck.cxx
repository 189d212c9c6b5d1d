#include "IO/LegacyVtkCheck.h"

#include "Support/Text.h"

#include "Support/Error.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>
#include <vector>

// The grammar follows VTK 9.1's vtkDataReader and vtkPolyDataReader (IO/Legacy): keywords are
// matched case-insensitively by prefix, in VTK's order; names and keywords are read as VTK's
// ReadString reads them (at most 255 bytes); numbers as whole tokens; binary values are
// big-endian, after the rest of the header line. Nothing of the data is kept.

namespace pqmesh
{
namespace
{

constexpr std::uintmax_t kUnlimited = std::numeric_limits<std::uintmax_t>::max();

/// File text for a message: quoted, cut to 40 bytes, non-printable bytes as \xNN.
std::string Quote(const std::string& text)
{
  return "'" + PrintableText(text) + "'";
}

/// What VTK compares of a word: up to its first NUL, lower case (VTK's LowerCase).
std::string Key(const std::string& word)
{
  std::string key = word.substr(0, word.find('\0'));
  for (char& c : key)
  {
    if (c >= 'A' && c <= 'Z')
    {
      c = static_cast<char>(c - 'A' + 'a');
    }
  }
  return key;
}

bool StartsWith(const std::string& text, const char* prefix)
{
  return text.compare(0, std::strlen(prefix), prefix) == 0;
}

/// vtkDataReader::DecodeString reads past the end of a name shorter than 3 bytes that holds a
/// '%' (it takes the two bytes after the '%' without looking for the end).
bool DecodeOverreads(const std::string& text)
{
  const std::string name = text.substr(0, text.find('\0'));
  return name.size() < 3 && name.find('%') != std::string::npos;
}

std::string Str(std::uintmax_t value)
{
  return std::to_string(value);
}

std::string Str(long long value)
{
  return std::to_string(value);
}

/// Whether `token` is, as a whole, an integer that `>>` reads into a type of `bits` bits
/// (a sign allowed; negative values refused for unsigned types). Sets `value` if it fits.
bool IsInteger(const std::string& token, int bits, bool isSigned, long long* value = nullptr)
{
  std::size_t i = 0;
  bool negative = false;
  if (!token.empty() && (token[0] == '+' || token[0] == '-'))
  {
    negative = token[0] == '-';
    i = 1;
  }
  if (i == token.size())
  {
    return false;
  }
  std::uint64_t magnitude = 0;
  for (; i < token.size(); ++i)
  {
    if (token[i] < '0' || token[i] > '9')
    {
      return false;
    }
    const auto digit = static_cast<std::uint64_t>(token[i] - '0');
    if (magnitude > (std::numeric_limits<std::uint64_t>::max() - digit) / 10)
    {
      return false;
    }
    magnitude = magnitude * 10 + digit;
  }
  std::uint64_t limit = 0;
  if (isSigned)
  {
    limit = (std::uint64_t(1) << (bits - 1)) - (negative ? 0 : 1);
  }
  else
  {
    if (negative && magnitude != 0)
    {
      return false;
    }
    limit = bits == 64 ? std::numeric_limits<std::uint64_t>::max() : (std::uint64_t(1) << bits) - 1;
  }
  if (magnitude > limit)
  {
    return false;
  }
  if (value && magnitude <= std::uint64_t(1) << 63)
  {
    if (negative)
    {
      *value = magnitude == std::uint64_t(1) << 63 ? std::numeric_limits<long long>::min()
                                                   : -static_cast<long long>(magnitude);
    }
    else if (magnitude < std::uint64_t(1) << 63)
    {
      *value = static_cast<long long>(magnitude);
    }
  }
  return true;
}

/// Whether `token` is, as a whole, a number `>>` reads into a float (`single`) or a double:
/// decimal digits with an optional sign, point and exponent (no nan, inf or hexadecimal, which
/// the stream refuses), not beyond the type's range (the stream fails there; it reads values
/// too small as 0 or denormals).
bool IsReal(const std::string& token, bool single)
{
  const std::size_t n = token.size();
  std::size_t i = 0;
  if (i < n && (token[i] == '+' || token[i] == '-'))
  {
    ++i;
  }
  const std::size_t begin = n > 0 && token[0] == '+' ? 1 : 0;
  long long magnitude = 0; // the decimal exponent of the first non-zero digit
  bool nonZero = false;
  std::size_t intDigits = 0;
  for (; i < n && token[i] >= '0' && token[i] <= '9'; ++i, ++intDigits)
  {
    if (!nonZero && token[i] != '0')
    {
      nonZero = true;
      magnitude = -static_cast<long long>(intDigits); // corrected by intDigits below
    }
  }
  if (nonZero)
  {
    magnitude += static_cast<long long>(intDigits) - 1;
  }
  std::size_t fracDigits = 0;
  if (i < n && token[i] == '.')
  {
    for (++i; i < n && token[i] >= '0' && token[i] <= '9'; ++i, ++fracDigits)
    {
      if (!nonZero && token[i] != '0')
      {
        nonZero = true;
        magnitude = -static_cast<long long>(fracDigits) - 1;
      }
    }
  }
  if (intDigits + fracDigits == 0)
  {
    return false;
  }
  long long exponent = 0;
  if (i < n && (token[i] == 'e' || token[i] == 'E'))
  {
    ++i;
    bool negative = false;
    if (i < n && (token[i] == '+' || token[i] == '-'))
    {
      negative = token[i] == '-';
      ++i;
    }
    if (i == n)
    {
      return false;
    }
    for (; i < n && token[i] >= '0' && token[i] <= '9'; ++i)
    {
      exponent = std::min<long long>(exponent * 10 + (token[i] - '0'), 1000000000);
    }
    exponent = negative ? -exponent : exponent;
  }
  if (i != n)
  {
    return false;
  }
  const char* first = token.data() + begin;
  const char* last = token.data() + n;
  std::from_chars_result result{};
  if (single)
  {
    float value = 0;
    result = std::from_chars(first, last, value);
  }
  else
  {
    double value = 0;
    result = std::from_chars(first, last, value);
  }
  if (result.ptr != last)
  {
    return false;
  }
  // Out of range: too large fails in the stream, too small reads as 0.
  return result.ec != std::errc::result_out_of_range || !nonZero || magnitude + exponent < 0;
}

// --- Array types -------------------------------------------------------------------------

enum class Kind
{
  Bit,
  Integer,
  Real,
  String,
  Variant,
};

struct Type
{
  Kind What = Kind::Integer;
  const char* Name = "";
  unsigned Bytes = 0; ///< per value in a BINARY file (integers and reals)
  int Bits = 32;      ///< range of an ASCII integer (VTK reads char and vtkIdType as int)
  bool Signed = true;
  int CellGroup = 0; ///< types vtkCellArray::SetData takes; equal groups are the same type
};

/// The type VTK's ReadArray makes of `word`, in its order of (prefix) tests; false if none.
bool ParseType(const std::string& word, Type& type)
{
  const std::string t = Key(word);
  auto is = [&t](const char* prefix) { return StartsWith(t, prefix); };
  if (is("bit"))
  {
    type = { Kind::Bit, "bit", 0, 64, true, 0 };
  }
  else if (t == "char" || t == "signed_char")
  {
    type = { Kind::Integer, "char", 1, 32, true, 0 };
  }
  else if (is("unsigned_char"))
  {
    type = { Kind::Integer, "unsigned_char", 1, 32, true, 0 };
  }
  else if (is("short"))
  {
    type = { Kind::Integer, "short", 2, 16, true, 0 };
  }
  else if (is("unsigned_short"))
  {
    type = { Kind::Integer, "unsigned_short", 2, 16, false, 0 };
  }
  else if (is("vtkidtype"))
  {
    type = { Kind::Integer, "vtkIdType", 4, 32, true, 3 }; // written as int
  }
  else if (is("int"))
  {
    type = { Kind::Integer, "int", 4, 32, true, 1 };
  }
  else if (is("unsigned_int"))
  {
    type = { Kind::Integer, "unsigned_int", 4, 32, false, 0 };
  }
  else if (is("long"))
  {
    type = { Kind::Integer, "long", 8, 64, true, 2 };
  }
  else if (is("unsigned_long"))
  {
    type = { Kind::Integer, "unsigned_long", 8, 64, false, 0 };
  }
  else if (is("vtktypeint64"))
  {
    type = { Kind::Integer, "vtktypeint64", 8, 64, true, 3 };
  }
  else if (is("vtktypeuint64"))
  {
    type = { Kind::Integer, "vtktypeuint64", 8, 64, false, 0 };
  }
  else if (is("float"))
  {
    type = { Kind::Real, "float", 4, 0, true, 0 };
  }
  else if (is("double"))
  {
    type = { Kind::Real, "double", 8, 0, true, 0 };
  }
  else if (is("string") || is("utf8_string"))
  {
    type = { Kind::String, "string", 0, 0, true, 0 };
  }
  else if (is("variant"))
  {
    type = { Kind::Variant, "variant", 0, 0, true, 0 };
  }
  else
  {
    return false;
  }
  return true;
}

// --- The stream --------------------------------------------------------------------------

bool IsSpace(int c)
{
  return c == ' ' || (c >= '\t' && c <= '\r');
}

/// The file through a small buffer, with the position, the line, and look-ahead of a few
/// hundred bytes.
class Input
{
public:
  Input(std::istream& in, std::uintmax_t size)
    : In(in)
    , Size(size)
    , Buffer(1 << 16)
  {
  }

  /// The byte `ahead` bytes on (`ahead` < 4096), or -1 past the end of the file.
  int Peek(std::size_t ahead = 0)
  {
    if (Begin + ahead >= End && !Fill(ahead + 1))
    {
      return -1;
    }
    return static_cast<unsigned char>(Buffer[Begin + ahead]);
  }

  int Get()
  {
    const int c = Peek();
    if (c >= 0)
    {
      ++Begin;
      ++Offset;
      Line += c == '\n' ? 1 : 0;
    }
    return c;
  }

  /// Skips up to `count` bytes (binary data: lines are not counted); returns how many.
  std::uintmax_t Skip(std::uintmax_t count)
  {
    std::uintmax_t done = 0;
    while (done < count && (Begin < End || Fill(1)))
    {
      const auto step =
        static_cast<std::size_t>(std::min<std::uintmax_t>(End - Begin, count - done));
      Begin += step;
      Offset += step;
      done += step;
    }
    return done;
  }

  /// Like VTK's ReadString (`>>` into char[256]): skips white space, then reads at most 255
  /// bytes that are not (the rest of a longer word stays for the next read). "" at the end.
  bool Word(std::string& word)
  {
    SkipSpaces();
    word.clear();
    while (word.size() < 255 && Peek() >= 0 && !IsSpace(Peek()))
    {
      word += static_cast<char>(Get());
    }
    return !word.empty();
  }

  /// Like `>>` into a number or a std::string: skips white space, then reads the whole run of
  /// bytes that are not, keeping its first `keep`. Returns the run's length (0 at the end).
  std::uintmax_t Token(std::string& token, std::size_t keep)
  {
    SkipSpaces();
    token.clear();
    std::uintmax_t length = 0;
    for (int c = Peek(); c >= 0 && !IsSpace(c); c = Peek(), ++length)
    {
      Get();
      if (token.size() < keep)
      {
        token += static_cast<char>(c);
      }
    }
    return length;
  }

  /// Like VTK's ReadLine (getline into char[256]): consumes a line; `line` is its first `keep`
  /// bytes up to a NUL, less a final '\r' (`stripReturn`). False at the end of the file.
  bool ReadLine(std::string& line, std::size_t keep = 255, bool stripReturn = true)
  {
    Mark();
    if (Peek() < 0)
    {
      return false;
    }
    line.clear();
    bool cut = false;
    for (int c = Get(); c >= 0 && c != '\n'; c = Get())
    {
      cut = cut || c == 0 || line.size() >= keep;
      if (!cut)
      {
        line += static_cast<char>(c);
      }
    }
    if (stripReturn && !line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    return true;
  }

  /// Where the last word, token or line began: for messages.
  void Mark()
  {
    MarkLine = Line;
    MarkOffset = Offset;
  }

  void SkipSpaces()
  {
    while (IsSpace(Peek()))
    {
      Get();
    }
    Mark();
  }

  std::uintmax_t Remaining() const { return Size > Offset ? Size - Offset : 0; }

  std::uintmax_t Offset = 0;
  std::size_t Line = 1;
  std::uintmax_t MarkOffset = 0;
  std::size_t MarkLine = 1;

private:
  bool Fill(std::size_t need)
  {
    if (End - Begin >= need)
    {
      return true;
    }
    if (Begin > 0)
    {
      std::memmove(Buffer.data(), Buffer.data() + Begin, End - Begin);
      End -= Begin;
      Begin = 0;
    }
    while (End < need && !Ended)
    {
      In.read(Buffer.data() + End, static_cast<std::streamsize>(Buffer.size() - End));
      End += static_cast<std::size_t>(In.gcount());
      Ended = !In;
    }
    return End >= need;
  }

  std::istream& In;
  std::uintmax_t Size;
  std::vector<char> Buffer;
  std::size_t Begin = 0;
  std::size_t End = 0;
  bool Ended = false;
};

/// Takes the values of an integer array (cells, offsets) one by one.
class ValueSink
{
public:
  virtual ~ValueSink() = default;
  virtual void Value(long long value, std::uintmax_t index) = 0;
};

// --- The checker -------------------------------------------------------------------------

class Checker
{
public:
  Checker(std::istream& in, const std::string& name, std::uintmax_t size)
    : In(in, size)
    , Name(name)
  {
  }

  void Run()
  {
    if (In.Peek() < 0)
    {
      throw FileError(Name, "the file is empty");
    }
    std::string line;
    In.ReadLine(line);
    const char* magic = "# vtk DataFile Version";
    if (!StartsWith(line, magic))
    {
      Fail("not a legacy VTK file (its first line must start with '" + std::string(magic) +
           "', found " + Quote(line) + ")");
    }
    PastFirstLine = true;
    Major = MajorVersion(line.substr(std::strlen(magic)));
    if (!In.ReadLine(line))
    {
      Fail("truncated: the file ends after its first line (no title line)");
    }
    std::string word;
    if (!In.Word(word))
    {
      Fail("truncated: the file ends before 'ASCII' or 'BINARY'");
    }
    if (StartsWith(Key(word), "ascii"))
    {
      Binary = false;
    }
    else if (StartsWith(Key(word), "binary"))
    {
      Binary = true;
    }
    else
    {
      Fail("expected 'ASCII' or 'BINARY' after the title line, found " + Quote(word));
    }
    if (!In.Word(word))
    {
      Fail("truncated: the file ends before 'DATASET POLYDATA'");
    }
    if (!StartsWith(Key(word), "dataset"))
    {
      Fail("expected 'DATASET POLYDATA', found " + Quote(word));
    }
    if (!In.Word(word))
    {
      Fail("truncated: the file ends after 'DATASET'");
    }
    if (!StartsWith(Key(word), "polydata"))
    {
      return; // not a surface: the caller says so
    }
    Geometry();
  }

private:
  // --- messages

  /// Fails at the last word read: its line (ASCII and headers) or byte offset (BINARY). A
  /// defect at the end of the file (a word cut short) is said to be a truncation too.
  [[noreturn]] void Fail(const std::string& defect)
  {
    const std::string where =
      Binary ? "byte " + Str(In.MarkOffset) : "line " + std::to_string(In.MarkLine);
    const bool cut = PastFirstLine && !StartsWith(defect, "truncated") && In.Peek() < 0;
    throw FileError(Name, where + ": " + defect + (cut ? " (truncated: the file ends there)" : ""));
  }

  /// Fails in binary data: at the current byte.
  [[noreturn]] void FailHere(const std::string& defect)
  {
    In.Mark();
    Fail(defect);
  }

  // --- words and counts

  std::string NeedWord(const std::string& what, const std::string& section)
  {
    std::string word;
    if (!In.Word(word))
    {
      Fail("truncated: the file ends before the " + what + " of " + section);
    }
    return word;
  }

  /// A name VTK decodes (%XX escapes).
  std::string NeedName(const std::string& section)
  {
    const std::string name = NeedWord("name", section);
    CheckDecodable(name, section + " name");
    return name;
  }

  void CheckDecodable(const std::string& text, const std::string& what)
  {
    if (DecodeOverreads(text))
    {
      Fail(what + " " + Quote(text) +
           " is too short for its '%' escape (VTK's reader would read past its end)");
    }
  }

  /// A count (vtkIdType, or int for `bits` 32) that must not be negative.
  long long Count(const std::string& what, const std::string& section, int bits = 64)
  {
    std::string token;
    const std::uintmax_t length = In.Token(token, 64);
    if (length == 0)
    {
      Fail("truncated: the file ends before the " + what + " of " + section);
    }
    long long value = -1;
    if (length > 64 || !IsInteger(token, bits, true, &value) || value < 0)
    {
      Fail(section + ": expected the " + what + ", found " + Quote(token));
    }
    return value;
  }

  Type NeedType(const std::string& section, bool numeric)
  {
    const std::string word = NeedWord("type", section);
    Type type;
    if (!ParseType(word, type))
    {
      Fail(section + ": unknown type " + Quote(word));
    }
    if (numeric && (type.What == Kind::String || type.What == Kind::Variant))
    {
      Fail(section + ": " + type.Name + " values are not numbers, which VTK's reader needs here");
    }
    return type;
  }

  /// sscanf("%d.%d") of the text after "# vtk DataFile Version"; 0 if it does not match.
  static int MajorVersion(const std::string& text)
  {
    std::size_t i = 0;
    long long major = 0;
    long long minor = 0;
    if (!ScanInt(text, i, major) || i >= text.size() || text[i++] != '.' ||
        !ScanInt(text, i, minor))
    {
      return 0;
    }
    return static_cast<int>(major);
  }

  /// sscanf's %d as glibc reads it, from text[i] on: white space, a sign, digits, read as a
  /// long (saturated) and cut to an int. False if there are no digits.
  static bool ScanInt(const std::string& text, std::size_t& i, long long& value)
  {
    while (i < text.size() && IsSpace(static_cast<unsigned char>(text[i])))
    {
      ++i;
    }
    const bool negative = i < text.size() && text[i] == '-';
    i += i < text.size() && (text[i] == '-' || text[i] == '+') ? 1 : 0;
    const std::size_t digits = i;
    std::uint64_t magnitude = 0;
    const std::uint64_t limit = (std::uint64_t(1) << 63) - (negative ? 0 : 1);
    for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i)
    {
      const auto digit = static_cast<std::uint64_t>(text[i] - '0');
      magnitude = magnitude > (limit - digit) / 10 ? limit : magnitude * 10 + digit;
    }
    const std::uint64_t bits = negative ? 0 - magnitude : magnitude;
    value = static_cast<std::int32_t>(static_cast<std::uint32_t>(bits));
    return i > digits;
  }

  // --- sections

  void Geometry()
  {
    std::string word;
    while (In.Word(word))
    {
      const std::string key = Key(word);
      if (StartsWith(key, "field"))
      {
        Field("", -1);
      }
      else if (StartsWith(key, "points"))
      {
        const long long n = Count("point count", "POINTS");
        const Type type = NeedType("POINTS", true);
        Array("POINTS", type, n, 3);
        NumPoints = n;
      }
      else if (StartsWith(key, "vertices"))
      {
        Cells[0] = CellArray("VERTICES");
      }
      else if (StartsWith(key, "lines"))
      {
        Cells[1] = CellArray("LINES");
      }
      else if (StartsWith(key, "polygons"))
      {
        Cells[2] = CellArray("POLYGONS");
      }
      else if (StartsWith(key, "triangle_strips"))
      {
        Cells[3] = CellArray("TRIANGLE_STRIPS");
      }
      else if (StartsWith(key, "cell_data"))
      {
        Attributes(true);
        return;
      }
      else if (StartsWith(key, "point_data"))
      {
        Attributes(false);
        return;
      }
      else
      {
        Fail("unknown section " + Quote(word));
      }
    }
  }

  long long CellArray(const std::string& label)
  {
    return Major >= 5 ? OffsetCells(label) : LegacyCells(label);
  }

  /// "LABEL ncells size", then `size` ints: each cell "npts id...".
  long long LegacyCells(const std::string& label)
  {
    const long long ncells = Count("cell count", label);
    const long long size = Count("size", label);
    const std::uintmax_t remaining = In.Remaining();
    const std::uintmax_t capacity = Binary ? remaining / 4 : remaining / 2 + 1;
    if (static_cast<std::uintmax_t>(size) > capacity)
    {
      Fail("truncated: " + label + " announces " + Str(ncells) + " cells in " + Str(size) +
           " values, more than the " + Str(remaining) + " bytes left in the file can hold");
    }
    if (ncells > size)
    {
      Fail(label + " announces " + Str(ncells) + " cells in " + Str(size) +
           " values (each cell takes at least one)");
    }

    class Walker : public ValueSink
    {
    public:
      Walker(Checker& checker, const std::string& label, long long size)
        : Self(checker)
        , Label(label)
        , Size(size)
      {
      }
      void Value(long long value, std::uintmax_t index) override
      {
        if (Left > 0)
        {
          --Left;
          return;
        }
        const long long rest = Size - static_cast<long long>(index) - 1;
        if (value < 0)
        {
          Self.FailValue(
            Label + ": cell " + Str(Cells) + " has a negative point count (" + Str(value) + ")");
        }
        if (value > rest)
        {
          Self.FailValue(Label + ": cell " + Str(Cells) + " announces " + Str(value) +
                         " points, but only " + Str(rest) + " of the " + Str(Size) +
                         " values are left");
        }
        Left = value;
        ++Cells;
      }
      Checker& Self;
      std::string Label;
      long long Size;
      long long Left = 0;
      long long Cells = 0;
    } walker(*this, label, size);

    const Type int32{ Kind::Integer, "int", 4, 32, true, 1 };
    if (Binary)
    {
      EndOfHeaderLine(label);
    }
    Values(label, int32, static_cast<std::uintmax_t>(size), &walker);
    if (walker.Cells != ncells)
    {
      Fail(label + " announces " + Str(ncells) + " cells, its " + Str(size) + " values hold " +
           Str(walker.Cells));
    }
    return ncells;
  }

  /// Version 5: "LABEL noffsets nconnectivity", OFFSETS type + values, CONNECTIVITY type + values.
  long long OffsetCells(const std::string& label)
  {
    const long long offsets = Count("offset count", label);
    const long long size = Count("connectivity count", label);
    if (offsets == 0)
    {
      if (size != 0)
      {
        Fail(label + " announces 0 offsets but " + Str(size) + " connectivity values");
      }
      return 0; // VTK reads nothing more
    }
    const std::uintmax_t remaining = In.Remaining();
    const std::uintmax_t capacity = Binary ? remaining / 4 : remaining / 2 + 1;
    if (static_cast<std::uintmax_t>(offsets) > capacity ||
        static_cast<std::uintmax_t>(size) > capacity - static_cast<std::uintmax_t>(offsets))
    {
      Fail("truncated: " + label + " announces " + Str(offsets) + " offsets and " + Str(size) +
           " connectivity values, more than the " + Str(remaining) +
           " bytes left in the file can hold");
    }

    class Walker : public ValueSink
    {
    public:
      Walker(Checker& checker, const std::string& label, long long size)
        : Self(checker)
        , Label(label)
        , Size(size)
      {
      }
      void Value(long long value, std::uintmax_t index) override
      {
        if (index == 0 && value != 0)
        {
          Self.FailValue(Label + ": the first offset is " + Str(value) + ", not 0");
        }
        if (value < Last)
        {
          Self.FailValue(Label + ": offset " + Str(index) + " (" + Str(value) +
                         ") is smaller than the one before it (" + Str(Last) + ")");
        }
        if (value > Size)
        {
          Self.FailValue(Label + ": offset " + Str(index) + " is " + Str(value) + ", past the " +
                         Str(Size) + " connectivity values");
        }
        Last = value;
      }
      Checker& Self;
      std::string Label;
      long long Size;
      long long Last = 0;
    } walker(*this, label + " OFFSETS", size);

    std::string word = NeedWord("OFFSETS", label);
    if (Key(word) != "offsets")
    {
      Fail(
        label + ": expected 'OFFSETS' (the cell layout of version 5 files), found " + Quote(word));
    }
    const Type offsetType = NeedType(label + " OFFSETS", true);
    CheckCellType(label + " OFFSETS", offsetType);
    Array(label + " OFFSETS", offsetType, offsets, 1, &walker);
    if (walker.Last != size)
    {
      Fail(label + ": the last offset is " + Str(walker.Last) + ", but " + label + " announces " +
           Str(size) + " connectivity values");
    }
    word = NeedWord("CONNECTIVITY", label);
    if (Key(word) != "connectivity")
    {
      Fail(label + ": expected 'CONNECTIVITY' after the offsets, found " + Quote(word));
    }
    const Type type = NeedType(label + " CONNECTIVITY", true);
    CheckCellType(label + " CONNECTIVITY", type);
    if (type.CellGroup != offsetType.CellGroup)
    {
      Fail(label + ": CONNECTIVITY is " + type.Name + " but OFFSETS " + offsetType.Name +
           " (VTK's vtkCellArray needs the same type)");
    }
    Array(label + " CONNECTIVITY", type, size, 1);
    return offsets - 1;
  }

  void CheckCellType(const std::string& section, const Type& type)
  {
    if (type.CellGroup == 0)
    {
      Fail(section + ": type " + type.Name +
           " (VTK's vtkCellArray takes only int, long, vtktypeint64 and vtkIdType)");
    }
  }

  long long TotalCells() const { return Cells[0] + Cells[1] + Cells[2] + Cells[3]; }

  /// POINT_DATA or CELL_DATA (keyword read): the count, then attributes up to the end of the
  /// file; the other kind may follow once.
  void Attributes(bool cells)
  {
    for (;;)
    {
      const std::string section = cells ? "CELL_DATA" : "POINT_DATA";
      const long long n = Count("count", section);
      const long long expected = cells ? TotalCells() : NumPoints;
      if (n != expected)
      {
        Fail(section + " announces " + Str(n) + (cells ? " cells" : " points") +
             ", the dataset has " + Str(expected));
      }
      (cells ? SeenCellData : SeenPointData) = true;
      bool other = false;
      std::string word;
      while (!other && In.Word(word))
      {
        other = Attribute(section, word, n, cells);
      }
      if (!other)
      {
        return;
      }
      cells = !cells;
    }
  }

  /// One attribute of `section`; true for the keyword of the other kind of data.
  bool Attribute(const std::string& section, const std::string& word, long long n, bool cells)
  {
    const std::string key = Key(word);
    auto named = [&](const char* kind) { return section + " " + kind; };
    if (StartsWith(key, "scalars"))
    {
      const std::string name = NeedName(named("SCALARS"));
      const std::string scalars = named("SCALARS ") + Quote(name);
      const Type type = NeedType(scalars, true);
      std::string next = NeedWord("LOOKUP_TABLE", scalars);
      long long components = 1;
      if (Key(next) != "lookup_table")
      {
        if (!IsInteger(next, 32, true, &components) || components < 1)
        {
          Fail(scalars + ": expected the component count or 'LOOKUP_TABLE', found " + Quote(next));
        }
        next = NeedWord("LOOKUP_TABLE", scalars);
      }
      if (Key(next) != "lookup_table")
      {
        Fail(scalars + ": expected 'LOOKUP_TABLE', found " + Quote(next));
      }
      NeedWord("lookup table name", scalars);
      Array(scalars, type, n, components);
    }
    else if (StartsWith(key, "vectors"))
    {
      NamedArray(named("VECTORS"), n, 3, true);
    }
    else if (StartsWith(key, "tensors6"))
    {
      NamedArray(named("TENSORS6"), n, 6, true);
    }
    else if (StartsWith(key, "tensors"))
    {
      NamedArray(named("TENSORS"), n, 9, true);
    }
    else if (StartsWith(key, "normals"))
    {
      NamedArray(named("NORMALS"), n, 3, true);
    }
    else if (StartsWith(key, "texture_coordinates"))
    {
      const std::string name = NeedName(named("TEXTURE_COORDINATES"));
      const std::string tcoords = named("TEXTURE_COORDINATES ") + Quote(name);
      const long long dimension = Count("dimension", tcoords, 32);
      if (dimension < 1 || dimension > 3)
      {
        Fail(tcoords + ": dimension " + Str(dimension) + " (VTK reads 1 to 3)");
      }
      Array(tcoords, NeedType(tcoords, true), n, dimension);
    }
    else if (StartsWith(key, "global_ids"))
    {
      NamedArray(named("GLOBAL_IDS"), n, 1, true);
    }
    else if (StartsWith(key, "pedigree_ids"))
    {
      NamedArray(named("PEDIGREE_IDS"), n, 1, false);
    }
    else if (!cells && StartsWith(key, "edge_flags"))
    {
      NamedArray(named("EDGE_FLAGS"), n, 1, false);
    }
    else if (StartsWith(key, "color_scalars"))
    {
      const std::string name = NeedName(named("COLOR_SCALARS"));
      const std::string colors = named("COLOR_SCALARS ") + Quote(name);
      const long long components = Count("component count", colors, 32);
      if (components < 1)
      {
        Fail(colors + ": 0 components");
      }
      Type type;
      ParseType(Binary ? "unsigned_char" : "float", type);
      Array(colors, type, n, components);
    }
    else if (StartsWith(key, "lookup_table"))
    {
      LookupTable(section);
    }
    else if (StartsWith(key, "field"))
    {
      Field(section, n);
    }
    else if (StartsWith(key, "point_data") || StartsWith(key, "cell_data"))
    {
      const bool toCells = StartsWith(key, "cell_data");
      if (toCells ? SeenCellData : SeenPointData)
      {
        Fail(std::string("a second ") + (toCells ? "CELL_DATA" : "POINT_DATA") + " section");
      }
      return true;
    }
    else
    {
      Fail("unknown section " + Quote(word) + " in " + section);
    }
    return false;
  }

  /// "KIND name type" and `components` values per tuple.
  void NamedArray(const std::string& kind, long long n, long long components, bool numeric)
  {
    const std::string name = NeedName(kind);
    const std::string section = kind + " " + Quote(name);
    Array(section, NeedType(section, numeric), n, components);
  }

  void LookupTable(const std::string& section)
  {
    const std::string name = NeedWord("name", section + " LOOKUP_TABLE");
    const std::string table = section + " LOOKUP_TABLE " + Quote(name);
    const long long size = Count("size", table, 32);
    const std::uintmax_t remaining = In.Remaining();
    // four colour components each: bytes in a binary file, numbers in an ASCII one
    const std::uintmax_t capacity = (Binary ? remaining : remaining / 2 + 1) / 4;
    if (static_cast<std::uintmax_t>(size) > capacity)
    {
      Fail("truncated: " + table + " announces " + Str(size) + " colours, more than the " +
           Str(remaining) + " bytes left in the file can hold");
    }
    const auto values = static_cast<std::uintmax_t>(size) * 4;
    if (Binary)
    {
      EndOfHeaderLine(table);
      const std::uintmax_t skipped = In.Skip(values);
      if (skipped < values)
      {
        FailHere("truncated: " + table + " announces " + Str(values) + " bytes, the file holds " +
                 Str(skipped));
      }
      return;
    }
    Type type;
    ParseType("float", type);
    Values(table, type, values, nullptr);
  }

  /// "FIELD name narrays", then each array "name ncomponents ntuples type" and its values (or
  /// NULL_ARRAY). In POINT_DATA or CELL_DATA (`section`), arrays have `tuples` tuples.
  void Field(const std::string& section, long long tuples)
  {
    const std::string where = section.empty() ? "" : section + " ";
    const std::string name = NeedWord("name", where + "FIELD");
    const std::string field = where + "FIELD " + Quote(name);
    const long long arrays = Count("array count", field, 32);
    const std::uintmax_t remaining = In.Remaining();
    if (static_cast<std::uintmax_t>(arrays) > remaining / 8 + 1)
    {
      Fail("truncated: " + field + " announces " + Str(arrays) + " arrays, more than the " +
           Str(remaining) + " bytes left in the file can hold");
    }
    for (long long i = 0; i < arrays; ++i)
    {
      std::string word;
      if (!In.Word(word))
      {
        Fail("truncated: " + field + " announces " + Str(arrays) + " arrays, the file ends after " +
             Str(i));
      }
      if (word.substr(0, word.find('\0')) == "NULL_ARRAY")
      {
        continue;
      }
      const std::string array = field + " array " + Quote(word);
      CheckDecodable(word, field + " array name");
      const long long components = Count("component count", array);
      const long long n = Count("tuple count", array);
      const Type type = NeedType(array, false);
      if (components < 1 || components > std::numeric_limits<int>::max())
      {
        Fail(array + ": " + Str(components) + " components");
      }
      if (tuples >= 0 && n != tuples)
      {
        Fail(array + " has " + Str(n) + " tuples, " + section + " has " + Str(tuples));
      }
      Array(array, type, n, components);
    }
  }

  // --- arrays

  /// vtkDataReader::ReadArray: `tuples` x `components` values of `type`, then the blank lines
  /// and the METADATA block that may follow.
  void Array(const std::string& section, const Type& type, long long tuples, long long components,
    ValueSink* sink = nullptr)
  {
    const std::uintmax_t values = Capacity(section, type, tuples, components);
    if (type.What == Kind::String)
    {
      Strings(section, values);
    }
    else if (type.What == Kind::Variant)
    {
      Variants(section, values);
    }
    else if (values > 0)
    {
      if (Binary)
      {
        EndOfHeaderLine(section);
      }
      Values(section, type, values, sink);
    }
    AfterArray(section, components);
  }

  /// tuples * components, refused at once if the rest of the file cannot hold that many.
  std::uintmax_t Capacity(
    const std::string& section, const Type& type, long long tuples, long long components)
  {
    if (tuples == 0 || components == 0)
    {
      return 0;
    }
    const std::uintmax_t remaining = In.Remaining();
    std::uintmax_t capacity = 0; // the most values the rest of the file can hold
    if (type.What == Kind::String)
    {
      capacity = remaining; // a line each (ASCII), a length byte each (BINARY)
    }
    else if (type.What == Kind::Variant)
    {
      capacity = remaining / 4 + 1; // "type value" and a space
    }
    else if (!Binary)
    {
      capacity = remaining / 2 + 1; // a digit and a space
    }
    else if (type.What == Kind::Bit)
    {
      capacity = remaining > kUnlimited / 8 ? kUnlimited : remaining * 8;
    }
    else
    {
      capacity = remaining / type.Bytes;
    }
    const auto t = static_cast<std::uintmax_t>(tuples);
    const auto c = static_cast<std::uintmax_t>(components);
    if (c > capacity || t > capacity / c)
    {
      const std::string announced =
        components == 1
          ? Str(tuples) + " " + type.Name + " values"
          : Str(tuples) + " tuples of " + Str(components) + " " + type.Name + " values";
      Fail("truncated: " + section + " announces " + announced + ", more than the " +
           Str(remaining) + " bytes left in the file can hold");
    }
    return t * c;
  }

  /// vtkDataReader sucks up the rest of the header line with getline(line, 256) before binary
  /// data: at most 255 bytes, then the line break.
  void EndOfHeaderLine(const std::string& section, bool mayEnd = false)
  {
    for (int length = 0;; ++length)
    {
      const int c = In.Get();
      if (c < 0 && mayEnd)
      {
        return;
      }
      if (c < 0)
      {
        FailHere("truncated: the file ends after the header of " + section);
      }
      if (c == '\n')
      {
        return;
      }
      if (length == 255)
      {
        FailHere(section + ": no line break within 256 bytes after its header");
      }
    }
  }

  void Values(const std::string& section, const Type& type, std::uintmax_t values, ValueSink* sink)
  {
    const std::string announced = "truncated: " + section + " announces " + Str(values) + " ";
    if (Binary && type.What == Kind::Bit)
    {
      const std::uintmax_t bytes = values / 8 + (values % 8 ? 1 : 0);
      const std::uintmax_t skipped = In.Skip(bytes);
      if (skipped < bytes)
      {
        FailHere(announced + "bits (" + Str(bytes) + " bytes), the file holds " + Str(skipped));
      }
    }
    else if (Binary && !sink)
    {
      const std::uintmax_t bytes = values * type.Bytes;
      const std::uintmax_t skipped = In.Skip(bytes);
      if (skipped < bytes)
      {
        FailHere(announced + type.Name + " values (" + Str(bytes) + " bytes), the file holds " +
                 Str(skipped / type.Bytes));
      }
    }
    else if (Binary)
    {
      for (std::uintmax_t i = 0; i < values; ++i)
      {
        std::uint64_t bits = 0;
        for (unsigned b = 0; b < type.Bytes; ++b)
        {
          const int c = In.Get();
          if (c < 0)
          {
            FailHere(announced + type.Name + " values, the file holds " + Str(i));
          }
          bits = bits << 8 | static_cast<unsigned>(c);
        }
        const long long value =
          type.Bytes == 4
            ? static_cast<long long>(static_cast<std::int32_t>(static_cast<std::uint32_t>(bits)))
            : static_cast<long long>(bits);
        sink->Value(value, i);
      }
    }
    else
    {
      std::string token;
      for (std::uintmax_t i = 0; i < values; ++i)
      {
        const std::uintmax_t length = In.Token(token, 400);
        if (length == 0)
        {
          Fail(announced + "values, the file ends after " + Str(i));
        }
        long long value = 0;
        const bool ok = length <= 400 && (type.What == Kind::Real
                                             ? IsReal(token, type.Bytes == 4)
                                             : IsInteger(token, type.Bits, type.Signed, &value));
        if (!ok)
        {
          Fail(section + ": value " + Str(i) + ", " + Quote(token) + ", is not " +
               (type.What == Kind::Real ? "a number VTK's reader accepts as "
                                        : "an integer of type ") +
               type.Name);
        }
        if (sink)
        {
          sink->Value(value, i);
        }
      }
    }
  }

  void Strings(const std::string& section, std::uintmax_t values)
  {
    const std::string announced =
      "truncated: " + section + " announces " + Str(values) + " strings, the file ";
    std::string line;
    if (Binary)
    {
      EndOfHeaderLine(section, values == 0);
      for (std::uintmax_t i = 0; i < values; ++i)
      {
        // The length in 1, 2, 4 or 8 big-endian bytes, told by the top two bits of the first.
        const int first = In.Get();
        if (first < 0)
        {
          FailHere(announced + "holds " + Str(i));
        }
        const int kind = first >> 6;
        const int bytes = kind == 3 ? 1 : kind == 2 ? 2 : kind == 1 ? 4 : 8;
        std::uint64_t length = static_cast<unsigned>(first) & (kind == 0 ? 0xFFu : 0x3Fu);
        for (int b = 1; b < bytes; ++b)
        {
          const int c = In.Get();
          if (c < 0)
          {
            FailHere(announced + "holds " + Str(i));
          }
          length = length << 8 | static_cast<unsigned>(c);
        }
        if (length > In.Remaining())
        {
          FailHere("truncated: " + section + ": string " + Str(i) + " announces " + Str(length) +
                   " bytes, only " + Str(In.Remaining()) + " are left");
        }
        if (In.Skip(length) < length)
        {
          FailHere(announced + "holds " + Str(i));
        }
      }
      return;
    }
    // ASCII: the rest of the header line, then a line each (VTK's my_getline: no limit).
    for (int c = In.Get(); c >= 0 && c != '\n'; c = In.Get())
    {
    }
    for (std::uintmax_t i = 0; i < values; ++i)
    {
      if (!In.ReadLine(line, 3, false))
      {
        Fail(announced + "ends after " + Str(i));
      }
      CheckDecodable(line, section + " string " + Str(i));
    }
  }

  /// Variant values: "typeid value" pairs, read as text whatever the file type.
  void Variants(const std::string& section, std::uintmax_t values)
  {
    const std::string announced =
      "truncated: " + section + " announces " + Str(values) + " variants, the file ends after ";
    std::string token;
    for (std::uintmax_t i = 0; i < values; ++i)
    {
      const std::uintmax_t length = In.Token(token, 64);
      if (length == 0)
      {
        Fail(announced + Str(i));
      }
      long long id = 0;
      if (length > 64 || !IsInteger(token, 32, true, &id))
      {
        Fail(section + ": variant " + Str(i) + " has no type number, found " + Quote(token));
      }
      // The types VTK converts variants to: char ... double, string, signed char, long long.
      if (id < 2 || id > 17 || id == 12 || id == 14)
      {
        Fail(section + ": variant " + Str(i) + " has type number " + Str(id) +
             ", which VTK's reader does not know");
      }
      if (In.Token(token, 3) == 0)
      {
        Fail(announced + Str(i));
      }
      CheckDecodable(token, section + " variant " + Str(i));
    }
  }

  /// What vtkDataReader::ReadArray does after the values: it pops blank lines, then reads a
  /// METADATA block if one starts right there. It loops for ever on 256 spaces or '\r's.
  void AfterArray(const std::string& section, long long components)
  {
    for (;;)
    {
      std::size_t i = 0;
      int c = In.Peek();
      for (; i < 256 && (c == ' ' || c == '\r'); c = In.Peek(++i))
      {
      }
      if (i == 256)
      {
        In.Mark();
        Fail(section + ": 256 spaces after the values, without a line break (VTK's reader "
                       "would loop for ever)");
      }
      if (c != '\n')
      {
        break;
      }
      for (std::size_t k = 0; k <= i; ++k)
      {
        In.Get();
      }
    }
    const char* metadata = "metadata";
    for (std::size_t k = 0; k < 8; ++k)
    {
      const int c = In.Peek(k);
      if (c < 0 || (c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c) != metadata[k])
      {
        return;
      }
    }
    Metadata(section + " METADATA", components);
  }

  /// vtkDataReader's METADATA block: lines up to a blank one; COMPONENT_NAMES (a line per
  /// component) and INFORMATION (keys) are read.
  void Metadata(const std::string& section, long long components)
  {
    std::string line;
    In.ReadLine(line); // "METADATA"
    while (In.ReadLine(line))
    {
      const std::string key = Key(line);
      if (key.empty())
      {
        return;
      }
      if (StartsWith(key, "component_names"))
      {
        if (static_cast<std::uintmax_t>(components) > In.Remaining())
        {
          Fail("truncated: " + section + ": COMPONENT_NAMES announces " + Str(components) +
               " names, more than the " + Str(In.Remaining()) + " bytes left can hold");
        }
        for (long long i = 0; i < components; ++i)
        {
          if (!In.ReadLine(line))
          {
            Fail("truncated: " + section + ": COMPONENT_NAMES announces " + Str(components) +
                 " names, the file ends after " + Str(i));
          }
          CheckDecodable(line, section + " component name");
        }
      }
      else if (StartsWith(key, "information"))
      {
        long long keys = 0;
        std::size_t at = std::strlen("information");
        if (ScanInt(key, at, keys))
        {
          Information(section, keys);
        }
      }
    }
  }

  /// The keys of an INFORMATION block as vtkDataWriter::WriteInformation writes them: "NAME n
  /// LOCATION l", then "DATA value...". VTK reads the DATA line by the key's type, which only
  /// its key registry knows; the layouts that would make it read past the block are refused.
  void Information(const std::string& section, long long keys)
  {
    const std::string information = section + ": INFORMATION";
    std::string line;
    for (long long k = 0; k < keys; ++k)
    {
      if (!In.ReadLine(line))
      {
        Fail("truncated: " + information + " announces " + Str(keys) +
             " keys, the file ends after " + Str(k));
      }
      if (line.empty())
      {
        // VTK skips blank lines here, and so would read on past the end of the block.
        Fail(information + " announces " + Str(keys) + " keys, the block holds " + Str(k));
      }
      // VTK's reader may count the keys differently (it skips the DATA line of a key it does
      // not know): a line it could take for a new METADATA entry would end the block elsewhere.
      if (IsMetadataEntry(line))
      {
        Fail(information + ": " + Quote(line) +
             " among its keys (VTK's reader may read it as a "
             "new METADATA entry)");
      }
      if (!IsKeyName(line))
      {
        continue; // VTK ignores the line (and counts it as a key)
      }
      const std::string key = information + " key " + Quote(line.substr(5));
      // The DATA line: its first two words and how many words it has.
      In.Mark();
      if (In.Peek() < 0)
      {
        Fail("truncated: the file ends after " + key);
      }
      std::string words[2];
      std::uintmax_t count = 0;
      bool numbers = true; // every value starts like a number
      std::string start;
      auto endWord = [&]()
      {
        const std::size_t sign = !start.empty() && (start[0] == '+' || start[0] == '-') ? 1 : 0;
        numbers = numbers &&
                  (count < 2 ||
                    (start.size() > sign && std::isdigit(static_cast<unsigned char>(start[sign]))));
        start.clear();
      };
      bool inWord = false;
      for (int c = In.Get(); c >= 0 && c != '\n'; c = In.Get())
      {
        if (IsSpace(c))
        {
          if (inWord)
          {
            endWord();
          }
          inWord = false;
          continue;
        }
        if (!inWord)
        {
          inWord = true;
          ++count;
        }
        if (count <= 2 && words[count - 1].size() < 255)
        {
          words[count - 1] += static_cast<char>(c);
        }
        if (start.size() < 2)
        {
          start += static_cast<char>(c);
        }
      }
      if (inWord)
      {
        endWord();
      }
      if (words[0] != "DATA" || count < 2)
      {
        Fail(key + ": expected 'DATA' and a value on the line after it");
      }
      // A number key whose value does not read as one leaves VTK's stream failed, and its
      // reader then loops for ever looking for the next key.
      if (!numbers && k + 1 < keys && !IsStringKey(line))
      {
        Fail(key + ": DATA " + Quote(words[1]) +
             " is not a number, and more keys follow (VTK's reader would loop for ever if the key "
             "holds numbers)");
      }
      long long length = 0;
      const bool counted = IsInteger(words[1], 32, true, &length) && length >= 0;
      if (count == 2 && counted && length > 0)
      {
        // "DATA n": an integer key, or a string-vector key and n lines of strings. Told apart by
        // the key (VTK's string-vector keys) or else by the next line: a blank one or the next
        // key means an integer.
        const int c0 = In.Peek();
        const bool blank = c0 < 0 || c0 == '\n' || c0 == 0 || (c0 == '\r' && In.Peek(1) == '\n');
        bool name = true;
        for (std::size_t i = 0; i < 5 && name; ++i)
        {
          name = In.Peek(i) == "NAME "[i];
        }
        if (IsStringVectorKey(line) || (!blank && !name))
        {
          for (long long i = 0; i < length; ++i)
          {
            if (!In.ReadLine(line))
            {
              Fail("truncated: " + key + " announces " + Str(length) +
                   " strings, the file ends after " + Str(i));
            }
            if (line.empty() || IsMetadataEntry(line))
            {
              Fail(key + ": " + (line.empty() ? "a blank line" : Quote(line)) + " among its " +
                   Str(length) +
                   " strings (VTK's reader would take it for a value or for the end of the block "
                   "or a new entry, depending on the key)");
            }
            CheckDecodable(line, key + " string");
          }
        }
      }
      else if (count > 2 && counted && static_cast<std::uintmax_t>(length) > count - 2)
      {
        Fail(key + ": DATA announces " + Str(length) + " values, its line holds " + Str(count - 2));
      }
      else if (count == 2)
      {
        CheckDecodable(words[1], key + " value");
      }
    }
  }

  /// Whether VTK's METADATA loop acts on `line`.
  static bool IsMetadataEntry(const std::string& line)
  {
    const std::string key = Key(line);
    return StartsWith(key, "information") || StartsWith(key, "component_names");
  }

  /// "NAME n LOCATION l" with single spaces.
  static std::string KeyWords(const std::string& line)
  {
    std::string words;
    std::istringstream in(line.substr(5));
    for (std::string word; in >> word;)
    {
      words += (words.empty() ? "" : " ") + word;
    }
    return words;
  }

  /// Whether "NAME n LOCATION l" is one of VTK 9.1's string-vector keys.
  static bool IsStringVectorKey(const std::string& line)
  {
    const std::string words = KeyWords(line);
    return words == "INPUT_REQUIRED_DATA_TYPE LOCATION vtkAlgorithm" ||
           words == "SELECTORS LOCATION vtkSelectionNode";
  }

  /// Whether "NAME n LOCATION l" is one of VTK 9.1's string keys.
  static bool IsStringKey(const std::string& line)
  {
    static const char* const keys[] = { "UNITS_LABEL LOCATION vtkDataArray",
      "LABEL LOCATION vtkAnnotation", "FAMILY LOCATION vtkCGNSReader",
      "NAME LOCATION vtkCompositeDataSet", "DATA_TYPE_NAME LOCATION vtkDataObject",
      "FIELD_NAME LOCATION vtkDataObject",
      "QUADRATURE_OFFSET_ARRAY_NAME LOCATION vtkQuadratureSchemeDefinition",
      "ASSEMBLY_NAME LOCATION vtkSelectionNode",
      "ORIGINAL_ARRAY_NAME LOCATION vtkSplitColumnComponents" };
    return std::find(std::begin(keys), std::end(keys), KeyWords(line)) != std::end(keys);
  }

  /// sscanf(line, "NAME %s LOCATION %s") == 2.
  static bool IsKeyName(const std::string& line)
  {
    if (!StartsWith(line, "NAME "))
    {
      return false;
    }
    std::size_t i = 4;
    auto space = [&]()
    {
      while (i < line.size() && IsSpace(static_cast<unsigned char>(line[i])))
      {
        ++i;
      }
    };
    auto word = [&]()
    {
      const std::size_t begin = i;
      while (i < line.size() && !IsSpace(static_cast<unsigned char>(line[i])))
      {
        ++i;
      }
      return i > begin;
    };
    space();
    if (!word())
    {
      return false;
    }
    space();
    if (line.compare(i, 8, "LOCATION") != 0)
    {
      return false;
    }
    i += 8;
    space();
    return word();
  }

  /// For the cell walkers: a defect in the values, at the last value read.
  void FailValue(const std::string& defect)
  {
    if (Binary)
    {
      FailHere(defect);
    }
    Fail(defect);
  }

  Input In;
  const std::string& Name;
  bool PastFirstLine = false;
  bool Binary = false;
  int Major = 0;
  long long NumPoints = 0;
  long long Cells[4] = { 0, 0, 0, 0 };
  bool SeenPointData = false;
  bool SeenCellData = false;
};

} // namespace

void CheckLegacyVtk(std::istream& in, const std::string& name, std::uintmax_t size)
{
  Checker(in, name, size).Run();
}

void CheckLegacyVtk(const std::string& path)
{
  std::error_code error;
  if (!std::filesystem::exists(path, error))
  {
    throw FileError(path, "no such file");
  }
  if (std::filesystem::is_directory(path, error))
  {
    throw FileError(path, "is a directory, not a file");
  }
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error)
  {
    throw FileError(path, "cannot tell the file's size");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw FileError(path, "cannot open the file");
  }
  CheckLegacyVtk(in, path, size);
}

} // namespace pqmesh
