// The BGK collision of eq (15) with the second-order equilibrium and Guo's
// body force, for one cell, in lattice units. These inline functions are the
// whole arithmetic of the fluid: the bulk sweep (sweep.h), the marked-cell
// policies (markedCells.h) and the initialisation all call them, so a policy
// that applies plain BGK gives the bulk's bits.
//
// References:
//     the project paper, section 3.2, eqs (15)-(17), (19);
//     Guo, Z., Zheng, C., Shi, B., 2002. Discrete lattice effects on the
//     forcing term in the lattice Boltzmann method. Phys. Rev. E 65, 046308
//     (their eqs (4), (19), (20): the forcing term below and the half-force
//     velocity shift).
//
// With omega = 1/tau and F the body force density, one update is
//     f_i* = f_i - omega (f_i - f_i^eq(rho, u)) + S_i                    (15)
//     f_i^eq = w_i rho (1 + 3 c_i.u + 9/2 (c_i.u)^2 - 3/2 u.u)
//     S_i = (1 - omega/2) w_i (3 (c_i - u) + 9 (c_i.u) c_i) . F           (Guo)
//     rho = sum_i f_i                                                     (16)
//     rho u = sum_i f_i c_i + F/2                                         (17) + Guo
// It conserves mass exactly (sum_i S_i = 0) and adds F to the momentum.
//
// The two-relaxation-time collision (TRT) relaxes the symmetric and the
// antisymmetric part of each opposite pair (i, -i) at their own rates:
//     f_i^+- = (f_i +- f_{-i})/2, the same for f_i^eq and S_i,
//     f_i* = f_i - omega+ (f_i^+ - f_i^eq+) - omega- (f_i^- - f_i^eq-)
//            + (1 - omega+/2) S_i^+ + (1 - omega-/2) S_i^-
// with omega+ = 1/tau+ = 1/tau (the viscosity, eq (19)) and omega- = 1/tau-
// from the magic parameter Lambda = (tau+ - 1/2)(tau- - 1/2). Lambda = 3/16
// puts a halfway bounce-back wall exactly in the middle of its link for every
// tau (plane Poiseuille flow exact); omega- = omega+ is BGK. Guo's term splits
// as S_i^+ = w_i (9 (c_i.u)(c_i.F) - 3 u.F), S_i^- = 3 w_i c_i.F.
//     Ginzburg, I., Verhaeghe, F., d'Humieres, D., 2008. Two-relaxation-time
//     lattice Boltzmann scheme: about parametrization, velocity, pressure and
//     mixed boundary conditions. Commun. Comput. Phys. 3, 427-478;
//     Ginzburg, I., d'Humieres, D., Kuzmin, A., 2010. Optimal stability of
//     advection-diffusion lattice Boltzmann models with two relaxation times
//     for positive/negative equilibrium. J. Stat. Phys. 139, 1090-1143.
// The collision is a compile-time choice of the sweep (Bgk or Trt), like the
// force: BGK's code and bits are those of eq (15) above.
//
// Floating point: every fused multiply-add is written out (fmadd) and the
// library is built with -ffp-contract=off (a public flag of finesLbm), so the
// vectorised bulk loop, the scalar edge cells and a policy give the same bits.
#pragma once

#include "lbm/d3q15.h"

#include <type_traits>

// The per-cell kernel is inlined into every sweep, its vectorised bulk loop
// included: left to its heuristics, GCC 12 keeps an out-of-line copy of the
// forced collision, and the bulk loop of every forced or marked-cell sweep
// then calls it once per cell instead of vectorising it (four times slower)
#define FINES_LBM_KERNEL inline __attribute__((always_inline))

namespace fines::lbm
{

//- a*b + c, one rounding where the target has FMA
FINES_LBM_KERNEL double fmadd(double a, double b, double c)
{
#ifdef __FMA__
    return __builtin_fma(a, b, c);
#else
    return a * b + c;
#endif
}

// ---- Body force, chosen at compile time -------------------------------------

//- No body force
struct NoForce
{
};

//- A uniform force density F (lattice units): a pressure gradient G = -dp/dx
//  drives the same flow as F = G
struct UniformForceDensity
{
    double F[3] = {0.0, 0.0, 0.0};
};

//- A uniform acceleration g (lattice units): force density F = rho g
struct UniformAcceleration
{
    double g[3] = {0.0, 0.0, 0.0};
};

template<class Force>
inline constexpr bool hasForce = !std::is_same_v<Force, NoForce>;

//- The force density F acting on a cell of density rho
template<class Force>
FINES_LBM_KERNEL void forceDensity(const Force& force, double rho, double (&F)[3])
{
    if constexpr (std::is_same_v<Force, UniformForceDensity>)
    {
        F[0] = force.F[0];
        F[1] = force.F[1];
        F[2] = force.F[2];
    }
    else if constexpr (std::is_same_v<Force, UniformAcceleration>)
    {
        F[0] = rho * force.g[0];
        F[1] = rho * force.g[1];
        F[2] = rho * force.g[2];
    }
    else
    {
        static_assert(std::is_same_v<Force, NoForce>, "unknown force type");
        F[0] = F[1] = F[2] = 0.0;
    }
}

// ---- Collision operator, chosen at compile time ------------------------------

//- BGK, eq (15): one rate omega = 1/tau
struct Bgk
{
};

//- Two relaxation times: omega+ = omega (viscosity) and omega-
struct Trt
{
};

//- The collision as a run-time setting (FluidLattice::setCollision), turned
//  into Bgk or Trt once per sweep
enum class CollisionKind
{
    bgk,
    trt
};

//- The rates of a collision: omega = 1/tau (BGK's rate, TRT's omega+) and
//  TRT's antisymmetric rate omegaMinus (not used by BGK)
struct RelaxationRates
{
    double omega = 1.0;
    double omegaMinus = 1.0;
};

//- Ginzburg's magic parameter of the TRT rates that gives exact bounce-back
//  walls for plane Poiseuille flow
inline constexpr double trtMagicDefault = 3.0 / 16.0;

//- TRT's omega- = 1/tau- with tau- = 1/2 + Lambda/(tau+ - 1/2)
inline double trtOmegaMinus(double tauPlus, double magic)
{
    return 1.0 / (0.5 + magic / (tauPlus - 0.5));
}

// ---- Macroscopic quantities -------------------------------------------------

//- Eqs (16), (17) with Guo's half-force shift: density rho = sum_i f_i and
//  momentum j = rho u = sum_i f_i c_i + F/2 of the populations f, and the force
//  density F at the cell
template<class Force>
FINES_LBM_KERNEL void moments(const double (&f)[d3q15::q], const Force& force, double& rho,
                              double (&j)[3], double (&F)[3])
{
    // Sums and differences of the opposite pairs
    const double s1 = f[1] + f[2], s3 = f[3] + f[4], s5 = f[5] + f[6];
    const double s7 = f[7] + f[8], s9 = f[9] + f[10], s11 = f[11] + f[12];
    const double s13 = f[13] + f[14];
    const double d1 = f[1] - f[2], d3 = f[3] - f[4], d5 = f[5] - f[6];
    const double d7 = f[7] - f[8];    // (1, 1, 1)
    const double d9 = f[9] - f[10];   // (1, 1, -1)
    const double d11 = f[11] - f[12]; // (1, -1, 1)
    const double d13 = f[13] - f[14]; // (-1, 1, 1)

    rho = f[0] + ((s1 + s3) + s5) + ((s7 + s9) + (s11 + s13));
    const double a = d7 + d9, b = d11 - d13;
    j[0] = d1 + (a + b);
    j[1] = d3 + (a - b);
    j[2] = d5 + ((d7 - d9) + (d11 + d13));

    forceDensity(force, rho, F);
    if constexpr (hasForce<Force>)
        for (int k = 0; k < 3; ++k) j[k] = fmadd(0.5, F[k], j[k]);
}

//- Density rho and velocity u = j/rho (eqs (16), (17) with Guo's shift), and
//  the force density F at the cell
template<class Force>
FINES_LBM_KERNEL void macroscopic(const double (&f)[d3q15::q], const Force& force, double& rho,
                                  double (&u)[3], double (&F)[3])
{
    double j[3];
    moments(f, force, rho, j, F);
    const double invRho = 1.0 / rho;
    for (int k = 0; k < 3; ++k) u[k] = j[k] * invRho;
}

// ---- Equilibrium and collision ----------------------------------------------

//- The second-order equilibrium f_i^eq(rho, u)
FINES_LBM_KERNEL void equilibrium(double rho, const double (&u)[3], double (&feq)[d3q15::q])
{
    using namespace d3q15;
    const double usq = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    // Unrolled, so that a loop over cells that calls it can vectorise
#pragma GCC unroll 15
    for (int i = 0; i < q; ++i)
    {
        const double cu = c[i][0] * u[0] + c[i][1] * u[1] + c[i][2] * u[2];
        feq[i] = w[i] * rho * (1.0 + 3.0 * cu + 4.5 * cu * cu - 1.5 * usq);
    }
}

namespace detail
{

//- The parts of Guo's term that do not depend on the pair's populations:
//  cF[i] = c_i.F for the first direction i of each pair (odd i), and the
//  symmetric part's -3 (tau - 1/2) j.F added to Q (collidePair)
FINES_LBM_KERNEL void guoPairTerms(const double (&F)[3], const double (&j)[3], double tauHalf,
                                   double (&cF)[d3q15::q], double& Q)
{
    const double Fx = F[0], Fy = F[1], Fz = F[2];
    cF[1] = Fx;
    cF[3] = Fy;
    cF[5] = Fz;
    cF[7] = (Fx + Fy) + Fz;
    cF[9] = (Fx + Fy) - Fz;
    cF[11] = (Fx - Fy) + Fz;
    cF[13] = Fz - (Fx - Fy);
    Q = fmadd(-3.0 * tauHalf, fmadd(j[0], Fx, fmadd(j[1], Fy, j[2] * Fz)), Q);
}

//- One opposite pair (i, j = opposite(i)) of eq (15) with Guo's term. In
//  terms of the momentum j (cj = c_i.j) the equilibrium is
//      f_i^eq = w (rho + 3 cj + (9/2 cj^2 - 3/2 j.j)/rho)
//  so that only the symmetric part needs 1/rho:
//      X    = 9/2 cj^2 + Q                       (Q = -3/2 j.j, per cell)
//      sym  = A X + C                            (A = omega w/rho, C = omega w rho)
//      f_i* = (1 - omega) f_i + sym + 3 omega w cj
//      f_j* = (1 - omega) f_j + sym - 3 omega w cj
//  Guo's term adds k w (9 cj cF - 3 j.F)/rho to sym and 3 k w cF to the
//  antisymmetric part (k = 1 - omega/2, cF = c_i.F): X gets a cj with
//  a = 9 (tau - 1/2) cF, Q gets -3 (tau - 1/2) j.F, and b = 3 k w cF is added.
//  a and b do not depend on the cell for a uniform force density.
template<bool withForce>
FINES_LBM_KERNEL void collidePair(double fi, double fj, double cj, double Q, double A, double C,
                                  double o3w, double cm, double a, double b, double& outI,
                                  double& outJ)
{
    double X = fmadd(4.5 * cj, cj, Q);
    if constexpr (withForce) X = fmadd(a, cj, X);
    const double sym = fmadd(A, X, C);
    const double ti = fmadd(cm, fi, sym);
    const double tj = fmadd(cm, fj, sym);
    if constexpr (withForce)
    {
        const double anti = fmadd(o3w, cj, b);
        outI = ti + anti;
        outJ = tj - anti;
    }
    else
    {
        outI = fmadd(o3w, cj, ti);
        outJ = fmadd(-o3w, cj, tj);
    }
}

} // namespace detail

//- Eq (15) with Guo's forcing: the post-collision populations out of the
//  pre-collision f, given their density rho, momentum j = rho u (moments())
//  and the force density F at the cell; omega = 1/tau. out may be f.
template<bool withForce>
FINES_LBM_KERNEL void collideBgk(const double (&f)[d3q15::q], double rho, const double (&j)[3],
                                 const double (&F)[3], double omega, double (&out)[d3q15::q])
{
    using namespace d3q15;
    const double jx = j[0], jy = j[1], jz = j[2];
    const double invRho = 1.0 / rho;
    const double cm = 1.0 - omega;
    const double ow0 = omega * wRest, ow1 = omega * wAxis, ow2 = omega * wDiagonal;
    const double o3w1 = 3.0 * ow1, o3w2 = 3.0 * ow2;
    const double A0 = ow0 * invRho, A1 = ow1 * invRho, A2 = ow2 * invRho;
    const double C0 = ow0 * rho, C1 = ow1 * rho, C2 = ow2 * rho;
    double Q = -1.5 * fmadd(jx, jx, fmadd(jy, jy, jz * jz));

    // Guo's term, per direction: a = 9 (tau - 1/2) c.F, b = 3 k w c.F
    double cF[q] = {};
    const double tauHalf = 1.0 / omega - 0.5, k = 1.0 - 0.5 * omega;
    if constexpr (withForce) detail::guoPairTerms(F, j, tauHalf, cF, Q);
    const double a9 = 9.0 * tauHalf, b1 = 3.0 * k * wAxis, b2 = 3.0 * k * wDiagonal;

    double o[q];
    o[0] = fmadd(cm, f[0], fmadd(A0, Q, C0));
    detail::collidePair<withForce>(f[1], f[2], jx, Q, A1, C1, o3w1, cm, a9 * cF[1], b1 * cF[1],
                                   o[1], o[2]);
    detail::collidePair<withForce>(f[3], f[4], jy, Q, A1, C1, o3w1, cm, a9 * cF[3], b1 * cF[3],
                                   o[3], o[4]);
    detail::collidePair<withForce>(f[5], f[6], jz, Q, A1, C1, o3w1, cm, a9 * cF[5], b1 * cF[5],
                                   o[5], o[6]);
    const double jxy = jx + jy, jxmy = jx - jy;
    detail::collidePair<withForce>(f[7], f[8], jxy + jz, Q, A2, C2, o3w2, cm, a9 * cF[7],
                                   b2 * cF[7], o[7], o[8]);
    detail::collidePair<withForce>(f[9], f[10], jxy - jz, Q, A2, C2, o3w2, cm, a9 * cF[9],
                                   b2 * cF[9], o[9], o[10]);
    detail::collidePair<withForce>(f[11], f[12], jxmy + jz, Q, A2, C2, o3w2, cm, a9 * cF[11],
                                   b2 * cF[11], o[11], o[12]);
    detail::collidePair<withForce>(f[13], f[14], jz - jxmy, Q, A2, C2, o3w2, cm, a9 * cF[13],
                                   b2 * cF[13], o[13], o[14]);
    for (int i = 0; i < q; ++i) out[i] = o[i];
}

namespace detail
{

//- One opposite pair of the TRT update with Guo's term, in the terms of
//  collidePair: with p = f_i + f_j and m = f_i - f_j,
//      sym  = hp p + A X + C                     (hp = (1 - omega+)/2)
//      anti = hm m + 3 omega- w cj + b           (hm = (1 - omega-)/2,
//                                                 b = 3 (1 - omega-/2) w cF)
//      f_i* = sym + anti,  f_j* = sym - anti
template<bool withForce>
FINES_LBM_KERNEL void collidePairTrt(double fi, double fj, double cj, double Q, double A, double C,
                                     double o3w, double hp, double hm, double a, double b,
                                     double& outI, double& outJ)
{
    double X = fmadd(4.5 * cj, cj, Q);
    if constexpr (withForce) X = fmadd(a, cj, X);
    const double sym = fmadd(hp, fi + fj, fmadd(A, X, C));
    double anti = fmadd(hm, fi - fj, o3w * cj);
    if constexpr (withForce) anti += b;
    outI = sym + anti;
    outJ = sym - anti;
}

} // namespace detail

//- The TRT update with Guo's forcing split by parity (see the top of this
//  file): omega = omega+ = 1/tau, omegaMinus = omega-. out may be f.
template<bool withForce>
FINES_LBM_KERNEL void collideTrt(const double (&f)[d3q15::q], double rho, const double (&j)[3],
                                 const double (&F)[3], double omega, double omegaMinus,
                                 double (&out)[d3q15::q])
{
    using namespace d3q15;
    const double jx = j[0], jy = j[1], jz = j[2];
    const double invRho = 1.0 / rho;
    const double hp = 0.5 * (1.0 - omega), hm = 0.5 * (1.0 - omegaMinus);
    const double ow0 = omega * wRest, ow1 = omega * wAxis, ow2 = omega * wDiagonal;
    const double o3w1 = 3.0 * omegaMinus * wAxis, o3w2 = 3.0 * omegaMinus * wDiagonal;
    const double A0 = ow0 * invRho, A1 = ow1 * invRho, A2 = ow2 * invRho;
    const double C0 = ow0 * rho, C1 = ow1 * rho, C2 = ow2 * rho;
    double Q = -1.5 * fmadd(jx, jx, fmadd(jy, jy, jz * jz));

    // Guo's term: the symmetric part through a and Q (tau+ - 1/2), the
    // antisymmetric one b = 3 (1 - omega-/2) w c.F
    double cF[q] = {};
    const double tauHalf = 1.0 / omega - 0.5, kMinus = 1.0 - 0.5 * omegaMinus;
    if constexpr (withForce) detail::guoPairTerms(F, j, tauHalf, cF, Q);
    const double a9 = 9.0 * tauHalf, b1 = 3.0 * kMinus * wAxis, b2 = 3.0 * kMinus * wDiagonal;

    double o[q];
    o[0] = fmadd(1.0 - omega, f[0], fmadd(A0, Q, C0));
    detail::collidePairTrt<withForce>(f[1], f[2], jx, Q, A1, C1, o3w1, hp, hm, a9 * cF[1],
                                      b1 * cF[1], o[1], o[2]);
    detail::collidePairTrt<withForce>(f[3], f[4], jy, Q, A1, C1, o3w1, hp, hm, a9 * cF[3],
                                      b1 * cF[3], o[3], o[4]);
    detail::collidePairTrt<withForce>(f[5], f[6], jz, Q, A1, C1, o3w1, hp, hm, a9 * cF[5],
                                      b1 * cF[5], o[5], o[6]);
    const double jxy = jx + jy, jxmy = jx - jy;
    detail::collidePairTrt<withForce>(f[7], f[8], jxy + jz, Q, A2, C2, o3w2, hp, hm, a9 * cF[7],
                                      b2 * cF[7], o[7], o[8]);
    detail::collidePairTrt<withForce>(f[9], f[10], jxy - jz, Q, A2, C2, o3w2, hp, hm, a9 * cF[9],
                                      b2 * cF[9], o[9], o[10]);
    detail::collidePairTrt<withForce>(f[11], f[12], jxmy + jz, Q, A2, C2, o3w2, hp, hm, a9 * cF[11],
                                      b2 * cF[11], o[11], o[12]);
    detail::collidePairTrt<withForce>(f[13], f[14], jz - jxmy, Q, A2, C2, o3w2, hp, hm, a9 * cF[13],
                                      b2 * cF[13], o[13], o[14]);
    for (int i = 0; i < q; ++i) out[i] = o[i];
}

//- The collision of a cell given its moments: BGK or TRT
template<class Collision, bool withForce>
FINES_LBM_KERNEL void collide(const double (&f)[d3q15::q], double rho, const double (&j)[3],
                              const double (&F)[3], const RelaxationRates& rates,
                              double (&out)[d3q15::q])
{
    if constexpr (std::is_same_v<Collision, Trt>)
        collideTrt<withForce>(f, rho, j, F, rates.omega, rates.omegaMinus, out);
    else
    {
        static_assert(std::is_same_v<Collision, Bgk>, "unknown collision");
        collideBgk<withForce>(f, rho, j, F, rates.omega, out);
    }
}

//- One complete update of a cell: moments() then the collision
template<class Collision, class Force>
FINES_LBM_KERNEL void collideCell(const double (&f)[d3q15::q], const RelaxationRates& rates,
                                  const Force& force, double (&out)[d3q15::q])
{
    double rho, j[3], F[3];
    moments(f, force, rho, j, F);
    collide<Collision, hasForce<Force>>(f, rho, j, F, rates, out);
}

//- One complete BGK update of a cell: moments() then collideBgk()
template<class Force>
FINES_LBM_KERNEL void collideCell(const double (&f)[d3q15::q], double omega, const Force& force,
                                  double (&out)[d3q15::q])
{
    collideCell<Bgk>(f, RelaxationRates{omega, omega}, force, out);
}

} // namespace fines::lbm
