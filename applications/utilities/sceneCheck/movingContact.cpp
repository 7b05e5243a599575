#include "movingContact.h"

#include "sceneCheck.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace fines::sceneCheck
{

namespace
{

std::string percent(double v)
{
    std::ostringstream s;
    s.precision(2);
    s << 100.0 * v << "%";
    return s.str();
}

//- The columns the advice needs, by name
struct Columns
{
    std::map<std::string, std::size_t> at;

    Columns(const std::vector<std::string>& header, const std::string& file)
    {
        for (std::size_t k = 0; k < header.size(); ++k) at[header[k]] = k;
        for (const char* name : {"set", "method", "cells", "tau", "collision", "lubrication",
                                 "phases", "wall_s", "error_2ms", "referenceUncertainty"})
        {
            if (!at.count(name))
                throw std::runtime_error(file + ": the moving-contact table needs the column "
                                         + name);
        }
    }
};

double number(const std::vector<std::string>& cells, std::size_t k, const std::string& file,
              const std::string& column)
{
    try
    {
        std::size_t used = 0;
        const double v = std::stod(cells.at(k), &used);
        if (used == cells.at(k).size() && std::isfinite(v)) return v;
    }
    catch (const std::exception&)
    {
    }
    throw std::runtime_error(file + ": column " + column + ": expected a number, got '"
                             + (k < cells.size() ? cells[k] : std::string()) + "'");
}

std::string describe(const MovingContactSetting& s)
{
    std::ostringstream d;
    d << (s.method == "foam" ? std::string("resolvedDemFoam") : "lbmDem " + s.collision);
    if (s.method != "foam") d << " tau " << s.tau;
    d << ", " << s.lubrication << " lubrication";
    if (s.normalGapOffset > 0.0)
        d << " with the widened-gap normal form (" << s.normalGapOffset << " cells)";
    d << ", " << s.cellsPerDiameter << " cells per diameter (" << s.set << "; error "
      << percent(s.error) << " at 2 ms"
      << (s.phases > 1         ? ", the worst of " + std::to_string(s.phases) + " grid phases"
          : s.phaseNoise > 0.0 ? ", one grid phase: up to " + percent(s.phaseNoise) + " more"
                               : "")
      << ", " << s.wallTime << " s on 2 cores)";
    return d.str();
}

} // namespace

std::vector<MovingContactSetting> readMovingContactTable(const std::string& file)
{
    std::ifstream in(file);
    if (!in) throw std::runtime_error(file + ": cannot read the moving-contact table");
    std::string line;
    std::getline(in, line);
    const Columns col(splitCsv(line), file);
    std::vector<MovingContactSetting> rows;
    while (std::getline(in, line))
    {
        if (line.empty() || line == "\r") continue;
        const std::vector<std::string> c = splitCsv(line);
        auto text = [&](const char* name) {
            const std::size_t k = col.at.at(name);
            return k < c.size() ? c[k] : std::string();
        };
        auto value = [&](const char* name) { return number(c, col.at.at(name), file, name); };
        MovingContactSetting s;
        s.set = text("set");
        s.method = text("method");
        s.collision = text("collision");
        s.lubrication = text("lubrication");
        s.cellsPerDiameter = value("cells");
        s.tau = value("tau");
        s.phases = static_cast<int>(value("phases"));
        s.wallTime = value("wall_s");
        s.error = value("error_2ms");
        s.referenceUncertainty = value("referenceUncertainty");
        if (col.at.count("phaseNoise")) s.phaseNoise = value("phaseNoise");
        if (col.at.count("advised")) s.advised = value("advised") != 0.0;
        if (col.at.count("normalGapOffset") && !text("normalGapOffset").empty())
            s.normalGapOffset = value("normalGapOffset");
        rows.push_back(s);
    }
    if (rows.empty()) throw std::runtime_error(file + ": the moving-contact table has no rows");
    return rows;
}

MovingContactAdvice movingContactAdvice(const std::vector<MovingContactSetting>& settings,
                                        double accuracy, const std::string& source)
{
    MovingContactAdvice a;
    a.applies = true;
    a.source = source;
    if (settings.empty())
    {
        a.text = "The detachment study's table has no settings: no moving-contact advice.";
        return a;
    }
    double uncertainty = 0.0;
    for (const MovingContactSetting& s : settings)
        uncertainty = std::max(uncertainty, s.referenceUncertainty);
    // Below the reference's uncertainty errors are not resolved: the
    // setting that reaches it is as good as any can be shown to be
    const bool resolved = uncertainty < accuracy;
    const double within = resolved ? accuracy : uncertainty;
    const MovingContactSetting* cheapest = nullptr;
    const MovingContactSetting* best = nullptr;
    for (const MovingContactSetting& s : settings)
    {
        if (!s.advised) continue;
        const double bound = s.error + s.phaseNoise;
        if (!best || bound < best->error + best->phaseNoise) best = &s;
        if (bound <= within && (!cheapest || s.wallTime < cheapest->wallTime)) cheapest = &s;
    }
    std::ostringstream t;
    t << "A free particle starts within a cell of a surface: its detachment is decided in gaps "
         "the lattice does not resolve, which the drag table above does not cover. The "
         "detachment study's converged x displacement at 2 ms is known to "
      << percent(uncertainty) << ". ";
    if (!resolved)
        t << "That is above the requested " << percent(accuracy)
          << ": no setting can be shown to reach it. ";
    if (cheapest)
        t << "The cheapest setting measured within " << percent(within) << ": "
          << describe(*cheapest) << ".";
    else if (best)
        t << "No setting measured is within " << percent(within)
          << "; the most accurate: " << describe(*best) << ".";
    else t << "No advised setting is in the table.";
    a.text = t.str();
    return a;
}

} // namespace fines::sceneCheck
