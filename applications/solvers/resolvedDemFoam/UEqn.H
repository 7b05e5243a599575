// Momentum equation, with the particles' rigid-body velocity imposed by the
// coupling's implicit penalty in the covered cells

tmp<fvVectorMatrix> tUEqn
(
    fvm::ddt(U) + fvm::div(phi, U)
  - fvm::laplacian(nu, U)
  + coupling.penalty(U)
 ==
    drivingScale*fvOptions(U)
);
fvVectorMatrix& UEqn = tUEqn.ref();

UEqn.relax();

fvOptions.constrain(UEqn);

if (pimple.momentumPredictor())
{
    solve(UEqn == -fvc::grad(p));

    fvOptions.correct(U);

    // A NaN here would make OpenFOAM's own bookkeeping of the pressure
    // solver fail (its solverPerformance entry reads back 'nan')
    detectors.checkFluid("the momentum predictor");
}
