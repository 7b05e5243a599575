/*---------------------------------------------------------------------------*\
Application
    caseToScene

Description
    Turns an OpenFOAM case of the resolved CFD-DEM solver into the JSON scene
    of the lattice Boltzmann reference (src/dem/sceneFormat.md), so that both
    methods run the very same scene from one case directory:

        caseToScene [-case dir] [-output file]     (default <case>/scene.json)
        lbmDem <case>/scene.json

    The DEM part (box and boundaries from the mesh, force laws, particles)
    comes from the one translator Foam::demCloudScene, the one the solver
    uses ('lubricationModel corrected' becomes forces.lubrication.model
    "corrected" with its correctedCoeffs, the cut-offs in cells of
    forces.lubrication.cellSize, the mesh's smallest cell edge: fluid.spacing
    on the uniform mesh); so does box.wallVelocity, from the wall patches of
    the start time's U (fixedValue or movingWallVelocity: the patch value;
    noSlip: at rest), which lbmDem's moving bounce-back and the DEM's wall
    contact then see. The "fluid" section comes from the case:

        density, viscosity  rho and nu of constant/transportProperties
                            (viscosity is kinematic, m^2/s, as lbmDem reads it)
        spacing             the cell size: every cell must be the same cube
        bodyForce           U's explicit part Su of the fvOptions
                            vectorSemiImplicitSource (selectionMode all,
                            volumeMode specific: an acceleration, m/s^2)
        tau                 system/lbmDict tau, default 1 (the paper's)

    and time.end = controlDict endTime, output.interval = writeInterval
    (writeControl runTime or adjustableRunTime). The optional system/lbmDict
    may also give the lbmDem keys vtkInterval, maxMach, solidCollision,
    collision (bgk or trt), magic (TRT's Lambda, with collision trt),
    solidWeighting (nobleTorczynski, fixedPermeability or nobleTorczynskiTau1),
    demSubSteps, driveOnParticles, and outputDirectory (output.directory,
    relative to the scene file; default lbmDem).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "fvMesh.H"
#include "volFields.H"
#include "columnFvMesh.H"
#include "IOdictionary.H"
#include "Tuple2.H"
#include "Switch.H"

#include "demCloudScene.H"
#include "demCloudDictionary.H"
#include "sigFpe.H"
#include "inputErrors.H"
#include "dem/sceneWriter.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <utility>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

nlohmann::json toJson(const vector& v)
{
    return nlohmann::json::array({v.x(), v.y(), v.z()});
}

//- A word entry that must be one of two
word oneOf(const dictionary& dict, const word& key, const wordList& allowed)
{
    const word w = dict.get<word>(key);
    if (!allowed.found(w))
    {
        string choices;
        forAll(allowed, i)
        {
            choices += (i == 0 ? "" : (i + 1 == allowed.size() ? " or " : ", "))
                + allowed[i];
        }
        FatalIOErrorInFunction(dict)
            << "entry '" << key << "' in " << dict.name() << " must be "
            << choices << ", got " << w << exit(FatalIOError);
    }
    return w;
}

//- A case dictionary, or an empty one when it is optional and absent
IOdictionary readCaseDict
(
    const fvMesh& mesh,
    const word& name,
    const fileName& instance,
    bool required
)
{
    IOobject io
    (
        name,
        instance,
        mesh,
        required ? IOobject::MUST_READ : IOobject::READ_IF_PRESENT,
        IOobject::NO_WRITE,
        false
    );
    return IOdictionary(io);
}

//- The uniform cell size: every cell an axis-aligned cube of one size. It is
//  the box length over the cell count, exact for a blockMesh box
scalar uniformSpacing(const fvMesh& mesh)
{
    const pointField& points = mesh.points();
    const labelListList& cellPoints = mesh.cellPoints();
    const vector length = mesh.bounds().span();
    const scalar dx = length.x()/std::round(length.x()/std::cbrt(mesh.V()[0]));
    forAll(cellPoints, celli)
    {
        const boundBox cellBox(points, cellPoints[celli], false);
        const vector span = cellBox.span();
        if
        (
            cmptMax(cmptMag(span - vector::one*dx)) > 1e-6*dx
         || mag(mesh.V()[celli] - pow3(dx)) > 1e-6*pow3(dx)
        )
        {
            FatalErrorInFunction
                << "the lattice Boltzmann reference needs a mesh of uniform "
                << "cubic cells (fluid.spacing): cell " << celli << " at "
                << mesh.C()[celli] << " spans " << span << " m with volume "
                << mesh.V()[celli] << " m^3, not a cube of " << dx
                << " m; mesh the case with one uniform block (blockMeshDict)"
                << exit(FatalError);
        }
    }
    return dx;
}

//- The body-force acceleration of the fvOptions vectorSemiImplicitSource
vector bodyForce(const fvMesh& mesh, const scalar endTime)
{
    IOdictionary options(readCaseDict(mesh, "fvOptions", mesh.time().constant(), false));
    if (options.empty())
    {
        options = readCaseDict(mesh, "fvOptions", mesh.time().system(), false);
    }
    if (options.empty())
    {
        FatalIOErrorInFunction(options)
            << "no fvOptions (constant/fvOptions or system/fvOptions): the lattice "
            << "Boltzmann reference needs the driving body force, a "
            << "vectorSemiImplicitSource on U with selectionMode all and "
            << "volumeMode specific" << exit(FatalIOError);
    }

    bool found = false;
    vector g(Zero);
    for (const entry& e : options)
    {
        if (!e.isDict()) continue;
        const dictionary& dict = e.dict();
        if (!dict.getOrDefault<Switch>("active", true)) continue;
        const word type = dict.get<word>("type");
        if (type != "vectorSemiImplicitSource")
        {
            FatalIOErrorInFunction(dict)
                << e.keyword() << ": type " << type << ": caseToScene translates "
                << "only vectorSemiImplicitSource (the body force); the lattice "
                << "Boltzmann reference has no counterpart of this source"
                << exit(FatalIOError);
        }
        const dictionary& coeffs = dict.optionalSubDict(type + "Coeffs");

        const word selection = coeffs.get<word>("selectionMode");
        if (selection != "all")
        {
            FatalIOErrorInFunction(coeffs)
                << "selectionMode: expected all (a body force on the whole "
                << "fluid), got " << selection << exit(FatalIOError);
        }
        const word volumeMode = coeffs.get<word>("volumeMode");
        if (volumeMode != "specific")
        {
            FatalIOErrorInFunction(coeffs)
                << "volumeMode: expected specific (Su an acceleration in m/s^2), "
                << "got " << volumeMode << exit(FatalIOError);
        }
        scalar timeStart = -1;
        if (coeffs.readIfPresent("timeStart", timeStart))
        {
            const scalar duration = coeffs.get<scalar>("duration");
            if (timeStart > 0 || timeStart + duration < endTime)
            {
                FatalIOErrorInFunction(coeffs)
                    << "timeStart, duration: the source acts from " << timeStart
                    << " to " << timeStart + duration << " s, not over the whole "
                    << "run (0 to endTime " << endTime << " s); the lattice "
                    << "Boltzmann reference drives with a constant force"
                    << exit(FatalIOError);
            }
        }
        const dictionary& rates = coeffs.subDict("injectionRateSuSp");
        if (!rates.found("U"))
        {
            FatalIOErrorInFunction(rates)
                << "injectionRateSuSp: no entry U ((gx gy gz) 0)"
                << exit(FatalIOError);
        }
        const Tuple2<vector, scalar> suSp = rates.get<Tuple2<vector, scalar>>("U");
        if (suSp.second() != 0)
        {
            FatalIOErrorInFunction(rates)
                << "injectionRateSuSp: U: the implicit part Sp must be 0 (a "
                << "constant body force), got " << suSp.second() << exit(FatalIOError);
        }
        if (found)
        {
            FatalIOErrorInFunction(dict)
                << e.keyword() << ": a second body force; give one "
                << "vectorSemiImplicitSource" << exit(FatalIOError);
        }
        found = true;
        g = suSp.first();
    }
    if (!found)
    {
        FatalIOErrorInFunction(options)
            << "no active vectorSemiImplicitSource in fvOptions: the lattice "
            << "Boltzmann reference needs the driving body force U Su"
            << exit(FatalIOError);
    }
    return g;
}

//- The "fluid" section: rho and nu of transportProperties, the uniform cell
//  size, the fvOptions body force, and the lattice's own settings of the
//  optional system/lbmDict (each number checked before it is written);
//  sets the output directory of the run
nlohmann::json fluidSection
(
    const fvMesh& mesh,
    const scalar endTime,
    fines::dem::RunControl& run
)
{
    using namespace demCloudDictionary;
    const Time& runTime = mesh.time();
    const IOdictionary transport
    (
        readCaseDict(mesh, "transportProperties", runTime.constant(), true)
    );
    const scalar nu = dimensionedScalar("nu", dimViscosity, transport).value();
    const scalar rho = dimensionedScalar("rho", dimDensity, transport).value();
    // Every density times k, nu divided by k (src/dem/sceneFormat.md,
    // fluid.inertiaScale)
    const scalar inertiaScale = demCloudInertiaScale(mesh);

    const IOdictionary lbmDict
    (
        readCaseDict(mesh, "lbmDict", runTime.system(), false)
    );
    allowOnly
    (
        lbmDict,
        {"tau", "vtkInterval", "maxMach", "solidCollision", "collision",
         "magic", "solidWeighting", "demSubSteps", "driveOnParticles",
         "outputDirectory"}
    );
    run.outputDirectory =
        lbmDict.getOrDefault<fileName>("outputDirectory", "lbmDem");

    // tau above 1/2: eq (19), nu = (tau - 1/2) dx^2/(3 dt), for a positive
    // viscosity
    nlohmann::json fluid =
    {
        {"density", rho},
        {"viscosity", nu},
        {"spacing", uniformSpacing(mesh)},
        {"tau", above(lbmDict, "tau", "BGK relaxation time tau [-]", 0.5, 1.0)},
        {"bodyForce", toJson(bodyForce(mesh, endTime))}
    };
    if (transport.found("inertiaScale"))
    {
        fluid["inertiaScale"] = inertiaScale;
    }
    if (lbmDict.found("vtkInterval"))
    {
        fluid["vtkInterval"] =
            positive(lbmDict, "vtkInterval", "VTK interval [s]");
    }
    if (lbmDict.found("maxMach"))
    {
        fluid["maxMach"] =
            positive(lbmDict, "maxMach", "largest lattice Mach number [-]");
    }
    if (lbmDict.found("solidCollision"))
    {
        fluid["solidCollision"] = lbmDict.get<word>("solidCollision");
    }
    const std::pair<word, wordList> choices[] =
    {
        {"collision", {"bgk", "trt"}},
        {
            "solidWeighting",
            {"nobleTorczynski", "fixedPermeability", "nobleTorczynskiTau1"}
        }
    };
    for (const auto& [key, allowed] : choices)
    {
        if (lbmDict.found(key))
        {
            fluid[key] = oneOf(lbmDict, key, allowed);
        }
    }
    if (lbmDict.found("magic"))
    {
        fluid["magic"] = positive
        (
            lbmDict, "magic",
            "TRT magic parameter Lambda = (tau+ - 1/2)(tau- - 1/2) [-]"
        );
    }
    if (lbmDict.found("demSubSteps"))
    {
        const label n = lbmDict.get<label>("demSubSteps");
        if (n < 1 || n > 1000000000)
        {
            FatalIOErrorInFunction(lbmDict)
                << "entry 'demSubSteps' (DEM sub-steps per fluid step) in "
                << lbmDict.name() << " must be a whole number from 1 to 1e9,"
                << " got " << n << exit(FatalIOError);
        }
        fluid["demSubSteps"] = n;
    }
    if (lbmDict.found("driveOnParticles"))
    {
        fluid["driveOnParticles"] = bool(lbmDict.get<Switch>("driveOnParticles"));
    }
    return fluid;
}

} // namespace

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Write the lattice Boltzmann reference's JSON scene of a CFD-DEM case"
        " (default <case>/scene.json)"
    );
    argList::noParallel();
    argList::addOption("output", "file", "the scene file to write");
    #include "setRootCase.H"
    // OpenFOAM's floating-point trap would end the reading of a number that
    // overflows ("1e999") inside the parser with a bare SIGFPE; untrapped,
    // the parser refuses it as an ill-defined entry naming the keyword, and
    // the readers check every number before any arithmetic on it
    sigFpe::unset(false);
    inputErrors::throwWhileReading();
    try
    {
        #include "createTime.H"
        #include "createMesh.H"

        fines::dem::Scene scene = Foam::demCloudScene(mesh);

        const fileName output = args.getOrDefault<fileName>
        (
            "output", runTime.path()/"scene.json"
        );

        // Run control: the lattice takes its own step (eq (19)); end and output
        // times are the case's
        const dictionary& control = runTime.controlDict();
        const scalar endTime = runTime.endTime().value();
        const word writeControl = control.get<word>("writeControl");
        if (writeControl != "runTime" && writeControl != "adjustableRunTime")
        {
            FatalIOErrorInFunction(control)
                << "writeControl: expected runTime or adjustableRunTime (the output "
                << "interval in seconds, the same for both methods), got "
                << writeControl << exit(FatalIOError);
        }
        scene.run.timeStep = 0;
        scene.run.endTime = endTime;
        scene.run.outputInterval = demCloudDictionary::positive
        (
            control, "writeInterval", "output interval [s]"
        );

        const nlohmann::json fluid(fluidSection(mesh, endTime, scene.run));

        scene.document = {{"description", "from the OpenFOAM case " + runTime.path()}};
        try
        {
            fines::dem::writeScene(scene, output, fluid);
            // The written file must read back: the DEM checks of the reader
            fines::dem::readScene(output);
        }
        catch (const std::exception& e)
        {
            FatalErrorInFunction
                << e.what() << exit(FatalError);
        }

        Info<< "Wrote " << output << ": " << scene.particles.size() << " particles, "
            << "lattice spacing " << fluid["spacing"].get<double>() << " m, tau "
            << fluid["tau"].get<double>() << ", body force " << fluid["bodyForce"].dump()
            << " m/s^2" << nl << nl << "End" << nl << endl;

        return 0;
    }
    catch (Foam::error& err)
    {
        inputErrors::exitWith(err);
    }
}

// ************************************************************************* //
