// The host-vs-target comparison: parsing the table text and the ULP tolerance.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "common/table_format.hpp"
#include "host/table_compare.hpp"

using auvlos::firmware::LineBuffer;
using auvlos::firmware::ParsedRow;
using auvlos::firmware::Tolerance;
using auvlos::firmware::ulpKey;
using auvlos::firmware::withinTolerance;

namespace {

std::uint64_t floatBits(float f) {
  std::uint32_t b = 0;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

bool floatsAgree(float a, float b, const Tolerance& tol) {
  return withinTolerance(ulpKey(floatBits(a), true), static_cast<double>(a),
                         ulpKey(floatBits(b), true), static_cast<double>(b), tol);
}

}  // namespace

TEST_CASE("a formatted row parses back to the same values", "[firmware]") {
  auvlos::MissionOutput<float> out;
  out.command.rudder_rad = -0.4F;
  out.command.rpm = 1300.0F;
  out.guidance.heading_rad = 3.1415925F;
  out.guidance.segment = 2;
  out.status = auvlos::Status::kFinished;
  char storage[auvlos::firmware::kTableLineCapacity];
  LineBuffer line(storage, sizeof storage);
  auvlos::firmware::formatRow(line, 7, out);
  std::string text = line.c_str();
  REQUIRE(text.back() == '\n');
  text.pop_back();
  ParsedRow row;
  REQUIRE(auvlos::firmware::parseRow(text, true, row));
  CHECK(row.index == 7);
  CHECK(row.segment == 2);
  CHECK(row.status == static_cast<unsigned>(auvlos::Status::kFinished));
  REQUIRE(row.values.size() == auvlos::firmware::kTableColumnCount);
  CHECK(row.values[0] == static_cast<double>(-0.4F));
  CHECK(row.values[2] == 1300.0);
  CHECK(row.values[3] == static_cast<double>(3.1415925F));
}

TEST_CASE("malformed row lines are rejected", "[firmware]") {
  ParsedRow row;
  CHECK_FALSE(auvlos::firmware::parseRow("row 0 0 0", true, row));
  CHECK_FALSE(auvlos::firmware::parseRow("row 0 0 0 3f80000", true, row));    // 7 digits
  CHECK_FALSE(auvlos::firmware::parseRow("row 0 0 0 3f80000g", true, row));   // not hex
  CHECK_FALSE(auvlos::firmware::parseRow("figure tick 12", true, row));
  CHECK(auvlos::firmware::parseRow("row 0 0 0 3ff0000000000000", false, row));
  CHECK(row.values.at(0) == 1.0);
}

TEST_CASE("neighbouring floats are one ulp apart across zero and powers of two", "[firmware]") {
  const float one = 1.0F;
  const float above = std::nextafter(one, 2.0F);
  const float below = std::nextafter(one, 0.0F);
  CHECK(ulpKey(floatBits(above), true) - ulpKey(floatBits(one), true) == 1);
  CHECK(ulpKey(floatBits(one), true) - ulpKey(floatBits(below), true) == 1);
  const float tiny = std::numeric_limits<float>::denorm_min();
  CHECK(ulpKey(floatBits(tiny), true) - ulpKey(floatBits(-tiny), true) == 2);
  CHECK(ulpKey(floatBits(0.0F), true) == ulpKey(floatBits(-0.0F), true));
}

TEST_CASE("the tolerance accepts its ulp count and nothing more at any magnitude", "[firmware]") {
  const Tolerance four{4};
  float x = 0.7F;
  for (int i = 0; i < 4; ++i) {
    x = std::nextafter(x, 1.0F);
  }
  CHECK(floatsAgree(0.7F, x, four));                                    // 4 ulp
  CHECK_FALSE(floatsAgree(0.7F, std::nextafter(x, 1.0F), four));        // 5 ulp
  CHECK_FALSE(floatsAgree(1300.0F, 1300.01F, four));                    // 7.7e-6 relative: 80 ulp
  // Near zero an ulp is tiny: no absolute floor lets 0 and 5e-6 pass as equal.
  CHECK_FALSE(floatsAgree(0.0F, 5e-6F, four));
  CHECK(floatsAgree(0.0F, -0.0F, Tolerance{0}));  // the two zeros share a key
  // Bit for bit (the M4 table's allowance): only the same float.
  const Tolerance none{0};
  CHECK(floatsAgree(0.7F, 0.7F, none));
  CHECK_FALSE(floatsAgree(0.7F, std::nextafter(0.7F, 1.0F), none));
  CHECK_FALSE(floatsAgree(-1e-30F, 1e-30F, none));
}

TEST_CASE("nan matches only nan", "[firmware]") {
  const Tolerance tol{4};
  const float nan = std::numeric_limits<float>::quiet_NaN();
  CHECK(floatsAgree(nan, nan, tol));
  CHECK_FALSE(floatsAgree(nan, 0.0F, tol));
  CHECK_FALSE(floatsAgree(1.0F, nan, tol));
  const float inf = std::numeric_limits<float>::infinity();
  CHECK(floatsAgree(inf, inf, tol));
  CHECK_FALSE(floatsAgree(inf, std::numeric_limits<float>::max(), tol));
}
