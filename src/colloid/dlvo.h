// DLVO interaction: London-van der Waals attraction plus electric double layer
// repulsion, with the paper's constant-force cut-off.
//
// Reference: the project paper, sections 2.1.1 and 3.5: below a separation h_c
// (about 1% of the particle radius) the DLVO force is held at its value at h_c,
// standing in for the Born and acid-base forces the theory neglects there.
//
// Positive forces are repulsive; SI throughout.
#pragma once

#include <optional>
#include <string>

namespace fines::colloid
{

//- Which electric double layer law: eq (8) (Zhang and Zhang 2011) or eq (7a)
//  (Hogg-Healy-Fuerstenau as written by Bedrikovetsky et al. 2011)
enum class EdlModel
{
    zhang,
    hhf
};

//- The word a user writes for the model: "zhang" or "hhf"
const char* edlModelName(EdlModel model);

//- The model a word names, or nothing
std::optional<EdlModel> edlModelFromName(const std::string& name);

struct DlvoParameters
{
    //- Hamaker constant A132 [J]
    double hamaker = 0.0;
    //- Inverse Debye length kappa [1/m]
    double inverseDebyeLength = 0.0;
    //- Absolute permittivity of the brine epsilon_0 epsilon_r [F/m]
    double permittivity = 0.0;
    //- Electric double layer law
    EdlModel edlModel = EdlModel::zhang;
    //- Cut-off separation h_c [m]: the force is constant below it
    double cutoff = 0.0;
};

//- The two parts of a DLVO normal force [N], positive repulsive
struct DlvoForce
{
    double vanDerWaals = 0.0;
    double electricDoubleLayer = 0.0;

    double total() const { return vanDerWaals + electricDoubleLayer; }
};

//- Force between two spheres of radii r1, r2 [m] with surface potentials
//  psi1, psi2 [V] at surface separation h [m]
DlvoForce dlvoForceSphereSphere(const DlvoParameters& p, double r1, double r2, double psi1,
                                double psi2, double h);

//- Force between a sphere of radius r [m] and a plate
DlvoForce dlvoForceSpherePlate(const DlvoParameters& p, double r, double psiSphere, double psiPlate,
                               double h);

//- Interaction energy [J] consistent with dlvoForceSphereSphere: the energy of
//  eqs (1) and (7a) or (8) above h_c, continued linearly below it so that
//  F = -dV/dh holds at every separation.
double dlvoEnergySphereSphere(const DlvoParameters& p, double r1, double r2, double psi1,
                              double psi2, double h);

//- Energy [J] consistent with dlvoForceSpherePlate
double dlvoEnergySpherePlate(const DlvoParameters& p, double r, double psiSphere, double psiPlate,
                             double h);

} // namespace fines::colloid
