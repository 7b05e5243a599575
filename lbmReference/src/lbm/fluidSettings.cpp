#include "lbm/fluidSettings.h"

#include "dem/memoryBudget.h"
#include "dem/sceneFile.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace fines::lbm
{

namespace
{

using dem::SceneError;
using dem::SceneSection;

std::string format(double x)
{
    std::ostringstream s;
    s << x;
    return s.str();
}

} // namespace

Eigen::Vector3d FluidSettings::drivingForceDensity() const
{
    switch (drive)
    {
    case Drive::bodyForce:
        return physicalDensity() * driveValue;
    case Drive::pressureGradient:
        return -driveValue;
    case Drive::none:
        break;
    }
    return Eigen::Vector3d::Zero();
}

bool hasFluid(const dem::Scene& scene)
{
    return SceneSection(scene.file, "", scene.document).has("fluid");
}

PeakVelocityEstimate poiseuilleEstimate(const dem::Scene& scene, const FluidSettings& s)
{
    PeakVelocityEstimate e;
    if (s.drive == FluidSettings::Drive::none) return e;
    const Eigen::Vector3d g = s.fluidAcceleration();
    const Eigen::Vector3d length = scene.box.length();
    double gAlong = 0.0, H = 0.0;
    bool wall = false, periodic = false;
    for (int a = 0; a < 3; ++a)
    {
        if (scene.box.periodic(a))
        {
            periodic = true;
            gAlong += g[a] * g[a];
        }
        else
        {
            H = wall ? std::min(H, length[a]) : length[a];
            wall = true;
        }
    }
    gAlong = std::sqrt(gAlong);
    if (!(wall && periodic && gAlong > 0.0)) return e;
    e.valid = true;
    e.acceleration = gAlong;
    e.gap = H;
    e.velocity = gAlong * H * H / (8.0 * s.units.nu);
    e.mach = s.units.machNumber(e.velocity);
    return e;
}

namespace
{

//- fluid.collision, fluid.magic and fluid.solidWeighting
void readCollision(const SceneSection& f, FluidSettings& s)
{
    if (f.has("collision") && f.word("collision", {"bgk", "trt"}) == "trt")
        s.fluidCollision = CollisionKind::trt;
    // Noble and Torczynski's weighting with either collision: the fixed
    // permeability one holds a sphere array's drag nearly tau-independent
    // under TRT but makes the partially covered cells of a sub-cell gap solid,
    // which glues approaching surfaces (benchmarks/nearContact)
    s.solidWeighting = PartialWeighting::nobleTorczynski;
    if (f.has("solidWeighting"))
    {
        const std::string w = f.word(
            "solidWeighting", {"nobleTorczynski", "fixedPermeability", "nobleTorczynskiTau1"});
        s.solidWeighting = w == "fixedPermeability"     ? PartialWeighting::fixedPermeability
                           : w == "nobleTorczynskiTau1" ? PartialWeighting::nobleTorczynskiTau1
                                                        : PartialWeighting::nobleTorczynski;
        if (s.solidWeighting == PartialWeighting::nobleTorczynskiTau1
            && s.fluidCollision != CollisionKind::trt)
        {
            f.fail("solidWeighting", "\"nobleTorczynskiTau1\" scales the partial cells' TRT "
                                     "rates and needs fluid.collision \"trt\"; the collision "
                                     "is \"bgk\"");
        }
        if (s.solidWeighting == PartialWeighting::nobleTorczynskiTau1
            && s.collision != SolidCollision::bounceBackNonEquilibrium)
        {
            f.fail("solidWeighting", "\"nobleTorczynskiTau1\" scales the cells of the "
                                     "bounce-back operator; fluid.solidCollision is "
                                     "\"superposition\"");
        }
    }
    if (!f.has("magic")) return;
    if (s.fluidCollision != CollisionKind::trt)
    {
        f.fail("magic", "the magic parameter Lambda belongs to fluid.collision \"trt\"; "
                        "the collision is \"bgk\"");
    }
    s.magic = f.number("magic", "TRT magic parameter Lambda = (tau+ - 1/2)(tau- - 1/2) [-]");
    if (!(s.magic > 0.0) || !std::isfinite(s.magic))
    {
        f.fail("magic", "must be positive and finite (Lambda = (tau+ - 1/2)(tau- - 1/2), "
                        "3/16 for exact bounce-back walls), got "
                            + format(s.magic));
    }
}

//- fluid.inertiaScale, k >= 1 (1 without the key)
double readInertiaScale(const SceneSection& f)
{
    const double k = f.number("inertiaScale", "inertia scale k [-]", 1.0);
    if (!(k >= 1.0) || !std::isfinite(k))
    {
        f.fail("inertiaScale", "must be a finite number >= 1 (every density times k, the "
                               "viscosity nu divided by k), got "
                                   + format(k));
    }
    return k;
}

} // namespace

FluidSettings readFluid(const dem::Scene& scene)
{
    const SceneSection root(scene.file, "", scene.document);
    if (!root.has("fluid"))
    {
        root.fail("fluid", "lbmDem needs a fluid section (src/dem/sceneFormat.md); "
                           "demRun runs a scene without fluid");
    }
    const SceneSection f = root.section("fluid");
    f.allowOnly({"density", "viscosity", "spacing", "tau", "bodyForce", "pressureGradient",
                 "solidCollision", "solidWeighting", "collision", "magic", "maxMach", "vtkInterval",
                 "demSubSteps", "driveOnParticles", "inertiaScale"});
    FluidSettings s;
    const double rho = f.positive("density", "fluid density [kg/m^3]");
    const double nu = f.positive("viscosity", "kinematic viscosity nu [m^2/s]");
    s.inertiaScale = readInertiaScale(f);
    const double dx = f.positive("spacing", "lattice spacing dx [m]");
    const double tau = f.number("tau", "relaxation time tau (BGK; TRT's tau+) [-]");
    if (!(tau > 0.5) || !std::isfinite(tau))
    {
        f.fail("tau", "must be above 1/2, got " + format(tau)
                          + ": eq (19), nu = (tau - 1/2) dx^2/(3 dt), needs it for a positive "
                            "viscosity");
    }
    try
    {
        s.units =
            LatticeUnits::fromRelaxationTime(dx, nu / s.inertiaScale, tau, rho * s.inertiaScale);
    }
    catch (const std::invalid_argument& e)
    {
        throw SceneError(scene.file + ": fluid: " + e.what());
    }

    // The lattice covers the box
    const Eigen::Vector3d length = scene.box.length();
    int* cells[3] = {&s.domain.nx, &s.domain.ny, &s.domain.nz};
    for (int a = 0; a < 3; ++a)
    {
        const double n = length[a] / dx;
        const double whole = std::round(n);
        if (!(whole >= 1.0) || std::abs(n - whole) > 1e-6 * whole || whole > 2e9)
        {
            std::ostringstream msg;
            msg << scene.file << ": box, fluid.spacing: the box length along "
                << "xyz"[a] << " (" << length[a]
                << " m) is not a whole multiple of the lattice spacing " << dx << " m (" << n
                << " cells)";
            throw SceneError(msg.str());
        }
        *cells[a] = int(whole);
        s.domain.boundary[a] = scene.box.periodic(a) ? Boundary::periodic : Boundary::wall;
    }
    const double cellCount = double(s.domain.nx) * s.domain.ny * s.domain.nz;
    try
    {
        dem::checkMemory(dem::latticeMemoryBytes(cellCount),
                         "the lattice of " + format(cellCount) + " cells");
    }
    catch (const std::invalid_argument& e)
    {
        throw SceneError(scene.file + ": box, fluid.spacing: " + e.what());
    }

    if (f.has("bodyForce") && f.has("pressureGradient"))
    {
        f.fail("pressureGradient", "give bodyForce or pressureGradient, not both");
    }
    if (f.has("bodyForce"))
    {
        s.drive = FluidSettings::Drive::bodyForce;
        s.driveValue = f.vector("bodyForce", "body-force acceleration [m/s^2]");
    }
    else if (f.has("pressureGradient"))
    {
        s.drive = FluidSettings::Drive::pressureGradient;
        s.driveValue = f.vector("pressureGradient", "pressure gradient [Pa/m]");
    }
    if (f.has("solidCollision")
        && f.word("solidCollision", {"bounceBackNonEquilibrium", "superposition"})
               == "superposition")
    {
        s.collision = SolidCollision::superposition;
    }
    readCollision(f, s);
    s.maxMach = f.positive("maxMach", "largest lattice Mach number u/c_s [-]", 0.1);
    s.driveOnParticles = f.boolean("driveOnParticles", true);
    if (f.has("vtkInterval")) s.vtkInterval = f.positive("vtkInterval", "VTK interval [s]");
    if (f.has("demSubSteps"))
    {
        const long n = f.integer("demSubSteps", "DEM sub-steps per fluid step");
        if (n < 1 || n > 1000000000L) f.fail("demSubSteps", "expected a whole number >= 1");
        s.demSubSteps = int(n);
    }

    // Moving walls (box.wallVelocity) in lattice units, below fluid.maxMach
    for (std::size_t w = 0; w < 6; ++w)
    {
        const Eigen::Vector3d& u = scene.box.wallVelocity[w];
        for (int k = 0; k < 3; ++k)
            s.domain.wallVelocity[w][std::size_t(k)] = s.units.velocityToLattice(u[k]);
        if (s.units.machNumber(u.norm()) > s.maxMach)
        {
            root.section("box").fail(
                "wallVelocity",
                "the wall speed " + format(u.norm()) + " m/s has the lattice Mach number "
                    + format(s.units.machNumber(u.norm())) + ", above fluid.maxMach = "
                    + format(s.maxMach) + ": lower the speed, or lower tau or the spacing");
        }
    }

    const PeakVelocityEstimate peak = poiseuilleEstimate(scene, s);
    if (peak.valid && peak.mach > s.maxMach)
    {
        const char* key =
            s.drive == FluidSettings::Drive::bodyForce ? "bodyForce" : "pressureGradient";
        f.fail(key, "the Poiseuille estimate of the peak velocity between the walls, "
                    "g H^2/(8 nu) = "
                        + format(peak.velocity) + " m/s (g = " + format(peak.acceleration)
                        + " m/s^2, H = " + format(peak.gap) + " m), has the lattice Mach number "
                        + format(peak.mach) + ", above fluid.maxMach = " + format(s.maxMach)
                        + ": lower the force, or lower tau or the spacing"
                        + (s.inertiaScale > 1.0 ? ", or fluid.inertiaScale" : ""));
    }

    if (scene.run.timeStep > 0.0 && std::abs(scene.run.timeStep - s.units.dt) > 1e-9 * s.units.dt)
    {
        root.section("time").fail(
            "step", "the coupled step is the lattice's, dt = (tau - 1/2) dx^2/(3 nu) = "
                        + format(s.units.dt)
                        + " s by eq (19); leave time.step out or give "
                          "that value (the DEM sub-steps come from eq (14) or "
                          "fluid.demSubSteps), got "
                        + format(scene.run.timeStep) + " s");
    }
    return s;
}

} // namespace fines::lbm
