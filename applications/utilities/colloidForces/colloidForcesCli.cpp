#include "colloidForcesCli.h"

#include "cli/commandLine.h"

#include "colloid/constants.h"
#include "colloid/dlvo.h"
#include "colloid/electricDoubleLayer.h"
#include "colloid/lubrication.h"
#include "colloid/vanDerWaals.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace fines::colloidForces
{

namespace
{

//- What --help says above the options (CLI11 lists the options below it,
//  in the groups of optionSpecs())
const char* const description =
    R"(Print the DLVO and lubrication normal forces between two spheres, or a sphere
and a plate, as CSV over a range of surface separations. Positive forces push
the surfaces apart (repulsion). All values are SI.

Output columns: h_m,vdw_N,edl_N,dlvo_N,lubrication_N
  vdw_N          London-van der Waals force, eq (4) (sphere-plate: -dV/dh of eq (2))
  edl_N          electric double layer force, eq (8) or -dV/dh of eq (7a)
  dlvo_N         vdw_N + edl_N
  lubrication_N  eq (23); positive when the surfaces approach; zero without --viscosity
Below the cut-off separation the DLVO forces are held at their value there.)";

enum class Kind
{
    number,
    integer,
    word,
    flag
};

struct OptionSpec
{
    const char* name;
    //- The value's name in --help ("R" for a radius)
    const char* placeholder;
    Kind kind;
    //- What a value must be, for the message that rejects one
    const char* expected;
    const char* group;
    const char* help;
};

const char* const geometryGroup = "Geometry";
const char* const vanDerWaalsGroup =
    "van der Waals (exactly one of --hamaker or --A11 --A22 --A33)";
const char* const edlGroup = "Electric double layer";
const char* const lubricationGroup = "Lubrication (eq 23; only with --viscosity)";
const char* const separationGroup = "Separations";

const std::vector<OptionSpec>& optionSpecs()
{
    static const std::vector<OptionSpec> specs{
        {"geometry", "G", Kind::word, "sphere-sphere or sphere-plate", geometryGroup,
         "sphere-sphere (default) or sphere-plate"},
        {"r1", "R", Kind::number, "a radius in m", geometryGroup,
         "radius of particle 1 [m] (default 2e-6, the paper's fines)"},
        {"r2", "R", Kind::number, "a radius in m", geometryGroup,
         "radius of particle 2 [m] (default: r1; ignored for sphere-plate)"},
        {"hamaker", "A", Kind::number, "a Hamaker constant in J", vanDerWaalsGroup,
         "Hamaker constant A132 [J] (paper, Table 5: 2.02e-21)"},
        {"A11", "A", Kind::number, "a Hamaker constant in J", vanDerWaalsGroup,
         "Hamaker constant of the particle [J] (paper, Table 1: 6e-20);\n"
         "--A11 --A22 --A33 go together, combined by eq (6)"},
        {"A22", "A", Kind::number, "a Hamaker constant in J", vanDerWaalsGroup,
         "Hamaker constant of the surface [J] (paper, Table 1: 6e-20)"},
        {"A33", "A", Kind::number, "a Hamaker constant in J", vanDerWaalsGroup,
         "Hamaker constant of the fluid [J] (paper, Table 1: 4e-20)"},
        {"debye-length", "L", Kind::number, "a length in m", edlGroup,
         "Debye length 1/kappa [m] (paper, Table 5: 6.05e-10), or"},
        {"salinity", "C", Kind::number, "a concentration in mol/m^3", edlGroup,
         "salt concentration [mol/m^3]; kappa from eq (7b)"},
        {"valence", "z", Kind::number, "an ion valence", edlGroup,
         "valence of the symmetric z:z salt for --salinity [-] (default 1)"},
        {"psi1", "V", Kind::number, "a surface potential in V", edlGroup,
         "surface potential of particle 1 [V] (default -0.030, Table 5)"},
        {"psi2", "V", Kind::number, "a surface potential in V", edlGroup,
         "surface potential of particle 2 or the plate [V] (default: psi1)"},
        {"eps-r", "E", Kind::number, "a relative permittivity", edlGroup,
         "relative permittivity of the brine [-] (default 78.5)"},
        {"edl", "M", Kind::word, "zhang or hhf", edlGroup, "zhang (eq 8, default) or hhf (eq 7a)"},
        {"cutoff", "H", Kind::number, "a separation in m", edlGroup,
         "DLVO cut-off separation h_c [m] (default 1% of the smaller radius)"},
        {"viscosity", "MU", Kind::number, "a dynamic viscosity in Pa s", lubricationGroup,
         "dynamic viscosity [Pa s] (water: 1e-3)"},
        {"approach-velocity", "V", Kind::number, "a velocity in m/s", lubricationGroup,
         "approach speed of the surfaces [m/s]; required with --viscosity"},
        {"lub-inner", "H", Kind::number, "a separation in m", lubricationGroup,
         "inner cut-off h_min [m] (default 1% of the smaller radius)"},
        {"lub-outer", "H", Kind::number, "a separation in m", lubricationGroup,
         "outer range h_N [m], zero force beyond it\n"
         "(default 25% of the smaller radius: one lattice spacing at\n"
         "the paper's 8 cells per diameter)"},
        {"h-min", "H", Kind::number, "a separation in m", separationGroup,
         "smallest separation [m] (default 1e-9)"},
        {"h-max", "H", Kind::number, "a separation in m", separationGroup,
         "largest separation [m] (default 1e-7)"},
        {"n", "N", Kind::integer, "a whole number of separations", separationGroup,
         "number of separations (default 100)"},
        {"log", "", Kind::flag, "", separationGroup,
         "space them geometrically (default: linearly)"},
    };
    return specs;
}

//- Bad input: the message is the one line the user sees
struct InputError : std::runtime_error
{
    using std::runtime_error::runtime_error;
};

//- The options of a command line, declared on a CLI11 app: each value is
//  kept as its text and read by std::stod, as the force laws' tests read
//  theirs (CLI11 reads a double through long double)
class Arguments
{
  public:
    explicit Arguments(CLI::App& app) : app_(app)
    {
        for (const OptionSpec& spec : optionSpecs())
        {
            const std::string name = std::string("--") + spec.name;
            if (spec.kind == Kind::flag)
            {
                app.add_flag(name, spec.help)->group(spec.group)->disable_flag_override();
                continue;
            }
            CLI::Option* option = app.add_option(name, text_[spec.name], spec.help)
                                      ->type_name(spec.placeholder)
                                      ->group(spec.group);
            if (spec.kind == Kind::number) option->check(cli::finiteNumber(spec.expected));
            if (spec.kind == Kind::integer) option->check(cli::wholeNumber(spec.expected));
        }
    }

    bool has(const std::string& name) const { return app_.count("--" + name) > 0; }

    double number(const std::string& name, double fallback) const
    {
        return has(name) ? std::stod(text_.at(name)) : fallback;
    }

    std::string word(const std::string& name, const std::string& fallback) const
    {
        return has(name) ? text_.at(name) : fallback;
    }

  private:
    const CLI::App& app_;
    std::map<std::string, std::string> text_;
};

enum class Geometry
{
    sphereSphere,
    spherePlate
};

//- Everything one run needs, checked
struct Settings
{
    Geometry geometry = Geometry::sphereSphere;
    double r1 = 2e-6;
    double r2 = 2e-6;
    double psi1 = -0.030;
    double psi2 = -0.030;
    colloid::DlvoParameters dlvo;
    std::optional<colloid::LubricationParameters> lubrication;
    double approachVelocity = 0.0;
    double hMin = 1e-9;
    double hMax = 1e-7;
    long n = 100;
    bool logSpacing = false;
};

void requirePositive(const std::string& name, double value)
{
    if (!(value > 0.0))
    {
        std::ostringstream msg;
        msg << "option --" << name << " must be positive, got " << value;
        throw InputError(msg.str());
    }
}

void requireNonNegative(const std::string& name, double value)
{
    if (value < 0.0)
    {
        std::ostringstream msg;
        msg << "option --" << name << " must not be negative, got " << value;
        throw InputError(msg.str());
    }
}

double hamakerFrom(const Arguments& a)
{
    const bool direct = a.has("hamaker");
    const std::vector<std::string> parts{"A11", "A22", "A33"};
    std::vector<std::string> missing;
    for (const std::string& p : parts)
    {
        if (!a.has(p)) missing.push_back("--" + p);
    }
    const bool anyPart = missing.size() < parts.size();
    if (direct && anyPart)
    {
        throw InputError("give either --hamaker or --A11 --A22 --A33, not both");
    }
    if (!direct && !anyPart)
    {
        throw InputError("missing the Hamaker constant: give --hamaker A132 [J] "
                         "or --A11 --A22 --A33 [J]");
    }
    if (direct)
    {
        requirePositive("hamaker", a.number("hamaker", 0.0));
        return a.number("hamaker", 0.0);
    }
    if (!missing.empty())
    {
        std::string list;
        for (const std::string& m : missing) list += (list.empty() ? "" : " ") + m;
        throw InputError("--A11 --A22 --A33 go together: missing " + list);
    }
    for (const std::string& p : parts) requirePositive(p, a.number(p, 0.0));
    return colloid::hamakerCombined(a.number("A11", 0.0), a.number("A22", 0.0),
                                    a.number("A33", 0.0));
}

double inverseDebyeLengthFrom(const Arguments& a)
{
    const bool length = a.has("debye-length");
    const bool salinity = a.has("salinity");
    if (length && salinity)
    {
        throw InputError("give either --debye-length or --salinity, not both");
    }
    if (!length && !salinity)
    {
        throw InputError("missing the Debye length: give --debye-length L [m] "
                         "or --salinity C [mol/m^3]");
    }
    if (length)
    {
        if (a.has("valence"))
        {
            throw InputError("option --valence applies to --salinity only");
        }
        requirePositive("debye-length", a.number("debye-length", 0.0));
        return 1.0 / a.number("debye-length", 0.0);
    }
    requirePositive("salinity", a.number("salinity", 0.0));
    requirePositive("valence", a.number("valence", 1.0));
    return colloid::inverseDebyeLengthSymmetricSalt(a.number("salinity", 0.0),
                                                    a.number("valence", 1.0));
}

double smallerRadius(const Settings& s)
{
    return s.geometry == Geometry::spherePlate ? s.r1 : std::min(s.r1, s.r2);
}

void readGeometry(const Arguments& a, Settings& s)
{
    const std::string geometry = a.word("geometry", "sphere-sphere");
    if (geometry == "sphere-plate") s.geometry = Geometry::spherePlate;
    else if (geometry != "sphere-sphere")
    {
        throw InputError("option --geometry expects sphere-sphere or "
                         "sphere-plate, got '"
                         + geometry + "'");
    }

    s.r1 = a.number("r1", s.r1);
    requirePositive("r1", s.r1);
    s.r2 = a.number("r2", s.r1);
    requirePositive("r2", s.r2);
}

void readDlvo(const Arguments& a, Settings& s)
{
    s.psi1 = a.number("psi1", s.psi1);
    s.psi2 = a.number("psi2", s.psi1);

    s.dlvo.hamaker = hamakerFrom(a);
    s.dlvo.inverseDebyeLength = inverseDebyeLengthFrom(a);
    const double epsR = a.number("eps-r", colloid::constants::waterRelativePermittivity);
    requirePositive("eps-r", epsR);
    s.dlvo.permittivity = colloid::constants::vacuumPermittivity * epsR;

    const std::string edl = a.word("edl", "zhang");
    const auto model = colloid::edlModelFromName(edl);
    if (!model)
    {
        throw InputError("option --edl expects zhang or hhf, got '" + edl + "'");
    }
    s.dlvo.edlModel = *model;
    s.dlvo.cutoff = a.number("cutoff", 0.01 * smallerRadius(s));
    requireNonNegative("cutoff", s.dlvo.cutoff);
}

void readLubrication(const Arguments& a, Settings& s)
{
    const bool viscosity = a.has("viscosity");
    if (viscosity != a.has("approach-velocity"))
    {
        throw InputError(viscosity ? "option --viscosity needs --approach-velocity [m/s]"
                                   : "option --approach-velocity needs --viscosity [Pa s]");
    }
    if (!viscosity)
    {
        for (const char* name : {"lub-inner", "lub-outer"})
        {
            if (a.has(name))
            {
                throw InputError(std::string("option --") + name
                                 + " needs --viscosity and --approach-velocity");
            }
        }
        return;
    }
    colloid::LubricationParameters lub;
    lub.viscosity = a.number("viscosity", 0.0);
    requirePositive("viscosity", lub.viscosity);
    lub.innerCutoff = a.number("lub-inner", 0.01 * smallerRadius(s));
    requireNonNegative("lub-inner", lub.innerCutoff);
    lub.outerRange = a.number("lub-outer", 0.25 * smallerRadius(s));
    if (!(lub.outerRange > lub.innerCutoff))
    {
        std::ostringstream msg;
        msg << "option --lub-outer must exceed --lub-inner (" << lub.innerCutoff << " m), got "
            << lub.outerRange;
        throw InputError(msg.str());
    }
    s.lubrication = lub;
    s.approachVelocity = a.number("approach-velocity", 0.0);
}

void readSeparations(const Arguments& a, Settings& s)
{
    s.hMin = a.number("h-min", s.hMin);
    requirePositive("h-min", s.hMin);
    s.hMax = a.number("h-max", s.hMax);
    if (!(s.hMax > s.hMin))
    {
        std::ostringstream msg;
        msg << "option --h-max must exceed --h-min (" << s.hMin << " m), got " << s.hMax;
        throw InputError(msg.str());
    }
    s.n = a.has("n") ? std::stol(a.word("n", "")) : s.n;
    if (s.n < 1)
    {
        throw InputError("option --n expects at least 1 separation, got " + std::to_string(s.n));
    }
    s.logSpacing = a.has("log");
}

Settings settingsFrom(const Arguments& a)
{
    Settings s;
    readGeometry(a, s);
    readDlvo(a, s);
    readLubrication(a, s);
    readSeparations(a, s);
    return s;
}

double separation(const Settings& s, long i)
{
    if (s.n == 1) return s.hMin;
    const double t = double(i) / double(s.n - 1);
    return s.logSpacing ? s.hMin * std::pow(s.hMax / s.hMin, t) : s.hMin + t * (s.hMax - s.hMin);
}

//- One line of the table: h_m,vdw_N,edl_N,dlvo_N,lubrication_N
struct TableRow
{
    double h;
    colloid::DlvoForce dlvo;
    double lubrication;
};

TableRow tableRow(const Settings& s, double h)
{
    TableRow row{h, {}, 0.0};
    if (s.geometry == Geometry::sphereSphere)
    {
        row.dlvo = colloid::dlvoForceSphereSphere(s.dlvo, s.r1, s.r2, s.psi1, s.psi2, h);
        if (s.lubrication)
        {
            row.lubrication = colloid::lubricationForceSphereSphere(*s.lubrication, s.r1, s.r2, h,
                                                                    s.approachVelocity);
        }
    }
    else
    {
        row.dlvo = colloid::dlvoForceSpherePlate(s.dlvo, s.r1, s.psi1, s.psi2, h);
        if (s.lubrication)
        {
            row.lubrication =
                colloid::lubricationForceSpherePlate(*s.lubrication, s.r1, h, s.approachVelocity);
        }
    }
    return row;
}

//- Inputs each within range can still give a force no double holds (a
//  radius of 1e300 m): bad input, refused before a line is written
void requireFinite(const TableRow& row)
{
    if (!std::isfinite(row.h))
    {
        std::ostringstream msg;
        msg << "the separation h_m is not a finite number (" << row.h
            << "): --h-min and --h-max span more than a double holds";
        throw InputError(msg.str());
    }
    const std::pair<const char*, double> columns[] = {{"vdw_N", row.dlvo.vanDerWaals},
                                                      {"edl_N", row.dlvo.electricDoubleLayer},
                                                      {"dlvo_N", row.dlvo.total()},
                                                      {"lubrication_N", row.lubrication}};
    for (const auto& [name, value] : columns)
    {
        if (std::isfinite(value)) continue;
        std::ostringstream msg;
        msg << "the force " << name << " at h = " << row.h << " m is not a finite number (" << value
            << "): the radii, potentials, Hamaker constant or separations are outside the "
               "range of a double";
        throw InputError(msg.str());
    }
}

void writeTable(const Settings& s, std::ostream& out)
{
    std::vector<TableRow> rows;
    for (long i = 0; i < s.n; ++i)
    {
        rows.push_back(tableRow(s, separation(s, i)));
        requireFinite(rows.back());
    }
    out << "h_m,vdw_N,edl_N,dlvo_N,lubrication_N\n";
    out << std::setprecision(17);
    for (const TableRow& row : rows)
    {
        out << row.h << ',' << row.dlvo.vanDerWaals << ',' << row.dlvo.electricDoubleLayer << ','
            << row.dlvo.total() << ',' << row.lubrication << '\n';
    }
}

} // namespace

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err)
{
    CLI::App app(description, "colloidForces");
    cli::setUsage(app, "Usage: colloidForces [OPTIONS]\n");
    const Arguments arguments(app);
    try
    {
        // CLI11 takes a vector of arguments last first
        std::vector<std::string> reversed(args.rbegin(), args.rend());
        app.parse(reversed);
        writeTable(settingsFrom(arguments), out);
        return 0;
    }
    catch (const CLI::CallForHelp&)
    {
        out << app.help();
        return 0;
    }
    catch (const CLI::ParseError& e)
    {
        err << "colloidForces: " << e.what() << '\n';
        return 1;
    }
    catch (const InputError& e)
    {
        err << "colloidForces: " << e.what() << '\n';
        return 1;
    }
}

} // namespace fines::colloidForces
