// sceneCheck: the report of a scene before it is run (sceneCheck.h): the
// dimensionless numbers, the bounds, which physics matter and which can be
// switched off, and the resolution a drag accuracy needs.
//
//   sceneCheck scene.json [options]
//   sceneCheck -case DIR  [options]   an OpenFOAM case: caseToScene writes its
//                                     scene to a temporary folder (the case's
//                                     own scene.json when caseToScene fails)
// options (one dash or two):
//   -accuracy A      relative drag accuracy wanted (default 0.05)
//   -temperature T   brine temperature [K] for eq (25) (default 293)
//   -velocity U      characteristic (peak) flow velocity [m/s] instead of the
//                    Poiseuille estimate
//   -table CSV       speed-accuracy table (default: the first of
//                    $FINES_DIR/benchmarks/speedAccuracy/results/*.csv, else
//                    the built-in Zick & Homsy table)
//   -output DIR      where sceneCheck.json goes (default: the scene's folder,
//                    or the case)
// Prints the report (Markdown) on stdout. Exit status 0, 1 on bad input.
#include "sceneCheck.h"

#include "cli/commandLine.h"
#include "cli/guardedMain.h"
#include "dem/scene.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace fines;

namespace
{

const char* const description =
    "Reports a scene's dimensionless numbers (particle Reynolds, Stokes, Peclet eq (25),\n"
    "Bond eq (24), dislodgement eq (27)), the Debye length against the DLVO cut-off, the\n"
    "lattice Mach number, cells per diameter, the eq (14) and lubrication step bounds,\n"
    "which physics matter or can be switched off, and the cells per diameter the drag\n"
    "accuracy A needs. Writes sceneCheck.json. Each option takes one dash or two.";

const char* const usage =
    "Usage: sceneCheck <scene.json> | -case <dir> [-accuracy A] [-temperature T]\n"
    "                  [-velocity U] [-table file.csv] [-output dir]";

//- The command line
struct Arguments
{
    sceneCheck::Options options;
    std::string scene, caseDir, output;
};

//- The options declared on app, read into a
void declareOptions(CLI::App& app, Arguments& a)
{
    app.add_option("scene", a.scene, "the scene file (src/dem/sceneFormat.md)")
        ->type_name("<scene.json>");
    app.add_option("--case", a.caseDir,
                   "an OpenFOAM case instead of a scene: caseToScene writes its scene\n"
                   "(the case's own scene.json when caseToScene fails)")
        ->type_name("DIR");
    // A relative accuracy of 1 or more asks for nothing
    const CLI::Validator belowOne(
        [](std::string& text) {
            return std::stod(text) < 1.0 ? std::string()
                                         : cli::expected("a fraction below 1", text);
        },
        "");
    cli::addNumber(app, "--accuracy", a.options.accuracy,
                   "relative drag accuracy wanted, between 0 and 1 (default 0.05)")
        ->type_name("A")
        ->check(cli::positiveNumber("a positive number"))
        ->check(belowOne);
    cli::addNumber(app, "--temperature", a.options.temperature,
                   "brine temperature [K] for eq (25) (default 293)")
        ->type_name("T")
        ->check(cli::positiveNumber("a positive number"));
    cli::addNumber(app, "--velocity", a.options.velocity,
                   "characteristic (peak) flow velocity [m/s] instead of the\n"
                   "Poiseuille estimate")
        ->type_name("U")
        ->check(cli::positiveNumber("a positive number"));
    app.add_option("--table", a.options.accuracyTable,
                   "speed-accuracy table (default: the first of\n"
                   "$FINES_DIR/benchmarks/speedAccuracy/results/*.csv, else\n"
                   "the built-in Zick & Homsy table)")
        ->type_name("file.csv");
    app.add_option("--moving-contact-table", a.options.movingContactTable,
                   "the detachment convergence study's table for a free particle\n"
                   "that starts within a cell of a surface (default:\n"
                   "$FINES_DIR/tutorials/detachment/convergence/results/\n"
                   "speedAccuracy.csv where it exists)")
        ->type_name("file.csv");
    app.add_option("--output", a.output,
                   "where sceneCheck.json goes (default: the scene's folder, or the case)")
        ->type_name("dir");
}

//- The first CSV of the speed-accuracy study, or empty
std::string studyTable()
{
    const char* root = std::getenv("FINES_DIR");
    if (!root) return {};
    const fs::path dir = fs::path(root) / "benchmarks" / "speedAccuracy" / "results";
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return {};
    std::string first;
    for (const auto& e : fs::directory_iterator(dir, ec))
        if (e.path().extension() == ".csv" && (first.empty() || e.path().string() < first))
            first = e.path().string();
    return first;
}

//- The detachment convergence study's table, or empty
std::string movingContactStudyTable()
{
    const char* root = std::getenv("FINES_DIR");
    if (!root) return {};
    const fs::path file = fs::path(root) / "tutorials" / "detachment" / "convergence" / "results"
                          / "speedAccuracy.csv";
    std::error_code ec;
    return fs::is_regular_file(file, ec) ? file.string() : std::string();
}

//- The scene file of an OpenFOAM case, written by caseToScene into a
//  temporary folder; the case's scene.json when caseToScene fails
std::string caseScene(const std::string& caseDir)
{
    char pattern[] = "/tmp/sceneCheck.XXXXXX";
    const char* tmp = mkdtemp(pattern);
    if (tmp)
    {
        const std::string out = std::string(tmp) + "/scene.json";
        const std::string command = "caseToScene -case '" + caseDir + "' -output '" + out + "' > '"
                                    + std::string(tmp) + "/log.caseToScene' 2>&1";
        if (std::system(command.c_str()) == 0 && fs::exists(out)) return out;
        std::cerr << "sceneCheck: caseToScene -case " << caseDir << " failed (log: " << tmp
                  << "/log.caseToScene)";
    }
    const fs::path own = fs::path(caseDir) / "scene.json";
    if (fs::exists(own))
    {
        std::cerr << "; using " << own.string() << '\n';
        return own.string();
    }
    throw std::invalid_argument(caseDir
                                + ": no scene: caseToScene failed (is the mesh there: "
                                  "blockMesh, placeParticles?) and there is no scene.json");
}

//- The report of the scene or case of a; writes sceneCheck.json
int check(Arguments a)
{
    sceneCheck::Options& options = a.options;
    if (options.accuracyTable.empty())
    {
        options.accuracyTable = studyTable();
        options.accuracyTableFound = !options.accuracyTable.empty();
    }
    if (options.movingContactTable.empty()) options.movingContactTable = movingContactStudyTable();
    if (!a.caseDir.empty())
    {
        options.openFoamCase = true;
        a.scene = caseScene(a.caseDir);
        if (a.output.empty()) a.output = a.caseDir;
    }
    if (a.output.empty()) a.output = fs::path(a.scene).parent_path().string();
    if (a.output.empty()) a.output = ".";

    const dem::Scene s = dem::readScene(a.scene);
    // caseToScene's temporary folder is not needed once the scene is read
    if (!a.caseDir.empty() && a.scene.rfind("/tmp/sceneCheck.", 0) == 0)
        fs::remove_all(fs::path(a.scene).parent_path());
    sceneCheck::Report report = sceneCheck::checkScene(s, options);
    if (!a.caseDir.empty()) report.scene = a.caseDir + " (caseToScene)";
    std::cout << sceneCheck::markdown(report);
    fs::create_directories(a.output);
    const fs::path json = fs::path(a.output) / "sceneCheck.json";
    std::ofstream(json) << sceneCheck::toJson(report).dump(2) << '\n';
    std::cerr << "sceneCheck: wrote " << json.string() << '\n';
    return cli::exitDone;
}

} // namespace

int main(int argc, char* argv[])
{
    return cli::guardedMain("sceneCheck", [&]() -> int {
        CLI::App app(description, "sceneCheck");
        cli::setUsage(app, usage);
        Arguments arguments;
        declareOptions(app, arguments);
        try
        {
            cli::parse(app, argc, argv);
        }
        catch (const CLI::CallForHelp&)
        {
            std::cout << app.help();
            return cli::exitDone;
        }
        catch (const CLI::ParseError& e)
        {
            std::cerr << "sceneCheck: " << e.what() << " (see --help)\n";
            return cli::exitBadInput;
        }
        if (arguments.scene.empty() == arguments.caseDir.empty())
        {
            std::cerr << "sceneCheck: give a scene file or -case DIR (one of the two)\n";
            return cli::exitBadInput;
        }
        try
        {
            return check(arguments);
        }
        catch (const std::exception& e)
        {
            // A scene, a case or a table that cannot be read or checked
            std::cerr << "sceneCheck: " << e.what() << '\n';
            return cli::exitBadInput;
        }
    });
}
