#include "sceneCheck.h"

#include "colloid/constants.h"
#include "colloid/detachment.h"
#include "colloid/dlvo.h"
#include "dem/demSystem.h"
#include "dem/subSteps.h"
#include "lbm/fluidSettings.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace fines::sceneCheck
{

namespace
{

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();
using colloid::constants::pi;

// ---- Thresholds (documented in sceneCheck.h and in the report) --------------

//- Brownian motion is negligible above this Peclet number (Semwogerere et al.
//  2007, as the paper cites them for eq (25))
constexpr double brownianPeclet = 100.0;
//- A force below this fraction of the dominant one is negligible
constexpr double negligibleFraction = 0.01;
//- The paper's lift coefficient chi of eq (9) for eq (27)'s F_N (Fig 11)
constexpr double heleShawChi = 1190.0;
//- Drag on a sphere touching a wall in shear flow over the Stokes drag of
//  the velocity at its centre (Goldman, Cox and Brenner 1967, Chem. Eng. Sci.
//  22, 653)
constexpr double goldmanCoxBrenner = 1.7005;
//- Bounds of the order of convergence fitted to the accuracy table
constexpr double minOrder = 0.5, maxOrder = 2.0;
//- Brine density [kg/m^3] assumed for the buoyancy of eq (24) in a dry scene
//  without gravity (water, as the paper's scenes)
constexpr double assumedFluidDensity = 1000.0;
//- Separations sampled (log-spaced) between the DLVO cut-off and its range
constexpr int dlvoSamples = 400;
//- Oseen's (1910) first inertial correction of the Stokes drag: F = 6 pi mu a
//  U (1 + (3/16) Re), Re = 2 a U / nu
constexpr double oseenCoefficient = 3.0 / 16.0;
//- The scene's inertia matters when the largest inertia scale is below this
constexpr double inertiaScaleWorthIt = 2.0;

std::string num(double x, int digits = 3)
{
    if (std::isnan(x)) return "n/a";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    std::ostringstream s;
    s.precision(digits);
    s << x;
    return s.str();
}

//- Largest |F| and largest attraction -F over log-spaced separations from the
//  cut-off to the range; f(h) returns the signed force (positive repulsive)
template<class Force>
std::pair<double, double> dlvoExtremes(double cutoff, double range, Force f)
{
    double largest = std::abs(f(cutoff)), attraction = std::max(0.0, -f(cutoff));
    if (range > cutoff)
    {
        const double ratio = std::log(range / cutoff);
        for (int k = 1; k <= dlvoSamples; ++k)
        {
            const double h = cutoff * std::exp(ratio * k / dlvoSamples);
            const double F = f(h);
            largest = std::max(largest, std::abs(F));
            attraction = std::max(attraction, -F);
        }
    }
    return {largest, attraction};
}

//- Smallest surface gap of a free particle to any other particle (nearest
//  periodic image) or wall [m]; inf without free particles
double smallestFreeGap(const dem::Scene& scene)
{
    const Eigen::Vector3d L = scene.box.length();
    double gap = inf;
    const auto& ps = scene.particles;
    for (std::size_t i = 0; i < ps.size(); ++i)
    {
        if (ps[i].fixed) continue;
        for (int a = 0; a < 3; ++a)
        {
            if (scene.box.periodic(a)) continue;
            gap = std::min(gap, ps[i].position[a] - scene.box.lo[a] - ps[i].radius);
            gap = std::min(gap, scene.box.hi[a] - ps[i].position[a] - ps[i].radius);
        }
        for (std::size_t j = 0; j < ps.size(); ++j)
        {
            if (j == i) continue;
            Eigen::Vector3d d = ps[j].position - ps[i].position;
            for (int a = 0; a < 3; ++a)
                if (scene.box.periodic(a)) d[a] -= L[a] * std::round(d[a] / L[a]);
            gap = std::min(gap, d.norm() - ps[i].radius - ps[j].radius);
        }
    }
    return gap;
}

//- The advice word of a verdict
std::string advise(bool active, bool matters)
{
    if (active) return matters ? "keep" : "can be switched off";
    return matters ? "missing" : "off (fine)";
}

const char* collisionName(lbm::SolidCollision c)
{
    return c == lbm::SolidCollision::superposition ? "superposition" : "bounceBackNonEquilibrium";
}

} // namespace

// ---- The accuracy table -----------------------------------------------------

AccuracyTable builtInAccuracyTable()
{
    AccuracyTable t;
    t.source = "built-in: Zick & Homsy (1982) periodic array drag, measured by "
               "tests/lbm/testImmersedBoundary.cpp (table in lbmReference/README.md) and "
               "tests/openfoam/resolvedDemFoam/zickHomsy.py (README.md: worst over phi <= 0.216)";
    // phi, then per (operator, tau) the signed errors at 8 and 16 cells per
    // diameter (NaN: not measured), copied from lbmReference/README.md
    struct Row
    {
        double phi, bb055[2], sp055[2], bb1[2], sp1[2];
    };
    const Row rows[] = {
        {0.027, {-0.0034, nan}, {-0.064, nan}, {-0.109, nan}, {-0.199, nan}},
        {0.064, {-0.0120, 0.0078}, {-0.084, -0.034}, {-0.143, -0.040}, {-0.245, -0.122}},
        {0.125, {-0.0150, nan}, {-0.110, nan}, {-0.190, nan}, {-0.311, nan}},
        {0.216, {-0.0350, 0.0152}, {-0.159, -0.065}, {-0.274, -0.091}, {-0.404, -0.229}},
        {0.343, {-0.050, 0.0054}, {-0.235, -0.104}, {-0.440, -0.165}, {-0.546, -0.319}},
    };
    const double cpd[2] = {8.0, 16.0};
    for (const Row& r : rows)
    {
        for (int k = 0; k < 2; ++k)
        {
            auto add = [&](const char* method, double tau, double e) {
                if (!std::isnan(e)) t.points.push_back({method, tau, r.phi, cpd[k], e});
            };
            add("bounceBackNonEquilibrium", 0.55, r.bb055[k]);
            add("superposition", 0.55, r.sp055[k]);
            add("bounceBackNonEquilibrium", 1.0, r.bb1[k]);
            add("superposition", 1.0, r.sp1[k]);
        }
    }
    // resolvedDemFoam: "within 2.6% at 8 and 1.1% at 16 cells per diameter"
    // (README.md, the worst of phi up to 0.216; its penalty is calibrated at
    // 8, so tau does not apply: stored at tau 0)
    t.points.push_back({"resolvedDemFoam", 0.0, 0.216, 8.0, 0.026});
    t.points.push_back({"resolvedDemFoam", 0.0, 0.216, 16.0, 0.011});
    return t;
}

std::vector<std::string> splitCsv(const std::string& line)
{
    std::vector<std::string> out;
    std::string cell;
    // Python's csv module ends its lines with \r\n
    std::istringstream ss(!line.empty() && line.back() == '\r' ? line.substr(0, line.size() - 1)
                                                               : line);
    while (std::getline(ss, cell, ',')) out.push_back(cell);
    return out;
}

namespace
{

//- Where the columns of an accuracy table are; -1: absent
struct AccuracyColumns
{
    int method, op, tau, phi, cpd, err, errPct, kase, status;

    explicit AccuracyColumns(const std::vector<std::string>& header)
    {
        auto column = [&](std::initializer_list<const char*> names) -> int {
            for (const char* n : names)
                for (std::size_t k = 0; k < header.size(); ++k)
                    if (header[k] == n) return int(k);
            return -1;
        };
        method = column({"method"});
        op = column({"solidCollision", "operator"});
        tau = column({"tau"});
        phi = column({"solidFraction", "phi"});
        cpd = column({"cellsPerDiameter", "cpd"});
        err = column({"error", "relativeError"});
        errPct = column({"errorPercent"});
        kase = column({"case"});
        status = column({"status"});
    }
};

//- The point of a table row; nothing for a row of another kind (another
//  case, a failed run, a blank)
std::optional<AccuracyPoint> accuracyPoint(const AccuracyColumns& col,
                                           const std::vector<std::string>& c)
{
    auto at = [&](int k) {
        return k >= 0 && k < int(c.size()) ? c[std::size_t(k)] : std::string();
    };
    // Only the Zick & Homsy array when the table holds several cases, and
    // only runs that ended well
    if (col.kase >= 0 && at(col.kase).find("ick") == std::string::npos) return std::nullopt;
    if (col.status >= 0 && at(col.status) != "ok") return std::nullopt;
    try
    {
        AccuracyPoint p;
        std::string m = at(col.method);
        if (m == "lbm" || m == "lbmDem" || m == "reference")
            m = col.op >= 0 && !at(col.op).empty() ? at(col.op) : "bounceBackNonEquilibrium";
        if (m == "foam" || m == "openfoam" || m == "OpenFOAM") m = "resolvedDemFoam";
        p.method = m;
        p.tau = col.tau >= 0 && !at(col.tau).empty() ? std::stod(at(col.tau)) : 0.0;
        p.solidFraction = col.phi >= 0 && !at(col.phi).empty() ? std::stod(at(col.phi)) : 0.0;
        p.cellsPerDiameter = std::stod(at(col.cpd));
        p.error = col.err >= 0 ? std::stod(at(col.err)) : 0.01 * std::stod(at(col.errPct));
        if (!(std::isfinite(p.error) && p.cellsPerDiameter > 0.0)) return std::nullopt;
        return p;
    }
    catch (const std::exception&)
    {
        return std::nullopt;
    }
}

//- Adds p to the points; several settings at one resolution (correctors,
//  time steps): the most accurate stands for it
void addMostAccurate(std::vector<AccuracyPoint>& points, const AccuracyPoint& p)
{
    bool merged = false;
    for (AccuracyPoint& q : points)
        if (q.method == p.method && q.tau == p.tau && q.solidFraction == p.solidFraction
            && q.cellsPerDiameter == p.cellsPerDiameter)
        {
            if (std::abs(p.error) < std::abs(q.error)) q.error = p.error;
            merged = true;
        }
    if (!merged) points.push_back(p);
}

} // namespace

AccuracyTable readAccuracyTable(const std::string& file)
{
    std::ifstream in(file);
    if (!in) throw std::runtime_error(file + ": cannot read the accuracy table");
    std::string line;
    std::getline(in, line);
    const AccuracyColumns col(splitCsv(line));
    if (col.method < 0 || col.cpd < 0 || (col.err < 0 && col.errPct < 0))
    {
        throw std::runtime_error(file
                                 + ": the accuracy table needs the columns method, "
                                   "cellsPerDiameter (or cpd) and error (or errorPercent); header: "
                                 + line);
    }
    AccuracyTable t;
    t.source = file + " (the most accurate setting at each resolution"
               + std::string(col.phi < 0 ? "; no solid fraction given" : "") + ")";
    while (std::getline(in, line))
    {
        if (const auto p = accuracyPoint(col, splitCsv(line))) addMostAccurate(t.points, *p);
    }
    return t;
}

namespace
{

//- The table's points of one method
std::vector<AccuracyPoint> pointsOf(const AccuracyTable& table, const std::string& method)
{
    std::vector<AccuracyPoint> mine;
    for (const AccuracyPoint& p : table.points)
        if (p.method == method) mine.push_back(p);
    return mine;
}

//- The solid fractions of the points, ascending, each once
std::vector<double> solidFractionsOf(const std::vector<AccuracyPoint>& points)
{
    std::vector<double> phis;
    for (const AccuracyPoint& p : points) phis.push_back(p.solidFraction);
    std::sort(phis.begin(), phis.end());
    phis.erase(std::unique(phis.begin(), phis.end()), phis.end());
    return phis;
}

//- The row: the smallest tabulated solid fraction at or above the scene's
//  (the drag error grows with phi), else the densest
double rowSolidFraction(const std::vector<double>& phis, double solidFraction)
{
    for (const double f : phis)
        if (f >= solidFraction - 1e-12) return f;
    return phis.back();
}

//- Error against cpd at the row's solid fraction, interpolated linearly in
//  tau between the tabulated relaxation times that bracket the scene's
//  (clamped outside)
std::map<double, double> errorCurve(const std::vector<AccuracyPoint>& points, double rowPhi,
                                    double tau)
{
    std::map<double, std::map<double, double>> byTau; // tau -> cpd -> error
    for (const AccuracyPoint& p : points)
        if (p.solidFraction == rowPhi) byTau[p.tau][p.cellsPerDiameter] = p.error;
    std::map<double, double> curve;
    auto hi = byTau.lower_bound(tau);
    if (hi == byTau.end()) return std::prev(hi)->second;
    if (hi->first == tau || hi == byTau.begin()) return hi->second;
    auto lo = std::prev(hi);
    const double w = (tau - lo->first) / (hi->first - lo->first);
    for (const auto& [c, e] : lo->second)
        if (hi->second.count(c)) curve[c] = e + w * (hi->second.at(c) - e);
    return curve;
}

//- The row used, in words; adds to note what the table cannot tell (no
//  solid fraction, tau outside it)
std::string rowText(const std::vector<AccuracyPoint>& points, const std::string& method, double phi,
                    double solidFraction, double tau, std::string& note)
{
    std::ostringstream row;
    row << method << ", solid fraction ";
    if (phi > 0.0) row << phi;
    else
    {
        row << "not given";
        note += "the table's array has one solid fraction, whatever the scene's (the error "
                "grows with it: lbmReference/README.md). ";
    }
    row << " (scene " << num(solidFraction) << ")";
    if (method != "resolvedDemFoam") row << ", tau " << tau;
    double taus[2] = {inf, -inf};
    for (const AccuracyPoint& p : points)
    {
        taus[0] = std::min(taus[0], p.tau);
        taus[1] = std::max(taus[1], p.tau);
    }
    if (method != "resolvedDemFoam" && (tau < taus[0] || tau > taus[1]))
    {
        note += "tau outside the table's " + num(taus[0]) + ".." + num(taus[1])
                + ": the nearest is used (the error grows with tau, so above the "
                  "table this is a lower bound). ";
    }
    return row.str();
}

//- The order p of |e| ~ cpd^-p between a curve's first two points or its
//  finest two; NaN with fewer than two
double convergenceOrder(const std::map<double, double>& curve, bool finest)
{
    if (curve.size() < 2) return nan;
    auto a = finest ? std::prev(std::prev(curve.end())) : curve.begin();
    auto b = std::next(a);
    return std::log(std::abs(a->second) / std::abs(b->second)) / std::log(b->first / a->first);
}

//- The orders of convergence below and above the tabulated resolutions
struct ConvergenceOrders
{
    double first, last;
};

//- An order held in [minOrder, maxOrder], saying so in note
double heldOrder(double q, std::string& note)
{
    if (!(q > 0.0)) return q;
    if (q > maxOrder || q < minOrder)
    {
        note += "order " + num(q) + " held to " + num(std::clamp(q, minOrder, maxOrder)) + ". ";
        q = std::clamp(q, minOrder, maxOrder);
    }
    return q;
}

//- The orders of the row's curve: the power law |e| ~ cpd^-p of the two
//  nearest points, p held in [1/2, 2] (the error may change sign between
//  resolutions, bounce-back at small tau: -1.2% at 8, +0.8% at 16, which
//  makes |e| fall faster than any scheme converges; the lattice is at best
//  second order, the partially saturated cells first). A row with one
//  resolution borrows p from the nearest row with two, else first order
ConvergenceOrders convergenceOrders(const std::vector<AccuracyPoint>& points,
                                    const std::vector<double>& phis, double phi, double tau,
                                    const std::map<double, double>& curve, std::string& note)
{
    ConvergenceOrders p{convergenceOrder(curve, false), convergenceOrder(curve, true)};
    if (std::isnan(p.first))
    {
        double best = inf;
        for (const double f : phis)
        {
            const double q = convergenceOrder(errorCurve(points, f, tau), true);
            if (!std::isnan(q) && std::abs(f - phi) < best)
            {
                best = std::abs(f - phi);
                p.first = p.last = q;
            }
        }
        if (!std::isnan(p.first))
            note += "one resolution in this row: the order " + num(p.first)
                    + " of the nearest row with two. ";
        else
        {
            p.first = p.last = 1.0;
            note += "one resolution only: first order assumed. ";
        }
    }
    p.first = heldOrder(p.first, note);
    p.last = heldOrder(p.last, note);
    return p;
}

//- |e| at cpd: log-log interpolation between the tabulated points; outside
//  them the power law of the nearest two
double errorAt(const std::map<double, double>& curve, const ConvergenceOrders& p, double cpd)
{
    const auto hi = curve.lower_bound(cpd);
    if (hi != curve.end() && hi->first == cpd) return hi->second;
    if (hi == curve.begin()) return hi->second * std::pow(hi->first / cpd, p.first);
    const auto lo = std::prev(hi);
    if (hi == curve.end()) return lo->second * std::pow(lo->first / cpd, p.last);
    const double w = std::log(cpd / lo->first) / std::log(hi->first / lo->first);
    return std::exp(std::log(lo->second) + w * (std::log(hi->second) - std::log(lo->second)));
}

//- The cells per diameter that meet the accuracy: the first tabulated
//  resolution that does, refined toward the point below it; beyond the
//  table, the power law of its finest two. NaN, saying why in note, when
//  the error does not fall at the finest resolutions
double resolutionNeeded(const std::map<double, double>& curve, const ConvergenceOrders& p,
                        double accuracy, std::string& note)
{
    double needed = nan;
    for (auto it = curve.begin(); it != curve.end(); ++it)
    {
        if (it->second > accuracy) continue;
        if (it == curve.begin())
            needed = p.first > 0.0 ? it->first * std::pow(it->second / accuracy, 1.0 / p.first)
                                   : it->first;
        else
        {
            const auto lo = std::prev(it);
            const double q = std::log(lo->second / it->second) / std::log(it->first / lo->first);
            needed = lo->first * std::pow(lo->second / accuracy, 1.0 / q);
        }
        break;
    }
    if (std::isnan(needed))
    {
        const auto last = std::prev(curve.end());
        if (!(p.last > 0.0))
        {
            note += "not reached in the table, and the error does not fall at its finest "
                    "resolutions. ";
            return nan;
        }
        needed = last->first * std::pow(last->second / accuracy, 1.0 / p.last);
        note += "beyond the table's finest resolution: extrapolated. ";
    }
    return std::ceil(needed - 1e-9);
}

} // namespace

Resolution resolutionFor(const AccuracyTable& table, const std::string& method, double tau,
                         double solidFraction, double cpdNow, double accuracy)
{
    Resolution r;
    r.method = method;
    r.source = table.source;
    r.errorNow = nan;
    r.cellsPerDiameterNeeded = nan;
    const std::vector<AccuracyPoint> mine = pointsOf(table, method);
    if (mine.empty())
    {
        r.note = "no measurements of " + method + " in the table";
        return r;
    }
    const std::vector<double> phis = solidFractionsOf(mine);
    const double phi = rowSolidFraction(phis, solidFraction);
    std::map<double, double> curve = errorCurve(mine, phi, tau);
    r.row = rowText(mine, method, phi, solidFraction, tau, r.note);
    if (curve.empty())
    {
        // A table of the user's whose rows at the two tau around the scene's
        // have no resolution in common
        r.note += "the table's rows at the relaxation times around tau " + num(tau)
                  + " have no resolution in common. ";
        return r;
    }
    for (auto& [c, e] : curve) e = std::max(std::abs(e), 1e-12);
    const ConvergenceOrders p = convergenceOrders(mine, phis, phi, tau, curve, r.note);
    if (std::isfinite(cpdNow) && cpdNow > 0.0) r.errorNow = errorAt(curve, p, cpdNow);
    r.cellsPerDiameterNeeded = resolutionNeeded(curve, p, accuracy, r.note);
    return r;
}

// ---- The check ----------------------------------------------------------------

namespace
{

//- The scene's lattice, when it has one: lbm::readFluid with the Mach limit
//  lifted, so that a scene above it is reported rather than refused
struct Lattice
{
    std::optional<lbm::FluidSettings> fluid;
    lbm::PeakVelocityEstimate peak;
};

//- The particles: the fine (the smallest free particle, the smallest of all
//  when none is free) and the bed (the largest fixed one, else the fine)
void describeParticles(const dem::Scene& scene, Numbers& n)
{
    n.particles = scene.particles.size();
    double fineR = inf, bedR = 0.0, fineRho = 0.0, solid = 0.0, smallestR = inf;
    double smallestRho = 0.0;
    for (const dem::ParticleSpec& p : scene.particles)
    {
        solid += colloid::sphereVolume(p.radius);
        if (p.radius < smallestR)
        {
            smallestR = p.radius;
            smallestRho = p.density;
        }
        if (p.fixed) bedR = std::max(bedR, p.radius);
        else
        {
            ++n.freeParticles;
            if (p.radius < fineR)
            {
                fineR = p.radius;
                fineRho = p.density;
            }
        }
    }
    if (n.freeParticles == 0)
    {
        fineR = smallestR;
        fineRho = smallestRho;
    }
    if (bedR == 0.0) bedR = fineR;
    n.fineRadius = fineR;
    n.bedRadius = bedR;
    n.particleDensity = fineRho;
    const Eigen::Vector3d L = scene.box.length();
    n.solidFraction = solid / (L[0] * L[1] * L[2]);
    n.smallestGap = n.freeParticles > 0 ? smallestFreeGap(scene) : nan;
}

//- The fluid: the lattice's, or in a dry scene that of the gravity
//  (buoyancy) and lubrication laws
Lattice describeFluid(const dem::Scene& scene, Numbers& n)
{
    const dem::ForceLaws& laws = scene.laws;
    Lattice lattice;
    n.hasFluid = lbm::hasFluid(scene);
    if (n.hasFluid)
    {
        dem::Scene probe = scene;
        n.maxMach = 0.1;
        if (probe.document["fluid"].contains("maxMach")
            && probe.document["fluid"]["maxMach"].is_number())
            n.maxMach = probe.document["fluid"]["maxMach"].get<double>();
        probe.document["fluid"]["maxMach"] = std::numeric_limits<double>::max();
        lattice.fluid = lbm::readFluid(probe);
        const lbm::FluidSettings& fluid = *lattice.fluid;
        lattice.fluid->maxMach = n.maxMach;
        lattice.peak = lbm::poiseuilleEstimate(probe, fluid);
        n.fluidDensity = fluid.units.rho;
        n.kinematicViscosity = fluid.units.nu;
        n.spacing = fluid.units.dx;
        n.tau = fluid.units.tau;
        n.latticeTimeStep = fluid.units.dt;
        n.solidCollision = collisionName(fluid.collision);
        n.cellsPerDiameterFine = 2.0 * n.fineRadius / n.spacing;
        n.cellsPerDiameterBed = 2.0 * n.bedRadius / n.spacing;
    }
    else
    {
        n.fluidDensity = laws.gravity ? laws.gravity->fluidDensity : 0.0;
        n.spacing = n.tau = n.latticeTimeStep = n.mach = n.maxMach = nan;
        n.cellsPerDiameterFine = n.cellsPerDiameterBed = nan;
    }
    const std::optional<lbm::FluidSettings>& fluid = lattice.fluid;
    n.dynamicViscosity = fluid              ? fluid->units.nu * fluid->units.rho
                         : laws.lubrication ? laws.lubrication->parameters.viscosity
                                            : nan;
    if (!fluid)
        n.kinematicViscosity = n.fluidDensity > 0.0 ? n.dynamicViscosity / n.fluidDensity : nan;
    return lattice;
}

//- The characteristic flow: the user's -velocity, else the Poiseuille peak
void describeFlow(const dem::Scene& scene, const Options& options, const Lattice& lattice,
                  Numbers& n)
{
    const Eigen::Vector3d L = scene.box.length();
    double closestWalls = inf;
    for (int a = 0; a < 3; ++a)
        if (!scene.box.periodic(a)) closestWalls = std::min(closestWalls, L[a]);
    if (options.velocity > 0.0)
    {
        n.hasFlow = true;
        n.velocity = options.velocity;
        n.velocitySource = "given (-velocity)";
        n.channelHeight = std::isfinite(closestWalls) ? closestWalls : L.minCoeff();
    }
    else if (lattice.fluid && lattice.peak.valid)
    {
        n.hasFlow = true;
        n.velocity = lattice.peak.velocity;
        n.channelHeight = lattice.peak.gap;
        n.velocitySource = "plane Poiseuille peak g H^2/(8 nu) between the closest walls "
                           "(an upper bound with particles in the channel)";
    }
    else
    {
        n.velocitySource = lattice.fluid ? "no drive along a periodic axis between walls: no "
                                           "estimate (give -velocity)"
                                         : "no fluid section: no flow";
        n.velocity = n.channelHeight = nan;
    }
    n.shearRate = n.hasFlow ? colloid::channelShearRate(n.velocity, n.channelHeight) : nan;
    if (lattice.fluid && n.hasFlow) n.mach = lattice.fluid->units.machNumber(n.velocity);
    else if (lattice.fluid) n.mach = nan;
}

//- The dimensionless numbers of the flow and the drag on the fine
void flowNumbers(const Options& options, Numbers& n)
{
    const double mu = n.dynamicViscosity, fineR = n.fineRadius;
    const double mass = n.particleDensity * colloid::sphereVolume(fineR);
    const double responseTime = mu > 0.0 ? mass / colloid::stokesDragCoefficient(mu, fineR) : nan;
    n.densityRatio = n.fluidDensity > 0.0 ? n.particleDensity / n.fluidDensity : nan;
    if (n.hasFlow && mu > 0.0)
    {
        n.reynolds = n.velocity * 2.0 * fineR / n.kinematicViscosity;
        n.stokes = responseTime * n.shearRate;
        n.peclet = colloid::pecletNumber(mu, n.shearRate, fineR, options.temperature);
        n.stokesDrag = colloid::stokesDragCoefficient(mu, fineR) * n.velocity;
        // A sphere touching a wall in a shear flow of rate gammaDot feels
        // 1.7005 times the Stokes drag of the velocity at its centre, gammaDot r
        // (Goldman, Cox and Brenner 1967); gammaDot is the Poiseuille wall
        // shear 4 u / H
        n.wallDrag = goldmanCoxBrenner * colloid::stokesDragCoefficient(mu, fineR) * fineR * 4.0
                     * n.velocity / n.channelHeight;
    }
    else n.reynolds = n.stokes = n.peclet = n.stokesDrag = n.wallDrag = nan;
}

//- The forces on the fine: its buoyant weight and the DLVO force between two
//  fines. Returns the largest DLVO attraction of the fine on a plate (0
//  without DLVO)
double fineForces(const dem::ForceLaws& laws, const Lattice& lattice, Numbers& n)
{
    const double fineR = n.fineRadius;
    const double g =
        laws.gravity ? laws.gravity->acceleration.norm() : colloid::constants::standardGravity;
    // Buoyancy: the gravity law's fluid, else the lattice's, else water (a
    // dry scene without gravity still sits in brine in the paper's eq (24))
    const double buoyancyRho = laws.gravity    ? laws.gravity->fluidDensity
                               : lattice.fluid ? n.fluidDensity
                                               : assumedFluidDensity;
    n.weight = colloid::buoyantWeight(fineR, n.particleDensity - buoyancyRho, g);
    double attractionOnPlate = 0.0;
    if (laws.dlvo)
    {
        const dem::DlvoLaw& d = *laws.dlvo;
        const colloid::DlvoParameters& dp = d.parameters;
        n.debyeLength = 1.0 / dp.inverseDebyeLength;
        n.dlvoCutoff = dp.cutoff;
        n.dlvoRange = d.range;
        const double psi = d.particlePotential;
        n.maxDlvo =
            dlvoExtremes(dp.cutoff, d.range, [&](double h) {
                return colloid::dlvoForceSphereSphere(dp, fineR, fineR, psi, psi, h).total();
            }).first;
        n.dlvoAtRange =
            std::abs(colloid::dlvoForceSphereSphere(dp, fineR, fineR, psi, psi, d.range).total());
        attractionOnPlate =
            dlvoExtremes(dp.cutoff, d.range, [&](double h) {
                return colloid::dlvoForceSpherePlate(dp, fineR, psi, d.wallPotential, h).total();
            }).second;
    }
    else n.debyeLength = n.dlvoCutoff = n.dlvoRange = n.maxDlvo = n.dlvoAtRange = nan;
    n.bond = laws.dlvo ? colloid::bondNumber(n.maxDlvo, n.weight) : nan;
    return attractionOnPlate;
}

//- The dislodgement number of eq (27)
void dislodgementNumber(const dem::ForceLaws& laws, double attractionOnPlate, Numbers& n)
{
    const double mu = n.dynamicViscosity, fineR = n.fineRadius;
    if (n.hasFlow && mu > 0.0)
    {
        n.heleShawLift = n.fluidDensity > 0.0 ? colloid::heleShawLift(
                             heleShawChi, n.fluidDensity, mu, fineR, n.velocity, n.channelHeight)
                                              : 0.0;
        n.retainingForce = attractionOnPlate + (laws.gravity ? n.weight : 0.0) - n.heleShawLift;
        n.dislodgement = n.retainingForce > 0.0 ? colloid::dislodgementNumber(
                             mu, fineR, n.velocity, n.channelHeight, n.retainingForce)
                                                : inf;
    }
    else n.heleShawLift = n.retainingForce = n.dislodgement = nan;
}

//- The largest inertia scale k each limit of sceneCheck.h allows for the
//  accuracy, from the scene's numbers (those of its own k) taken back to k = 1
InertiaAdvice inertiaAdvice(const dem::Scene& scene, const Options& options, double k,
                            double attractionOnPlate, const Numbers& n)
{
    InertiaAdvice a;
    a.scale = k;
    a.applies = n.hasFluid && n.hasFlow && n.dynamicViscosity > 0.0;
    if (!a.applies) return a;
    const double eps = options.accuracy;
    const double nu = n.kinematicViscosity * k, rho = n.fluidDensity / k;
    a.flowStartUp = n.channelHeight * n.channelHeight / (pi * pi * nu);
    a.wallLift = colloid::wallShearLift(rho, 4.0 * n.velocity / n.channelHeight, n.fineRadius);
    const double hold = attractionOnPlate + (scene.laws.gravity ? n.weight : 0.0);
    a.byReynolds = eps / (oseenCoefficient * n.reynolds / k);
    a.byStokes = eps / (n.stokes / k);
    a.byMach = n.maxMach / (n.mach / k);
    a.byStartUp = 1.0 + eps * scene.run.endTime / a.flowStartUp;
    a.byWallLift = 1.0 + eps * std::max(hold, n.wallDrag) / a.wallLift;
    const std::pair<double, const char*> limits[] = {{a.byReynolds, "Reynolds"},
                                                     {a.byStokes, "Stokes"},
                                                     {a.byMach, "Mach"},
                                                     {a.byStartUp, "start-up"},
                                                     {a.byWallLift, "wall lift"}};
    a.largest = inf;
    for (const auto& [bound, name] : limits)
    {
        if (bound < a.largest)
        {
            a.largest = bound;
            a.limit = name;
        }
    }
    a.largest = std::max(1.0, a.largest);
    std::ostringstream t;
    t << "k up to " << num(a.largest) << " (set by the " << a.limit << " limit) keeps the error "
      << "of the scaled inertia within " << num(100.0 * eps) << "%";
    if (a.largest < inertiaScaleWorthIt) t << ": the scene's inertia matters, keep k = 1";
    t << "; the scene runs k = " << num(k) << ".";
    a.text = t.str();
    return a;
}

//- The inertia scale of the scene's fluid section as given (1 without one);
//  lbm::readFluid (describeFluid) refuses one that is not a number >= 1
double sceneInertiaScale(const dem::Scene& scene)
{
    if (!lbm::hasFluid(scene)) return 1.0;
    const nlohmann::json& fluid = scene.document["fluid"];
    const bool given =
        fluid.is_object() && fluid.contains("inertiaScale") && fluid["inertiaScale"].is_number();
    return given ? fluid["inertiaScale"].get<double>() : 1.0;
}

//- The DEM step bounds of the system as the solvers build it, and the step
//  and sub-steps they take
void demStepBounds(const dem::Scene& scene, const Lattice& lattice, Numbers& n)
{
    {
        dem::Scene dry = scene;
        dry.run.timeStep = 0.0;
        const dem::DemSystem system = dem::buildSystem(dry);
        n.contactBound = system.contactStepBound(scene.run.lambda);
        n.lubricationBound = system.lubricationStepBound();
    }
    const double bound = std::min(n.contactBound, n.lubricationBound);
    if (lattice.fluid)
    {
        const int given = lattice.fluid->demSubSteps;
        n.subSteps = given > 0 ? given : dem::demSubStepCount(n.latticeTimeStep, bound);
        n.demStep = n.latticeTimeStep / n.subSteps;
    }
    else
    {
        n.demStep = scene.run.timeStep;
        n.subSteps = nan;
    }
    if (scene.laws.lubrication)
    {
        n.lubricationInnerCutoff = scene.laws.lubrication->parameters.innerCutoff;
        n.lubricationOuterRange = scene.laws.lubrication->parameters.outerRange;
    }
    else n.lubricationInnerCutoff = n.lubricationOuterRange = nan;
}

//- What the run would meet: a step above a bound, Mach above the limit, an
//  unresolved fine, a double layer inside the cut-off or cut by the range
std::vector<std::string> runWarnings(const dem::Scene& scene, const Lattice& lattice,
                                     const Numbers& n)
{
    const dem::ForceLaws& laws = scene.laws;
    const bool fluid = bool(lattice.fluid);
    const double bound = std::min(n.contactBound, n.lubricationBound);
    std::vector<std::string> warn;
    if (n.demStep > bound * (1.0 + 1e-12))
    {
        warn.push_back(
            "the DEM step " + num(n.demStep) + " s exceeds the bound " + num(bound)
            + " s (eq (14): " + num(n.contactBound) + " s, lubrication: " + num(n.lubricationBound)
            + " s)"
            + (scene.run.allowStepAboveBound ? "; allowed by time.allowStepAboveBound" : ""));
    }
    if (fluid && n.hasFlow && n.mach > n.maxMach)
    {
        warn.push_back("the lattice Mach number " + num(n.mach)
                       + " of the peak velocity exceeds "
                         "fluid.maxMach = "
                       + num(n.maxMach) + ": lbmDem refuses the scene");
    }
    if (fluid && n.cellsPerDiameterFine < 4.0)
    {
        warn.push_back("the fine has " + num(n.cellsPerDiameterFine)
                       + " cells per diameter: "
                         "below 4 the immersed boundary does not resolve it");
    }
    if (fluid && n.lubricationBound < n.contactBound)
    {
        warn.push_back("lubrication sets the DEM step: " + num(n.lubricationBound)
                       + " s against eq (14)'s " + num(n.contactBound)
                       + " s (h_min = " + num(n.lubricationInnerCutoff)
                       + " m); forces.lubrication.integration \"implicit\" leaves it to eq (14)");
    }
    if (laws.dlvo && n.debyeLength < n.dlvoCutoff)
    {
        warn.push_back("the Debye length " + num(n.debyeLength) + " m is below the DLVO cut-off "
                       + num(n.dlvoCutoff)
                       + " m: the double layer decays inside the "
                         "cut-off, where the force is held constant");
    }
    if (laws.dlvo && n.dlvoAtRange > negligibleFraction * n.maxDlvo)
    {
        warn.push_back("the DLVO force at its range " + num(n.dlvoRange) + " m is "
                       + num(100.0 * n.dlvoAtRange / n.maxDlvo)
                       + "% of its largest: the range "
                         "truncates it");
    }
    return warn;
}

//- Brownian motion: the Peclet number of eq (25), or without a flow the
//  thermal energy against the work of gravity over a radius and the DLVO
//  well at the cut-off
Verdict brownianVerdict(const dem::ForceLaws& laws, const Options& options, const Numbers& n)
{
    const double kT = colloid::constants::boltzmann * options.temperature;
    const double fineR = n.fineRadius;
    Verdict v{"Brownian motion", false, false, "", ""};
    std::ostringstream why;
    if (n.hasFlow)
    {
        v.matters = !(n.peclet >= brownianPeclet);
        why << "Pe = " << num(n.peclet) << " (eq (25), T = " << options.temperature
            << " K), threshold " << brownianPeclet;
    }
    else
    {
        const double wellDepth =
            laws.dlvo ? std::abs(colloid::dlvoEnergySphereSphere(
                laws.dlvo->parameters, fineR, fineR, laws.dlvo->particlePotential,
                laws.dlvo->particlePotential, laws.dlvo->parameters.cutoff))
                      : 0.0;
        const double gravityWork = laws.gravity ? n.weight * fineR : 0.0;
        const double ratio = std::max(wellDepth, gravityWork) / kT;
        v.matters = !(ratio >= brownianPeclet);
        why << "no flow: the larger of the DLVO energy at the cut-off (" << num(wellDepth)
            << " J) and the buoyant weight times a radius (" << num(gravityWork) << " J) is "
            << num(ratio) << " k_B T, threshold " << brownianPeclet;
    }
    v.advice = v.matters ? "missing (not modelled)" : "not modelled (fine)";
    v.reason = why.str();
    return v;
}

//- Gravity: negligible below 1% of the largest DLVO force and of the drag
Verdict gravityVerdict(const dem::ForceLaws& laws, const Numbers& n)
{
    Verdict v{"gravity", bool(laws.gravity), true, "", ""};
    const bool belowDlvo = laws.dlvo && n.weight < negligibleFraction * n.maxDlvo;
    const bool belowDrag = !n.hasFlow || n.weight < negligibleFraction * n.stokesDrag;
    v.matters = !(belowDlvo && belowDrag);
    std::ostringstream why;
    why << "buoyant weight " << num(n.weight) << " N; Bo = " << num(n.bond)
        << " (eq (24), negligible above " << 1.0 / negligibleFraction << ")";
    if (n.hasFlow)
        why << "; weight / Stokes drag 6 pi mu r u = " << num(n.weight / n.stokesDrag)
            << " (negligible below " << negligibleFraction << ")";
    v.reason = why.str();
    v.advice = advise(v.active, v.matters);
    return v;
}

//- DLVO: negligible below 1% of the weight, which every particle feels; not
//  of the drag: a fine sheltered in a bed or a pocket feels much less of it
//  than one exposed to the flow, and DLVO is what holds it
Verdict dlvoVerdict(const dem::ForceLaws& laws, const Numbers& n)
{
    Verdict v{"DLVO", bool(laws.dlvo), true, "", ""};
    std::ostringstream why;
    if (laws.dlvo)
    {
        const double weight = laws.gravity ? n.weight : 0.0;
        v.matters = !(weight > 0.0 && n.maxDlvo < negligibleFraction * weight);
        why << "largest |F| " << num(n.maxDlvo) << " N (at the cut-off h_c = " << num(n.dlvoCutoff)
            << " m, Debye length " << num(n.debyeLength)
            << " m = " << num(n.debyeLength / n.dlvoCutoff) << " h_c); against the weight "
            << num(weight) << " N (negligible below " << negligibleFraction << " of it)";
        if (n.hasFlow && n.maxDlvo < negligibleFraction * n.wallDrag)
            why << "; the drag on an exposed fine at the wall, " << num(n.wallDrag)
                << " N, detaches it regardless, but DLVO still holds the sheltered ones";
    }
    else
    {
        v.matters = false;
        why << "no DLVO parameters in the scene to judge it by";
    }
    v.reason = why.str();
    v.advice = advise(v.active, v.matters);
    return v;
}

//- Lubrication: gaps above a cell are resolved by the lattice, and eq (23)
//  adds nothing beyond h_N; what pulls a free particle onto a surface keeps
//  it on (a flow along the walls carries it parallel to them)
Verdict lubricationVerdict(const dem::ForceLaws& laws, bool fluid, bool attraction,
                           const Numbers& n)
{
    Verdict v{"lubrication", bool(laws.lubrication), true, "", ""};
    std::ostringstream why;
    double resolved = fluid ? n.spacing : 0.0;
    if (laws.lubrication) resolved = std::max(resolved, n.lubricationOuterRange);
    const bool closing = attraction || bool(laws.gravity);
    if (n.freeParticles == 0)
    {
        v.matters = false;
        why << "no particle moves";
    }
    else if (!(resolved > 0.0))
    {
        v.matters = false;
        why << "no fluid and no lubrication range: nothing to judge the gaps by";
    }
    else
    {
        v.matters = n.smallestGap < resolved || closing;
        why << "smallest gap of a free particle " << num(n.smallestGap) << " m against "
            << num(resolved) << " m (" << (fluid ? "a cell" : "")
            << (fluid && laws.lubrication ? ", " : "") << (laws.lubrication ? "h_N" : "") << ")";
        if (closing)
            why << "; " << (attraction ? "DLVO attraction" : "gravity") << " can close the gaps";
    }
    if (laws.lubrication)
        why << "; its step bound " << num(n.lubricationBound)
            << " s (eq (14): " << num(n.contactBound) << " s)";
    v.reason = why.str();
    v.advice = advise(v.active, v.matters);
    return v;
}

Verdict contactVerdict(const dem::ForceLaws& laws, const Numbers& n)
{
    Verdict v{"contact", bool(laws.contact), n.freeParticles > 0, "", ""};
    v.reason = n.freeParticles > 0 ? "free particles can touch" : "no particle moves";
    v.advice = advise(v.active, v.matters);
    return v;
}

Verdict fluidVerdict(const Lattice& lattice, const Numbers& n)
{
    const auto& fluid = lattice.fluid;
    const bool drive = fluid && fluid->drive != lbm::FluidSettings::Drive::none;
    Verdict v{"fluid", n.hasFluid, n.hasFluid && (drive || n.freeParticles > 0), "", ""};
    v.reason = !n.hasFluid           ? "DEM only by the scene's choice (no drag on the particles)"
               : drive               ? "a driven flow"
               : n.freeParticles > 0 ? "no drive, but free particles move the fluid"
                                     : "no drive and no particle moves: the lattice adds "
                                       "nothing (a scene without a fluid section runs DEM only)";
    v.advice = advise(v.active, v.matters);
    return v;
}

//- The accuracy table asked for, else the study's when found (the built-in
//  one, with a warning, when that is unreadable), else the built-in one
AccuracyTable accuracyTable(const Options& options, std::vector<std::string>& warnings)
{
    if (options.accuracyTable.empty()) return builtInAccuracyTable();
    try
    {
        return readAccuracyTable(options.accuracyTable);
    }
    catch (const std::runtime_error& e)
    {
        if (!options.accuracyTableFound) throw;
        // The study's table, found rather than asked for, may be half
        // written while the study runs: the built-in one
        warnings.push_back(std::string(e.what()) + ": the built-in table is used");
        return builtInAccuracyTable();
    }
}

//- The resolution for the requested accuracy of each method the scene runs
//  with: lbmDem's operator, and resolvedDemFoam for an OpenFOAM case
std::vector<Resolution> resolutions(const Options& options, const Lattice& lattice,
                                    const Numbers& n, std::vector<std::string>& warnings)
{
    const bool fluid = bool(lattice.fluid);
    if (!fluid && !options.openFoamCase) return {};
    const AccuracyTable table = accuracyTable(options, warnings);
    std::vector<std::string> methods;
    if (fluid) methods.push_back(n.solidCollision);
    if (options.openFoamCase) methods.push_back("resolvedDemFoam");
    std::vector<Resolution> result;
    for (const std::string& m : methods)
    {
        Resolution r = resolutionFor(table, m, fluid ? n.tau : 0.0, n.solidFraction,
                                     n.cellsPerDiameterFine, options.accuracy);
        if (r.row.empty() && table.source != builtInAccuracyTable().source)
        {
            // The study's table has no such method: the built-in one
            r = resolutionFor(builtInAccuracyTable(), m, fluid ? n.tau : 0.0, n.solidFraction,
                              n.cellsPerDiameterFine, options.accuracy);
            r.note = "not in " + table.source + ": " + r.note;
        }
        result.push_back(r);
    }
    return result;
}

} // namespace

Report checkScene(const dem::Scene& given, const Options& options)
{
    // The scene as it runs: its inertia scale applied to the particles and
    // gravity (the fluid's part is lbm::readFluid's)
    const double k = sceneInertiaScale(given);
    dem::Scene scene = given;
    dem::scaleInertia(scene, k);
    Report report;
    report.scene = scene.file;
    report.options = options;
    if (scene.document.contains("description") && scene.document["description"].is_string())
        report.description = scene.document["description"].get<std::string>();
    Numbers& n = report.numbers;
    const dem::ForceLaws& laws = scene.laws;

    describeParticles(scene, n);
    const Lattice lattice = describeFluid(scene, n);
    describeFlow(scene, options, lattice, n);
    flowNumbers(options, n);
    const double attractionOnPlate = fineForces(laws, lattice, n);
    dislodgementNumber(laws, attractionOnPlate, n);
    demStepBounds(scene, lattice, n);
    report.warnings = runWarnings(scene, lattice, n);
    report.inertia = inertiaAdvice(scene, options, k, attractionOnPlate, n);
    if (report.inertia.applies && k > report.inertia.largest)
    {
        report.warnings.push_back("fluid.inertiaScale " + num(k) + " is above the largest "
                                  + num(report.inertia.largest) + " for the accuracy (the "
                                  + report.inertia.limit + " limit)");
    }

    report.verdicts.push_back(brownianVerdict(laws, options, n));
    report.verdicts.push_back(gravityVerdict(laws, n));
    report.verdicts.push_back(dlvoVerdict(laws, n));
    report.verdicts.push_back(
        lubricationVerdict(laws, bool(lattice.fluid), attractionOnPlate > 0.0, n));
    report.verdicts.push_back(contactVerdict(laws, n));
    report.verdicts.push_back(fluidVerdict(lattice, n));

    report.resolutions = resolutions(options, lattice, n, report.warnings);
    if (n.hasFluid && n.freeParticles > 0 && n.smallestGap < n.spacing
        && !options.movingContactTable.empty())
    {
        // A bad table stops the check: it was asked for or is the study's own
        report.movingContact =
            movingContactAdvice(readMovingContactTable(options.movingContactTable),
                                options.accuracy, options.movingContactTable);
    }
    return report;
}

const Verdict& verdict(const Report& report, const std::string& physics)
{
    for (const Verdict& v : report.verdicts)
        if (v.physics == physics) return v;
    throw std::out_of_range("sceneCheck: no verdict about " + physics);
}

// ---- Output -------------------------------------------------------------------

namespace
{

struct Row
{
    const char* name;
    const char* key;
    double value;
    const char* unit;
    const char* what;
};

std::vector<Row> rows(const Numbers& n)
{
    return {
        {"particles (free)", "freeParticles", double(n.freeParticles), "", "free particles of all"},
        {"fine radius r_s", "fineRadius_m", n.fineRadius, "m", "the smallest free particle"},
        {"bed radius", "bedRadius_m", n.bedRadius, "m", "the largest fixed particle"},
        {"solid fraction", "solidFraction", n.solidFraction, "", "particle volume / box volume"},
        {"smallest gap", "smallestGap_m", n.smallestGap, "m", "of a free particle to a surface"},
        {"peak velocity u", "velocity_m_s", n.velocity, "m/s", "characteristic flow (below)"},
        {"channel height H", "channelHeight_m", n.channelHeight, "m", "closest walls"},
        {"shear rate", "shearRate_1_s", n.shearRate, "1/s", "u / (H/2), as for eq (25)"},
        {"particle Reynolds Re_p", "reynolds", n.reynolds, "", "u 2 r_s / nu"},
        {"Stokes St", "stokes", n.stokes, "", "t_p gammaDot, t_p = m / (6 pi mu r_s)"},
        {"Peclet Pe", "peclet", n.peclet, "", "eq (25), 6 pi mu gammaDot r_s^3 / (k_B T)"},
        {"Bond Bo", "bond", n.bond, "", "eq (24), max |F_DLVO| / buoyant weight"},
        {"dislodgement eps", "dislodgement", n.dislodgement, "", "eq (27), mu r_s^2 u / (H F_N)"},
        {"density ratio", "densityRatio", n.densityRatio, "", "rho_p / rho_f"},
        {"buoyant weight", "weight_N", n.weight, "N", "eq (10)"},
        {"Stokes drag", "stokesDrag_N", n.stokesDrag, "N", "6 pi mu r_s u (a fine in the bulk)"},
        {"drag at the wall", "wallDrag_N", n.wallDrag, "N",
         "1.7 6 pi mu r_s^2 (4 u / H) (a fine on a wall, Goldman et al. 1967)"},
        {"largest DLVO force", "maxDlvo_N", n.maxDlvo, "N", "two fines, cut-off to range"},
        {"DLVO at its range", "dlvoAtRange_N", n.dlvoAtRange, "N", "two fines"},
        {"Hele-Shaw lift", "heleShawLift_N", n.heleShawLift, "N", "eq (9), chi = 1190"},
        {"retaining force F_N", "retainingForce_N", n.retainingForce, "N",
         "DLVO attraction on a plate + weight - lift"},
        {"Debye length", "debyeLength_m", n.debyeLength, "m", "1 / kappa"},
        {"DLVO cut-off h_c", "dlvoCutoff_m", n.dlvoCutoff, "m", "force held below it"},
        {"DLVO range", "dlvoRange_m", n.dlvoRange, "m", "force neglected beyond it"},
        {"lattice spacing dx", "spacing_m", n.spacing, "m", ""},
        {"tau", "tau", n.tau, "", "BGK relaxation time"},
        {"lattice step dt", "latticeTimeStep_s", n.latticeTimeStep, "s", "eq (19)"},
        {"lattice Mach", "mach", n.mach, "", "of u; limit fluid.maxMach"},
        {"fluid.maxMach", "maxMach", n.maxMach, "", ""},
        {"cells per diameter (fine)", "cellsPerDiameterFine", n.cellsPerDiameterFine, "",
         "2 r_s / dx"},
        {"cells per diameter (bed)", "cellsPerDiameterBed", n.cellsPerDiameterBed, "", ""},
        {"eq (14) bound", "contactBound_s", n.contactBound, "s", "lambda sqrt(min m / k_n)"},
        {"lubrication bound", "lubricationBound_s", n.lubricationBound, "s",
         "min m / sum c(h_min)"},
        {"DEM step", "demStep_s", n.demStep, "s", "time.step, or dt / sub-steps"},
        {"DEM sub-steps", "subSteps", n.subSteps, "", "per lattice step"},
        {"lubrication h_min", "lubricationInnerCutoff_m", n.lubricationInnerCutoff, "m", ""},
        {"lubrication h_N", "lubricationOuterRange_m", n.lubricationOuterRange, "m", ""},
    };
}

nlohmann::json jsonNumber(double x)
{
    if (std::isnan(x)) return nullptr;
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    return x;
}

} // namespace

namespace
{

//- Text for a Markdown table cell: a '|' would end the cell
std::string cell(const std::string& text)
{
    std::string out;
    for (const char c : text)
    {
        if (c == '|') out += '\\';
        out += c;
    }
    return out;
}

} // namespace

std::string markdown(const Report& report)
{
    const Numbers& n = report.numbers;
    std::ostringstream s;
    s << "# Scene check: `" << report.scene << "`\n\n";
    if (!report.description.empty()) s << report.description << "\n\n";
    s << "Fluid: " << (n.hasFluid ? "lattice (`fluid` section)" : "none (DEM only)")
      << ". Flow: " << n.velocitySource << ". Temperature " << report.options.temperature
      << " K.\n\n";
    s << "| quantity | value | unit | meaning |\n| --- | --- | --- | --- |\n";
    for (const Row& r : rows(n))
        s << "| " << cell(r.name) << " | " << num(r.value) << " | " << r.unit << " | "
          << cell(r.what) << " |\n";
    s << "\n## Physics\n\n| physics | in the scene | advice | why |\n| --- | --- | --- | --- |\n";
    for (const Verdict& v : report.verdicts)
        s << "| " << v.physics << " | " << (v.active ? "on" : "off") << " | **" << v.advice
          << "** | " << cell(v.reason) << " |\n";
    if (!report.resolutions.empty())
    {
        s << "\n## Resolution for " << 100.0 * report.options.accuracy << "% drag accuracy\n\n";
        for (const Resolution& r : report.resolutions)
        {
            s << "- " << r.method << ": estimated error now " << num(100.0 * r.errorNow, 2)
              << "% at " << num(n.cellsPerDiameterFine) << " cells per diameter; needs "
              << num(r.cellsPerDiameterNeeded) << " cells per diameter (row: " << r.row << "). "
              << r.note << "Source: " << r.source << ".\n";
        }
    }
    if (report.movingContact.applies)
    {
        s << "\n## Moving contact for " << 100.0 * report.options.accuracy << "% accuracy\n\n"
          << report.movingContact.text << " Source: " << report.movingContact.source << ".\n";
    }
    if (report.inertia.applies)
    {
        const InertiaAdvice& a = report.inertia;
        s << "\n## Inertia scale for " << 100.0 * report.options.accuracy << "% accuracy\n\n"
          << a.text << " Each limit at k = 1 (sceneCheck.h):\n\n"
          << "| limit | largest k | from |\n| --- | --- | --- |\n"
          << "| Reynolds | " << num(a.byReynolds) << " | (3/16) Re_p k (Oseen) |\n"
          << "| Stokes | " << num(a.byStokes) << " | St k |\n"
          << "| Mach | " << num(a.byMach) << " | k Ma against fluid.maxMach |\n"
          << "| start-up | " << num(a.byStartUp)
          << " | (k - 1) H^2/(pi^2 nu), H^2/(pi^2 nu) = " << num(a.flowStartUp)
          << " s, against the end time (a steady answer: the run k "
          << "times longer instead) |\n"
          << "| wall lift | " << num(a.byWallLift)
          << " | (k - 1) 0.576 rho (4u/H)^2 r_s^4 (Leighton and Acrivos 1985) = (k - 1) "
          << num(a.wallLift) << " N, against the larger of the hold and the drag at the wall |\n";
    }
    if (!report.warnings.empty())
    {
        s << "\n## Warnings\n\n";
        for (const std::string& w : report.warnings) s << "- " << w << "\n";
    }
    return s.str();
}

nlohmann::json toJson(const Report& report)
{
    nlohmann::json j;
    j["scene"] = report.scene;
    j["description"] = report.description;
    j["temperature_K"] = report.options.temperature;
    j["accuracy"] = report.options.accuracy;
    j["hasFluid"] = report.numbers.hasFluid;
    j["hasFlow"] = report.numbers.hasFlow;
    j["velocitySource"] = report.numbers.velocitySource;
    j["particles"] = report.numbers.particles;
    j["solidCollision"] = report.numbers.solidCollision;
    for (const Row& r : rows(report.numbers)) j["numbers"][r.key] = jsonNumber(r.value);
    for (const Verdict& v : report.verdicts)
    {
        j["physics"][v.physics] = {{"active", v.active},
                                   {"matters", v.matters},
                                   {"advice", v.advice},
                                   {"reason", v.reason}};
    }
    j["resolution"] = nlohmann::json::array();
    for (const Resolution& r : report.resolutions)
    {
        j["resolution"].push_back({{"method", r.method},
                                   {"source", r.source},
                                   {"row", r.row},
                                   {"errorNow", jsonNumber(r.errorNow)},
                                   {"cellsPerDiameterNeeded", jsonNumber(r.cellsPerDiameterNeeded)},
                                   {"note", r.note}});
    }
    j["warnings"] = report.warnings;
    if (report.inertia.applies)
    {
        const InertiaAdvice& a = report.inertia;
        j["inertia"] = {{"scale", a.scale},
                        {"largest", jsonNumber(a.largest)},
                        {"limit", a.limit},
                        {"byReynolds", jsonNumber(a.byReynolds)},
                        {"byStokes", jsonNumber(a.byStokes)},
                        {"byMach", jsonNumber(a.byMach)},
                        {"byStartUp", jsonNumber(a.byStartUp)},
                        {"byWallLift", jsonNumber(a.byWallLift)},
                        {"flowStartUp_s", jsonNumber(a.flowStartUp)},
                        {"wallLift_N", jsonNumber(a.wallLift)},
                        {"advice", a.text}};
    }
    if (report.movingContact.applies)
        j["movingContact"] = {{"advice", report.movingContact.text},
                              {"source", report.movingContact.source}};
    return j;
}

} // namespace fines::sceneCheck
