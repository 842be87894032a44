#include <gtest/gtest.h>

#include "pendular/units.hpp"

using pendular::parse_quantity;

TEST(Units, SuffixesConvertToTheDeclaredUnit) {
  EXPECT_DOUBLE_EQ(*parse_quantity("20 kPa", "Pa").value, 20e3);
  EXPECT_DOUBLE_EQ(*parse_quantity("20kPa", "Pa").value, 20e3);
  EXPECT_DOUBLE_EQ(*parse_quantity("0.01 mm", "m").value, 1e-5);
  EXPECT_DOUBLE_EQ(*parse_quantity("10 um", "m").value, 1e-5);
  EXPECT_DOUBLE_EQ(*parse_quantity("0.073 N/m", "N/m").value, 0.073);
  EXPECT_DOUBLE_EQ(*parse_quantity("73 mN/m", "N/m").value, 0.073);
  EXPECT_DOUBLE_EQ(*parse_quantity("30 deg", "deg").value, 30.0);
  EXPECT_NEAR(*parse_quantity("1 rad", "deg").value, 57.29577951308232, 1e-12);
  EXPECT_DOUBLE_EQ(*parse_quantity("70 GPa", "Pa").value, 70e9);
  EXPECT_DOUBLE_EQ(*parse_quantity("2500 kg/m^3", "kg/m^3").value, 2500.0);
}

TEST(Units, BareNumbersAreInTheDeclaredUnit) {
  EXPECT_DOUBLE_EQ(*parse_quantity("1e-5", "m").value, 1e-5);
  EXPECT_DOUBLE_EQ(*parse_quantity(" 42 ", "1").value, 42.0);
}

TEST(Units, RefusesWhatIsNotAQuantityOfThatDimension) {
  auto bad = parse_quantity("20 kPaa", "Pa");
  EXPECT_FALSE(bad.value);
  EXPECT_NE(bad.error.find("kPaa"), std::string::npos);
  EXPECT_NE(bad.error.find("kPa"), std::string::npos);  // lists what is allowed
  EXPECT_FALSE(parse_quantity("0.01 mm", "Pa").value);  // wrong dimension
  EXPECT_FALSE(parse_quantity("abc", "Pa").value);
  EXPECT_FALSE(parse_quantity("", "Pa").value);
  EXPECT_FALSE(parse_quantity("nan", "Pa").value);
  EXPECT_FALSE(parse_quantity("3 m", "1").value);
  // C's hexadecimal forms are no physical value (0x10 Pa was read as 16 Pa).
  for (const char* hex : {"0x10", "0x1p4 kPa", "-0X10", "+0x1"}) {
    const auto h = parse_quantity(hex, "Pa");
    EXPECT_FALSE(h.value) << hex;
    EXPECT_NE(h.error.find("hexadecimal"), std::string::npos) << hex;
  }
  EXPECT_DOUBLE_EQ(*parse_quantity("020", "Pa").value, 20.0);  // decimal, not octal
}

// 1e308 MPa is a finite text whose value in Pa overflows: it must be refused, not
// turned into an infinite suction (issue 12).
TEST(Units, RefusesAValueThatOverflowsInTheDeclaredUnit) {
  const auto p = parse_quantity("1e308 MPa", "Pa");
  EXPECT_FALSE(p.value);
  EXPECT_NE(p.error.find("finite"), std::string::npos) << p.error;
  EXPECT_FALSE(parse_quantity("1e300GPa", "Pa").value);
  EXPECT_FALSE(parse_quantity("-1e308 GPa", "Pa").value);
  EXPECT_DOUBLE_EQ(*parse_quantity("1e308 cm", "m").value, 1e306);  // finite: ranges refuse it
}
