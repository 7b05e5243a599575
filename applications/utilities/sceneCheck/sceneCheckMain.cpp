// sceneCheck: the report of a scene before it is run (sceneCheck.h): the
// dimensionless numbers, the bounds, which physics matter and which can be
// switched off, and the resolution a drag accuracy needs.
//
//   sceneCheck scene.json [options]
//   sceneCheck -case DIR  [options]   an OpenFOAM case: caseToScene writes its
//                                     scene to a temporary folder (the case's
//                                     own scene.json when caseToScene fails)
// options:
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

void usage(std::ostream& os)
{
    os << "Usage: sceneCheck <scene.json> | -case <dir> [-accuracy A] [-temperature T]\n"
          "                  [-velocity U] [-table file.csv] [-output dir]\n"
          "Reports a scene's dimensionless numbers (particle Reynolds, Stokes, Peclet eq (25),\n"
          "Bond eq (24), dislodgement eq (27)), the Debye length against the DLVO cut-off, the\n"
          "lattice Mach number, cells per diameter, the eq (14) and lubrication step bounds,\n"
          "which physics matter or can be switched off, and the cells per diameter the drag\n"
          "accuracy A needs. Writes sceneCheck.json.\n";
}

double numberArgument(const std::string& option, const char* text)
{
    try
    {
        std::size_t used = 0;
        const double x = std::stod(text, &used);
        if (used == std::string(text).size() && x > 0.0) return x;
    }
    catch (const std::exception&)
    {
    }
    throw std::invalid_argument(option + ": expected a positive number, got '" + text + "'");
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

//- The scene file of an OpenFOAM case, written by caseToScene into a
//  temporary folder; the case's scene.json when caseToScene fails
std::string caseScene(const std::string& caseDir)
{
    char pattern[] = "/tmp/sceneCheck.XXXXXX";
    const char* tmp = mkdtemp(pattern);
    if (tmp)
    {
        const std::string out = std::string(tmp) + "/scene.json";
        const std::string command = "caseToScene -case '" + caseDir + "' -output '" + out
                                    + "' > '" + std::string(tmp) + "/log.caseToScene' 2>&1";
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
    throw std::invalid_argument(caseDir + ": no scene: caseToScene failed (is the mesh there: "
                                          "blockMesh, placeParticles?) and there is no scene.json");
}

} // namespace

int main(int argc, char* argv[])
{
    sceneCheck::Options options;
    std::string scene, caseDir, output;
    try
    {
        for (int a = 1; a < argc; ++a)
        {
            const std::string arg = argv[a];
            auto value = [&]() -> const char* {
                if (a + 1 >= argc) throw std::invalid_argument(arg + ": expected a value");
                return argv[++a];
            };
            if (arg == "-help" || arg == "--help")
            {
                usage(std::cout);
                return 0;
            }
            else if (arg == "-case") caseDir = value();
            else if (arg == "-accuracy") options.accuracy = numberArgument(arg, value());
            else if (arg == "-temperature") options.temperature = numberArgument(arg, value());
            else if (arg == "-velocity") options.velocity = numberArgument(arg, value());
            else if (arg == "-table") options.accuracyTable = value();
            else if (arg == "-output") output = value();
            else if (!arg.empty() && arg[0] == '-')
                throw std::invalid_argument("unknown option " + arg);
            else if (scene.empty()) scene = arg;
            else throw std::invalid_argument("one scene only, got " + scene + " and " + arg);
        }
        if (scene.empty() == caseDir.empty())
            throw std::invalid_argument("give a scene file or -case DIR (one of the two)");
    }
    catch (const std::invalid_argument& e)
    {
        std::cerr << "sceneCheck: " << e.what() << '\n';
        usage(std::cerr);
        return 1;
    }

    try
    {
        if (options.accuracyTable.empty())
        {
            options.accuracyTable = studyTable();
            options.accuracyTableFound = !options.accuracyTable.empty();
        }
        if (!caseDir.empty())
        {
            options.openFoamCase = true;
            scene = caseScene(caseDir);
            if (output.empty()) output = caseDir;
        }
        if (output.empty()) output = fs::path(scene).parent_path().string();
        if (output.empty()) output = ".";

        const dem::Scene s = dem::readScene(scene);
        // caseToScene's temporary folder is not needed once the scene is read
        if (!caseDir.empty() && scene.rfind("/tmp/sceneCheck.", 0) == 0)
            fs::remove_all(fs::path(scene).parent_path());
        sceneCheck::Report report = sceneCheck::checkScene(s, options);
        if (!caseDir.empty()) report.scene = caseDir + " (caseToScene)";
        std::cout << sceneCheck::markdown(report);
        fs::create_directories(output);
        const fs::path json = fs::path(output) / "sceneCheck.json";
        std::ofstream(json) << sceneCheck::toJson(report).dump(2) << '\n';
        std::cerr << "sceneCheck: wrote " << json.string() << '\n';
    }
    catch (const std::exception& e)
    {
        std::cerr << "sceneCheck: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
