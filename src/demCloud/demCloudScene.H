/*---------------------------------------------------------------------------*\
Description
    The translator from an OpenFOAM case to the project's DEM scene
    (src/dem/scene.h), the one place where a case becomes a Scene: the solver
    builds its DEM system from it (fines::dem::buildSystem) and caseToScene
    writes it as the JSON scene of the lattice Boltzmann reference.

    - box: the mesh bounds; per axis 'periodic' when a cyclic patch pair is
      normal to it, 'wall' when wall patches are (an axis with neither or
      both, or a patch of any other type, is an error naming the patch);
      the walls' velocities from the U boundary field of the start time
      (demCloudWallVelocities), so that the DEM contact sees a moving wall;
    - constant/transportProperties: nu [m^2/s] and rho [kg/m^3] (the
      lubrication viscosity rho nu, the buoyancy of gravity), the scene as
      given; the optional inertiaScale k is the solver's
      (demCloudScaledScene);
    - constant/demCloudProperties: solution, material (the particles'
      default density), the submodels contactModel, colloidModel,
      lubricationModel (run-time selected, each reading its <model>Coeffs
      and setting its law in Scene::laws), gravity, damping, particles (an empty
      list is allowed: flow without particles); 'coupling' is the solver's
      (resolvedCoupling) and not part of the scene.
    - In a decomposed case the box and boundaries are those of the whole
      mesh (a cyclic pair split between processors counts as periodic).
    - run: endTime from system/controlDict, lambda from solution; the DEM
      step is left to the fluid (run.timeStep = 0, sub-steps by eq (14)).

    Bad input is a FatalIOError naming the file and the entry; the particles
    are checked against the box and for overlaps (buildSystem's checks) here,
    before any time step.

SourceFiles
    demCloudScene.C

\*---------------------------------------------------------------------------*/

#ifndef demCloudScene_H
#define demCloudScene_H

#include "fvMesh.H"

#include "dem/scene.h"

namespace Foam
{

//- The DEM scene of the case of mesh
fines::dem::Scene demCloudScene(const fvMesh& mesh);

//- k of constant/transportProperties' optional inertiaScale (1 without it;
//  FatalIOError unless a finite number >= 1): every density times k and nu
//  divided by k, the forces kept (fines::dem::scaleInertia, the lattice
//  reference's fluid.inertiaScale of src/dem/sceneFormat.md)
scalar demCloudInertiaScale(const fvMesh& mesh);

//- The scene resolvedDemFoam's cloud runs: demCloudScene with the inertia
//  scale applied to the particles and gravity
fines::dem::Scene demCloudScaledScene(const fvMesh& mesh);

//- The smallest cell edge [m] over all processors: the diffusion bound of
//  resolvedDemFoam's step, the cell of the corrected lubrication's cut-offs
scalar smallestCellEdge(const fvMesh& mesh);

//- The DEM boundaries of the mesh: per axis periodic (cyclic patches) or
//  wall (wall patches); FatalError otherwise
fines::dem::Box demCloudBox(const fvMesh& mesh);

//- The velocity of each wall of box, from the velocity field U of the start
//  time: the values of its wall patches that fix the velocity (fixedValue,
//  movingWallVelocity: their value; noSlip: zero), walls at rest without a U
//  file. FatalError for a wall moving across itself or not as one plane.
void demCloudWallVelocities(const fvMesh& mesh, fines::dem::Box& box);

} // End namespace Foam

#endif
