#include "dem/implicitLubrication.h"

#include "colloid/lubrication.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fines::dem
{

namespace
{

//- Sum of a . b over the motions: velocities with impulses, or spins with
//  angular impulses [J]
double dot(const std::vector<Vector3>& av, const std::vector<Vector3>& aw,
           const std::vector<Vector3>& bv, const std::vector<Vector3>& bw)
{
    double s = 0.0;
    for (std::size_t p = 0; p < av.size(); ++p) s += av[p].dot(bv[p]) + aw[p].dot(bw[p]);
    return s;
}

//- The corrected law's damping of sphere 1 in a gap at its own motions: normal
//  and tangential translation [kg/s], spin about a tangent [N m s]
colloid::CorrectedLubricationCoefficients
correctedDamping(const colloid::CorrectedLubricationParameters& c, double a1, double a2, double h,
                 const Vector3& n)
{
    const Vector3 t = n.unitOrthogonal();
    const colloid::SphereMotion rest;
    const auto on1 = [&](const colloid::SphereMotion& m) {
        return std::isfinite(a2)
                   ? colloid::correctedLubricationSphereSphere(c, a1, a2, h, n, m, rest)
                   : colloid::correctedLubricationSphereWall(c, a1, h, n, m, Vector3::Zero());
    };
    colloid::CorrectedLubricationCoefficients d;
    d.normal = -on1({n, Vector3::Zero()}).force.dot(n);
    d.tangential = -on1({t, Vector3::Zero()}).force.dot(t);
    d.rotational = -on1({Vector3::Zero(), t}).torque.dot(t);
    return d;
}

} // namespace

double addGapLubrication(const LubricationLaw& law,
                         const colloid::CorrectedLubricationParameters& corrected,
                         const std::vector<double>& radius, const LubricatedGap& g,
                         const std::vector<Vector3>& velocity,
                         const std::vector<Vector3>& angularVelocity,
                         const WallVelocities& wallVelocity, std::vector<Vector3>& force,
                         std::vector<Vector3>& torque)
{
    const bool isCorrected = law.model == LubricationLaw::Model::corrected;
    const int i = g.i, j = g.j;
    if (j >= 0 && isCorrected)
    {
        const colloid::SphereMotion mi{velocity[i], angularVelocity[i]};
        const colloid::SphereMotion mj{velocity[j], angularVelocity[j]};
        const colloid::ForceTorque onI = colloid::correctedLubricationSphereSphere(
            corrected, radius[i], radius[j], g.h, g.n, mi, mj);
        const colloid::ForceTorque onJ = colloid::correctedLubricationSphereSphere(
            corrected, radius[j], radius[i], g.h, -g.n, mj, mi);
        force[i] += onI.force;
        force[j] -= onI.force;
        torque[i] += onI.torque;
        torque[j] += onJ.torque;
        return 0.0;
    }
    if (j >= 0)
    {
        const double approach = (velocity[i] - velocity[j]).dot(g.n);
        const double F = colloid::lubricationForceSphereSphere(law.parameters, radius[i], radius[j],
                                                               g.h, approach);
        force[i] -= F * g.n;
        force[j] += F * g.n;
        return 0.0;
    }
    if (isCorrected)
    {
        const Vector3& wall = wallVelocity[std::size_t(g.wall)];
        const colloid::ForceTorque f = colloid::correctedLubricationSphereWall(
            corrected, radius[i], g.h, g.n, {velocity[i], angularVelocity[i]}, wall);
        force[i] += f.force;
        torque[i] += f.torque;
        return f.force.dot(wall);
    }
    // The wall moves in its own plane: eq (23) sees the normal motion only
    force[i] -=
        colloid::lubricationForceSpherePlate(law.parameters, radius[i], g.h, velocity[i].dot(g.n))
        * g.n;
    return 0.0;
}

double addLubrication(const LubricationLaw& law, const std::vector<double>& radius,
                      const std::vector<LubricatedGap>& gaps, const std::vector<Vector3>& velocity,
                      const std::vector<Vector3>& angularVelocity,
                      const WallVelocities& wallVelocity, std::vector<Vector3>& force,
                      std::vector<Vector3>& torque)
{
    const colloid::CorrectedLubricationParameters corrected = law.correctedOrNone();
    double wallPower = 0.0;
    for (const LubricatedGap& g : gaps)
    {
        wallPower += addGapLubrication(law, corrected, radius, g, velocity, angularVelocity,
                                       wallVelocity, force, torque);
    }
    return wallPower;
}

ImplicitLubrication::Result ImplicitLubrication::kick(const LubricationLaw& law,
                                                      const std::vector<LubricatedGap>& gaps,
                                                      const std::vector<double>& inverseMass,
                                                      const std::vector<double>& inverseInertia,
                                                      bool spin, const WallVelocities& wallVelocity,
                                                      double h, Particles& P)
{
    const std::size_t n = P.size();
    if (gaps.empty()) return Result{};
    spin_ = spin && law.model == LubricationLaw::Model::corrected;
    freeV_.assign(n, 0.0);
    freeW_.assign(n, 0.0);
    for (std::size_t p = 0; p < n; ++p)
    {
        freeV_[p] = inverseMass[p] != 0.0 ? 1.0 : 0.0;
        freeW_[p] = spin_ && inverseInertia[p] != 0.0 ? 1.0 : 0.0;
    }
    for (auto* v : {&xv_, &xw_, &rv_, &rw_, &zv_, &zw_, &pv_, &pw_, &qv_, &qw_})
        v->assign(n, Vector3::Zero());

    // r = h F(u*), the lubrication at the velocities after the other forces'
    // kick, over the free motions
    addLubrication(law, P.radius, gaps, P.velocity, P.angularVelocity, wallVelocity, rv_, rw_);
    for (std::size_t p = 0; p < n; ++p)
    {
        rv_[p] *= h;
        rw_[p] *= h;
    }
    mask(rv_, rw_);
    diagonal(law, gaps, P, h);
    const Result result = solve(law, gaps, P, h);
    for (std::size_t p = 0; p < n; ++p)
    {
        P.velocity[p] += xv_[p];
        P.angularVelocity[p] += xw_[p];
    }
    return result;
}

ImplicitLubrication::Result ImplicitLubrication::solve(const LubricationLaw& law,
                                                       const std::vector<LubricatedGap>& gaps,
                                                       const Particles& P, double h)
{
    // Preconditioned conjugate gradients from x = 0 with the residual r set
    const std::size_t n = P.size();
    const auto precondition = [&] {
        for (std::size_t p = 0; p < n; ++p)
        {
            zv_[p] = rv_[p] / diagonalV_[p];
            zw_[p] = rw_[p] / diagonalW_[p];
        }
    };
    precondition();
    pv_ = zv_;
    pw_ = zw_;
    double rz = dot(rv_, rw_, zv_, zw_);
    const double stop = tolerance * tolerance * rz;
    Result result;
    while (rz > stop && rz > 0.0)
    {
        if (result.iterations == maxIterations)
        {
            result.converged = false;
            break;
        }
        ++result.iterations;
        apply(law, gaps, P, h, pv_, pw_, qv_, qw_);
        const double alpha = rz / dot(pv_, pw_, qv_, qw_);
        for (std::size_t p = 0; p < n; ++p)
        {
            xv_[p] += alpha * pv_[p];
            xw_[p] += alpha * pw_[p];
            rv_[p] -= alpha * qv_[p];
            rw_[p] -= alpha * qw_[p];
        }
        precondition();
        const double rzNew = dot(rv_, rw_, zv_, zw_);
        const double beta = rzNew / rz;
        rz = rzNew;
        for (std::size_t p = 0; p < n; ++p)
        {
            pv_[p] = zv_[p] + beta * pv_[p];
            pw_[p] = zw_[p] + beta * pw_[p];
        }
    }
    return result;
}

void ImplicitLubrication::apply(const LubricationLaw& law, const std::vector<LubricatedGap>& gaps,
                                const Particles& P, double h, const std::vector<Vector3>& xv,
                                const std::vector<Vector3>& xw, std::vector<Vector3>& yv,
                                std::vector<Vector3>& yw)
{
    // J x: the law at the motions x (zero where locked), the walls at rest
    std::fill(yv.begin(), yv.end(), Vector3::Zero());
    std::fill(yw.begin(), yw.end(), Vector3::Zero());
    static const WallVelocities atRest{};
    addLubrication(law, P.radius, gaps, xv, xw, atRest, yv, yw);
    for (std::size_t p = 0; p < P.size(); ++p)
    {
        yv[p] = P.mass[p] * xv[p] - h * yv[p];
        yw[p] = P.inertia[p] * xw[p] - h * yw[p];
    }
    mask(yv, yw);
}

void ImplicitLubrication::diagonal(const LubricationLaw& law,
                                   const std::vector<LubricatedGap>& gaps, const Particles& P,
                                   double h)
{
    // The locked motions keep 1: their residual is zero anyway
    const std::size_t n = P.size();
    diagonalV_.assign(n, 0.0);
    diagonalW_.assign(n, 0.0);
    const bool corrected = law.model == LubricationLaw::Model::corrected;
    const colloid::CorrectedLubricationParameters c = law.correctedOrNone();
    const double wall = std::numeric_limits<double>::infinity();
    for (const LubricatedGap& g : gaps)
    {
        const double ri = P.radius[std::size_t(g.i)];
        const double rj = g.j >= 0 ? P.radius[std::size_t(g.j)] : wall;
        if (corrected)
        {
            const auto di = correctedDamping(c, ri, rj, g.h, g.n);
            diagonalV_[std::size_t(g.i)] += std::max(di.normal, di.tangential);
            diagonalW_[std::size_t(g.i)] += di.rotational;
            if (g.j < 0) continue;
            const auto dj = correctedDamping(c, rj, ri, g.h, -g.n);
            diagonalV_[std::size_t(g.j)] += std::max(dj.normal, dj.tangential);
            diagonalW_[std::size_t(g.j)] += dj.rotational;
            continue;
        }
        const double damping =
            g.j >= 0 ? colloid::lubricationForceSphereSphere(law.parameters, ri, rj, g.h, 1.0)
                     : colloid::lubricationForceSpherePlate(law.parameters, ri, g.h, 1.0);
        diagonalV_[std::size_t(g.i)] += damping;
        if (g.j >= 0) diagonalV_[std::size_t(g.j)] += damping;
    }
    for (std::size_t p = 0; p < n; ++p)
    {
        diagonalV_[p] = freeV_[p] != 0.0 ? P.mass[p] + h * diagonalV_[p] : 1.0;
        diagonalW_[p] = freeW_[p] != 0.0 ? P.inertia[p] + h * diagonalW_[p] : 1.0;
    }
}

void ImplicitLubrication::mask(std::vector<Vector3>& v, std::vector<Vector3>& w) const
{
    for (std::size_t p = 0; p < v.size(); ++p)
    {
        v[p] *= freeV_[p];
        w[p] *= freeW_[p];
    }
}

} // namespace fines::dem
