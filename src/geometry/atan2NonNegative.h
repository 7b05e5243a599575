// atan2 for non-negative arguments, branch-free (a loop of them vectorizes),
// for the edge terms of the sphere-box overlap (sphereCellOverlap.cpp): libm's
// atan2 took three quarters of the time per cut cell.
#pragma once

namespace fines::geometry::detail
{

//- atan2(y, x) for y, x >= 0 (atan2(0, 0) = 0), branch-free so that a loop of
//  them vectorizes. The ratio min/max is reduced to |u| <= tan(pi/8) by
//  atan(t) = pi/4 + atan((t - 1)/(t + 1)); there atan(u) = u + u^3 p(u^2), p
//  of degree 10 interpolating (atan(u) - u)/u^3 at Chebyshev nodes of
//  [0, tan(pi/8)^2] (fitted in 60-digit arithmetic for this project; its own
//  error below 2e-18). Error against long double atan2l below 2.3e-16 (one
//  ulp of pi/2; libm: 1.1e-16), checked in tests/geometry.
inline double atan2NonNegative(double y, double x)
{
    constexpr double tanPi8 = 0.41421356237309504880;
    constexpr double quarterPi = 0.78539816339744830962;
    constexpr double halfPi = 1.57079632679489661923;
    constexpr double c[11] = {
        -0.3333333333333333016,   0.19999999999995520678,   -0.14285714284666542922,
        0.11111111015256361727,   -0.090909045781239018905, 0.076921831908260865637,
        -0.066645114473819480001, 0.058581489128022098816,  -0.050854497379402598613,
        0.039231658295587191303,  -0.019176887119062258989};
    const bool swap = y > x;
    const double small = swap ? x : y;
    const double large = swap ? y : x;
    const bool reduce = small > tanPi8 * large;
    const double num = reduce ? small - large : small;
    const double den = reduce ? small + large : large;
    const double u = num / (den > 0.0 ? den : 1.0);
    const double s = u * u;
    double p = c[10];
    for (int i = 9; i >= 0; --i) p = p * s + c[i];
    double a = u + (u * s) * p;
    a = reduce ? a + quarterPi : a;
    return swap ? halfPi - a : a;
}

} // namespace fines::geometry::detail
