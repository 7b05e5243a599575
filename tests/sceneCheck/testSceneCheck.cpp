// The scene check (applications/utilities/sceneCheck): each number of a tiny
// scene against a value worked out by hand here (closed forms, not the
// library's functions, so that a factor 2 or a wrong radius in the check
// shows), and each recommendation flipping when its parameter crosses the
// threshold.
//
// The scene: a channel 20 x 10 x 10 um, walls across y (H = 10 um), water
// (rho 1000 kg/m^3, nu 1e-6 m^2/s), dx = 0.5 um, tau = 0.8, driven along x by
// a body force g; a free fine of radius 1 um (2650 kg/m^3) above a fixed
// 2 um bed particle; contact k_n = 0.5 N/m; gravity -9.81 m/s^2 across y with
// buoyancy; DLVO of the paper's Table 5 brine.
#include "sceneCheck.h"

#include "dem/scene.h"
#include "dem/sceneFile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace fines;
using nlohmann::json;

namespace
{

constexpr double pi = 3.14159265358979323846;
constexpr double kB = 1.380649e-23;

const fs::path outputDir = FINES_TEST_OUTPUT_DIR;

//- Expects call to throw std::runtime_error with text in its message
template <class Call>
void expectRuntimeError(Call call, const std::string& text)
{
    try
    {
        call();
        ADD_FAILURE() << "no exception (expected one saying: " << text << ")";
    }
    catch (const std::runtime_error& e)
    {
        EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
}

struct Tiny
{
    double g = 100.0;            // body force [m/s^2]
    double hamaker = 2.02e-21;   // [J]
    double debye = 6.05e-10;     // [m]
    double potential = -0.030;   // [V]
    bool dlvo = true, gravity = true, fluid = true, lubrication = false;
    double fineY = 5e-6;         // the fine's centre across the channel [m]
    double step = 0.0;           // time.step (dry scenes) [s]
    bool allowAbove = false;
    double end = 1e-6;           // time.end [s]
    double inertiaScale = 1.0;   // fluid.inertiaScale (1: left out)
    std::string lubricationIntegration = "explicit";  // forces.lubrication.integration
};

json tinyScene(const Tiny& t)
{
    json forces = {{"contact", true}};
    if (t.dlvo)
        forces["dlvo"] = {{"hamaker", t.hamaker}, {"debyeLength", t.debye},
                          {"particlePotential", t.potential}};
    if (t.gravity)
        forces["gravity"] = {{"acceleration", {0.0, -9.81, 0.0}}, {"fluidDensity", 1000.0}};
    if (t.lubrication)
        forces["lubrication"] = {{"viscosity", 1e-3},
                                 {"outerRange", 2e-7},
                                 {"integration", t.lubricationIntegration}};
    json s = {
        {"description", "sceneCheck test channel"},
        {"box", {{"lo", {0, 0, 0}}, {"hi", {20e-6, 10e-6, 10e-6}},
                 {"boundaries", {"periodic", "wall", "periodic"}}}},
        {"material", {{"density", 2650}, {"normalStiffness", 0.5}, {"friction", 0.3}}},
        {"forces", forces},
        {"particles",
         {{{"id", 1}, {"radius", 2e-6}, {"position", {5e-6, 2e-6, 5e-6}}, {"fixed", true}},
          {{"id", 2}, {"radius", 1e-6}, {"position", {15e-6, t.fineY, 5e-6}}}}},
        {"time", {{"end", t.end}}},
    };
    if (t.fluid)
        s["fluid"] = {{"density", 1000}, {"viscosity", 1e-6}, {"spacing", 5e-7}, {"tau", 0.8},
                      {"bodyForce", {t.g, 0.0, 0.0}}};
    if (t.fluid && t.inertiaScale != 1.0) s["fluid"]["inertiaScale"] = t.inertiaScale;
    if (t.step > 0.0) s["time"]["step"] = t.step;
    if (t.allowAbove) s["time"]["allowStepAboveBound"] = true;
    return s;
}

sceneCheck::Report check(const Tiny& t, const std::string& name,
                         const sceneCheck::Options& options = {})
{
    fs::create_directories(outputDir);
    const fs::path file = outputDir / (name + ".json");
    std::ofstream(file) << tinyScene(t).dump(2);
    return sceneCheck::checkScene(dem::readScene(file.string()), options);
}

bool hasWarning(const sceneCheck::Report& r, const std::string& text)
{
    for (const std::string& w : r.warnings)
        if (w.find(text) != std::string::npos) return true;
    return false;
}

// Hand values of the tiny scene at g = 100 m/s^2
constexpr double r = 1e-6, H = 10e-6, mu = 1e-3, nu = 1e-6, rhoP = 2650.0, rhoF = 1000.0;
constexpr double u = 100.0*H*H/(8.0*nu);       // 1.25e-3 m/s, plane Poiseuille peak
constexpr double shear = u/(H/2.0);            // 250 1/s
constexpr double mass = rhoP*4.0/3.0*pi*r*r*r;
const double weight = (rhoP - rhoF)*4.0/3.0*pi*r*r*r*9.81;

} // namespace

TEST(SceneCheck, FlowNumbersMatchHandValues)
{
    const sceneCheck::Report rep = check(Tiny{}, "flowNumbers");
    const sceneCheck::Numbers& n = rep.numbers;
    EXPECT_TRUE(n.hasFluid);
    ASSERT_TRUE(n.hasFlow);
    EXPECT_DOUBLE_EQ(n.fineRadius, r);
    EXPECT_DOUBLE_EQ(n.bedRadius, 2e-6);
    EXPECT_NEAR(n.velocity, u, 1e-9*u);
    EXPECT_NEAR(n.channelHeight, H, 1e-12*H);
    EXPECT_NEAR(n.shearRate, shear, 1e-9*shear);
    // Re_p = u d / nu = 2.5e-3
    EXPECT_NEAR(n.reynolds, u*2.0*r/nu, 1e-9*n.reynolds);
    EXPECT_NEAR(n.reynolds, 2.5e-3, 1e-9);
    // St = m / (6 pi mu r) * shear = 1.47e-4
    EXPECT_NEAR(n.stokes, mass/(6.0*pi*mu*r)*shear, 1e-9*n.stokes);
    // Pe, eq (25) = 1165 at 293 K
    const double pe = 6.0*pi*mu*shear*r*r*r/(kB*293.0);
    EXPECT_NEAR(n.peclet, pe, 1e-9*pe);
    EXPECT_NEAR(n.peclet, 1165.0, 1.0);
    EXPECT_NEAR(n.stokesDrag, 6.0*pi*mu*r*u, 1e-9*n.stokesDrag);
    // On the wall: 1.7005 6 pi mu r (r 4u/H)
    EXPECT_NEAR(n.wallDrag, 1.7005*6.0*pi*mu*r*r*4.0*u/H, 1e-9*n.wallDrag);
    EXPECT_NEAR(n.densityRatio, 2.65, 1e-12);
}

TEST(SceneCheck, ForceNumbersMatchHandValues)
{
    const sceneCheck::Report rep = check(Tiny{}, "forceNumbers");
    const sceneCheck::Numbers& n = rep.numbers;
    EXPECT_NEAR(n.weight, weight, 1e-9*weight);
    // The Table 5 brine: the double layer is gone at the cut-off h_c = 1% of
    // the smaller radius (10 nm, 16 Debye lengths), so the largest force is
    // van der Waals there; for two equal spheres, Derjaguin: A r / (12 h^2)
    // (reduced radius r/2), for a sphere on a plate A r / (6 h^2), each to
    // O(h/r) = 1%
    const double hc = 0.01*r, A = 2.02e-21;
    EXPECT_DOUBLE_EQ(n.dlvoCutoff, hc);
    EXPECT_DOUBLE_EQ(n.debyeLength, 6.05e-10);
    const double fvdw = A*r/(12.0*hc*hc);
    EXPECT_NEAR(n.maxDlvo, fvdw, 0.03*fvdw);
    // Bond, eq (24) = 24.8
    EXPECT_NEAR(n.bond, fvdw/weight, 0.03*fvdw/weight);
    // Dislodgement, eq (27): F_N = plate attraction + weight - Hele-Shaw
    // lift (chi 1190) = 1.77e-12 N; eps = 0.0705
    const double lift = 1190.0*r*r*r*std::sqrt(rhoF*mu*u*u*u/(H*H*H));
    EXPECT_NEAR(n.heleShawLift, lift, 1e-9*lift);
    const double fn = A*r/(6.0*hc*hc) + weight - lift;
    EXPECT_NEAR(n.retainingForce, fn, 0.03*fn);
    const double eps = mu*r*r*u/(H*fn);
    EXPECT_NEAR(n.dislodgement, eps, 0.03*eps);
    // Debye length below the cut-off: said
    EXPECT_TRUE(hasWarning(rep, "Debye length 6.05e-10 m is below the DLVO cut-off 1e-08 m"));
}

TEST(SceneCheck, LatticeAndStepNumbersMatchHandValues)
{
    const sceneCheck::Report rep = check(Tiny{}, "latticeNumbers");
    const sceneCheck::Numbers& n = rep.numbers;
    // eq (19): dt = (tau - 1/2) dx^2 / (3 nu) = 2.5e-8 s
    const double dx = 5e-7, dt = 0.3*dx*dx/(3.0*nu);
    EXPECT_NEAR(n.latticeTimeStep, dt, 1e-12*dt);
    // Mach = u dt/dx / c_s, c_s = 1/sqrt(3): 1.08e-4
    EXPECT_NEAR(n.mach, u*dt/dx*std::sqrt(3.0), 1e-9*n.mach);
    EXPECT_DOUBLE_EQ(n.cellsPerDiameterFine, 4.0);
    EXPECT_DOUBLE_EQ(n.cellsPerDiameterBed, 8.0);
    // eq (14): 0.1 sqrt(m / k_n) = 1.49e-8 s, so two sub-steps of dt
    const double bound = 0.1*std::sqrt(mass/0.5);
    EXPECT_NEAR(n.contactBound, bound, 1e-9*bound);
    EXPECT_TRUE(std::isinf(n.lubricationBound));
    EXPECT_DOUBLE_EQ(n.subSteps, 2.0);
    EXPECT_NEAR(n.demStep, dt/2.0, 1e-12*dt);
    EXPECT_FALSE(hasWarning(rep, "exceeds"));
}

// The largest inertia scale of each limit (sceneCheck.h) at 5%, by hand:
// Oseen's (3/16) Re_p k, St k, k Ma against 0.1, the start-up (k - 1) H^2 /
// (pi^2 nu) against the end time of 1 ms, the Leighton-Acrivos wall lift
// (k - 1) 0.576 rho (4u/H)^2 r^4 against the larger of the DLVO hold on a
// plate plus the weight and the drag at the wall (the drag here). The scene
// run with k = 4 has four times the Reynolds, Stokes and Mach numbers and
// step, and the same limits
TEST(SceneCheck, InertiaScaleLimitsMatchHandValues)
{
    Tiny t;
    t.end = 1e-3;
    const sceneCheck::Report one = check(t, "inertia1");
    const sceneCheck::InertiaAdvice& a = one.inertia;
    ASSERT_TRUE(a.applies);
    const double eps = 0.05, reynolds = u*2.0*r/nu, stokes = mass/(6.0*pi*mu*r)*shear;
    const double dt = 0.3*0.5e-6*0.5e-6/(3.0*nu), mach = u*dt/0.5e-6*std::sqrt(3.0);
    const double startUp = H*H/(pi*pi*nu);
    const double lift = 0.576*rhoF*std::pow(4.0*u/H, 2)*std::pow(r, 4);
    const double hold = 2.02e-21*r/(6.0*1e-8*1e-8) + weight;
    const double wallDrag = 1.7005*6.0*pi*mu*r*r*4.0*u/H;
    ASSERT_GT(wallDrag, hold);
    EXPECT_NEAR(a.byReynolds, eps/(3.0/16.0*reynolds), 1e-9*a.byReynolds);
    EXPECT_NEAR(a.byReynolds, 106.7, 0.1);
    EXPECT_NEAR(a.byStokes, eps/stokes, 1e-9*a.byStokes);
    EXPECT_NEAR(a.byMach, 0.1/mach, 1e-9*a.byMach);
    EXPECT_NEAR(a.flowStartUp, startUp, 1e-9*startUp);
    EXPECT_NEAR(a.byStartUp, 1.0 + eps*1e-3/startUp, 1e-9*a.byStartUp);
    EXPECT_NEAR(a.wallLift, lift, 1e-9*lift);
    EXPECT_NEAR(a.byWallLift, 1.0 + eps*wallDrag/lift, 1e-9*a.byWallLift);
    EXPECT_NEAR(a.largest, 1.0 + eps*1e-3/startUp, 1e-9*a.largest);
    EXPECT_EQ(a.limit, "start-up");
    EXPECT_FALSE(hasWarning(one, "fluid.inertiaScale"));

    t.inertiaScale = 4.0;
    const sceneCheck::Report four = check(t, "inertia4");
    const sceneCheck::InertiaAdvice& b = four.inertia;
    EXPECT_EQ(b.scale, 4.0);
    EXPECT_NEAR(four.numbers.reynolds, 4.0*reynolds, 1e-9*four.numbers.reynolds);
    EXPECT_NEAR(four.numbers.stokes, 4.0*stokes, 1e-9*four.numbers.stokes);
    EXPECT_NEAR(four.numbers.mach, 4.0*mach, 1e-9*four.numbers.mach);
    EXPECT_NEAR(four.numbers.latticeTimeStep, 4.0*dt, 1e-9*dt);
    EXPECT_NEAR(four.numbers.weight, weight, 1e-9*weight);
    for (const auto& [x, y] : {std::pair{a.byReynolds, b.byReynolds}, {a.byStokes, b.byStokes},
                               {a.byMach, b.byMach}, {a.byStartUp, b.byStartUp},
                               {a.byWallLift, b.byWallLift}})
        EXPECT_NEAR(y, x, 1e-9*x);

    t.inertiaScale = 8.0;
    EXPECT_TRUE(hasWarning(check(t, "inertia8"),
                           "fluid.inertiaScale 8 is above the largest 5.93 for the accuracy "
                           "(the start-up limit)"));
}

TEST(SceneCheck, MachAboveTheLimitIsReportedNotRefused)
{
    // g = 2e5 m/s^2: Ma = 1.08e-4 * 2000 = 0.217 > 0.1; lbmDem refuses it,
    // the check reports it
    Tiny t;
    t.g = 2e5;
    const sceneCheck::Report rep = check(t, "machAbove");
    EXPECT_NEAR(rep.numbers.mach, 0.2165, 0.001);
    EXPECT_TRUE(hasWarning(rep, "exceeds fluid.maxMach = 0.1: lbmDem refuses the scene"));
    t.g = 100.0;
    EXPECT_FALSE(hasWarning(check(t, "machBelow"), "maxMach"));
}

TEST(SceneCheck, BrownianMotionFlipsAtPeclet100)
{
    // Pe is linear in g: 1165 at 100 m/s^2, so 100 at 8.58 m/s^2
    Tiny t;
    t.g = 9.5; // Pe 111
    const sceneCheck::Verdict above = sceneCheck::verdict(check(t, "brownAbove"), "Brownian motion");
    EXPECT_FALSE(above.matters);
    EXPECT_EQ(above.advice, "not modelled (fine)");
    t.g = 7.5; // Pe 87
    const sceneCheck::Verdict below = sceneCheck::verdict(check(t, "brownBelow"), "Brownian motion");
    EXPECT_TRUE(below.matters);
    EXPECT_EQ(below.advice, "missing (not modelled)");
    EXPECT_NE(below.reason.find("Pe = 87"), std::string::npos) << below.reason;
}

TEST(SceneCheck, GravityFlipsWhenBondExceeds100)
{
    // Weight / drag = 2.9e-3 (below 1%); Bo = 24.8 keeps gravity, ten times
    // the Hamaker constant (Bo 248) lets it go
    Tiny t;
    const sceneCheck::Verdict keep = sceneCheck::verdict(check(t, "gravityKeep"), "gravity");
    EXPECT_TRUE(keep.matters);
    EXPECT_EQ(keep.advice, "keep");
    t.hamaker = 2.02e-20;
    const sceneCheck::Report rep = check(t, "gravityOff");
    EXPECT_GT(rep.numbers.bond, 100.0);
    const sceneCheck::Verdict off = sceneCheck::verdict(rep, "gravity");
    EXPECT_FALSE(off.matters);
    EXPECT_EQ(off.advice, "can be switched off");
    // ... but not when the drag is weak: g = 0.5 m/s^2 makes weight / drag 0.58
    t.g = 0.5;
    EXPECT_TRUE(sceneCheck::verdict(check(t, "gravityWeakFlow"), "gravity").matters);
    // A scene without gravity where it matters: missing
    t = Tiny{};
    t.gravity = false;
    EXPECT_EQ(sceneCheck::verdict(check(t, "gravityMissing"), "gravity").advice, "missing");
}

TEST(SceneCheck, DlvoFlipsWhenNegligibleAtTheCutoff)
{
    // The largest DLVO force (van der Waals at the cut-off, A r / (12 h_c^2))
    // against 1% of the weight 6.78e-14 N: A = 2.02e-21 J gives 1.7e-12 N
    // (keep); A = 2e-24 J gives 1.7e-15 N less 2e-16 N of double layer, 2%
    // (keep, though below 1% of the drag: sheltered fines); A = 5e-25 J,
    // 0.3% (off)
    Tiny t;
    EXPECT_EQ(sceneCheck::verdict(check(t, "dlvoKeep"), "DLVO").advice, "keep");
    t.hamaker = 2e-24;
    const sceneCheck::Verdict sheltered = sceneCheck::verdict(check(t, "dlvoSheltered"), "DLVO");
    EXPECT_EQ(sheltered.advice, "keep");
    EXPECT_NE(sheltered.reason.find("DLVO still holds the sheltered ones"), std::string::npos)
        << sheltered.reason;
    t.hamaker = 5e-25;
    const sceneCheck::Verdict off = sceneCheck::verdict(check(t, "dlvoOff"), "DLVO");
    EXPECT_FALSE(off.matters);
    EXPECT_EQ(off.advice, "can be switched off");
    // The same weak DLVO is all there is without flow and gravity: keep
    t.fluid = false;
    t.gravity = false;
    t.step = 1e-9;
    EXPECT_TRUE(sceneCheck::verdict(check(t, "dlvoAlone"), "DLVO").matters);
}

TEST(SceneCheck, LubricationFlipsWithTheGap)
{
    // No attraction (no DLVO, no gravity): the gaps decide. The fine at
    // y = 5 um is 2.5 um from the bed particle's surface (x 10 um apart) and
    // 4 um from the walls, above a cell (0.5 um) and h_N (0.2 um): off
    Tiny t;
    t.dlvo = false;
    t.gravity = false;
    t.lubrication = true;
    const sceneCheck::Report far = check(t, "lubFar");
    EXPECT_NEAR(far.numbers.smallestGap, 4e-6, 1e-12);
    EXPECT_EQ(sceneCheck::verdict(far, "lubrication").advice, "can be switched off");
    // 0.3 um from the lower wall: below a cell, keep
    t.fineY = 1.3e-6;
    const sceneCheck::Report near = check(t, "lubNear");
    EXPECT_NEAR(near.numbers.smallestGap, 0.3e-6, 1e-12);
    EXPECT_EQ(sceneCheck::verdict(near, "lubrication").advice, "keep");
    // Far again, but with DLVO attraction pulling the fine in: keep
    t.fineY = 5e-6;
    t.dlvo = true;
    const sceneCheck::Verdict pulled = sceneCheck::verdict(check(t, "lubPulled"), "lubrication");
    EXPECT_TRUE(pulled.matters);
    EXPECT_NE(pulled.reason.find("DLVO attraction can close the gaps"), std::string::npos);
    // Off in a scene where the fine sits in a gap below a cell: missing
    t.lubrication = false;
    t.dlvo = false;
    t.fineY = 1.3e-6;
    EXPECT_EQ(sceneCheck::verdict(check(t, "lubMissing"), "lubrication").advice, "missing");
}

// The explicit lubrication's bound sets the DEM step of the tiny scene (9.8e-10
// s at h_min = 10 nm on the 1 um fine, 26 sub-steps, below eq (14)'s 1.5e-8
// s): warned, with the implicit integration named; with it, eq (14) alone
// sets the step (2 sub-steps)
TEST(SceneCheck, LubricationBoundNamesTheImplicitIntegration)
{
    Tiny t;
    t.lubrication = true;
    const sceneCheck::Report stiff = check(t, "lubExplicit");
    EXPECT_LT(stiff.numbers.lubricationBound, stiff.numbers.contactBound);
    EXPECT_DOUBLE_EQ(stiff.numbers.subSteps, 26.0);
    EXPECT_TRUE(hasWarning(stiff, "lubrication sets the DEM step"));
    EXPECT_TRUE(hasWarning(stiff, "forces.lubrication.integration \"implicit\""));
    t.lubricationIntegration = "implicit";
    const sceneCheck::Report implicit = check(t, "lubImplicit");
    EXPECT_TRUE(std::isinf(implicit.numbers.lubricationBound));
    EXPECT_DOUBLE_EQ(implicit.numbers.subSteps, 2.0);
    EXPECT_FALSE(hasWarning(implicit, "lubrication sets the DEM step"));
}

TEST(SceneCheck, StepAboveTheBoundIsWarned)
{
    // A dry scene stepped at 3e-8 s against eq (14)'s 1.49e-8 s
    Tiny t;
    t.fluid = false;
    t.step = 3e-8;
    t.allowAbove = true;
    const sceneCheck::Report rep = check(t, "stepAbove");
    EXPECT_TRUE(hasWarning(rep, "the DEM step 3e-08 s exceeds the bound 1.49e-08 s"));
    EXPECT_TRUE(hasWarning(rep, "allowed by time.allowStepAboveBound"));
    EXPECT_FALSE(rep.numbers.hasFluid);
    EXPECT_TRUE(std::isnan(rep.numbers.mach));
    EXPECT_TRUE(rep.resolutions.empty());
    t.step = 1e-8;
    EXPECT_FALSE(hasWarning(check(t, "stepBelow"), "exceeds the bound"));
}

TEST(SceneCheck, ResolutionFromTheBuiltInTable)
{
    const sceneCheck::AccuracyTable table = sceneCheck::builtInAccuracyTable();
    // Bounce-back, tau 0.55, phi 0.216: -3.50% at 8, +1.52% at 16 cells per
    // diameter, so |e| ~ cpd^-p with p = log2(3.50/1.52) = 1.20; 2% needs
    // 8 (3.50/2)^(1/p) = 12.7, i.e. 13
    const double p = std::log2(3.50/1.52);
    sceneCheck::Resolution r =
        sceneCheck::resolutionFor(table, "bounceBackNonEquilibrium", 0.55, 0.2, 8.0, 0.02);
    EXPECT_NEAR(r.errorNow, 0.0350, 1e-12);
    EXPECT_DOUBLE_EQ(r.cellsPerDiameterNeeded, std::ceil(8.0*std::pow(3.50/2.0, 1.0/p)));
    EXPECT_DOUBLE_EQ(r.cellsPerDiameterNeeded, 13.0);
    // tau 1: -27.4% at 8, -9.1% at 16: 5% is beyond the table, extrapolated
    // 16 (9.1/5)^(1/p'), p' = log2(27.4/9.1): 24
    r = sceneCheck::resolutionFor(table, "bounceBackNonEquilibrium", 1.0, 0.2, 8.0, 0.05);
    const double q = std::log2(27.4/9.1);
    EXPECT_DOUBLE_EQ(r.cellsPerDiameterNeeded, std::ceil(16.0*std::pow(9.1/5.0, 1.0/q)));
    EXPECT_NE(r.note.find("extrapolated"), std::string::npos);
    // Halfway in tau (0.775): the errors halfway, -15.5% at 8
    r = sceneCheck::resolutionFor(table, "bounceBackNonEquilibrium", 0.775, 0.2, 8.0, 0.05);
    EXPECT_NEAR(r.errorNow, 0.5*(0.0350 + 0.274), 1e-12);
    // The OpenFOAM solver: 2.6% at 8
    r = sceneCheck::resolutionFor(table, "resolvedDemFoam", 0.0, 0.1, 8.0, 0.05);
    EXPECT_NEAR(r.errorNow, 0.026, 1e-12);
    EXPECT_LE(r.cellsPerDiameterNeeded, 8.0);
}

TEST(SceneCheck, ResolutionFromAStudyCsv)
{
    fs::create_directories(outputDir);
    const fs::path csv = outputDir / "speedAccuracy.csv";
    std::ofstream(csv) << "case,method,tau,cpd,errorPercent,wall_s\n"
                          "zickHomsy,lbm,0.6,4,-20,1\n"
                          "zickHomsy,lbm,0.6,8,-8,2\n"
                          "zickHomsy,lbm,0.6,16,-3,9\n"
                          "dislodgement,lbm,0.6,8,-1,3\n";
    const sceneCheck::AccuracyTable table = sceneCheck::readAccuracyTable(csv.string());
    ASSERT_EQ(table.points.size(), 3u); // the dislodgement row is not the array
    // 5% lies between 8 (8%) and 16 (3%): p = log2(8/3), 8 (8/5)^(1/p) = 12.3 -> 13
    const sceneCheck::Resolution r =
        sceneCheck::resolutionFor(table, "bounceBackNonEquilibrium", 0.6, 0.1, 8.0, 0.05);
    EXPECT_NEAR(r.errorNow, 0.08, 1e-12);
    EXPECT_DOUBLE_EQ(r.cellsPerDiameterNeeded,
                     std::ceil(8.0*std::pow(8.0/5.0, 1.0/std::log2(8.0/3.0))));
    EXPECT_EQ(r.source.find(csv.string()), 0u) << r.source;
    // A table without the error column names what it misses
    const fs::path bad = outputDir / "bad.csv";
    std::ofstream(bad) << "method,cpd\nlbm,8\n";
    expectRuntimeError([&] { sceneCheck::readAccuracyTable(bad.string()); },
                       "bad.csv: the accuracy table needs the columns");
}

// The moving-contact advice: the cheapest setting within the accuracy,
// where the study's uncertainty resolves it; said so where it does not
TEST(SceneCheck, MovingContactAdviceTakesTheCheapestSettingWithinTheAccuracy)
{
    const fs::path csv = outputDir / "movingContact.csv";
    std::ofstream(csv) << "set,run,method,cells,tau,collision,lubrication,demFactor,phases,"
                          "wall_s,error_2ms,referenceUncertainty\n"
                          "a-8,attractive,lbm,8,1.0,trt,corrected,1,4,90,0.12,0.04\n"
                          "b-12,attractive,lbm,12,1.0,trt,corrected,1,1,1000,0.03,0.04\n"
                          "c-8,attractive,foam,8,1.0,bgk,corrected,1,1,800,0.08,0.04\n";
    const auto rows = sceneCheck::readMovingContactTable(csv.string());
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[0].phases, 4);
    EXPECT_DOUBLE_EQ(rows[1].error, 0.03);
    // 10%: the foam setting (8%, 800 s) is cheaper than b-12; a-8 is outside
    const auto ten = sceneCheck::movingContactAdvice(rows, 0.10, csv.string());
    EXPECT_TRUE(ten.applies);
    EXPECT_NE(ten.text.find("cheapest setting measured within 10%: resolvedDemFoam"),
              std::string::npos) << ten.text;
    EXPECT_NE(ten.text.find("(c-8;"), std::string::npos) << ten.text;
    // 2%: the reference (4%) cannot resolve it; within its 4%, b-12
    const auto two = sceneCheck::movingContactAdvice(rows, 0.02, csv.string());
    EXPECT_NE(two.text.find("no setting can be shown to reach it"), std::string::npos) << two.text;
    EXPECT_NE(two.text.find("within 4%: lbmDem trt tau 1"), std::string::npos) << two.text;
    EXPECT_NE(two.text.find("(b-12;"), std::string::npos) << two.text;
    // 5% with b-12 gone: none within it, the most accurate named
    const auto five = sceneCheck::movingContactAdvice({rows[0], rows[2]}, 0.05, csv.string());
    EXPECT_NE(five.text.find("No setting measured is within 5%; the most accurate: "
                             "resolvedDemFoam"),
              std::string::npos) << five.text;
    // A cheap setting run at one grid phase counts with its phase noise:
    // 5% + 20% is not within 10%
    const fs::path noisy = outputDir / "movingContactNoise.csv";
    std::ofstream(noisy) << "set,method,cells,tau,collision,lubrication,phases,wall_s,error_2ms,"
                            "phaseNoise,referenceUncertainty\n"
                            "cheap-8,lbm,8,1.0,bgk,corrected,1,80,0.05,0.20,0.04\n"
                            "b-12,lbm,12,1.0,trt,corrected,4,1000,0.08,0,0.04\n";
    const auto noisyAdvice =
        sceneCheck::movingContactAdvice(sceneCheck::readMovingContactTable(noisy.string()), 0.10,
                                        noisy.string());
    EXPECT_NE(noisyAdvice.text.find("(b-12;"), std::string::npos) << noisyAdvice.text;
    // A cheaper setting within 10% that is not advised (another lubrication
    // law than the reference's, its family not shown to converge to it) is
    // charted, not advised; an advised one with the widened-gap normal form
    // says so (column normalGapOffset, empty for the cut-off form)
    const fs::path law = outputDir / "movingContactLaw.csv";
    std::ofstream(law) << "set,method,cells,tau,collision,lubrication,phases,wall_s,error_2ms,"
                          "referenceUncertainty,advised,normalGapOffset\n"
                          "other-8,lbm,8,0.6,trt,corrected,2,600,0.05,0.04,0,\n"
                          "b-12,lbm,12,1.0,trt,corrected,4,1000,0.08,0.04,1,0.3\n";
    const auto lawRows = sceneCheck::readMovingContactTable(law.string());
    EXPECT_FALSE(lawRows[0].advised);
    EXPECT_TRUE(lawRows[1].advised);
    EXPECT_DOUBLE_EQ(lawRows[0].normalGapOffset, 0.0);
    EXPECT_DOUBLE_EQ(lawRows[1].normalGapOffset, 0.3);
    const auto lawAdvice = sceneCheck::movingContactAdvice(lawRows, 0.10, law.string());
    EXPECT_NE(lawAdvice.text.find("corrected lubrication with the widened-gap normal form "
                                  "(0.3 cells), 12 cells per diameter (b-12;"),
              std::string::npos) << lawAdvice.text;
    const auto noLaw = sceneCheck::movingContactAdvice({lawRows[0]}, 0.10, law.string());
    EXPECT_NE(noLaw.text.find("No advised setting"), std::string::npos) << noLaw.text;
    // A table without a needed column names it
    const fs::path bad = outputDir / "badMovingContact.csv";
    std::ofstream(bad) << "set,method,cells\na,lbm,8\n";
    expectRuntimeError([&] { sceneCheck::readMovingContactTable(bad.string()); },
                       "badMovingContact.csv: the moving-contact table needs the column tau");
}

// A user's table whose rows at the two tau around the scene's have no
// resolution in common: no curve to read, said in the note
TEST(SceneCheck, ResolutionWithoutACommonResolutionSaysSo)
{
    sceneCheck::AccuracyTable table;
    table.source = "a table of two rows";
    table.points = {{"bounceBackNonEquilibrium", 0.6, 0.1, 8.0, 0.05},
                    {"bounceBackNonEquilibrium", 1.0, 0.1, 16.0, 0.02}};
    const sceneCheck::Resolution r =
        sceneCheck::resolutionFor(table, "bounceBackNonEquilibrium", 0.8, 0.1, 10.0, 0.01);
    EXPECT_TRUE(std::isnan(r.cellsPerDiameterNeeded));
    EXPECT_TRUE(std::isnan(r.errorNow));
    EXPECT_NE(r.note.find("have no resolution in common"), std::string::npos) << r.note;
    EXPECT_NE(r.row.find("tau 0.8"), std::string::npos) << r.row;
}

TEST(SceneCheck, ReportsCarryEveryNumber)
{
    const sceneCheck::Report rep = check(Tiny{}, "outputs");
    const json j = sceneCheck::toJson(rep);
    for (const char* key : {"reynolds", "stokes", "peclet", "bond", "dislodgement", "mach",
                            "cellsPerDiameterFine", "contactBound_s", "lubricationBound_s",
                            "debyeLength_m", "dlvoCutoff_m"})
        EXPECT_TRUE(j["numbers"].contains(key)) << key;
    EXPECT_NEAR(j["numbers"]["peclet"].get<double>(), rep.numbers.peclet, 0.0);
    EXPECT_EQ(j["physics"]["gravity"]["advice"], "keep");
    EXPECT_EQ(j["numbers"]["lubricationBound_s"], "inf");
    const std::string md = sceneCheck::markdown(rep);
    EXPECT_NE(md.find("| Peclet Pe | 1.16e+03 |"), std::string::npos) << md;
    EXPECT_NE(md.find("## Resolution for 5% drag accuracy"), std::string::npos);
    // A '|' inside a cell is escaped, so the table keeps its columns
    EXPECT_NE(md.find("max \\|F_DLVO\\|"), std::string::npos);
}
