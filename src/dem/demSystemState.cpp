// DemSystem::writeState / readState: the full state of a DEM system for a
// restart, in a binary file of exact doubles.
//
// Layout (native byte order, checked by a byte-order mark on reading):
//     "FINESDEM" (8 bytes), uint32 version, uint32 byte-order mark 0x01020304
//     configuration: uint32 count, then per item uint32 name length, name,
//         double value (box, rotation lock, neighbour range and skin, the laws'
//         parameters); readState compares them with its own system's
//     double time, int64 steps, uint8 forcesReady
//     particles: uint64 count, then per array (int64 ids; doubles radius, mass,
//         inertia; uint8 fixed; 3-double vectors position, velocity, angular
//         velocity; 3 int32 images; the force arrays; 1/m, 1/I, buoyant weight)
//     uint64 count + wall histories (6 per particle), uint64 count + wall
//         candidates (uint64 particle, int32 wall)
//     neighbour list: int64 builds, uint64 count + pairs (int32 i, j; 3 int8
//         image; uint8 shifted; 3 doubles history; double dashpot), positions
//         at the build
//     energy ledger: 4 doubles, the spring energy of the last evaluation
//     "ENDSTATE" (8 bytes)
// Every array carries its count, so a truncated or foreign file fails with
// the item it was reading instead of yielding a wrong state.
#include "dem/demSystem.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace fines::dem
{

namespace
{

constexpr char stateMagic[8] = {'F', 'I', 'N', 'E', 'S', 'D', 'E', 'M'};
constexpr char stateEnd[8] = {'E', 'N', 'D', 'S', 'T', 'A', 'T', 'E'};
//- Version 1: the first layout (above)
constexpr std::uint32_t stateVersion = 1;
constexpr std::uint32_t byteOrderMark = 0x01020304;

static_assert(sizeof(Vector3) == 3*sizeof(double), "Vector3 must be three packed doubles");
static_assert(sizeof(Eigen::Vector3i) == 3*sizeof(std::int32_t),
              "Eigen::Vector3i must be three packed 32-bit ints");

class StateWriter
{
public:
    explicit StateWriter(std::ostream& out) : out_(out) {}

    template<class T>
    void put(const T& x)
    {
        static_assert(std::is_trivially_copyable_v<T>);
        out_.write(reinterpret_cast<const char*>(&x), sizeof(T));
    }

    void putBytes(const void* data, std::size_t bytes)
    {
        out_.write(static_cast<const char*>(data), std::streamsize(bytes));
    }

    //- Count, then the elements' bytes (elements of packed scalars)
    template<class T>
    void putArray(const std::vector<T>& v)
    {
        put<std::uint64_t>(v.size());
        putBytes(v.data(), v.size()*sizeof(T));
    }

private:
    std::ostream& out_;
};

class StateReader
{
public:
    StateReader(std::istream& in, const std::string& source) : in_(in), source_(source) {}

    [[noreturn]] void fail(const std::string& what) const
    {
        throw std::runtime_error(source_ + ": " + what);
    }

    void getBytes(void* data, std::size_t bytes, const char* what)
    {
        in_.read(static_cast<char*>(data), std::streamsize(bytes));
        if (!in_ || std::size_t(in_.gcount()) != bytes)
        {
            fail(std::string("the file ends (or cannot be read) in ") + what
                 + ": truncated, or not a DEM state");
        }
    }

    template<class T>
    T get(const char* what)
    {
        static_assert(std::is_trivially_copyable_v<T>);
        T x;
        getBytes(&x, sizeof(T), what);
        return x;
    }

    //- An array of the expected count (expected = npos: any count up to a
    //  sanity limit of the bytes left in a state file)
    template<class T>
    void getArray(std::vector<T>& v, std::size_t expected, const char* what)
    {
        const auto n = get<std::uint64_t>(what);
        if (expected != std::size_t(-1) && n != expected)
        {
            std::ostringstream msg;
            msg << what << " has " << n << " entries, expected " << expected
                << " (a corrupt file)";
            fail(msg.str());
        }
        if (n > (std::uint64_t(1) << 40)/sizeof(T))
        {
            fail(std::string(what) + " claims " + std::to_string(n)
                 + " entries: a corrupt file or not a DEM state");
        }
        v.resize(std::size_t(n));
        getBytes(v.data(), v.size()*sizeof(T), what);
    }

private:
    std::istream& in_;
    const std::string& source_;
};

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

} // namespace

namespace
{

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

void DemSystem::writeState(std::ostream& out) const
{
    StateWriter w(out);
    w.putBytes(stateMagic, sizeof stateMagic);
    w.put(stateVersion);
    w.put(byteOrderMark);

    const Configuration config = configurationOf(box_, laws_, lockRotation_, neighbours_);
    w.put(std::uint32_t(config.size()));
    for (const auto& [name, value] : config)
    {
        w.put(std::uint32_t(name.size()));
        w.putBytes(name.data(), name.size());
        w.put(value);
    }

    w.put(time_);
    w.put(std::int64_t(steps_));
    w.put(std::uint8_t(forcesReady_ ? 1 : 0));

    const Particles& P = particles_;
    std::vector<std::int64_t> ids(P.id.begin(), P.id.end());
    w.putArray(ids);
    w.putArray(P.radius);
    w.putArray(P.mass);
    w.putArray(P.inertia);
    w.putArray(P.fixed);
    for (const std::vector<Vector3>* field :
         {&P.position, &P.velocity, &P.angularVelocity, &P.contactForce, &P.dlvoForce,
          &P.lubricationForce, &P.externalForce, &P.externalTorque, &P.contactTorque,
          &internalForce_, &internalTorque_, &buoyantWeight_})
    {
        w.putArray(*field);
    }
    w.putArray(P.image);
    w.putArray(inverseMass_);
    w.putArray(inverseInertia_);

    w.putArray(wallHistory_);
    w.put(std::uint64_t(wallCandidates_.size()));
    for (const WallCandidate& c : wallCandidates_)
    {
        w.put(std::uint64_t(c.particle));
        w.put(std::int32_t(c.wall));
    }

    w.put(std::int64_t(neighbours_.builds()));
    w.put(std::uint64_t(neighbours_.pairs().size()));
    for (const NeighbourPair& pair : neighbours_.pairs())
    {
        w.put(std::int32_t(pair.i));
        w.put(std::int32_t(pair.j));
        w.put(pair.image);
        w.put(std::uint8_t(pair.shifted ? 1 : 0));
        w.putBytes(pair.tangentialDisplacement.data(), 3*sizeof(double));
        w.put(pair.dashpot);
    }
    w.putArray(neighbours_.positionsAtBuild());

    w.put(ledger_.energy);
    w.put(ledger_.startEnergy);
    w.put(ledger_.sourceWork);
    w.put(ledger_.grossWork);
    w.put(springEnergy_);

    w.putBytes(stateEnd, sizeof stateEnd);
    if (!out)
    {
        throw std::runtime_error("DEM state: writing failed (disk full or stream closed)");
    }
}

void DemSystem::readState(std::istream& in, const std::string& source)
{
    StateReader r(in, source);

    char magic[8];
    r.getBytes(magic, sizeof magic, "the header");
    if (std::memcmp(magic, stateMagic, sizeof magic) != 0)
    {
        r.fail("not a DEM state (the file does not start with FINESDEM)");
    }
    const auto version = r.get<std::uint32_t>("the header version");
    if (version != stateVersion)
    {
        r.fail("DEM state version " + std::to_string(version) + ", this build reads version "
               + std::to_string(stateVersion));
    }
    if (r.get<std::uint32_t>("the byte-order mark") != byteOrderMark)
    {
        r.fail("written on a machine of the other byte order");
    }

    // The configuration: the state belongs to a system set up as this one
    const Configuration mine = configurationOf(box_, laws_, lockRotation_, neighbours_);
    const auto configCount = r.get<std::uint32_t>("the configuration count");
    if (configCount > 10000) r.fail("a corrupt configuration count");
    Configuration theirs;
    for (std::uint32_t k = 0; k < configCount; ++k)
    {
        const auto length = r.get<std::uint32_t>("a configuration name");
        if (length > 1000) r.fail("a corrupt configuration name");
        std::string name(length, '\0');
        r.getBytes(name.data(), length, "a configuration name");
        theirs.emplace_back(name, r.get<double>("a configuration value"));
    }
    for (std::size_t k = 0; k < std::max(mine.size(), theirs.size()); ++k)
    {
        if (k < mine.size() && k < theirs.size() && mine[k] == theirs[k]) continue;
        std::ostringstream msg;
        msg << "the state was written by a differently set up system: ";
        if (k < mine.size() && k < theirs.size() && mine[k].first == theirs[k].first)
        {
            msg << mine[k].first << " is " << exactText(theirs[k].second) << " in the state and "
                << exactText(mine[k].second) << " here";
        }
        else
        {
            msg << "the state has " << (k < theirs.size() ? theirs[k].first : "nothing")
                << " where this system has " << (k < mine.size() ? mine[k].first : "nothing");
        }
        msg << " (restart with the scene the state was written with)";
        r.fail(msg.str());
    }

    // Read everything into temporaries: a failure leaves this system as it was
    const double time = r.get<double>("the time");
    const auto steps = r.get<std::int64_t>("the step count");
    const bool forcesReady = r.get<std::uint8_t>("the forces-ready flag") != 0;

    Particles P;
    std::vector<std::int64_t> ids;
    r.getArray(ids, std::size_t(-1), "the particle ids");
    const std::size_t n = ids.size();
    if (particles_.size() != 0)
    {
        if (particles_.size() != n)
        {
            r.fail("the state has " + std::to_string(n) + " particles, this system "
                   + std::to_string(particles_.size())
                   + " (restart with the scene the state was written with)");
        }
        for (std::size_t p = 0; p < n; ++p)
        {
            if (particles_.id[p] != ids[p])
            {
                r.fail("particle " + std::to_string(p) + " has id " + std::to_string(ids[p])
                       + " in the state and " + std::to_string(particles_.id[p])
                       + " here (restart with the scene the state was written with)");
            }
        }
    }
    P.id.assign(ids.begin(), ids.end());
    r.getArray(P.radius, n, "the particle radii");
    r.getArray(P.mass, n, "the particle masses");
    r.getArray(P.inertia, n, "the particle moments of inertia");
    r.getArray(P.fixed, n, "the particle fixed flags");
    std::vector<Vector3> internalForce, internalTorque, buoyantWeight;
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
        {&internalForce, "the internal forces"},
        {&internalTorque, "the internal torques"},
        {&buoyantWeight, "the buoyant weights"}};
    for (const auto& [field, what] : fields) r.getArray(*field, n, what);
    r.getArray(P.image, n, "the periodic images");
    std::vector<double> inverseMass, inverseInertia;
    r.getArray(inverseMass, n, "the inverse masses");
    r.getArray(inverseInertia, n, "the inverse moments of inertia");

    std::vector<Vector3> wallHistory;
    r.getArray(wallHistory, 6*n, "the wall contact histories");
    const auto candidateCount = r.get<std::uint64_t>("the wall candidate count");
    if (candidateCount > 6*n) r.fail("a corrupt wall candidate count");
    std::vector<WallCandidate> wallCandidates(candidateCount);
    for (WallCandidate& c : wallCandidates)
    {
        c.particle = std::size_t(r.get<std::uint64_t>("a wall candidate"));
        c.wall = r.get<std::int32_t>("a wall candidate");
        if (c.particle >= n || c.wall < 0 || c.wall > 5) r.fail("a corrupt wall candidate");
    }

    const auto builds = r.get<std::int64_t>("the neighbour build count");
    const auto pairCount = r.get<std::uint64_t>("the neighbour pair count");
    if (pairCount > (std::uint64_t(1) << 36)) r.fail("a corrupt neighbour pair count");
    std::vector<NeighbourPair> pairs(pairCount);
    for (NeighbourPair& pair : pairs)
    {
        pair.i = r.get<std::int32_t>("a neighbour pair");
        pair.j = r.get<std::int32_t>("a neighbour pair");
        pair.image = r.get<std::array<std::int8_t, 3>>("a neighbour pair image");
        pair.shifted = r.get<std::uint8_t>("a neighbour pair") != 0;
        r.getBytes(pair.tangentialDisplacement.data(), 3*sizeof(double),
                   "a neighbour pair history");
        pair.dashpot = r.get<double>("a neighbour pair dashpot");
        if (pair.i < 0 || pair.j < 0 || std::size_t(pair.i) >= n || std::size_t(pair.j) >= n)
        {
            r.fail("a corrupt neighbour pair (particle index out of range)");
        }
    }
    std::vector<Vector3> positionsAtBuild;
    // Empty until the first build (a state written before any step)
    r.getArray(positionsAtBuild, std::size_t(-1), "the positions at the neighbour build");
    if (!positionsAtBuild.empty() && positionsAtBuild.size() != n)
    {
        r.fail("the positions at the neighbour build do not match the particle count "
               "(a corrupt file)");
    }

    EnergyLedger ledger;
    ledger.energy = r.get<double>("the energy ledger");
    ledger.startEnergy = r.get<double>("the energy ledger");
    ledger.sourceWork = r.get<double>("the energy ledger");
    ledger.grossWork = r.get<double>("the energy ledger");
    const double springEnergy = r.get<double>("the spring energy");

    char end[8];
    r.getBytes(end, sizeof end, "the end mark");
    if (std::memcmp(end, stateEnd, sizeof end) != 0)
    {
        r.fail("no end mark where the state should end: a corrupt file");
    }

    // The arrays a state file does not hold are zero-sized in P: none
    particles_ = std::move(P);
    internalForce_ = std::move(internalForce);
    internalTorque_ = std::move(internalTorque);
    buoyantWeight_ = std::move(buoyantWeight);
    inverseMass_ = std::move(inverseMass);
    inverseInertia_ = std::move(inverseInertia);
    wallHistory_ = std::move(wallHistory);
    wallCandidates_ = std::move(wallCandidates);
    neighbours_.restore(std::move(pairs), std::move(positionsAtBuild), long(builds));
    ledger_ = ledger;
    springEnergy_ = springEnergy;
    time_ = time;
    steps_ = long(steps);
    forcesReady_ = forcesReady;
    worstOverlap_ = OverlapRecord{};
    stepWork_ = stepGrossWork_ = 0.0;
}

} // namespace fines::dem
