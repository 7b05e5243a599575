Info<< "Reading transportProperties\n" << endl;

IOdictionary transportProperties
(
    IOobject
    (
        "transportProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ_IF_MODIFIED,
        IOobject::NO_WRITE
    )
);

// The inertia scale k (inertiaScale, default 1): every density times k and
// nu divided by k, mu kept; the fluid solved is the scaled one and the
// particles' densities are scaled by the cloud (demCloudScaledScene)
const scalar inertiaScale = demCloudInertiaScale(mesh);
// Kinematic viscosity [m^2/s]; density [kg/m^3] for the SI particle forces
// (p is kinematic, p/rho): both as solved, scaled by k
const dimensionedScalar nu
(
    dimensionedScalar("nu", dimViscosity, transportProperties)/inertiaScale
);
const dimensionedScalar rho
(
    dimensionedScalar("rho", dimDensity, transportProperties)*inertiaScale
);
// The fvOptions give the driving acceleration of the unscaled fluid: the
// scaled one gets it divided by k, so that its force density rho g stays
const dimensionedScalar drivingScale("drivingScale", dimless, 1/inertiaScale);

Info<< "Reading field p\n" << endl;
volScalarField p
(
    IOobject
    (
        "p",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject
    (
        "U",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

#include "createPhi.H"

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());

#include "createFvOptions.H"
