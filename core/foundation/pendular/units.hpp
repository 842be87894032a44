#pragma once
// Quantities with unit suffixes: "20 kPa", "0.01 mm", "0.073 N/m", "30 deg".
// A bare number is in the parameter's declared unit (SI everywhere, except angles,
// which are declared in degrees because that is how every user states them).
#include <optional>
#include <string>
#include <vector>

namespace pendular {

struct UnitParse {
  std::optional<double> value;  // in the declared unit; empty on error
  std::string error;            // why the text was refused
};

// Parses `text` as a number in `unit` (a dimension symbol such as "Pa", "m",
// "N/m", "deg", "s", "kg/m^3", "N", "1"), accepting the suffixes of that dimension.
UnitParse parse_quantity(const std::string& text, const std::string& unit);

// The suffixes accepted for `unit`, for error messages and `pendular plugins`.
std::vector<std::string> accepted_suffixes(const std::string& unit);

}  // namespace pendular
