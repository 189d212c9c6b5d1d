#include "IO/PlyReader.h"

#include "Support/Text.h"

#include "IO/InputFile.h"
#include "IO/TokenStream.h"
#include "Mesh/MeshValidation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

namespace pqmesh
{

namespace
{

enum class Type
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Float32,
  Float64,
};

bool ParseType(const std::string& word, Type& type)
{
  static const std::pair<const char*, Type> names[] = { { "char", Type::Int8 },
    { "int8", Type::Int8 }, { "uchar", Type::UInt8 }, { "uint8", Type::UInt8 },
    { "short", Type::Int16 }, { "int16", Type::Int16 }, { "ushort", Type::UInt16 },
    { "uint16", Type::UInt16 }, { "int", Type::Int32 }, { "int32", Type::Int32 },
    { "uint", Type::UInt32 }, { "uint32", Type::UInt32 }, { "float", Type::Float32 },
    { "float32", Type::Float32 }, { "double", Type::Float64 }, { "float64", Type::Float64 } };
  for (const auto& [name, value] : names)
  {
    if (word == name)
    {
      type = value;
      return true;
    }
  }
  return false;
}

std::size_t SizeOf(Type type)
{
  switch (type)
  {
    case Type::Int8:
    case Type::UInt8:
      return 1;
    case Type::Int16:
    case Type::UInt16:
      return 2;
    case Type::Int32:
    case Type::UInt32:
    case Type::Float32:
      return 4;
    case Type::Float64:
      return 8;
  }
  return 0;
}

struct Property
{
  std::string Name;
  bool IsList = false;
  Type CountType = Type::UInt8;
  Type ValueType = Type::Float32;
};

struct Element
{
  std::string Name;
  long long Count = 0;
  std::vector<Property> Properties;
};

enum class Format
{
  Ascii,
  BinaryLittleEndian,
  BinaryBigEndian,
};

// The values of one file, in order, whatever its format.
class ValueReader
{
public:
  ValueReader(std::istream& in, const std::string& name, Format format, std::size_t headerLines)
    : In(in)
    , Name(name)
    , Mode(format)
    , Tokens(in, name)
    , HeaderLines(headerLines)
  {
  }

  /// Whether the file has nothing more (whitespace and comments aside, in ASCII).
  bool AtEnd()
  {
    if (Mode == Format::Ascii)
    {
      std::string token;
      return !Tokens.Next(token);
    }
    return In.peek() == std::char_traits<char>::eof();
  }

  // Reads one value of `type` in instance `index` of `element` (named in errors only).
  double Read(Type type, const std::string& element, long long index)
  {
    if (Mode == Format::Ascii)
    {
      std::string token;
      if (!Tokens.Next(token))
      {
        Fail("the file ends in " + Where(element, index));
      }
      double value = 0;
      if (!ParseDouble(token, value))
      {
        Fail(Where(element, index) + ": '" + PrintableText(token) + "' is not a number");
      }
      return value;
    }
    unsigned char bytes[8];
    const std::size_t size = SizeOf(type);
    In.read(reinterpret_cast<char*>(bytes), static_cast<std::streamsize>(size));
    if (static_cast<std::size_t>(In.gcount()) != size)
    {
      Fail("the file ends in " + Where(element, index));
    }
    const bool little = Mode == Format::BinaryLittleEndian;
    std::uint64_t bits = 0;
    for (std::size_t i = 0; i < size; ++i)
    {
      bits |= static_cast<std::uint64_t>(bytes[little ? i : size - 1 - i]) << (8 * i);
    }
    switch (type)
    {
      case Type::Int8:
        return static_cast<std::int8_t>(bits);
      case Type::UInt8:
        return static_cast<std::uint8_t>(bits);
      case Type::Int16:
        return static_cast<std::int16_t>(bits);
      case Type::UInt16:
        return static_cast<std::uint16_t>(bits);
      case Type::Int32:
        return static_cast<std::int32_t>(bits);
      case Type::UInt32:
        return static_cast<std::uint32_t>(bits);
      case Type::Float32:
      {
        const auto word = static_cast<std::uint32_t>(bits);
        float value;
        std::memcpy(&value, &word, sizeof(value));
        return value;
      }
      case Type::Float64:
      {
        double value;
        std::memcpy(&value, &bits, sizeof(value));
        return value;
      }
    }
    return 0;
  }

  static std::string Where(const std::string& element, long long index)
  {
    return "'" + PrintableText(element) + "' " + std::to_string(index);
  }

  [[noreturn]] void Fail(const std::string& defect) const
  {
    if (Mode == Format::Ascii)
    {
      throw FileError(Name, "line " + std::to_string(HeaderLines + Tokens.Line()) + ": " + defect);
    }
    throw FileError(Name, defect);
  }

private:
  std::istream& In;
  const std::string& Name;
  Format Mode;
  TokenStream Tokens;
  std::size_t HeaderLines;
};

std::vector<std::string> Words(const std::string& line)
{
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string word; in >> word;)
  {
    words.push_back(word);
  }
  return words;
}

} // namespace

PolygonMesh ReadPly(std::istream& in, const std::string& name, std::size_t size)
{
  auto fail = [&name](std::size_t line, const std::string& defect)
  { throw FileError(name, "line " + std::to_string(line) + ": " + defect); };
  std::string line;
  std::size_t lineNumber = 0;
  auto nextLine = [&]()
  {
    if (!std::getline(in, line))
    {
      fail(lineNumber, "the file ends before 'end_header'");
    }
    ++lineNumber;
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
  };
  if (!std::getline(in, line))
  {
    throw FileError(name, "the file is empty");
  }
  ++lineNumber;
  if (line != "ply" && line != "ply\r")
  {
    fail(1, "not a PLY file (it must start with the line 'ply')");
  }

  Format format = Format::Ascii;
  bool haveFormat = false;
  std::vector<Element> elements;
  for (nextLine(); line != "end_header"; nextLine())
  {
    const std::vector<std::string> words = Words(line);
    if (words.empty() || words[0] == "comment" || words[0] == "obj_info")
    {
      continue;
    }
    if (words[0] == "format")
    {
      if (words.size() < 3 || words[2] != "1.0")
      {
        fail(lineNumber, "expected 'format <ascii|binary_little_endian|binary_big_endian> 1.0'");
      }
      if (words[1] == "ascii")
      {
        format = Format::Ascii;
      }
      else if (words[1] == "binary_little_endian")
      {
        format = Format::BinaryLittleEndian;
      }
      else if (words[1] == "binary_big_endian")
      {
        format = Format::BinaryBigEndian;
      }
      else
      {
        fail(lineNumber, "unknown PLY format '" + PrintableText(words[1]) + "'");
      }
      haveFormat = true;
    }
    else if (words[0] == "element")
    {
      Element element;
      if (words.size() != 3 || !ParseInteger(words[2], element.Count) || element.Count < 0)
      {
        fail(lineNumber, "expected 'element <name> <count>'");
      }
      element.Name = words[1];
      elements.push_back(element);
    }
    else if (words[0] == "property")
    {
      if (elements.empty())
      {
        fail(lineNumber, "a property before any element");
      }
      Property property;
      if (words.size() == 5 && words[1] == "list")
      {
        property.IsList = true;
        if (!ParseType(words[2], property.CountType) || !ParseType(words[3], property.ValueType) ||
            property.CountType == Type::Float32 || property.CountType == Type::Float64)
        {
          fail(lineNumber, "unknown or unusable types in '" + PrintableText(line, 80) + "'");
        }
        property.Name = words[4];
      }
      else if (words.size() == 3)
      {
        if (!ParseType(words[1], property.ValueType))
        {
          fail(lineNumber, "unknown property type '" + PrintableText(words[1]) + "'");
        }
        property.Name = words[2];
      }
      else
      {
        fail(
          lineNumber, "expected 'property <type> <name>' or 'property list <type> <type> <name>'");
      }
      elements.back().Properties.push_back(property);
    }
    else
    {
      fail(lineNumber, "unknown header line '" + PrintableText(line, 80) + "'");
    }
  }
  if (!haveFormat)
  {
    fail(lineNumber, "the header has no 'format' line");
  }

  // Where x, y, z and the vertex indices are.
  const Element* vertices = nullptr;
  int coordinate[3] = { -1, -1, -1 };
  for (const Element& element : elements)
  {
    if (element.Name == "vertex")
    {
      vertices = &element;
      for (std::size_t p = 0; p < element.Properties.size(); ++p)
      {
        for (int k = 0; k < 3; ++k)
        {
          if (element.Properties[p].Name == std::string(1, static_cast<char>('x' + k)) &&
              !element.Properties[p].IsList)
          {
            coordinate[k] = static_cast<int>(p);
          }
        }
      }
    }
  }
  if (!vertices || coordinate[0] < 0 || coordinate[1] < 0 || coordinate[2] < 0)
  {
    fail(lineNumber, "no 'vertex' element with properties x, y and z");
  }

  // A header must not announce more than the file can hold: that would allocate for nothing.
  const auto kMaxCount = static_cast<long long>(kMaxElements);
  for (const Element& element : elements)
  {
    std::size_t smallest = 0;
    for (const Property& property : element.Properties)
    {
      smallest += format == Format::Ascii
                    ? 2
                    : SizeOf(property.IsList ? property.CountType : property.ValueType);
    }
    if (element.Count > kMaxCount ||
        (size > 0 && smallest > 0 &&
          static_cast<double>(element.Count) * smallest > static_cast<double>(size)))
    {
      fail(lineNumber, "the header announces " + std::to_string(element.Count) + " '" +
                         PrintableText(element.Name) +
                         "' elements, more than the file can hold (truncated or corrupt)");
    }
  }

  ValueReader values(in, name, format, lineNumber);
  PolygonMesh mesh;
  std::vector<double> xyz;
  xyz.reserve(3 * static_cast<std::size_t>(std::min<long long>(vertices->Count, 1 << 20)));
  CompressedRows& polygons = mesh.Polygons;
  constexpr long long kMaxPolygonSize = 1 << 16;
  for (const Element& element : elements)
  {
    const bool isVertex = &element == vertices;
    const bool isFace = element.Name == "face";
    if (element.Properties.empty())
    {
      continue; // nothing to read, however many there are
    }
    for (long long i = 0; i < element.Count; ++i)
    {
      double point[3] = { 0, 0, 0 };
      for (std::size_t p = 0; p < element.Properties.size(); ++p)
      {
        const Property& property = element.Properties[p];
        if (!property.IsList)
        {
          const double value = values.Read(property.ValueType, element.Name, i);
          for (int k = 0; k < 3; ++k)
          {
            if (isVertex && coordinate[k] == static_cast<int>(p))
            {
              point[k] = value;
            }
          }
          continue;
        }
        const double count = values.Read(property.CountType, element.Name, i);
        if (!(count >= 0 && count <= kMaxPolygonSize) || count != std::floor(count))
        {
          values.Fail(ValueReader::Where(element.Name, i) + ": a list of " + std::to_string(count) +
                      " values");
        }
        const bool indices =
          isFace && (property.Name == "vertex_indices" || property.Name == "vertex_index");
        if (indices && count < 3)
        {
          values.Fail("face " + std::to_string(i) + " has " +
                      std::to_string(static_cast<int>(count)) +
                      " vertices; a face needs at least 3");
        }
        for (int k = 0; k < static_cast<int>(count); ++k)
        {
          const double value = values.Read(property.ValueType, element.Name, i);
          if (indices)
          {
            if (value != std::floor(value))
            {
              values.Fail(ValueReader::Where(element.Name, i) + ": vertex index " +
                          std::to_string(value) + " is not an integer");
            }
            if (polygons.Values.size() >= kMaxElements)
            {
              values.Fail(
                "more face indices than pqmesh handles (" + std::to_string(kMaxElements) + ")");
            }
            // Out-of-range values are kept (clamped to Index) and reported as a mesh defect.
            polygons.Values.push_back(static_cast<Index>(
              std::clamp(value, -1.0, static_cast<double>(std::numeric_limits<Index>::max()))));
          }
        }
        if (indices)
        {
          polygons.Offsets.push_back(static_cast<Index>(polygons.Values.size()));
        }
      }
      if (isVertex)
      {
        xyz.insert(xyz.end(), point, point + 3);
      }
    }
  }
  if (!values.AtEnd())
  {
    // More than the header announces: reading only the announced part would cut it silently.
    values.Fail("data after the last element the header announces: the counts do not match "
                "the file");
  }
  mesh.Coordinates =
    Eigen::Map<const Points>(xyz.data(), 3, static_cast<Eigen::Index>(xyz.size() / 3));
  CheckPolygonIndices(static_cast<std::size_t>(mesh.Coordinates.cols()), polygons);
  return mesh;
}

PolygonMesh ReadPly(const std::string& path)
{
  std::ifstream in = OpenInputFile(path);
  std::error_code error;
  return ReadPly(in, path, static_cast<std::size_t>(std::filesystem::file_size(path, error)));
}

} // namespace pqmesh
