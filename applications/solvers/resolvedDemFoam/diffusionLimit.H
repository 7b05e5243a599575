// The stability of the PISO loop with the particles' penalty: it holds only
// up to a diffusion number D = nu dt / h^2 (h the smallest cell edge) that
// grows with the pressure correctors. Measured on the dislodgement case
// (tutorials/dislodgement/openfoam/system/fvSolution): 2 correctors stable at
// D = 4, unstable at 8; 4 stable at 16, oscillating at 40; 8 stable at 40.
// The bound min(n^2, 5 n) for n correctors follows those; controlDict's
// maxDiffusionNumber overrides it. With adjustTimeStep the step is held to
// it, landing on the write times without going above it
// (boundedStepToWrite; setDeltaT's adjustment to the write time lengthened a
// 1.6e-5 s step to 2e-5 s, diffusion number 20 where 16 holds, and the
// detachment's fines at k = 4 ran away); with a fixed step a step above it
// is a warning, once.
{
    const label nCorr = pimple.dict().getOrDefault<label>("nCorrectors", 1);
    const scalar dMax = demCloudDictionary::positive
    (
        runTime.controlDict(), "maxDiffusionNumber",
        "largest diffusion number nu dt / h^2 [-]",
        min(scalar(nCorr*nCorr), scalar(5*nCorr))
    );
    const scalar dtMax = dMax*sqr(smallestCellEdge)/nu.value();
    if (coupling.solidVolume() > 0 && runTime.deltaTValue() > dtMax*(1 + 1e-9))
    {
        if (adjustTimeStep)
        {
            // No adjustment by Time: the step already lands on the write
            runTime.setDeltaT(boundedStepToWrite(runTime, dtMax), false);
            Info<< "deltaT = " << runTime.deltaTValue()
                << " (the diffusion bound " << dtMax << " s)" << endl;
        }
        else if (!diffusionWarned)
        {
            WarningInFunction
                << "the time step " << runTime.deltaTValue() << " s is above the"
                << " diffusion bound " << dtMax << " s (nu dt / h^2 = " << dMax
                << " for nCorrectors " << nCorr << "): the PISO loop may go"
                << " unstable with the particles; lower deltaT, raise"
                << " nCorrectors, or set adjustTimeStep yes" << endl;
            diffusionWarned = true;
        }
    }
}
