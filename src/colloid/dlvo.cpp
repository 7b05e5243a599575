#include "colloid/dlvo.h"

#include "colloid/electricDoubleLayer.h"
#include "colloid/vanDerWaals.h"

#include <algorithm>

namespace fines::colloid
{

const char* edlModelName(EdlModel model)
{
    return model == EdlModel::zhang ? "zhang" : "hhf";
}

std::optional<EdlModel> edlModelFromName(const std::string& name)
{
    if (name == "zhang") return EdlModel::zhang;
    if (name == "hhf") return EdlModel::hhf;
    return std::nullopt;
}

namespace
{

// The laws without the cut-off. The effective radius of eq (7a) is the sphere
// radius against a plate and the Derjaguin radius between two spheres.

DlvoForce sphereSphere(const DlvoParameters& p, double r1, double r2, double psi1, double psi2,
                       double h)
{
    DlvoForce f;
    f.vanDerWaals = vanDerWaalsForceSphereSphere(p.hamaker, r1, r2, h);
    f.electricDoubleLayer =
        p.edlModel == EdlModel::zhang
            ? edlForceZhangSphereSphere(p.permittivity, p.inverseDebyeLength, r1, r2, psi1, psi2, h)
            : edlForceHHF(p.permittivity, p.inverseDebyeLength, derjaguinRadius(r1, r2), psi1, psi2,
                          h);
    return f;
}

double sphereSphereEnergy(const DlvoParameters& p, double r1, double r2, double psi1, double psi2,
                          double h)
{
    const double edl = p.edlModel == EdlModel::zhang
                           ? edlEnergyZhangSphereSphere(p.permittivity, p.inverseDebyeLength, r1,
                                                        r2, psi1, psi2, h)
                           : edlEnergyHHF(p.permittivity, p.inverseDebyeLength,
                                          derjaguinRadius(r1, r2), psi1, psi2, h);
    return vanDerWaalsEnergySphereSphere(p.hamaker, r1, r2, h) + edl;
}

DlvoForce spherePlate(const DlvoParameters& p, double r, double psiSphere, double psiPlate,
                      double h)
{
    DlvoForce f;
    f.vanDerWaals = vanDerWaalsForceSpherePlate(p.hamaker, r, h);
    f.electricDoubleLayer =
        p.edlModel == EdlModel::zhang
            ? edlForceZhangSpherePlate(p.permittivity, p.inverseDebyeLength, r, psiSphere, psiPlate,
                                       h)
            : edlForceHHF(p.permittivity, p.inverseDebyeLength, r, psiSphere, psiPlate, h);
    return f;
}

double spherePlateEnergy(const DlvoParameters& p, double r, double psiSphere, double psiPlate,
                         double h)
{
    const double edl =
        p.edlModel == EdlModel::zhang
            ? edlEnergyZhangSpherePlate(p.permittivity, p.inverseDebyeLength, r, psiSphere,
                                        psiPlate, h)
            : edlEnergyHHF(p.permittivity, p.inverseDebyeLength, r, psiSphere, psiPlate, h);
    return vanDerWaalsEnergySpherePlate(p.hamaker, r, h) + edl;
}

} // namespace

DlvoForce dlvoForceSphereSphere(const DlvoParameters& p, double r1, double r2, double psi1,
                                double psi2, double h)
{
    return sphereSphere(p, r1, r2, psi1, psi2, std::max(h, p.cutoff));
}

DlvoForce dlvoForceSpherePlate(const DlvoParameters& p, double r, double psiSphere, double psiPlate,
                               double h)
{
    return spherePlate(p, r, psiSphere, psiPlate, std::max(h, p.cutoff));
}

double dlvoEnergySphereSphere(const DlvoParameters& p, double r1, double r2, double psi1,
                              double psi2, double h)
{
    if (h >= p.cutoff)
    {
        return sphereSphereEnergy(p, r1, r2, psi1, psi2, h);
    }
    const double hc = p.cutoff;
    return sphereSphereEnergy(p, r1, r2, psi1, psi2, hc)
           + sphereSphere(p, r1, r2, psi1, psi2, hc).total() * (hc - h);
}

double dlvoEnergySpherePlate(const DlvoParameters& p, double r, double psiSphere, double psiPlate,
                             double h)
{
    if (h >= p.cutoff)
    {
        return spherePlateEnergy(p, r, psiSphere, psiPlate, h);
    }
    const double hc = p.cutoff;
    return spherePlateEnergy(p, r, psiSphere, psiPlate, hc)
           + spherePlate(p, r, psiSphere, psiPlate, hc).total() * (hc - h);
}

} // namespace fines::colloid
