// DemSystem::writeState / readState: the full state of a DEM system for a
// restart, in a binary file of exact doubles (the codec of dem/binaryState.h).
//
// Layout (native byte order, checked by a byte-order mark on reading):
//     "FINESDEM" (8 bytes), uint32 version, uint32 byte-order mark 0x01020304
//     configuration: uint32 count, then per item uint32 name length, name,
//         double value (box, rotation lock, neighbour range and skin, the laws'
//         parameters); readState compares them with its own system's
//     double time, int64 steps, uint8 forcesReady
//     particles: uint64 count, then per array (int64 ids; doubles radius, mass,
//         inertia; uint8 fixed; 3-double vectors position, velocity, angular
//         velocity; 3 int32 images; the force arrays (applied force and
//         torque included); 1/m, 1/I, buoyant weight)
//     uint64 count + wall histories (6 per particle), uint64 count + wall
//         candidates (uint64 particle, int32 wall)
//     neighbour list: int64 builds, uint64 count + pairs (int32 i, j; 3 int8
//         image; uint8 shifted; 3 doubles history; double dashpot), positions
//         at the build
//     energy ledger: 4 doubles, the spring energy of the last evaluation
//     "ENDSTATE" (8 bytes)
// Every array carries its count, so a truncated or foreign file fails with
// the item it was reading instead of yielding a wrong state.
#include "dem/binaryState.h"
#include "dem/demSystem.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace fines::dem
{

namespace
{

constexpr char stateMagic[8] = {'F', 'I', 'N', 'E', 'S', 'D', 'E', 'M'};
constexpr char stateEnd[8] = {'E', 'N', 'D', 'S', 'T', 'A', 'T', 'E'};
//- Version 1: the first layout (above)
constexpr std::uint32_t stateVersion = 2;
//- Sanity limits of the counts a state file gives
constexpr std::uint32_t maxConfigurationItems = 10000, maxConfigurationName = 1000;
constexpr std::uint64_t maxNeighbourPairs = std::uint64_t(1) << 36;

static_assert(sizeof(Vector3) == 3 * sizeof(double), "Vector3 must be three packed doubles");
static_assert(sizeof(Eigen::Vector3i) == 3 * sizeof(std::int32_t),
              "Eigen::Vector3i must be three packed 32-bit ints");

[[noreturn]] void fail(const std::string& what)
{
    throw std::runtime_error(what);
}

//- The shortest text that reads back as x (values that differ in the last
//  digit show where)
std::string exactText(double x)
{
    std::ostringstream s;
    for (int digits = 6; digits <= 17; ++digits)
    {
        s.str("");
        s.precision(digits);
        s << x;
        if (std::stod(s.str()) == x) break;
    }
    return s.str();
}

//- Named configuration values a restart must agree on
using Configuration = std::vector<std::pair<std::string, double>>;

Configuration configurationOf(const Box& box, const ForceLaws& laws, bool lockRotation,
                              const NeighbourList& neighbours)
{
    Configuration c;
    for (int a = 0; a < 3; ++a)
    {
        const std::string axis(1, "xyz"[a]);
        c.emplace_back("box.lo." + axis, box.lo[a]);
        c.emplace_back("box.hi." + axis, box.hi[a]);
        c.emplace_back("box.periodic." + axis, box.periodic(a) ? 1.0 : 0.0);
    }
    c.emplace_back("lockRotation", lockRotation ? 1.0 : 0.0);
    c.emplace_back("neighbour.range", neighbours.range());
    c.emplace_back("neighbour.skin", neighbours.skin());
    c.emplace_back("laws.translationalDamping", laws.translationalDamping);
    c.emplace_back("laws.rotationalDamping", laws.rotationalDamping);
    c.emplace_back("laws.contact", laws.contact ? 1.0 : 0.0);
    if (laws.contact)
    {
        c.emplace_back("laws.contact.normalStiffness", laws.contact->normalStiffness);
        c.emplace_back("laws.contact.tangentialStiffness", laws.contact->tangentialStiffness);
        c.emplace_back("laws.contact.friction", laws.contact->friction);
        c.emplace_back("laws.contact.restitution", laws.contact->restitution);
    }
    c.emplace_back("laws.dlvo", laws.dlvo ? 1.0 : 0.0);
    if (laws.dlvo)
    {
        const colloid::DlvoParameters& p = laws.dlvo->parameters;
        c.emplace_back("laws.dlvo.hamaker", p.hamaker);
        c.emplace_back("laws.dlvo.inverseDebyeLength", p.inverseDebyeLength);
        c.emplace_back("laws.dlvo.permittivity", p.permittivity);
        c.emplace_back("laws.dlvo.edlModel", double(int(p.edlModel)));
        c.emplace_back("laws.dlvo.cutoff", p.cutoff);
        c.emplace_back("laws.dlvo.particlePotential", laws.dlvo->particlePotential);
        c.emplace_back("laws.dlvo.wallPotential", laws.dlvo->wallPotential);
        c.emplace_back("laws.dlvo.range", laws.dlvo->range);
    }
    c.emplace_back("laws.lubrication", laws.lubrication ? 1.0 : 0.0);
    if (laws.lubrication)
    {
        const colloid::LubricationParameters& p = laws.lubrication->parameters;
        c.emplace_back("laws.lubrication.viscosity", p.viscosity);
        c.emplace_back("laws.lubrication.innerCutoff", p.innerCutoff);
        c.emplace_back("laws.lubrication.outerRange", p.outerRange);
        // Only when set: a state of the explicit step reads as before
        if (laws.lubrication->implicit) c.emplace_back("laws.lubrication.implicit", 1.0);
        if (laws.lubrication->model == LubricationLaw::Model::corrected)
        {
            const colloid::CorrectedLubricationParameters q = laws.lubrication->corrected();
            c.emplace_back("laws.lubrication.model", 1.0);
            c.emplace_back("laws.lubrication.normalCutoff", q.normalCutoff);
            c.emplace_back("laws.lubrication.tangentialCutoff", q.tangentialCutoff);
            // Only when set: a state of the cut-off form reads as before
            if (q.normalGapOffset > 0.0)
                c.emplace_back("laws.lubrication.normalGapOffset", q.normalGapOffset);
            if (q.pairTangentialCutoff)
                c.emplace_back("laws.lubrication.pairTangentialCutoff", *q.pairTangentialCutoff);
            if (q.pocketDeficit > 0.0)
            {
                c.emplace_back("laws.lubrication.pocketDeficit", q.pocketDeficit);
                c.emplace_back("laws.lubrication.pocketRange", q.pocketRange);
            }
        }
    }
    c.emplace_back("laws.gravity", laws.gravity ? 1.0 : 0.0);
    if (laws.gravity)
    {
        for (int a = 0; a < 3; ++a)
        {
            c.emplace_back(std::string("laws.gravity.acceleration.") + "xyz"[a],
                           laws.gravity->acceleration[a]);
        }
        c.emplace_back("laws.gravity.fluidDensity", laws.gravity->fluidDensity);
    }
    return c;
}

} // namespace

//- The state's own view of a DemSystem (its friend): the layout above, one
//  function per part
struct DemStateCodec
{
    //- What readState reads, held apart until the whole file has been read:
    //  a failure leaves the system as it was
    struct Saved
    {
        double time = 0.0;
        std::int64_t steps = 0;
        bool forcesReady = false;
        //- The arrays a state file does not hold are zero-sized here: none
        Particles particles;
        std::vector<Vector3> internalForce, internalTorque, buoyantWeight;
        std::vector<double> inverseMass, inverseInertia;
        std::vector<Vector3> wallHistory;
        std::vector<DemSystem::WallCandidate> wallCandidates;
        std::int64_t builds = 0;
        std::vector<NeighbourPair> pairs;
        std::vector<Vector3> positionsAtBuild;
        DemSystem::EnergyLedger ledger;
        double springEnergy = 0.0;
    };

    static Configuration configuration(const DemSystem& s)
    {
        return configurationOf(s.box_, s.laws_, s.lockRotation_, s.neighbours_);
    }

    // ---- Writing

    static void writeHeader(const DemSystem& s, std::ostream& out)
    {
        binary::putMagic(out, stateMagic);
        binary::put(out, stateVersion);
        binary::put(out, binary::byteOrderMark);
        const Configuration config = configuration(s);
        binary::put(out, std::uint32_t(config.size()));
        for (const auto& [name, value] : config)
        {
            binary::put(out, std::uint32_t(name.size()));
            binary::putBytes(out, name.data(), name.size());
            binary::put(out, value);
        }
        binary::put(out, s.time_);
        binary::put(out, std::int64_t(s.steps_));
        binary::put(out, std::uint8_t(s.forcesReady_ ? 1 : 0));
    }

    static void writeParticles(const DemSystem& s, std::ostream& out)
    {
        const Particles& P = s.particles_;
        binary::putArray(out, std::vector<std::int64_t>(P.id.begin(), P.id.end()));
        binary::putArray(out, P.radius);
        binary::putArray(out, P.mass);
        binary::putArray(out, P.inertia);
        binary::putArray(out, P.fixed);
        for (const std::vector<Vector3>* field :
             {&P.position, &P.velocity, &P.angularVelocity, &P.contactForce, &P.dlvoForce,
              &P.lubricationForce, &P.externalForce, &P.externalTorque, &P.contactTorque,
              &P.appliedForce, &P.appliedTorque, &s.internalForce_, &s.internalTorque_,
              &s.buoyantWeight_})
        {
            binary::putArray(out, *field);
        }
        binary::putArray(out, P.image);
        binary::putArray(out, s.inverseMass_);
        binary::putArray(out, s.inverseInertia_);
    }

    static void writeContacts(const DemSystem& s, std::ostream& out)
    {
        binary::putArray(out, s.wallHistory_);
        binary::put(out, std::uint64_t(s.wallCandidates_.size()));
        for (const DemSystem::WallCandidate& c : s.wallCandidates_)
        {
            binary::put(out, std::uint64_t(c.particle));
            binary::put(out, std::int32_t(c.wall));
        }
        binary::put(out, std::int64_t(s.neighbours_.builds()));
        binary::put(out, std::uint64_t(s.neighbours_.pairs().size()));
        for (const NeighbourPair& pair : s.neighbours_.pairs())
        {
            binary::put(out, std::int32_t(pair.i));
            binary::put(out, std::int32_t(pair.j));
            binary::put(out, pair.image);
            binary::put(out, std::uint8_t(pair.shifted ? 1 : 0));
            binary::putBytes(out, pair.tangentialDisplacement.data(), 3 * sizeof(double));
            binary::put(out, pair.dashpot);
        }
        binary::putArray(out, s.neighbours_.positionsAtBuild());
    }

    static void writeLedger(const DemSystem& s, std::ostream& out)
    {
        binary::put(out, s.ledger_.energy);
        binary::put(out, s.ledger_.startEnergy);
        binary::put(out, s.ledger_.sourceWork);
        binary::put(out, s.ledger_.grossWork);
        binary::put(out, s.springEnergy_);
        binary::putMagic(out, stateEnd);
    }

    // ---- Reading

    static void readOpening(std::istream& in)
    {
        if (!binary::getMagic(in, stateMagic, "the header"))
        {
            fail("not a DEM state (the file does not start with FINESDEM)");
        }
        const auto version = binary::get<std::uint32_t>(in, "the header version");
        if (version != stateVersion)
        {
            fail("DEM state version " + std::to_string(version) + ", this build reads version "
                 + std::to_string(stateVersion));
        }
        if (binary::get<std::uint32_t>(in, "the byte-order mark") != binary::byteOrderMark)
        {
            fail("written on a machine of the other byte order");
        }
    }

    static Configuration readConfiguration(std::istream& in)
    {
        const auto count = binary::get<std::uint32_t>(in, "the configuration count");
        if (count > maxConfigurationItems) fail("a corrupt configuration count");
        Configuration theirs;
        for (std::uint32_t k = 0; k < count; ++k)
        {
            const auto length = binary::get<std::uint32_t>(in, "a configuration name");
            if (length > maxConfigurationName) fail("a corrupt configuration name");
            std::string name(length, '\0');
            binary::getBytes(in, name.data(), length, "a configuration name");
            theirs.emplace_back(name, binary::get<double>(in, "a configuration value"));
        }
        return theirs;
    }

    //- The state belongs to a system set up as this one: the first item that
    //  differs is named
    static void checkConfiguration(const Configuration& mine, const Configuration& theirs)
    {
        for (std::size_t k = 0; k < std::max(mine.size(), theirs.size()); ++k)
        {
            if (k < mine.size() && k < theirs.size() && mine[k] == theirs[k]) continue;
            std::ostringstream msg;
            msg << "the state was written by a differently set up system: ";
            if (k < mine.size() && k < theirs.size() && mine[k].first == theirs[k].first)
            {
                msg << mine[k].first << " is " << exactText(theirs[k].second)
                    << " in the state and " << exactText(mine[k].second) << " here";
            }
            else
            {
                msg << "the state has " << (k < theirs.size() ? theirs[k].first : "nothing")
                    << " where this system has " << (k < mine.size() ? mine[k].first : "nothing");
            }
            msg << " (restart with the scene the state was written with)";
            fail(msg.str());
        }
    }

    //- A system with particles takes only the state of the same ids in the
    //  same order
    static void checkIds(const Particles& mine, const std::vector<std::int64_t>& ids)
    {
        if (mine.size() == 0) return;
        const std::string hint = " (restart with the scene the state was written with)";
        if (mine.size() != ids.size())
        {
            fail("the state has " + std::to_string(ids.size()) + " particles, this system "
                 + std::to_string(mine.size()) + hint);
        }
        for (std::size_t p = 0; p < ids.size(); ++p)
        {
            if (mine.id[p] != ids[p])
            {
                fail("particle " + std::to_string(p) + " has id " + std::to_string(ids[p])
                     + " in the state and " + std::to_string(mine.id[p]) + " here" + hint);
            }
        }
    }

    static void readParticles(std::istream& in, const Particles& mine, Saved& s)
    {
        Particles& P = s.particles;
        std::vector<std::int64_t> ids;
        binary::getArray(in, ids, binary::anyCount, "the particle ids");
        checkIds(mine, ids);
        const std::size_t n = ids.size();
        P.id.assign(ids.begin(), ids.end());
        binary::getArray(in, P.radius, n, "the particle radii");
        binary::getArray(in, P.mass, n, "the particle masses");
        binary::getArray(in, P.inertia, n, "the particle moments of inertia");
        binary::getArray(in, P.fixed, n, "the particle fixed flags");
        const std::pair<std::vector<Vector3>*, const char*> fields[] = {
            {&P.position, "the particle positions"},
            {&P.velocity, "the particle velocities"},
            {&P.angularVelocity, "the particle angular velocities"},
            {&P.contactForce, "the contact forces"},
            {&P.dlvoForce, "the DLVO forces"},
            {&P.lubricationForce, "the lubrication forces"},
            {&P.externalForce, "the external forces"},
            {&P.externalTorque, "the external torques"},
            {&P.contactTorque, "the contact torques"},
            {&P.appliedForce, "the applied forces"},
            {&P.appliedTorque, "the applied torques"},
            {&s.internalForce, "the internal forces"},
            {&s.internalTorque, "the internal torques"},
            {&s.buoyantWeight, "the buoyant weights"}};
        for (const auto& [field, what] : fields) binary::getArray(in, *field, n, what);
        binary::getArray(in, P.image, n, "the periodic images");
        binary::getArray(in, s.inverseMass, n, "the inverse masses");
        binary::getArray(in, s.inverseInertia, n, "the inverse moments of inertia");
    }

    static void readWallContacts(std::istream& in, std::size_t n, Saved& s)
    {
        binary::getArray(in, s.wallHistory, 6 * n, "the wall contact histories");
        const auto count = binary::get<std::uint64_t>(in, "the wall candidate count");
        if (count > 6 * n) fail("a corrupt wall candidate count");
        s.wallCandidates.resize(count);
        for (DemSystem::WallCandidate& c : s.wallCandidates)
        {
            c.particle = std::size_t(binary::get<std::uint64_t>(in, "a wall candidate"));
            c.wall = binary::get<std::int32_t>(in, "a wall candidate");
            if (c.particle >= n || c.wall < 0 || c.wall > 5) fail("a corrupt wall candidate");
        }
    }

    static NeighbourPair readPair(std::istream& in, std::size_t n)
    {
        NeighbourPair pair;
        pair.i = binary::get<std::int32_t>(in, "a neighbour pair");
        pair.j = binary::get<std::int32_t>(in, "a neighbour pair");
        pair.image = binary::get<std::array<std::int8_t, 3>>(in, "a neighbour pair image");
        pair.shifted = binary::get<std::uint8_t>(in, "a neighbour pair") != 0;
        binary::getBytes(in, pair.tangentialDisplacement.data(), 3 * sizeof(double),
                         "a neighbour pair history");
        pair.dashpot = binary::get<double>(in, "a neighbour pair dashpot");
        if (pair.i < 0 || pair.j < 0 || std::size_t(pair.i) >= n || std::size_t(pair.j) >= n)
        {
            fail("a corrupt neighbour pair (particle index out of range)");
        }
        return pair;
    }

    static void readNeighbours(std::istream& in, std::size_t n, Saved& s)
    {
        s.builds = binary::get<std::int64_t>(in, "the neighbour build count");
        const auto count = binary::get<std::uint64_t>(in, "the neighbour pair count");
        if (count > maxNeighbourPairs) fail("a corrupt neighbour pair count");
        s.pairs.resize(count);
        for (NeighbourPair& pair : s.pairs) pair = readPair(in, n);
        // Empty until the first build (a state written before any step)
        binary::getArray(in, s.positionsAtBuild, binary::anyCount,
                         "the positions at the neighbour build");
        if (!s.positionsAtBuild.empty() && s.positionsAtBuild.size() != n)
        {
            fail("the positions at the neighbour build do not match the particle count "
                 "(a corrupt file)");
        }
    }

    static void readLedger(std::istream& in, Saved& s)
    {
        s.ledger.energy = binary::get<double>(in, "the energy ledger");
        s.ledger.startEnergy = binary::get<double>(in, "the energy ledger");
        s.ledger.sourceWork = binary::get<double>(in, "the energy ledger");
        s.ledger.grossWork = binary::get<double>(in, "the energy ledger");
        s.springEnergy = binary::get<double>(in, "the spring energy");
        if (!binary::getMagic(in, stateEnd, "the end mark"))
        {
            fail("no end mark where the state should end: a corrupt file");
        }
    }

    static Saved read(const DemSystem& system, std::istream& in)
    {
        readOpening(in);
        checkConfiguration(configuration(system), readConfiguration(in));
        Saved s;
        s.time = binary::get<double>(in, "the time");
        s.steps = binary::get<std::int64_t>(in, "the step count");
        s.forcesReady = binary::get<std::uint8_t>(in, "the forces-ready flag") != 0;
        readParticles(in, system.particles_, s);
        const std::size_t n = s.particles.size();
        readWallContacts(in, n, s);
        readNeighbours(in, n, s);
        readLedger(in, s);
        return s;
    }

    static void adopt(DemSystem& system, Saved&& s)
    {
        system.particles_ = std::move(s.particles);
        system.internalForce_ = std::move(s.internalForce);
        system.internalTorque_ = std::move(s.internalTorque);
        system.buoyantWeight_ = std::move(s.buoyantWeight);
        system.inverseMass_ = std::move(s.inverseMass);
        system.inverseInertia_ = std::move(s.inverseInertia);
        system.anyApplied_ = false;
        for (std::size_t p = 0; p < system.particles_.size(); ++p)
        {
            system.anyApplied_ = system.anyApplied_
                                 || !system.particles_.appliedForce[p].isZero(0.0)
                                 || !system.particles_.appliedTorque[p].isZero(0.0);
        }
        system.wallHistory_ = std::move(s.wallHistory);
        system.wallCandidates_ = std::move(s.wallCandidates);
        system.neighbours_.restore(std::move(s.pairs), std::move(s.positionsAtBuild),
                                   long(s.builds));
        system.ledger_ = s.ledger;
        system.springEnergy_ = s.springEnergy;
        system.time_ = s.time;
        system.steps_ = long(s.steps);
        system.forcesReady_ = s.forcesReady;
        system.gapsListed_ = false;
        system.worstOverlap_ = DemSystem::OverlapRecord{};
        system.stepWork_ = system.stepGrossWork_ = 0.0;
    }
};

void DemSystem::writeState(std::ostream& out) const
{
    DemStateCodec::writeHeader(*this, out);
    DemStateCodec::writeParticles(*this, out);
    DemStateCodec::writeContacts(*this, out);
    DemStateCodec::writeLedger(*this, out);
    if (!out)
    {
        throw std::runtime_error("DEM state: writing failed (disk full or stream closed)");
    }
}

void DemSystem::readState(std::istream& in, const std::string& source)
{
    DemStateCodec::Saved saved;
    try
    {
        saved = DemStateCodec::read(*this, in);
    }
    catch (const std::runtime_error& e)
    {
        throw std::runtime_error(source + ": " + e.what());
    }
    DemStateCodec::adopt(*this, std::move(saved));
}

} // namespace fines::dem
