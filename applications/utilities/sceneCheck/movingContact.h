// Resolution advice for a moving contact: a free particle that starts within
// a cell of another surface (a fine in its pocket) detaches through gaps the
// lattice does not resolve, so the fixed-particle drag table does not say how
// accurate its motion is. The detachment convergence study
// (tutorials/detachment/convergence) measures that: each setting's error of
// the fines' x displacement at 2 ms against the converged value, its cost,
// and the converged value's own uncertainty. This gives the cheapest measured
// setting for a requested accuracy, or says that none is known to reach it.
#pragma once

#include <string>
#include <vector>

namespace fines::sceneCheck
{

//- One setting of the study (a row of its speedAccuracy.csv)
struct MovingContactSetting
{
    std::string set, method, collision, lubrication;
    double cellsPerDiameter = 0.0, tau = 0.0;
    //- Grid phases run of it; error is the worst of them
    int phases = 1;
    double wallTime = 0.0, error = 0.0;
    //- Run at one phase: the scatter a single run has at its resolution
    //  (column phaseNoise, optional, 0 without it)
    double phaseNoise = 0.0;
    //- The corrected law's widened-gap normal form, cells per sphere
    //  surface (column normalGapOffset, optional, empty or absent: none)
    double normalGapOffset = 0.0;
    //- The converged value's relative uncertainty
    double referenceUncertainty = 0.0;
    //- Of the reference's own lubrication law, or of a family whose own
    //  convergence study reaches the reference (column advised, optional, 1
    //  without it): another setting is charted, not advised, since its
    //  error may be one bias cancelling another
    bool advised = true;
};

struct MovingContactAdvice
{
    //- Whether the scene has a moving contact (and a fluid)
    bool applies = false;
    //- The study's CSV, empty when none was read
    std::string source;
    std::string text;
};

//- The study's speedAccuracy.csv; throws std::runtime_error naming the file
//  and the missing column or bad value
std::vector<MovingContactSetting> readMovingContactTable(const std::string& file);

//- The advice for the requested relative accuracy: the cheapest advised
//  setting whose error plus phase noise is within it, where the study's
//  uncertainty resolves it (else within that uncertainty)
MovingContactAdvice movingContactAdvice(const std::vector<MovingContactSetting>& settings,
                                        double accuracy, const std::string& source);

} // namespace fines::sceneCheck
