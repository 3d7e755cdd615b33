// SPDX-License-Identifier: AGPL-3.0-or-later
#include "JsonWriter.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace crossvol::cli
{
std::string jsonQuoted(const std::string& text)
{
  std::string quoted = "\"";
  for (const char c : text)
  {
    switch (c)
    {
      case '"': quoted += "\\\""; break;
      case '\\': quoted += "\\\\"; break;
      case '\n': quoted += "\\n"; break;
      case '\r': quoted += "\\r"; break;
      case '\t': quoted += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
        {
          char escaped[8];
          std::snprintf(escaped, sizeof(escaped), "\\u%04x", static_cast<unsigned>(c));
          quoted += escaped;
        }
        else
        {
          quoted += c; // UTF-8 bytes pass through: JSON text is UTF-8
        }
    }
  }
  return quoted + "\"";
}

std::string jsonNumber(double value)
{
  if (!std::isfinite(value))
  {
    return "null";
  }
  // The fewest digits that read back to the same double (17 always do).
  char text[32];
  for (int digits = 1; digits <= 17; ++digits)
  {
    std::snprintf(text, sizeof(text), "%.*g", digits, value);
    if (std::strtod(text, nullptr) == value)
    {
      break;
    }
  }
  return text;
}

JsonObject& JsonObject::add(const std::string& key, const std::vector<double>& values)
{
  std::string list = "[";
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    list += (i ? ", " : "") + jsonNumber(values[i]);
  }
  return this->addText(key, list + "]");
}

JsonObject& JsonObject::add(const std::string& key, const JsonObject& value)
{
  Member& member = this->slot(key);
  member.isObject = true;
  member.scalar.clear();
  member.children = value.Members;
  return *this;
}

JsonObject& JsonObject::addText(const std::string& key, const std::string& text)
{
  Member& member = this->slot(key);
  member.isObject = false;
  member.children.clear();
  member.scalar = text;
  return *this;
}

JsonObject::Member& JsonObject::slot(const std::string& key)
{
  for (Member& member : this->Members)
  {
    if (member.key == key)
    {
      return member;
    }
  }
  this->Members.push_back(Member{ key, {}, {}, false });
  return this->Members.back();
}

std::string JsonObject::text(int indent) const
{
  return text(this->Members, indent);
}

std::string JsonObject::text(const std::vector<Member>& members, int indent)
{
  if (members.empty())
  {
    return "{}";
  }
  const std::string inner(static_cast<std::size_t>(2 * (indent + 1)), ' ');
  std::string result = "{\n";
  for (std::size_t i = 0; i < members.size(); ++i)
  {
    const Member& member = members[i];
    result += inner + jsonQuoted(member.key) + ": " +
      (member.isObject ? text(member.children, indent + 1) : member.scalar) + (i + 1 < members.size() ? ",\n" : "\n");
  }
  return result + std::string(static_cast<std::size_t>(2 * indent), ' ') + "}";
}
} // namespace crossvol::cli
