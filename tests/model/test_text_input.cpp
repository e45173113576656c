// The number parsing shared by the readers (libs/model/src/text_input.hpp).
#include <doctest/doctest.h>

#include <cmath>

#include "../../libs/model/src/text_input.hpp"

using namespace rub::detail;

TEST_CASE("NASTRAN reals: exponent-less, D exponents, plain forms") {
  CHECK(parse_nastran_real("3.+5").value() == 3e5);
  CHECK(parse_nastran_real("1.-2").value() == 1e-2);
  CHECK(parse_nastran_real("-4.5-3").value() == -4.5e-3);
  CHECK(parse_nastran_real("+.5+1").value() == 5.0);
  CHECK(parse_nastran_real("1.0D+3").value() == 1e3);
  CHECK(parse_nastran_real("1.0d3").value() == 1e3);
  CHECK(parse_nastran_real("2.5E-01").value() == 0.25);
  CHECK(parse_nastran_real("1.0-100").value() == 1e-100);  // Fortran's 3-digit exponent
  CHECK(parse_nastran_real(" 7 ").value() == 7.0);
  CHECK(parse_nastran_real("5.").value() == 5.0);
  CHECK(parse_nastran_real("-1.25+5").value() == -125000.0);
  for (const char* bad : {"", "1.0E", "1.0+", "1.0 +3", "1.0E+3x", "E+3", ".", "-", "1..0",
                          "1.0D+3.0", "nan", "inf", "1.0+-3", "0x10"})
    CHECK_MESSAGE(!parse_nastran_real(bad), bad);
  CHECK_FALSE(parse_nastran_real("1.0+999"));  // out of range
}

TEST_CASE("plain reals and integers are parsed whole or not at all") {
  CHECK(parse_real("1e3").value() == 1000.0);
  CHECK(parse_real("+2.5").value() == 2.5);
  CHECK(std::isnan(parse_real("nan").value()));  // the readers reject it with a message
  CHECK_FALSE(parse_real("1.0 "));
  CHECK_FALSE(parse_real("1,0"));
  CHECK_FALSE(parse_real("+-1"));
  CHECK_FALSE(parse_real("1e400"));
  CHECK(parse_integer("-12").value() == -12);
  CHECK(parse_integer("+7").value() == 7);
  CHECK_FALSE(parse_integer("1.0"));
  CHECK_FALSE(parse_integer("99999999999999999999"));
  CHECK_FALSE(parse_integer(""));
}
