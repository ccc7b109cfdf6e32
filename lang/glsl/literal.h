// GLSL text for constants. Floats are written as the shortest decimal that reads back to the same float
// (always with a '.' or an exponent, so ESSL sees a float literal); values GLSL has no literal for (±inf,
// NaN) are written through their bits, `uintBitsToFloat(0x7F800000u)`, which every target accepts.
// Negative values start with '-': callers parenthesize them as operands.
#pragma once

#include "lang/constant.h"

#include <cstdint>
#include <string>

namespace lobe::glsl {

std::string float_literal(float x);
std::string int_literal(int32_t x);           // INT_MIN as (-2147483647 - 1): 2147483648 is no int literal
std::string constant_text(const Constant& c); // bool, int, float or vecN

} // namespace lobe::glsl
