// SPDX-License-Identifier: AGPL-3.0-or-later
// Locale-independent number parsing and formatting for the text readers and writers (OFF, CSV).
// std::from_chars / std::to_chars ignore the C locale, which a GUI (ParaView) may have set to
// one with a decimal comma.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

namespace crossvol::text
{
/// True when the whole token is a non-negative integer that fits in 31 bits.
inline bool parseIndex(std::string_view token, long& value)
{
  const char* end = token.data() + token.size();
  const auto [last, status] = std::from_chars(token.data(), end, value);
  return status == std::errc() && last == end && value >= 0 &&
         value <= std::numeric_limits<std::int32_t>::max();
}

/// True when the whole token is a finite floating-point number.
inline bool parseFiniteDouble(std::string_view token, double& value)
{
  const char* end = token.data() + token.size();
  const auto [last, status] = std::from_chars(token.data(), end, value);
  return status == std::errc() && last == end && std::isfinite(value);
}

/// %.17g: enough digits for any double to read back exactly.
inline std::string formatExact(double value)
{
  char buffer[32];
  const auto result =
    std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::general, 17);
  return std::string(buffer, result.ptr);
}
} // namespace crossvol::text
