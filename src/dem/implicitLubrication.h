// The lubrication of the DEM integrated implicitly: backward Euler on the
// lubrication forces in each half kick of velocity Verlet.
//
// Lubrication is a dashpot whose coefficient grows as 1/h near contact (eq (23)
// and the corrected law's normal part), so the explicit kick is stable only for
// dt < 2 m / sum c (DemSystem::lubricationStepBound), often far below the
// contact bound of eq (14). The forces are linear in the velocities for a fixed
// geometry, F = F(u*) + J (u - u*), with J symmetric and negative semidefinite
// (they only dissipate, and the corrected law's translation-rotation couplings
// are reciprocal: src/colloid/lubrication.h). A half kick of h after the other
// forces' kick to u* solves
//     M (u - u*) = h F(u)   <=>   (M - h J) d = h F(u*),   u = u* + d,
// an SPD system, by conjugate gradients with the particles' own diagonal as
// preconditioner, matrix-free (J d is the law evaluated with the motions d and
// the walls at rest). The step is stable for every h, and for h >> m/c it gives
// the quasi-steady creep u = F_other / c of Stokes flow, which a splitting of
// the dashpot from the other forces would lose.
//
// Reference: Ladd, A. J. C., Verberg, R., 2001. Lattice-Boltzmann simulations
// of particle-fluid suspensions. J. Stat. Phys. 104, 1191-1251 (the particles'
// velocities updated implicitly with their lubrication, for the same reason).
#pragma once

#include "dem/forceLaws.h"
#include "dem/particles.h"

#include <array>
#include <vector>

namespace fines::dem
{

//- A gap within the lubrication's range: particles i and j (j < 0: the wall
//  `wall` of i, 0 lower x, 1 upper x, ...), surface gap h [m], unit normal n
//  from i to j (to the wall)
struct LubricatedGap
{
    int i = 0;
    int j = -1;
    int wall = -1;
    double h = 0.0;
    Vector3 n = Vector3::Zero();
};

using WallVelocities = std::array<Vector3, 6>;

//- Adds the lubrication of one gap to its particles for the motions
//  (velocity [m/s], angular velocity [1/s] per particle) into force [N] and
//  torque [N m] (torque unused by eq (23)): equal and opposite forces between
//  two spheres, each sphere's own torque; corrected is
//  law.correctedOrNone(), hoisted out of the caller's loop. Returns the wall's
//  power on the particle, F . u_wall [W] (0 between spheres). The explicit
//  kick's force loops and the implicit solve share it
double addGapLubrication(const LubricationLaw& law,
                         const colloid::CorrectedLubricationParameters& corrected,
                         const std::vector<double>& radius, const LubricatedGap& gap,
                         const std::vector<Vector3>& velocity,
                         const std::vector<Vector3>& angularVelocity,
                         const WallVelocities& wallVelocity, std::vector<Vector3>& force,
                         std::vector<Vector3>& torque);

//- Adds the lubrication of the gaps for the motions (velocity [m/s], angular
//  velocity [1/s] per particle) into force [N] and torque [N m] (torque unused
//  by eq (23)), the walls moving at wallVelocity; returns the walls' power on
//  the particles, sum F . u_wall [W]
double addLubrication(const LubricationLaw& law, const std::vector<double>& radius,
                      const std::vector<LubricatedGap>& gaps, const std::vector<Vector3>& velocity,
                      const std::vector<Vector3>& angularVelocity,
                      const WallVelocities& wallVelocity, std::vector<Vector3>& force,
                      std::vector<Vector3>& torque);

//- The backward Euler half kick above, with its scratch arrays
class ImplicitLubrication
{
  public:
    //- Relative residual (in the energy norm of the preconditioner) at which
    //  the solve stops, and the most iterations it may take
    static constexpr double tolerance = 1e-10;
    static constexpr int maxIterations = 500;

    //- What a solve did: its iterations and whether it met the tolerance
    struct Result
    {
        int iterations = 0;
        bool converged = true;
    };

    //- Kick the free motions of P (those with a non-zero inverse mass,
    //  inverse inertia where spin) by h [s] of their lubrication, implicitly
    Result kick(const LubricationLaw& law, const std::vector<LubricatedGap>& gaps,
                const std::vector<double>& inverseMass, const std::vector<double>& inverseInertia,
                bool spin, const WallVelocities& wallVelocity, double h, Particles& P);

  private:
    //- (M - h J) x = r for x, from the residual r and the diagonal set
    Result solve(const LubricationLaw& law, const std::vector<LubricatedGap>& gaps,
                 const Particles& P, double h);
    //- y = (M - h J) x over the free motions, x's locked motions zero
    void apply(const LubricationLaw& law, const std::vector<LubricatedGap>& gaps,
               const Particles& P, double h, const std::vector<Vector3>& xv,
               const std::vector<Vector3>& xw, std::vector<Vector3>& yv, std::vector<Vector3>& yw);
    //- The diagonal of M - h J, a scalar per motion: the preconditioner
    void diagonal(const LubricationLaw& law, const std::vector<LubricatedGap>& gaps,
                  const Particles& P, double h);
    //- Zero the locked motions of v and w
    void mask(std::vector<Vector3>& v, std::vector<Vector3>& w) const;

    std::vector<double> freeV_, freeW_;
    bool spin_ = false;
    std::vector<double> diagonalV_, diagonalW_;
    std::vector<Vector3> xv_, xw_, rv_, rw_, zv_, zw_, pv_, pw_, qv_, qw_;
};

} // namespace fines::dem
