#include "pendular/units.hpp"

#include <cmath>
#include <cstdlib>
#include <map>
#include <numbers>

namespace pendular {
namespace {

struct Suffix {
  const char* symbol;
  double factor;  // value in the dimension's base unit = number * factor
};

const std::map<std::string, std::vector<Suffix>>& unit_table() {
  static const std::map<std::string, std::vector<Suffix>> table = {
      {"Pa", {{"Pa", 1.0}, {"kPa", 1e3}, {"MPa", 1e6}, {"GPa", 1e9}}},
      {"m", {{"m", 1.0}, {"cm", 1e-2}, {"mm", 1e-3}, {"um", 1e-6}, {"µm", 1e-6}, {"nm", 1e-9}}},
      {"N/m", {{"N/m", 1.0}, {"mN/m", 1e-3}}},
      {"N", {{"N", 1.0}, {"mN", 1e-3}, {"uN", 1e-6}, {"µN", 1e-6}, {"nN", 1e-9}}},
      {"deg", {{"deg", 1.0}, {"rad", 180.0 / std::numbers::pi}}},
      {"s", {{"s", 1.0}, {"ms", 1e-3}, {"us", 1e-6}, {"µs", 1e-6}, {"ns", 1e-9}}},
      {"1/s", {{"1/s", 1.0}}},
      {"kg/m^3", {{"kg/m^3", 1.0}, {"kg/m3", 1.0}, {"g/cm^3", 1e3}, {"g/cm3", 1e3}}},
      {"1", {}},
  };
  return table;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

}  // namespace

std::vector<std::string> accepted_suffixes(const std::string& unit) {
  std::vector<std::string> out;
  auto it = unit_table().find(unit);
  if (it == unit_table().end()) return out;
  for (const auto& s : it->second) out.emplace_back(s.symbol);
  return out;
}

UnitParse parse_quantity(const std::string& raw, const std::string& unit) {
  const std::string text = trim(raw);
  if (text.empty()) return {std::nullopt, "it is empty"};
  const char* begin = text.c_str();
  // strtod reads C's hexadecimal forms (0x10, 0x1p4): no physical value is written so,
  // and 0x10 Pa read as 16 Pa would be a typo passed on.
  const size_t digits = text.find_first_not_of("+-");
  if (digits != std::string::npos && (text.compare(digits, 2, "0x") == 0 || text.compare(digits, 2, "0X") == 0))
    return {std::nullopt, "it is a hexadecimal number (write it in decimal)"};
  char* end = nullptr;
  const double number = std::strtod(begin, &end);
  if (end == begin) return {std::nullopt, "it is not a number"};
  if (!std::isfinite(number)) return {std::nullopt, "it is not a finite number"};
  const std::string suffix = trim(std::string(end));
  if (suffix.empty()) return {number, ""};
  auto it = unit_table().find(unit);
  if (it == unit_table().end()) return {std::nullopt, "unit '" + unit + "' is not known"};
  for (const auto& s : it->second) {
    if (suffix == s.symbol) {
      // Express the value in the declared unit (the first suffix of the table). The
      // finiteness is checked again after the conversion: 1e308 MPa is a finite number
      // whose value in Pa is not.
      const double value = number * s.factor / it->second.front().factor;
      if (!std::isfinite(value)) return {std::nullopt, "it is not a finite number in " + unit};
      return {value, ""};
    }
  }
  if (it->second.empty()) return {std::nullopt, "unit '" + suffix + "' is not allowed on a dimensionless value"};
  std::string list;
  for (const auto& s : it->second) list += (list.empty() ? "" : ", ") + std::string(s.symbol);
  return {std::nullopt, "unit '" + suffix + "' is not one of " + list};
}

}  // namespace pendular
