// Golden reference of each colloid law as the DEM applies it (DemSystem, the
// engine of demRun, lbmDem and resolvedDemFoam): per-particle forces (and
// contact torques) on a seeded random cluster of 20 spheres with only that law
// on, at the start and after 20 steps, with the displacements and velocities
// they produce. References: tests/reference/colloidLaw.<law>.json.
#include "goldenTest.h"

#include "dem/demSystem.h"

#include "colloid/constants.h"

#include <cmath>
#include <cstdint>
#include <random>

using namespace fines;
using namespace fines::dem;
using fines::golden::Reference;

namespace
{

constexpr int clusterSize = 20;
constexpr std::uint64_t seed = 20261217;
constexpr int steps = 20;

//- Uniform in [0, 1) from the 53 high bits of mt19937_64, whose sequence the
//  C++ standard fixes (the standard distributions are not portable)
class Random
{
public:
    explicit Random(std::uint64_t s) : engine_(s) {}
    double uniform() { return double(engine_() >> 11)*0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo)*uniform(); }
    Vector3 direction()
    {
        const double z = uniform(-1.0, 1.0);
        const double phi = uniform(0.0, 2.0*colloid::constants::pi);
        const double s = std::sqrt(1.0 - z*z);
        return {s*std::cos(phi), s*std::sin(phi), z};
    }
    Vector3 vector(double scale)
    {
        return {uniform(-scale, scale), uniform(-scale, scale), uniform(-scale, scale)};
    }

private:
    std::mt19937_64 engine_;
};

//- 20 spheres of radius 0.8-1.2 um, each placed at a surface separation of
//  -4 nm (a contact) to 150 nm from a random earlier one, none overlapping
//  another by more than 4 nm: pairs in contact, inside the DLVO cut-off and
//  the lubrication inner cut-off, inside and beyond the ranges. Velocities
//  up to 1e-4 m/s and spins up to 100 rad/s. The lowest sphere is 20 nm
//  above the box's lower wall (z), the others periodic in x and y.
struct Cluster
{
    Box box;
    std::vector<ParticleSpec> particles;
};

Cluster randomCluster()
{
    Random random(seed);
    Cluster cluster;
    auto& ps = cluster.particles;
    ps.push_back({0, 1e-6, 2650.0, Vector3::Zero()});
    while (int(ps.size()) < clusterSize)
    {
        const double radius = random.uniform(0.8e-6, 1.2e-6);
        const ParticleSpec& anchor = ps[std::size_t(random.uniform()*double(ps.size()))];
        const double h = random.uniform(-4e-9, 150e-9);
        const Vector3 x = anchor.position + (anchor.radius + radius + h)*random.direction();
        bool clear = true;
        for (const ParticleSpec& q : ps)
        {
            clear = clear && (x - q.position).norm() - q.radius - radius >= -4e-9;
        }
        if (!clear) continue;
        ParticleSpec p{long(ps.size()), radius, 2650.0, x};
        p.velocity = random.vector(1e-4);
        p.angularVelocity = random.vector(100.0);
        ps.push_back(p);
    }
    double bottom = 1.0;
    for (const ParticleSpec& p : ps) bottom = std::min(bottom, p.position[2] - p.radius);
    cluster.box.lo = Vector3(-20e-6, -20e-6, bottom - 20e-9);
    cluster.box.hi = Vector3(20e-6, 20e-6, bottom + 40e-6);
    cluster.box.boundary = {Boundary::periodic, Boundary::periodic, Boundary::wall};
    return cluster;
}

DlvoLaw dlvo(double hamaker, colloid::EdlModel model, double potential)
{
    DlvoLaw law;
    law.parameters.hamaker = hamaker;
    law.parameters.inverseDebyeLength = 1.0/10e-9;
    law.parameters.permittivity = colloid::constants::vacuumPermittivity*78.5;
    law.parameters.edlModel = model;
    law.parameters.cutoff = 10e-9;
    law.particlePotential = potential;
    law.wallPotential = 0.7*potential;
    law.range = 100e-9;
    return law;
}

LubricationLaw lubrication()
{
    LubricationLaw law;
    law.parameters = {1e-3, 5e-9, 100e-9};
    return law;
}

ContactLaw contact()
{
    return {0.5, 0.4, 0.3, 0.5};
}

nlohmann::json describe(const ForceLaws& laws)
{
    nlohmann::json j = nlohmann::json::object();
    if (laws.dlvo)
    {
        const DlvoLaw& d = *laws.dlvo;
        j["dlvo"] = {{"hamaker_J", d.parameters.hamaker},
                     {"inverseDebyeLength_1_m", d.parameters.inverseDebyeLength},
                     {"permittivity_F_m", d.parameters.permittivity},
                     {"edlModel", colloid::edlModelName(d.parameters.edlModel)},
                     {"cutoff_m", d.parameters.cutoff},
                     {"particlePotential_V", d.particlePotential},
                     {"wallPotential_V", d.wallPotential},
                     {"range_m", d.range}};
    }
    if (laws.lubrication)
    {
        const auto& l = laws.lubrication->parameters;
        j["lubrication"] = {{"viscosity_Pa_s", l.viscosity},
                            {"innerCutoff_m", l.innerCutoff},
                            {"outerRange_m", l.outerRange}};
    }
    if (laws.contact)
    {
        const ContactLaw& c = *laws.contact;
        j["contact"] = {{"normalStiffness_N_m", c.normalStiffness},
                        {"tangentialStiffness_N_m", c.tangentialStiffness},
                        {"friction", c.friction},
                        {"restitution", c.restitution}};
    }
    return j;
}

nlohmann::json describe(const Cluster& cluster, const ForceLaws& laws, double dt)
{
    nlohmann::json particles = nlohmann::json::array();
    for (const ParticleSpec& p : cluster.particles)
    {
        particles.push_back({{"id", p.id},
                             {"radius", p.radius},
                             {"density", p.density},
                             {"position", {p.position[0], p.position[1], p.position[2]}},
                             {"velocity", {p.velocity[0], p.velocity[1], p.velocity[2]}},
                             {"angularVelocity",
                              {p.angularVelocity[0], p.angularVelocity[1], p.angularVelocity[2]}}});
    }
    const Box& b = cluster.box;
    return {{"cluster", "randomCluster() of tests/golden/testColloidLawsGolden.cpp, seed "
                            + std::to_string(seed)},
            {"box",
             {{"lo", {b.lo[0], b.lo[1], b.lo[2]}},
              {"hi", {b.hi[0], b.hi[1], b.hi[2]}},
              {"boundaries", {"periodic", "periodic", "wall"}}}},
            {"laws", describe(laws)},
            {"timeStep_s", dt},
            {"steps", steps},
            {"particles", particles}};
}

//- The forces of the laws that are on, by origin
void addForces(Reference& reference, const DemSystem& system, const std::string& at)
{
    const ForceLaws& laws = system.laws();
    const Particles& p = system.particles();
    // The sum over a particle's neighbours cancels to round-off where they
    // balance: the floor is 1e-11 of the largest component
    if (laws.dlvo) reference.addVectors("dlvoForce", at, "N", p.dlvoForce, 1e-9, 1e-11);
    if (laws.lubrication)
    {
        reference.addVectors("lubricationForce", at, "N", p.lubricationForce, 1e-9, 1e-11);
    }
    if (laws.contact)
    {
        reference.addVectors("contactForce", at, "N", p.contactForce, 1e-9, 1e-11);
        reference.addVectors("contactTorque", at, "N m", p.contactTorque, 1e-9, 1e-11);
    }
}

void checkLaw(const std::string& name, const ForceLaws& laws)
{
    const Cluster cluster = randomCluster();
    DemSystem system(cluster.box, laws, false, 0.25*0.8e-6);
    for (const ParticleSpec& p : cluster.particles) system.addParticle(p);
    const double bound = system.timeStepBound(0.1);
    const double dt = std::isfinite(bound) ? bound : 1e-8;

    Reference reference(golden::referencePath("colloidLaw." + name + ".json"),
                        "Per-particle forces of the " + name
                            + " law(s) alone in DemSystem on a seeded random cluster of "
                            + std::to_string(clusterSize) + " spheres, at the start and after "
                            + std::to_string(steps) + " steps, with the displacements and velocities",
                        "tests/golden/testColloidLawsGolden.cpp (ctest golden.ColloidLaws." + name
                            + ")");
    reference.scene() = describe(cluster, laws, dt);

    system.prepare();
    addForces(reference, system, "step 0");
    for (int s = 0; s < steps; ++s) system.step(dt);
    const std::string at = "step " + std::to_string(steps);
    addForces(reference, system, at);
    std::vector<Vector3> displacement;
    for (std::size_t i = 0; i < system.particles().size(); ++i)
    {
        displacement.push_back(system.unwrappedPosition(i) - cluster.particles[i].position);
    }
    const Particles& p = system.particles();
    reference.addVectors("displacement", at, "m", displacement, 1e-9, 1e-11);
    reference.addVectors("velocity", at, "m/s", p.velocity, 1e-9, 1e-11);
    reference.addVectors("angularVelocity", at, "rad/s", p.angularVelocity, 1e-9, 1e-11);
    golden::expectMatchesReference(reference);
}

} // namespace

TEST(ColloidLaws, vanDerWaals)
{
    ForceLaws laws;
    // Zero surface potentials: eq (8)'s double layer vanishes, eqs (4a) and
    // (5) remain, held constant below the cut-off
    laws.dlvo = dlvo(1e-20, colloid::EdlModel::zhang, 0.0);
    checkLaw("vanDerWaals", laws);
}

TEST(ColloidLaws, doubleLayerZhang)
{
    ForceLaws laws;
    laws.dlvo = dlvo(0.0, colloid::EdlModel::zhang, -0.03);
    checkLaw("doubleLayerZhang", laws);
}

TEST(ColloidLaws, doubleLayerHhf)
{
    ForceLaws laws;
    laws.dlvo = dlvo(0.0, colloid::EdlModel::hhf, -0.03);
    checkLaw("doubleLayerHhf", laws);
}

TEST(ColloidLaws, dlvo)
{
    ForceLaws laws;
    laws.dlvo = dlvo(1e-20, colloid::EdlModel::zhang, -0.03);
    checkLaw("dlvo", laws);
}

TEST(ColloidLaws, lubrication)
{
    ForceLaws laws;
    laws.lubrication = lubrication();
    checkLaw("lubrication", laws);
}

TEST(ColloidLaws, contact)
{
    ForceLaws laws;
    laws.contact = contact();
    checkLaw("contact", laws);
}

//- All three pair laws at once: the pair loop's combined variant
TEST(ColloidLaws, contactDlvoLubrication)
{
    ForceLaws laws;
    laws.contact = contact();
    laws.dlvo = dlvo(1e-20, colloid::EdlModel::hhf, -0.03);
    laws.lubrication = lubrication();
    checkLaw("contactDlvoLubrication", laws);
}
