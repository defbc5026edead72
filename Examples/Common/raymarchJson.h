/**
 * @file raymarchJson.h
 * @brief JSON values as text, for the programs that write JSON (raymarch-compare's figures,
 * raymarch-benchmark's results.json).
 *
 * Numbers that are not finite have no JSON literal; the rule here:
 * - NaN (nothing measured, no threshold given) is written `null`;
 * - +-infinity (the PSNR of two identical images) is written `1e999` / `-1e999`: valid JSON
 *   (RFC 8259's number grammar), larger than any double, so parsers read it as +-infinity
 *   (Python's json, JavaScript's JSON.parse) or as the largest double (jq). The parity
 *   report (Testing/generate-parity-report.sh) prints it as "inf".
 *
 * Part of the static library raymarch_examples_common.
 */
#ifndef raymarchJson_h
#define raymarchJson_h

#include <string>

/// @p text as a JSON string, quotes included: '"' and '\' escaped, a line feed as \n, the
/// other control characters as \u00XX; other bytes as they are (UTF-8 passes through).
std::string JsonString(const std::string& text);

/// @p value as a JSON number with at most @p significantDigits digits (as an ostream with
/// that precision writes it), `null` for NaN, `1e999` / `-1e999` for +-infinity.
std::string JsonNumber(double value, int significantDigits);

/// `true` or `false`.
inline const char* JsonBool(bool value)
{
  return value ? "true" : "false";
}

#endif
