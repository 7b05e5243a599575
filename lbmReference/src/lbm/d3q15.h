// The D3Q15 velocity set of the paper (section 3.2, Figure 3): the rest
// velocity, the six axis velocities (orthogonal set, Fig 3a) and the eight
// body diagonals (+-1, +-1, +-1) (bidiagonal set, Fig 3b), in lattice units.
//
// Directions come in opposite pairs (i, i + 1) for odd i, so that
// opposite(i) is a constant table and the collision can work pair by pair:
//     0: rest
//     1, 2: +-x      3, 4: +-y      5, 6: +-z
//     7, 8: +-(1, 1, 1)    9, 10: +-(1, 1, -1)
//     11, 12: +-(1, -1, 1) 13, 14: +-(-1, 1, 1)
// Weights 2/9 (rest), 1/9 (axis), 1/72 (diagonal); speed of sound squared
// c_s^2 = 1/3, the value that makes the second-order equilibrium recover the
// equation of state p = c^2 rho / 3 of eq (18).
#pragma once

namespace fines::lbm::d3q15
{

//- Number of velocities
inline constexpr int q = 15;

//- Lattice velocities c_i
inline constexpr int c[q][3] = {
    {0, 0, 0},                                                                // rest
    {1, 0, 0},  {-1, 0, 0},   {0, 1, 0},  {0, -1, 0},  {0, 0, 1}, {0, 0, -1}, // axis
    {1, 1, 1},  {-1, -1, -1}, {1, 1, -1}, {-1, -1, 1},                        // diagonal
    {1, -1, 1}, {-1, 1, -1},  {-1, 1, 1}, {1, -1, -1},
};

//- Lattice weights w_i
inline constexpr double wRest = 2.0 / 9.0;
inline constexpr double wAxis = 1.0 / 9.0;
inline constexpr double wDiagonal = 1.0 / 72.0;
inline constexpr double w[q] = {wRest,     wAxis,     wAxis,     wAxis,     wAxis,
                                wAxis,     wAxis,     wDiagonal, wDiagonal, wDiagonal,
                                wDiagonal, wDiagonal, wDiagonal, wDiagonal, wDiagonal};

//- Speed of sound squared c_s^2 (lattice units)
inline constexpr double cs2 = 1.0 / 3.0;

//- Index of the velocity -c_i
inline constexpr int opposite[q] = {0, 2, 1, 4, 3, 6, 5, 8, 7, 10, 9, 12, 11, 14, 13};

} // namespace fines::lbm::d3q15
