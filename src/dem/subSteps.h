#pragma once
// The number of DEM sub-steps in one fluid (coupling) step: the one rule that
// lbmDem, resolvedDemFoam's demCloud and sceneCheck use.

namespace fines::dem
{

//- Sub-steps that keep each DEM step within `bound` [s] over a coupling step
//  `dt` [s]: n = ceil(dt/bound), raised by one where the rounding of dt/n
//  still leaves it above the bound; 1 where dt <= bound or the bound is
//  infinite (no stiff law, no free particle). Returned as a double, so that a
//  count past any integer type is reported rather than wrapped.
double demSubStepCount(double dt, double bound);

//- demSubStepCount as an int. Throws std::range_error naming eq (14), dt and
//  the bound where it exceeds 2^31 - 1, or where dt or the bound is not a
//  positive number.
int demSubSteps(double dt, double bound);

} // namespace fines::dem
