// lbmDem: run a coupled LBM-DEM scene: the DEM scene of src/dem/sceneFormat.md
// with its "fluid" section, a D3Q15 lattice over the whole box, coupled by the
// Noble-Torczynski immersed boundary (lbmReference, CoupledSystem). A scene
// without a fluid section runs the DEM alone (as demRun does: no lattice is
// made, the same outputs), so that a dry scene costs no lattice.
//
// Writes, in the scene's output folder: particles.csv (the project's particle
// time series, fh = the fluid's force) at output.interval, fluid_<step>.vti at
// fluid.vtkInterval, checkpoint.bin (the whole state, for -restart) at
// output.checkpointInterval and at the end, summary.json at the end, and, if
// the run fails (a non-finite fluid or particle state, a lattice Mach number
// above fluid.maxMach, a particle through a wall, the DEM's energy and overlap
// checks, more DEM sub-steps than an int holds), lastGoodState.csv with the
// last particle state that passed the checks and checkpoint.bin of that
// state, to restart from.
//
// lbmDem scene.json -restart (or "restart": true in the scene) continues from
// checkpoint.bin: particles.csv is cut back to the rows written up to the
// checkpoint and continued, so that on one thread it ends identical, byte for
// byte, to that of an uninterrupted run.
// Exit status: 0 done, 1 bad input (a bad or missing checkpoint included,
// and a scene whose eq (14) asks for more DEM sub-steps than an int holds),
// 2 the run failed.
#include "lbmDemRun.h"

#include "cli/commandLine.h"
#include "cli/guardedMain.h"

#include <iostream>
#include <optional>

namespace
{

//- Empty when the command line is not a run (help: status 0; a usage error:
//  status 1, with the error on one line)
std::optional<fines::lbmDem::Arguments> parseArguments(int argc, char* argv[], int* status)
{
    namespace cli = fines::cli;
    fines::lbmDem::Arguments a;
    CLI::App app("Runs a coupled lattice Boltzmann - DEM scene (the DEM alone without a\n"
                 "fluid section); the scene format, every key with its unit, the fluid\n"
                 "section included, is documented in src/dem/sceneFormat.md.",
                 "lbmDem");
    cli::setUsage(app, "Usage: lbmDem <scene.json> [-restart]");
    app.add_option("scene", a.scene, "the scene file")->type_name("<scene.json>")->required();
    app.add_flag("--restart", a.restart,
                 "continue from <output>/checkpoint.bin (also \"restart\": true\n"
                 "in the scene)");
    try
    {
        cli::parse(app, argc, argv);
    }
    catch (const CLI::CallForHelp&)
    {
        std::cout << app.help();
        *status = cli::exitDone;
        return std::nullopt;
    }
    catch (const CLI::ParseError& e)
    {
        std::cerr << "lbmDem: " << e.what() << " (see --help)\n";
        *status = cli::exitBadInput;
        return std::nullopt;
    }
    return a;
}

} // namespace

int main(int argc, char* argv[])
{
    return fines::cli::guardedMain("lbmDem", [&] {
        int status = 0;
        const std::optional<fines::lbmDem::Arguments> args = parseArguments(argc, argv, &status);
        if (!args) return status;
        fines::lbmDem::Run run(*args);
        return run.execute();
    });
}
