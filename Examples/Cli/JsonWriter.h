// SPDX-License-Identifier: AGPL-3.0-or-later
// A JSON object built member by member and printed with indentation: enough for the CLI's
// reports (numbers, strings, booleans, number lists, nested objects), with proper escaping.
#pragma once

#include <string>
#include <type_traits>
#include <vector>

namespace crossvol::cli
{
/// `text` as a JSON string literal (quotes, backslashes and control characters escaped).
std::string jsonQuoted(const std::string& text);
/// A number as JSON: shortest round-trip digits; null for NaN and infinities, which JSON lacks.
std::string jsonNumber(double value);

class JsonObject
{
public:
  /// Members keep the order they were added in; adding a key twice replaces its value.
  JsonObject& add(const std::string& key, double value) { return this->addText(key, jsonNumber(value)); }
  JsonObject& add(const std::string& key, bool value) { return this->addText(key, value ? "true" : "false"); }
  JsonObject& add(const std::string& key, const std::string& value) { return this->addText(key, jsonQuoted(value)); }
  JsonObject& add(const std::string& key, const char* value) { return this->add(key, std::string(value)); }
  JsonObject& add(const std::string& key, const std::vector<double>& values);
  JsonObject& add(const std::string& key, const JsonObject& value);
  template <typename Integer,
    std::enable_if_t<std::is_integral_v<Integer> && !std::is_same_v<Integer, bool>, int> = 0>
  JsonObject& add(const std::string& key, Integer value)
  {
    return this->addText(key, std::to_string(value));
  }

  bool empty() const { return this->Members.empty(); }
  /// The object as indented JSON text; `indent` is the depth of the object itself.
  std::string text(int indent = 0) const;

private:
  struct Member
  {
    std::string key;
    std::string scalar;           ///< the value's JSON text, unless it is an object
    std::vector<Member> children; ///< the members of an object value
    bool isObject = false;
  };
  JsonObject& addText(const std::string& key, const std::string& text);
  Member& slot(const std::string& key);
  static std::string text(const std::vector<Member>& members, int indent);

  std::vector<Member> Members;
};
} // namespace crossvol::cli
