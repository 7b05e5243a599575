// The defaults of a scene's optional keys, one place for both readers: the
// JSON scene files (scene.cpp) and the OpenFOAM case dictionaries
// (src/demCloud). Documented in sceneFormat.md.
#pragma once

namespace fines::dem::defaults
{

//- k_t when not given: 2/7 k_n
inline double tangentialStiffness(double normalStiffness)
{
    return 2.0 / 7.0 * normalStiffness;
}

//- DLVO cut-off h_c: 1% of the smallest radius
inline double dlvoCutoff(double smallestRadius)
{
    return 0.01 * smallestRadius;
}

//- Separation beyond which DLVO is neglected: the smallest radius
inline double dlvoRange(double smallestRadius)
{
    return smallestRadius;
}

//- Lubrication inner cut-off h_min: 1% of the smallest radius
inline double lubricationInnerCutoff(double smallestRadius)
{
    return 0.01 * smallestRadius;
}

//- Verlet skin: a quarter of the smallest radius
inline double neighbourSkin(double smallestRadius)
{
    return 0.25 * smallestRadius;
}

//- lambda of eq (14)
inline constexpr double lambda = 0.1;

} // namespace fines::dem::defaults
