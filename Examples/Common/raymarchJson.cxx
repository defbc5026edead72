#include "raymarchJson.h"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

std::string JsonString(const std::string& text)
{
  std::string out = "\"";
  for (const char c : text)
  {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\')
    {
      out += '\\';
      out += c;
    }
    else if (c == '\n')
    {
      out += "\\n";
    }
    else if (byte < 0x20)
    {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\u%04x", static_cast<unsigned int>(byte));
      out += escaped;
    }
    else
    {
      out += c;
    }
  }
  return out + "\"";
}

std::string JsonNumber(double value, int significantDigits)
{
  if (std::isnan(value))
  {
    return "null";
  }
  if (std::isinf(value))
  {
    return value > 0 ? "1e999" : "-1e999";
  }
  std::ostringstream os;
  os << std::setprecision(significantDigits) << value;
  return os.str();
}
