/*---------------------------------------------------------------------------*\
Class
    Foam::lubricationModels::corrected

Description
    Lubrication with the resolved part removed (src/colloid/lubrication.h:
    Simeonov & Calantoni 2012, Rettinger & Ruede 2022), between particles and
    with the walls: normal and tangential, force and torque, each the leading
    term less its value at its cut-off. The viscosity is the fluid's, rho nu
    from constant/transportProperties; the cut-offs are in cells of the mesh,
    its smallest cell edge. Coefficients in 'correctedCoeffs':

        normalCutoff      0.6667; // [cells] >= 0, default 2/3; 0: off
        tangentialCutoff  0.5;    // [cells] >= 0, default 1/2; 0: off
        pairTangentialCutoff 0.5; // [cells] >= 0, between two spheres;
                                  // default tangentialCutoff
        normalGapOffset   0;      // [cells] >= 0, default 0: the widened-gap
                                  // form of the normal part, normalCutoff
                                  // its range
        pocketDeficit     0;      // [cells] >= 0, default 0: the pocket
                                  // term between spheres (lubrication.h)
        pocketRange       8;      // [cells] > 0, its range; needs
                                  // pocketDeficit > 0
        innerCutoff       2e-8;   // h_min [m] > 0, default 1% smallest radius

SourceFiles
    correctedLubrication.C

\*---------------------------------------------------------------------------*/

#ifndef lubricationModels_corrected_H
#define lubricationModels_corrected_H

#include "lubricationModel.H"

namespace Foam
{
namespace lubricationModels
{

class corrected
:
    public lawModel
{
public:

    //- Runtime type information
    TypeName("corrected");

    corrected
    (
        const dictionary& cloudProperties,
        const demCloudModelInputs& inputs
    );
};

} // End namespace lubricationModels
} // End namespace Foam

#endif
