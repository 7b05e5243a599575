// The scene check: the dimensionless numbers and bounds of a scene before it
// is run, which physics they say matter, which can be switched off, and the
// resolution a requested accuracy needs.
//
// Reference: the project paper, eqs (14), (19), (24), (25), (27) and section
// 3.6 (the Bond and Peclet numbers of a scene); the force laws are those of
// src/colloid (one place for the physics: nothing here re-types them), the
// lattice numbers those of lbm::LatticeUnits and lbm::readFluid, the DEM step
// bounds those of dem::DemSystem.
//
// The characteristic flow: the peak velocity u of plane Poiseuille flow
// between the closest walls, g H^2 / (8 nu) (lbm::poiseuilleEstimate, the
// estimate lbmDem checks at start-up; an upper bound with particles in the
// channel), or the user's -velocity. The shear rate is the paper's for eq (25):
// u over half the channel height (colloid::channelShearRate). The fine is the
// smallest free particle (the one Brownian motion and the flow move most
// easily; the smallest particle when all are fixed); the bed, the largest
// fixed particle (the fine itself without fixed particles).
//
//   particle Reynolds  Re_p = u d / nu, d = 2 r (u the peak: an upper bound)
//   Stokes             St = t_p gammaDot, t_p = m / (6 pi mu r) = 2 rho_p r^2 /
//                      (9 mu): the particle's response time against the flow's
//   Peclet, eq (25)    Pe = 6 pi mu gammaDot r^3 / (k_B T)
//   Bond, eq (24)      Bo = max |F_DLVO| / F_gravity, F_DLVO between two fines
//                      (sphere-sphere, from the cut-off to the range, as the
//                      paper's 1.49 for two particles in contact), F_gravity
//                      the buoyant weight of eq (10) at |g| (9.81 m/s^2 when
//                      the scene has no gravity)
//   dislodgement (27)  eps = mu r^2 u / (H F_N), F_N = F_elect + F_grav -
//                      F_lift: the largest DLVO attraction of the fine on a
//                      plate (the fracture face), its buoyant weight and the
//                      Hele-Shaw lift of eq (9) with the paper's chi = 1190
//                      (tutorials/dislodgement/analyseDislodgement.py takes
//                      the same F_N); infinite when nothing holds the fine
//
// The switches (thresholds are named constants in sceneCheck.cpp):
//   Brownian motion    negligible at Pe above 100 (Semwogerere et al. 2007 as
//                      the paper cites them); the solvers do not model it, so
//                      Pe below 100 is a warning that the scene misses physics.
//                      Without a flow: the larger of the DLVO energy at the
//                      cut-off and the buoyant weight times a radius against
//                      100 k_B T
//   gravity            negligible when its weight is below 1% of the largest
//                      DLVO force (Bo above 100) and, with a flow, of the
//                      Stokes drag 6 pi mu r u; otherwise it matters (a dry
//                      scene without gravity takes water's 1000 kg/m^3 for
//                      the buoyancy of eq (24))
//   DLVO               negligible when its largest force (at the cut-off,
//                      where it is held) is below 1% of the weight (not of the
//                      drag: fines sheltered in a bed feel little of it, and
//                      DLVO is what holds them); the Debye length is compared with the cut-off
//                      (a double layer shorter than h_c is flattened by it)
//                      and the force at the range with that at the cut-off
//   lubrication        eq (23) corrects the flow a lattice cannot resolve in
//                      a gap below a cell; it can be off while the gaps stay
//                      above one cell and h_N: at the start the smallest gap
//                      of a free particle; attraction (DLVO, gravity) that can
//                      close the gaps keeps it on
//
// The inertia scale (fluid.inertiaScale, k): every density times k, nu divided
// by k. The numbers above are those of the scene as it runs (its k
// applied); the largest k for the requested accuracy eps is the smallest of
//   Reynolds           (3/16) Re_p k <= eps: Oseen's (1910) first inertial
//                      correction of the Stokes drag, Re_p at the peak
//                      velocity (an upper bound)
//   Stokes             St k <= eps: the particle's lag behind the flow
//   Mach               the lattice Mach number k Ma <= fluid.maxMach
//   start-up           (k - 1) t_f <= eps t_end, t_f = H^2 / (pi^2 nu): a flow
//                      started from rest develops k times slower, and the
//                      fines' history lags by a multiple of (k - 1) t_f
//                      (measured on the detachment: 12 us (k - 1), 0.3 t_f);
//                      a steady answer read at the end needs the run k
//                      times longer instead
//   wall lift          (k - 1) F_L <= eps max(F_hold, F_wall drag), F_L the
//                      inertial lift of Leighton and Acrivos (1985) on the
//                      fine at the wall in the wall shear 4 u / H, F_hold the
//                      DLVO attraction on a plate plus the buoyant weight:
//                      the lift grows with k against the forces that hold
//                      and drive the fine
// each at k = 1 (the scene's numbers divided by its k). The scene's inertia
// matters when the largest k is below 2.
#pragma once

#include "dem/scene.h"
#include "movingContact.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace fines::sceneCheck
{

struct Options
{
    //- Requested relative accuracy of the drag [-]
    double accuracy = 0.05;
    //- Absolute temperature of the brine for eq (25) [K] (the paper's 293 K)
    double temperature = 293.0;
    //- Characteristic (peak) flow velocity [m/s]; 0: the Poiseuille estimate
    double velocity = 0.0;
    //- Speed-accuracy table (benchmarks/speedAccuracy/results/*.csv); empty:
    //  the built-in Zick & Homsy table of lbmReference/README.md
    std::string accuracyTable;
    //- accuracyTable was found (the study's results), not given: an
    //  unreadable one falls back to the built-in table with a warning
    bool accuracyTableFound = false;
    //- The scene came from an OpenFOAM case: resolvedDemFoam's resolution too
    bool openFoamCase = false;
    //- The detachment convergence study's speedAccuracy.csv (movingContact.h);
    //  empty: no moving-contact advice
    std::string movingContactTable;
};

//- A physical effect and what the numbers say about it
struct Verdict
{
    //- "Brownian motion", "gravity", "DLVO", "lubrication", ...
    std::string physics;
    //- Whether the scene switches it on
    bool active = false;
    //- Whether the numbers say it matters (must stay on / is missing)
    bool matters = false;
    //- "keep", "can be switched off", "off (fine)", "missing", "not modelled (fine)"
    std::string advice;
    //- The numbers behind it, in words
    std::string reason;
};

//- Cells per diameter a target accuracy needs
struct Resolution
{
    //- "bounceBackNonEquilibrium", "superposition" (lbmDem) or "resolvedDemFoam"
    std::string method;
    //- Where the error table came from
    std::string source;
    //- The table's row that was used (solid fraction, tau, operator)
    std::string row;
    //- Estimated relative drag error at the scene's resolution [-] (NaN: no fluid)
    double errorNow = 0.0;
    //- Smallest cells per diameter for the requested accuracy (NaN: not reachable)
    double cellsPerDiameterNeeded = 0.0;
    std::string note;
};

//- Every number of the report; NaN where it does not apply (JSON: null)
struct Numbers
{
    // The scene
    std::size_t particles = 0, freeParticles = 0;
    double fineRadius = 0.0, bedRadius = 0.0, particleDensity = 0.0;
    double fluidDensity = 0.0, kinematicViscosity = 0.0, dynamicViscosity = 0.0;
    double solidFraction = 0.0;
    //- Smallest surface gap of a free particle to a particle or wall [m]
    double smallestGap = 0.0;

    // The flow
    bool hasFluid = false, hasFlow = false;
    std::string velocitySource;
    double velocity = 0.0, channelHeight = 0.0, shearRate = 0.0;

    // Dimensionless numbers
    double reynolds = 0.0, stokes = 0.0, peclet = 0.0, bond = 0.0, dislodgement = 0.0;
    double densityRatio = 0.0;

    // Forces [N] on the fine
    double weight = 0.0, stokesDrag = 0.0, wallDrag = 0.0, maxDlvo = 0.0, dlvoAtRange = 0.0;
    double retainingForce = 0.0, heleShawLift = 0.0;

    // DLVO lengths [m]
    double debyeLength = 0.0, dlvoCutoff = 0.0, dlvoRange = 0.0;

    // Lattice
    double spacing = 0.0, tau = 0.0, latticeTimeStep = 0.0, mach = 0.0, maxMach = 0.0;
    double cellsPerDiameterFine = 0.0, cellsPerDiameterBed = 0.0;
    std::string solidCollision;

    // DEM step bounds [s]
    double contactBound = 0.0, lubricationBound = 0.0, demStep = 0.0;
    double lubricationInnerCutoff = 0.0, lubricationOuterRange = 0.0;
    //- DEM sub-steps per lattice step the bounds ask for
    double subSteps = 0.0;
};

//- How far the scene's inertia can be scaled (fluid.inertiaScale)
struct InertiaAdvice
{
    //- A fluid with a flow: the limits below apply
    bool applies = false;
    //- The scene's k
    double scale = 1.0;
    //- H^2 / (pi^2 nu) at k = 1 [s]
    double flowStartUp = 0.0;
    //- Leighton and Acrivos's lift on the fine at the wall at k = 1 [N]
    double wallLift = 0.0;
    //- The largest k each limit allows for the accuracy
    double byReynolds = 0.0, byStokes = 0.0, byMach = 0.0, byStartUp = 0.0, byWallLift = 0.0;
    //- The smallest of them, at least 1, and the limit that sets it
    double largest = 1.0;
    std::string limit;
    //- The advice in words
    std::string text;
};

struct Report
{
    std::string scene;
    std::string description;
    Numbers numbers;
    std::vector<Verdict> verdicts;
    //- One per method the scene can run with (lbmDem's operator; with -case
    //  resolvedDemFoam too)
    std::vector<Resolution> resolutions;
    //- Problems the scene would run into (a step above a bound, Mach above the limit)
    std::vector<std::string> warnings;
    //- For a free particle that starts within a cell of a surface
    MovingContactAdvice movingContact;
    InertiaAdvice inertia;
    Options options;
};

//- The report of a scene read by dem::readScene. Throws dem::SceneError for a
//  bad fluid section (other than the start-up Mach limit, which is reported)
Report checkScene(const dem::Scene& scene, const Options& options = {});

//- The report as Markdown (what sceneCheck prints)
std::string markdown(const Report& report);

//- The report as JSON (sceneCheck.json): every number with its unit in the key
nlohmann::json toJson(const Report& report);

//- The verdict about one physics ("gravity", ...); throws std::out_of_range
const Verdict& verdict(const Report& report, const std::string& physics);

// ---- The accuracy table -----------------------------------------------------

//- Relative drag error against cells per diameter: measured points
struct AccuracyPoint
{
    //- "bounceBackNonEquilibrium", "superposition" (lbmDem) or "resolvedDemFoam"
    std::string method;
    double tau = 0.0;
    double solidFraction = 0.0;
    double cellsPerDiameter = 0.0;
    //- Signed relative error [-]
    double error = 0.0;
};

struct AccuracyTable
{
    std::string source;
    std::vector<AccuracyPoint> points;
};

//- The Zick & Homsy drag errors measured by tests/lbm/testImmersedBoundary.cpp
//  (lbmReference/README.md) and tests/openfoam/resolvedDemFoam (README.md)
AccuracyTable builtInAccuracyTable();

//- A CSV with the columns method, tau, solidFraction (or phi), cellsPerDiameter
//  (or cpd) and error (relative; or errorPercent); other columns are ignored.
//  Throws std::runtime_error naming the file and the missing column
AccuracyTable readAccuracyTable(const std::string& file);

//- The comma-separated cells of a CSV line (no quoting: the project's tables)
std::vector<std::string> splitCsv(const std::string& line);

//- The cells per diameter the accuracy needs for a method at tau and solid
//  fraction phi, and the error at cpd now: error ~ cpd^-p with p from the
//  table's two finest resolutions of the nearest row
Resolution resolutionFor(const AccuracyTable& table, const std::string& method, double tau,
                         double solidFraction, double cellsPerDiameterNow, double accuracy);

} // namespace fines::sceneCheck
