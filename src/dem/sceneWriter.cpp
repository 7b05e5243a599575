#include "dem/sceneWriter.h"

#include "colloid/constants.h"

#include <cmath>
#include <fstream>

namespace fines::dem
{

namespace
{

using nlohmann::json;

json vec(const Eigen::Vector3d& v)
{
    return json::array({v[0], v[1], v[2]});
}

//- The stored value x whose reading, read(x), comes closest to target: bit
//  for bit where some x gives it (always so for a value the reader made from a
//  file). The reader derives some members (1/debyeLength, eps_0 eps_r); the
//  plain inverse can read back one unit in the last place off, so its
//  neighbours are tried too.
template<class Read>
double preimage(double guess, double target, Read read)
{
    double best = guess, bestError = std::abs(read(guess) - target);
    double down = guess, up = guess;
    for (int step = 0; step < 8 && bestError > 0.0; ++step)
    {
        down = std::nextafter(down, -HUGE_VAL);
        up = std::nextafter(up, HUGE_VAL);
        for (const double x : {down, up})
        {
            const double error = std::abs(read(x) - target);
            if (error < bestError)
            {
                best = x;
                bestError = error;
            }
        }
    }
    return best;
}

json dlvoToJson(const DlvoLaw& d)
{
    const colloid::DlvoParameters& p = d.parameters;
    const double eps0 = colloid::constants::vacuumPermittivity;
    return {
        {"hamaker", p.hamaker},
        {"debyeLength", preimage(1.0 / p.inverseDebyeLength, p.inverseDebyeLength,
                                 [](double x) { return 1.0 / x; })},
        {"relativePermittivity",
         preimage(p.permittivity / eps0, p.permittivity, [eps0](double x) { return eps0 * x; })},
        {"edlModel", colloid::edlModelName(p.edlModel)},
        {"particlePotential", d.particlePotential},
        {"wallPotential", d.wallPotential},
        {"cutoff", p.cutoff},
        {"range", d.range},
    };
}

json particleToJson(const ParticleSpec& p, double materialDensity)
{
    json j = {{"id", p.id}, {"radius", p.radius}, {"position", vec(p.position)}};
    if (p.density != materialDensity) j["density"] = p.density;
    if (!p.velocity.isZero(0.0)) j["velocity"] = vec(p.velocity);
    if (!p.angularVelocity.isZero(0.0)) j["angularVelocity"] = vec(p.angularVelocity);
    if (p.fixed) j["fixed"] = true;
    if (!p.appliedForce.isZero(0.0)) j["appliedForce"] = vec(p.appliedForce);
    if (!p.appliedTorque.isZero(0.0)) j["appliedTorque"] = vec(p.appliedTorque);
    if (p.lockTranslation) j["lockTranslation"] = true;
    if (p.lockRotation) j["lockRotation"] = true;
    return j;
}

} // namespace

json sceneToJson(const Scene& scene)
{
    json j = json::object();
    if (scene.document.is_object() && scene.document.contains("description"))
    {
        j["description"] = scene.document.at("description");
    }

    const Box& box = scene.box;
    json boundaries = json::array();
    for (int a = 0; a < 3; ++a) boundaries.push_back(box.periodic(a) ? "periodic" : "wall");
    j["box"] = {{"lo", vec(box.lo)}, {"hi", vec(box.hi)}, {"boundaries", boundaries}};
    // Moving walls only: a scene of resting walls is written as before
    json walls = json::object();
    for (int a = 0; a < 3; ++a)
    {
        json sides = json::object();
        for (int upper = 0; upper < 2; ++upper)
        {
            const Eigen::Vector3d& u = box.wallVelocity[std::size_t(2 * a + upper)];
            if (!box.periodic(a) && !u.isZero(0.0)) sides[upper ? "hi" : "lo"] = vec(u);
        }
        if (!sides.empty()) walls[std::string(1, "xyz"[a])] = sides;
    }
    if (!walls.empty()) j["box"]["wallVelocity"] = walls;

    // The reader gives each particle the material density unless it has its
    // own: the first particle's density is the material's, the others differ
    const double density = scene.particles.empty() ? 0.0 : scene.particles.front().density;
    json material = json::object();
    if (density > 0.0) material["density"] = density;

    const ForceLaws& laws = scene.laws;
    json forces = json::object();
    forces["contact"] = laws.contact.has_value();
    if (laws.contact)
    {
        material["normalStiffness"] = laws.contact->normalStiffness;
        material["tangentialStiffness"] = laws.contact->tangentialStiffness;
        material["friction"] = laws.contact->friction;
        material["restitution"] = laws.contact->restitution;
    }
    if (laws.dlvo) forces["dlvo"] = dlvoToJson(*laws.dlvo);
    if (laws.lubrication)
    {
        const LubricationLaw& law = *laws.lubrication;
        const colloid::LubricationParameters& l = law.parameters;
        if (law.model == LubricationLaw::Model::corrected)
        {
            forces["lubrication"] = {{"model", "corrected"},
                                     {"viscosity", l.viscosity},
                                     {"innerCutoff", l.innerCutoff},
                                     {"normalCutoff", law.cells.normalCutoff},
                                     {"tangentialCutoff", law.cells.tangentialCutoff},
                                     {"cellSize", law.cellSize}};
            if (law.cells.normalGapOffset > 0.0)
                forces["lubrication"]["normalGapOffset"] = law.cells.normalGapOffset;
            if (law.cells.pairTangentialCutoff)
                forces["lubrication"]["pairTangentialCutoff"] = *law.cells.pairTangentialCutoff;
            if (law.cells.pocketDeficit > 0.0)
            {
                forces["lubrication"]["pocketDeficit"] = law.cells.pocketDeficit;
                forces["lubrication"]["pocketRange"] = law.cells.pocketRange;
            }
        }
        else
        {
            forces["lubrication"] = {{"viscosity", l.viscosity},
                                     {"innerCutoff", l.innerCutoff},
                                     {"outerRange", l.outerRange}};
        }
        if (law.implicit) forces["lubrication"]["integration"] = "implicit";
    }
    if (laws.gravity)
    {
        forces["gravity"] = {{"acceleration", vec(laws.gravity->acceleration)},
                             {"fluidDensity", laws.gravity->fluidDensity}};
    }
    forces["damping"] = {{"translational", laws.translationalDamping},
                         {"rotational", laws.rotationalDamping}};
    j["material"] = material;
    j["forces"] = forces;

    json particles = json::array();
    for (const ParticleSpec& p : scene.particles) particles.push_back(particleToJson(p, density));
    j["particles"] = particles;

    j["lockRotation"] = scene.lockRotation;
    // 0: not set, the reader's default (1/4 of the smallest radius)
    if (scene.neighbourSkin > 0.0) j["neighbourSkin"] = scene.neighbourSkin;

    const RunControl& run = scene.run;
    json time = json::object();
    // 0 means "the lattice's step" (a scene with a fluid section)
    if (run.timeStep > 0.0) time["step"] = run.timeStep;
    time["end"] = run.endTime;
    time["lambda"] = run.lambda;
    time["allowStepAboveBound"] = run.allowStepAboveBound;
    j["time"] = time;
    j["output"] = {{"interval", run.outputInterval},
                   {"directory", run.outputDirectory},
                   {"progressInterval", run.progressInterval}};

    if (scene.document.is_object() && scene.document.contains("fluid"))
    {
        j["fluid"] = scene.document.at("fluid");
    }
    return j;
}

json sceneToJson(const Scene& scene, const json& fluid)
{
    json j = sceneToJson(scene);
    if (!fluid.is_null()) j["fluid"] = fluid;
    return j;
}

void writeScene(const Scene& scene, const std::string& file, const json& fluid)
{
    const json j = sceneToJson(scene, fluid);
    std::ofstream out(file);
    out << j.dump(2) << '\n';
    out.close();
    if (!out)
    {
        throw SceneError(file + ": cannot write the scene file");
    }
}

} // namespace fines::dem
