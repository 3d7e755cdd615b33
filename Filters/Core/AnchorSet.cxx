// SPDX-License-Identifier: AGPL-3.0-or-later
#include "AnchorSet.h"

#include "TextParsing.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <unordered_map>

namespace crossvol
{
namespace
{
std::string trim(const std::string& field)
{
  const auto isSpace = [](unsigned char c) { return std::isspace(c) != 0; };
  const auto first = std::find_if_not(field.begin(), field.end(), isSpace);
  const auto last = std::find_if_not(field.rbegin(), field.rend(), isSpace).base();
  return first < last ? std::string(first, last) : std::string();
}

/// Comma-separated fields, each trimmed (a trailing '\r' of a CRLF file goes with the spaces).
std::vector<std::string> splitFields(const std::string& line)
{
  std::vector<std::string> fields;
  size_t begin = 0;
  for (size_t comma; (comma = line.find(',', begin)) != std::string::npos; begin = comma + 1)
  {
    fields.push_back(trim(line.substr(begin, comma - begin)));
  }
  fields.push_back(trim(line.substr(begin)));
  return fields;
}

bool isHeader(const std::vector<std::string>& fields)
{
  static const char* const expected[] = { "id", "x", "y", "z" };
  if (fields.size() != 4)
  {
    return false;
  }
  for (size_t k = 0; k < 4; ++k)
  {
    std::string lower = fields[k];
    std::transform(lower.begin(),
      lower.end(),
      lower.begin(),
      [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (lower != expected[k])
    {
      return false;
    }
  }
  return true;
}

/// Parses one data line's fields; empty string on success, else what is wrong with them.
std::string parseAnchor(const std::vector<std::string>& fields, Anchor& anchor)
{
  if (fields.size() != 4)
  {
    return "expected 4 fields 'id,x,y,z', found " + std::to_string(fields.size());
  }
  long id = 0;
  if (!text::parseIndex(fields[0], id))
  {
    return "id '" + fields[0] + "' is not a non-negative integer";
  }
  anchor.id = static_cast<Id>(id);
  for (int k = 0; k < 3; ++k)
  {
    if (!text::parseFiniteDouble(fields[k + 1], anchor.position[k]))
    {
      return std::string(1, "xyz"[k]) + " '" + fields[k + 1] + "' is not a finite number";
    }
  }
  return {};
}
} // namespace

std::string validateAnchors(const std::vector<Anchor>& anchors)
{
  std::unordered_map<Id, size_t> indexOfId;
  for (size_t k = 0; k < anchors.size(); ++k)
  {
    const Anchor& anchor = anchors[k];
    const Vec3& p = anchor.position;
    if (anchor.id < 0)
    {
      return "anchor " + std::to_string(k) + " has a negative id " + std::to_string(anchor.id);
    }
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      return "anchor " + std::to_string(anchor.id) + " has a non-finite position";
    }
    if (!indexOfId.emplace(anchor.id, k).second)
    {
      return "duplicate anchor id " + std::to_string(anchor.id);
    }
  }
  return {};
}

std::string readAnchorsCsv(const std::string& path, std::vector<Anchor>& anchors)
{
  std::ifstream in(path);
  if (!in)
  {
    return "cannot open " + path;
  }
  const auto at = [&](int line, const std::string& message)
  { return path + ":" + std::to_string(line) + ": " + message; };
  std::vector<Anchor> parsed;
  std::unordered_map<Id, int> lineOfId;
  bool headerSeen = false;
  std::string line;
  for (int lineNumber = 1; std::getline(in, line); ++lineNumber)
  {
    const std::vector<std::string> fields = splitFields(line);
    if (fields.size() == 1 && fields[0].empty())
    {
      continue; // blank line
    }
    if (!headerSeen)
    {
      if (!isHeader(fields))
      {
        return at(lineNumber, "expected the header 'id,x,y,z', found '" + trim(line) + "'");
      }
      headerSeen = true;
      continue;
    }
    Anchor anchor;
    const std::string error = parseAnchor(fields, anchor);
    if (!error.empty())
    {
      return at(lineNumber, error);
    }
    const auto [previous, isNew] = lineOfId.emplace(anchor.id, lineNumber);
    if (!isNew)
    {
      return at(lineNumber,
        "duplicate anchor id " + std::to_string(anchor.id) + " (first on line " +
          std::to_string(previous->second) + ")");
    }
    parsed.push_back(anchor);
  }
  if (!headerSeen)
  {
    return path + ": empty file, expected the header 'id,x,y,z'";
  }
  anchors = std::move(parsed);
  return {};
}

std::string writeAnchorsCsv(const std::string& path, const std::vector<Anchor>& anchors)
{
  // Refuse what readAnchorsCsv would refuse, so that a written file always reads back.
  const std::string invalid = validateAnchors(anchors);
  if (!invalid.empty())
  {
    return "cannot write " + path + ": " + invalid;
  }
  std::ofstream out(path);
  if (!out)
  {
    return "cannot write " + path;
  }
  out << "id,x,y,z\n";
  for (const Anchor& anchor : anchors)
  {
    out << anchor.id << ',' << text::formatExact(anchor.position[0]) << ','
        << text::formatExact(anchor.position[1]) << ',' << text::formatExact(anchor.position[2])
        << '\n';
  }
  out.close();
  return out.fail() ? "error while writing " + path : std::string();
}
} // namespace crossvol
