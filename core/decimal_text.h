#pragma once
// Numbers as text a person reads: a coordinate on a voxel grid printed to the grid's precision
// (`-7.52`, not `-7.5200000000000005`).
#include <string>

namespace morphplan {

/** Decimal places of a resolution as written: 0.08 -> 2, 0.1 -> 1, 0.125 -> 3, 1 -> 0 (at most 9). */
int resolutionDecimals(double resolution);

/** x rounded to the decimals of `resolution`, trailing zeros dropped ("-7.52", "2.6", "0"), when
 *  that moves x by under a thousandth of a voxel: a value on the grid loses only floating-point
 *  noise. A value off the grid (a bound given by hand at a finer step) keeps its shortest exact
 *  decimal (shortestDecimal). */
std::string decimalAtResolution(double x, double resolution);

}  // namespace morphplan
