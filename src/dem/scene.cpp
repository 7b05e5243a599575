#include "dem/scene.h"
#include "dem/memoryBudget.h"
#include "dem/neighbourList.h"
#include "dem/sceneDefaults.h"

#include "colloid/constants.h"
#include "colloid/electricDoubleLayer.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fines::dem
{

namespace
{

//- box.wallVelocity: {"z": {"lo": [..], "hi": [..]}, ...}, wall axes only,
//  each side optional (at rest), each velocity in the wall's plane
void readWallVelocities(const SceneSection& box, Box& b)
{
    const std::optional<SceneSection> walls = box.optionalSection("wallVelocity");
    if (!walls) return;
    walls->allowOnly({"x", "y", "z"});
    for (int a = 0; a < 3; ++a)
    {
        const std::string axis(1, "xyz"[a]);
        if (!walls->has(axis)) continue;
        if (b.periodic(a))
        {
            walls->fail(axis, "the " + axis
                                  + " axis is periodic (box.boundaries): only a \"wall\" axis "
                                    "has wall velocities");
        }
        const SceneSection side = walls->section(axis);
        side.allowOnly({"lo", "hi"});
        for (int upper = 0; upper < 2; ++upper)
        {
            const char* key = upper ? "hi" : "lo";
            const Eigen::Vector3d u =
                side.vector(key, "velocity of the wall [m/s]", Eigen::Vector3d::Zero());
            if (u[a] != 0.0)
            {
                std::ostringstream msg;
                msg << "a wall moves in its own plane: the " << axis
                    << " component (normal to the wall) must be 0, got " << u[a] << " m/s";
                side.fail(key, msg.str());
            }
            b.wallVelocity[std::size_t(2 * a + upper)] = u;
        }
    }
}

Box readBox(const SceneSection& s)
{
    s.allowOnly({"lo", "hi", "boundaries", "wallVelocity"});
    Box box;
    box.lo = s.vector("lo", "lower corner [m]");
    box.hi = s.vector("hi", "upper corner [m]");
    for (int a = 0; a < 3; ++a)
    {
        if (!(box.hi[a] > box.lo[a]))
        {
            s.fail("hi", std::string("must exceed lo along ") + "xyz"[a]);
        }
    }
    const std::size_t n = s.arraySize("boundaries");
    const auto& list = s.json().at("boundaries");
    if (n != 3) s.fail("boundaries", "expected three entries, one per axis");
    for (int a = 0; a < 3; ++a)
    {
        const auto& b = list[a];
        if (!b.is_string() || (b != "periodic" && b != "wall"))
        {
            s.fail("boundaries", std::string("entry ") + "xyz"[a]
                                     + " must be \"periodic\" or \"wall\", got " + b.dump());
        }
        box.boundary[a] = b == "periodic" ? Boundary::periodic : Boundary::wall;
    }
    readWallVelocities(s, box);
    return box;
}

ContactLaw readContact(const SceneSection& material)
{
    ContactLaw c;
    c.normalStiffness = material.positive("normalStiffness", "normal stiffness k_n [N/m]");
    c.tangentialStiffness =
        material.nonNegative("tangentialStiffness", "tangential stiffness k_t [N/m]",
                             defaults::tangentialStiffness(c.normalStiffness));
    c.friction = material.nonNegative("friction", "Coulomb friction coefficient [-]", 0.0);
    c.restitution = material.number("restitution", "coefficient of restitution [-]", 1.0);
    if (!(c.restitution > 0.0 && c.restitution <= 1.0))
    {
        material.fail("restitution", "expected a number in (0, 1]");
    }
    return c;
}

//- A JSON object read through the section interface: SceneSection's checks
//  and messages ("file: path.key: message")
class JsonLookup : public SectionLookup
{
  public:
    explicit JsonLookup(const SceneSection& s) : s_(s) {}

    void allowOnly(std::initializer_list<const char*> keys) const override { s_.allowOnly(keys); }
    bool has(const std::string& key) const override { return s_.has(key); }
    double number(const std::string& key, const std::string& what) const override
    {
        return s_.number(key, what);
    }
    double positive(const std::string& key, const std::string& what) const override
    {
        return s_.positive(key, what);
    }
    double nonNegative(const std::string& key, const std::string& what) const override
    {
        s_.number(key, what); // the message for a missing key
        return s_.nonNegative(key, what, 0.0);
    }
    std::string oneOf(std::initializer_list<const char*> keys) const override
    {
        return s_.oneOf(keys);
    }
    std::string word(const std::string& key,
                     std::initializer_list<const char*> allowed) const override
    {
        return s_.word(key, allowed);
    }
    void fail(const std::string& key, const std::string& message) const override
    {
        s_.fail(key, message);
    }

  private:
    const SceneSection& s_;
};

//- The corrected model's cell: cellSize, else the fluid's spacing, else an
//  error naming forces.lubrication.model
double correctedCell(const SceneSection& s, const std::optional<SceneSection>& fluid)
{
    if (s.has("cellSize")) return s.positive("cellSize", "cell size of the cut-offs [m]");
    if (fluid && fluid->has("spacing")) return fluid->positive("spacing", "lattice spacing dx [m]");
    s.fail("model", "\"corrected\" gives its cut-offs in cells: the scene needs "
                    "fluid.spacing or forces.lubrication.cellSize [m]");
    return 0.0;
}

LubricationLaw readLubrication(const SceneSection& s, double smallestRadius,
                               const std::optional<SceneSection>& fluid)
{
    LubricationLaw l;
    const bool corrected = s.has("model") && s.word("model", {"paper", "corrected"}) == "corrected";
    if (!corrected) s.allowOnly({"model", "viscosity", "innerCutoff", "outerRange", "integration"});
    l.parameters.viscosity = s.positive("viscosity", "dynamic viscosity [Pa s]");
    // A zero h_min makes eq (23) infinite at contact, and the DEM step bound zero
    l.parameters.innerCutoff = s.positive("innerCutoff", "inner cut-off h_min [m]",
                                          defaults::lubricationInnerCutoff(smallestRadius));
    if (corrected)
    {
        s.allowOnly({"model", "viscosity", "innerCutoff", "normalCutoff", "tangentialCutoff",
                     "pairTangentialCutoff", "normalGapOffset", "pocketDeficit", "pocketRange",
                     "cellSize", "integration"});
        readCorrectedLubrication(JsonLookup(s), correctedCell(s, fluid), l);
        l.implicit = readLubricationIntegration(JsonLookup(s));
        return l;
    }
    l.parameters.outerRange = s.positive("outerRange", "outer range h_N [m]");
    if (!(l.parameters.outerRange > l.parameters.innerCutoff))
    {
        s.fail("outerRange", "must exceed innerCutoff");
    }
    l.implicit = readLubricationIntegration(JsonLookup(s));
    return l;
}

std::vector<ParticleSpec> readParticles(const SceneSection& root, double defaultDensity)
{
    std::vector<ParticleSpec> particles;
    const std::size_t n = root.arraySize("particles");
    if (n == 0) root.fail("particles", "the scene has no particles");
    particles.reserve(n);
    for (std::size_t k = 0; k < n; ++k)
    {
        const SceneSection p = root.element("particles", k);
        p.allowOnly({"id", "radius", "density", "position", "velocity", "angularVelocity", "fixed",
                     "appliedForce", "appliedTorque", "lockTranslation", "lockRotation"});
        ParticleSpec spec;
        spec.id = p.has("id") ? p.integer("id", "particle id") : long(k);
        spec.radius = p.positive("radius", "radius [m]");
        spec.density =
            p.has("density") ? p.positive("density", "density [kg/m^3]") : defaultDensity;
        if (!(spec.density > 0.0))
        {
            p.fail("density", "no density: give one here or material.density [kg/m^3]");
        }
        spec.position = p.vector("position", "centre [m]");
        spec.velocity = p.vector("velocity", "velocity [m/s]", Vector3::Zero());
        spec.angularVelocity =
            p.vector("angularVelocity", "angular velocity [rad/s]", Vector3::Zero());
        spec.fixed = p.boolean("fixed", false);
        spec.appliedForce = p.vector("appliedForce", "applied force [N]", Vector3::Zero());
        spec.appliedTorque = p.vector("appliedTorque", "applied torque [N m]", Vector3::Zero());
        spec.lockTranslation = p.boolean("lockTranslation", false);
        spec.lockRotation = p.boolean("lockRotation", false);
        particles.push_back(spec);
    }
    return particles;
}

RunControl readRun(const SceneSection& time, const std::optional<SceneSection>& output,
                   bool hasFluid)
{
    time.allowOnly({"step", "end", "lambda", "allowStepAboveBound"});
    RunControl r;
    // With a fluid section the step may follow from the lattice (eq (19));
    // 0 then means "not given"
    r.timeStep = hasFluid && !time.has("step") ? 0.0 : time.positive("step", "DEM time step [s]");
    r.endTime = time.positive("end", "end time [s]");
    r.lambda = time.positive("lambda", "lambda of eq (14) [-]", defaults::lambda);
    r.allowStepAboveBound = time.boolean("allowStepAboveBound", false);
    r.outputInterval = r.endTime / 100.0;
    if (output)
    {
        // checkpointInterval [s] is lbmDem's (checked here, read by lbmDem
        // from the document)
        output->allowOnly({"interval", "directory", "progressInterval", "checkpointInterval"});
        if (output->has("checkpointInterval"))
        {
            output->positive("checkpointInterval", "checkpoint interval [s]");
        }
        r.outputInterval = output->positive("interval", "output interval [s]", r.outputInterval);
        if (output->has("directory"))
        {
            const auto& d = output->json().at("directory");
            if (!d.is_string()) output->fail("directory", "expected a folder name");
            r.outputDirectory = d.get<std::string>();
        }
        r.progressInterval =
            output->positive("progressInterval", "wall-clock seconds between progress lines", 5.0);
    }
    return r;
}

// The run-time checks of DemSystem::step (DemChecks); the defaults are
// DemChecks'
DemChecks readChecks(const SceneSection& checks)
{
    checks.allowOnly({"energy", "energyTolerance", "maxOverlapFraction"});
    DemChecks c;
    c.energy = checks.boolean("energy", c.energy);
    c.energyTolerance = checks.positive(
        "energyTolerance", "tolerance of the energy ledger, a fraction of the energy scale [-]",
        c.energyTolerance);
    c.maxOverlapFraction = checks.nonNegative(
        "maxOverlapFraction", "largest contact overlap, a fraction of the smaller radius [-]",
        c.maxOverlapFraction);
    return c;
}

std::string particleName(const Scene& scene, std::size_t k)
{
    return "particles[" + std::to_string(k) + "] (id " + std::to_string(scene.particles[k].id)
           + ")";
}

} // namespace

bool readLubricationIntegration(const SectionLookup& s)
{
    return s.has("integration") && s.word("integration", {"explicit", "implicit"}) == "implicit";
}

void readCorrectedLubrication(const SectionLookup& s, double cell, LubricationLaw& l)
{
    LubricationLaw::CorrectedCells c;
    c.normalCutoff = s.nonNegative("normalCutoff", "normal cut-off [cells]",
                                   defaults::lubricationNormalCutoffCells);
    c.tangentialCutoff = s.nonNegative("tangentialCutoff", "tangential cut-off [cells]",
                                       defaults::lubricationTangentialCutoffCells);
    c.normalGapOffset = s.nonNegative(
        "normalGapOffset", "widening of the resolved gap per sphere surface [cells]", 0.0);
    if (c.normalGapOffset > 0.0 && !(c.normalCutoff > 0.0))
    {
        s.fail("normalGapOffset", "the widened-gap form acts below normalCutoff, its range; "
                                  "normalCutoff is 0 (the normal part off)");
    }
    if (s.has("pairTangentialCutoff"))
    {
        c.pairTangentialCutoff =
            s.nonNegative("pairTangentialCutoff", "tangential cut-off between two spheres [cells]");
    }
    c.pocketDeficit = s.nonNegative("pocketDeficit", "length of the pocket term [cells]", 0.0);
    if (c.pocketDeficit > 0.0)
    {
        c.pocketRange = s.positive("pocketRange", "range of the pocket term [cells]");
    }
    else if (s.has("pocketRange"))
    {
        s.fail("pocketRange", "the range of the pocket term, which pocketDeficit > 0 switches on");
    }
    l.setCorrected(c, cell);
}

DlvoLaw readDlvoLaw(const SectionLookup& s, double smallestRadius)
{
    s.allowOnly({"hamaker", "debyeLength", "salinity", "valence", "relativePermittivity",
                 "edlModel", "particlePotential", "wallPotential", "cutoff", "range"});
    DlvoLaw d;
    d.parameters.hamaker = s.positive("hamaker", "Hamaker constant A132 [J]");
    if (s.oneOf({"debyeLength", "salinity"}) == "debyeLength")
    {
        d.parameters.inverseDebyeLength = 1.0 / s.positive("debyeLength", "Debye length [m]");
    }
    else
    {
        d.parameters.inverseDebyeLength = colloid::inverseDebyeLengthSymmetricSalt(
            s.positive("salinity", "salt concentration [mol/m^3]"),
            s.positive("valence", "valence of the symmetric salt [-]", 1.0));
    }
    d.parameters.permittivity = colloid::constants::vacuumPermittivity
                                * s.positive("relativePermittivity", "relative permittivity [-]",
                                             colloid::constants::waterRelativePermittivity);
    d.parameters.edlModel = s.has("edlModel") && s.word("edlModel", {"zhang", "hhf"}) == "hhf"
                                ? colloid::EdlModel::hhf
                                : colloid::EdlModel::zhang;
    d.particlePotential = s.number("particlePotential", "particle surface potential [V]");
    d.wallPotential = s.number("wallPotential", "wall surface potential [V]", d.particlePotential);
    d.parameters.cutoff = s.nonNegative("cutoff", "DLVO cut-off separation [m]",
                                        defaults::dlvoCutoff(smallestRadius));
    d.range = s.positive("range", "separation beyond which DLVO is neglected [m]",
                         defaults::dlvoRange(smallestRadius));
    // At or beyond the range the law is cut off everywhere it would act
    if (!(d.parameters.cutoff < d.range))
    {
        std::ostringstream msg;
        msg << "the DLVO cut-off separation (" << d.parameters.cutoff
            << " m) must be below the range (" << d.range << " m)";
        s.fail(s.has("cutoff") ? "cutoff" : "range", msg.str());
    }
    return d;
}

Scene readScene(const std::string& file)
{
    Scene scene;
    scene.file = file;
    scene.document = SceneSection::parseFile(file);
    const SceneSection root(file, "", scene.document);
    // restart (true/false) is lbmDem's: continue from its checkpoint
    root.allowOnly({"description", "box", "material", "forces", "particles", "lockRotation",
                    "neighbourSkin", "time", "output", "fluid", "restart", "checks"});
    root.boolean("restart", false);
    // Checked here, applied by buildSystem from the document (Scene keeps
    // its layout)
    if (const auto checks = root.optionalSection("checks")) readChecks(*checks);

    scene.box = readBox(root.section("box"));
    const SceneSection material = root.section("material");
    material.allowOnly(
        {"density", "normalStiffness", "tangentialStiffness", "friction", "restitution"});
    const double density =
        material.has("density") ? material.positive("density", "particle density [kg/m^3]") : 0.0;
    scene.particles = readParticles(root, density);

    double smallest = scene.particles.front().radius;
    for (const ParticleSpec& p : scene.particles) smallest = std::min(smallest, p.radius);

    const SceneSection forces = root.section("forces");
    forces.allowOnly({"contact", "dlvo", "lubrication", "gravity", "damping"});
    if (forces.boolean("contact", true))
    {
        scene.laws.contact = readContact(material);
    }
    if (const auto dlvo = forces.optionalSection("dlvo"))
    {
        scene.laws.dlvo = readDlvoLaw(JsonLookup(*dlvo), smallest);
    }
    if (const auto lub = forces.optionalSection("lubrication"))
    {
        scene.laws.lubrication = readLubrication(*lub, smallest, root.optionalSection("fluid"));
    }
    if (const auto g = forces.optionalSection("gravity"))
    {
        g->allowOnly({"acceleration", "fluidDensity"});
        GravityLaw gravity;
        gravity.acceleration = g->vector("acceleration", "gravitational acceleration [m/s^2]");
        gravity.fluidDensity = g->nonNegative("fluidDensity", "fluid density [kg/m^3]", 0.0);
        scene.laws.gravity = gravity;
    }
    if (const auto damping = forces.optionalSection("damping"))
    {
        damping->allowOnly({"translational", "rotational"});
        scene.laws.translationalDamping =
            damping->nonNegative("translational", "c_t of eq (11) [kg/s]", 0.0);
        scene.laws.rotationalDamping =
            damping->nonNegative("rotational", "c_r of eq (12) [N m s]", 0.0);
    }

    scene.lockRotation = root.boolean("lockRotation", false);
    scene.neighbourSkin =
        root.positive("neighbourSkin", "Verlet skin [m]", defaults::neighbourSkin(smallest));
    scene.run = readRun(root.section("time"), root.optionalSection("output"), root.has("fluid"));
    return scene;
}

void scaleInertia(Scene& scene, double k)
{
    for (ParticleSpec& p : scene.particles) p.density *= k;
    if (scene.laws.gravity)
    {
        scene.laws.gravity->fluidDensity *= k;
        scene.laws.gravity->acceleration /= k;
    }
}

DemSystem buildSystem(const Scene& scene)
{
    const Box& box = scene.box;
    for (std::size_t k = 0; k < scene.particles.size(); ++k)
    {
        const ParticleSpec& p = scene.particles[k];
        for (int a = 0; a < 3; ++a)
        {
            const double x = p.position[a];
            const bool outside = box.periodic(a) ? (x < box.lo[a] || x >= box.hi[a])
                                                 : (x - p.radius < box.lo[a] - 0.01 * p.radius
                                                    || x + p.radius > box.hi[a] + 0.01 * p.radius);
            if (outside)
            {
                std::ostringstream msg;
                msg << scene.file << ": " << particleName(scene, k) << ": "
                    << (box.periodic(a) ? "centre" : "sphere") << " outside the box along "
                    << "xyz"[a] << " (position " << x << " m, radius " << p.radius << " m, box "
                    << box.lo[a] << " to " << box.hi[a] << " m)";
                throw SceneError(msg.str());
            }
        }
    }

    const std::size_t n = scene.particles.size();
    try
    {
        checkMemory(demMemoryBytes(double(n), double(NeighbourList::maxCells(n))),
                    "the DEM of " + std::to_string(n) + " particles");
    }
    catch (const std::invalid_argument& e)
    {
        throw SceneError(scene.file + ": particles: " + e.what());
    }

    DemSystem system(box, scene.laws, scene.lockRotation, scene.neighbourSkin);
    for (const ParticleSpec& p : scene.particles) system.addParticle(p);
    if (scene.document.is_object() && scene.document.contains("checks"))
    {
        const SceneSection root(scene.file, "", scene.document);
        system.setChecks(readChecks(root.section("checks")));
    }

    // Overlaps, periodic images included, from a contact-range neighbour list
    Particles copy = system.particles();
    for (auto& f : copy.fixed) f = 0;
    NeighbourList overlaps(0.0, 0.0);
    try
    {
        overlaps.rebuild(copy, box);
    }
    catch (const std::runtime_error& e)
    {
        throw SceneError(scene.file + ": box: " + e.what());
    }
    for (const NeighbourPair& pair : overlaps.pairs())
    {
        const double ri = copy.radius[pair.i], rj = copy.radius[pair.j];
        const double distance = (copy.position[pair.j] + NeighbourList::shift(pair, box.length())
                                 - copy.position[pair.i])
                                    .norm();
        const double overlap = ri + rj - distance;
        if (overlap > 0.01 * std::min(ri, rj)
            && !(scene.particles[pair.i].fixed && scene.particles[pair.j].fixed))
        {
            std::ostringstream msg;
            msg << scene.file << ": " << particleName(scene, std::size_t(pair.i)) << " and "
                << particleName(scene, std::size_t(pair.j)) << " overlap by " << overlap
                << " m, more than 1% of the smaller radius";
            throw SceneError(msg.str());
        }
    }

    const double bound = system.timeStepBound(scene.run.lambda);
    if (scene.run.timeStep > 0.0 && scene.run.timeStep > bound && !scene.run.allowStepAboveBound)
    {
        std::ostringstream msg;
        msg << scene.file << ": time.step: the DEM time step " << scene.run.timeStep
            << " s exceeds " << system.stepBoundText(scene.run.lambda)
            << "; lower the step or set time.allowStepAboveBound to true";
        throw SceneError(msg.str());
    }
    return system;
}

} // namespace fines::dem
