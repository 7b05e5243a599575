// A DEM scene as read from a JSON scene file: box, material, force laws,
// particles and run control. The format is documented key by key, with units,
// in src/dem/sceneFormat.md; the lattice Boltzmann reference reads the same
// files, adding a "fluid" section.
#pragma once

#include "dem/box.h"
#include "dem/demSystem.h"
#include "dem/forceLaws.h"
#include "dem/sceneFile.h"

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <string>
#include <vector>

namespace fines::dem
{

struct RunControl
{
    //- DEM time step [s]; 0 when the scene has a fluid section and leaves the
    //  step to the lattice (eq (19))
    double timeStep = 0.0;
    //- End time [s]
    double endTime = 0.0;
    //- lambda of eq (14)
    double lambda = 0.1;
    //- Run even when the step exceeds the bound of eq (14)
    bool allowStepAboveBound = false;
    //- Interval of the particle time series [s]
    double outputInterval = 0.0;
    //- Folder of the outputs, relative to the scene file's folder
    std::string outputDirectory = ".";
    //- Wall-clock seconds between progress lines
    double progressInterval = 5.0;
};

struct Scene
{
    std::string file;
    Box box;
    ForceLaws laws;
    bool lockRotation = false;
    //- Verlet skin [m]
    double neighbourSkin = 0.0;
    std::vector<ParticleSpec> particles;
    RunControl run;
    //- The parsed file, for readers of sections beyond the DEM (e.g. "fluid")
    nlohmann::json document;
};

//- The keys of one section of a scene's input, as the reader of its format
//  looks them up: a JSON scene's object (SceneSection) or an OpenFOAM case
//  dictionary (src/demCloud). Each lookup checks the value (a finite number,
//  positive, ...) and otherwise fails with a message naming the file and the
//  key, the way of that format, so that a section reader written once serves
//  both.
class SectionLookup
{
  public:
    virtual ~SectionLookup() = default;

    //- Rejects keys that are not in the list (misspellings)
    virtual void allowOnly(std::initializer_list<const char*> keys) const = 0;
    virtual bool has(const std::string& key) const = 0;
    //- A number; "what" says what it is and its unit, for the message
    virtual double number(const std::string& key, const std::string& what) const = 0;
    virtual double positive(const std::string& key, const std::string& what) const = 0;
    virtual double nonNegative(const std::string& key, const std::string& what) const = 0;
    //- Exactly one of the keys must be present; returns it
    virtual std::string oneOf(std::initializer_list<const char*> keys) const = 0;
    //- A word from the allowed list
    virtual std::string word(const std::string& key,
                             std::initializer_list<const char*> allowed) const = 0;
    //- Stops with the message for the key (does not return)
    virtual void fail(const std::string& key, const std::string& message) const = 0;

    //- The optional ones: fallback when the key is absent
    double number(const std::string& key, const std::string& what, double fallback) const
    {
        return has(key) ? number(key, what) : fallback;
    }
    double positive(const std::string& key, const std::string& what, double fallback) const
    {
        return has(key) ? positive(key, what) : fallback;
    }
    double nonNegative(const std::string& key, const std::string& what, double fallback) const
    {
        return has(key) ? nonNegative(key, what) : fallback;
    }
};

//- The DLVO law of a section (forces.dlvo of a JSON scene, dlvoCoeffs of a
//  case's demCloudProperties): keys, units and defaults in sceneFormat.md;
//  the default cut-off and range are fractions of the smallest radius
DlvoLaw readDlvoLaw(const SectionLookup& section, double smallestRadius);

//- The corrected lubrication's cut-offs and widened-gap offset, in cells of
//  cell [m], into law (forces.lubrication of "model": "corrected" in a JSON
//  scene, correctedCoeffs of a case's demCloudProperties; the caller checks
//  the section's other keys and sets the viscosity and innerCutoff): keys,
//  units and defaults in sceneFormat.md
void readCorrectedLubrication(const SectionLookup& section, double cell, LubricationLaw& law);

//- The lubrication's integration, key "integration": "explicit" (default) or
//  "implicit" (LubricationLaw::implicit), in forces.lubrication of a JSON
//  scene and in the lubrication model's coefficients of demCloudProperties
bool readLubricationIntegration(const SectionLookup& section);

//- Read and check a scene file; throws SceneError naming the key or particle
Scene readScene(const std::string& file);

//- Every inertia of the scene times k (a fluid's inertiaScale): the
//  particles' densities, so their masses and moments of inertia, and gravity's
//  fluid density; gravity's acceleration divided by k, so that the buoyant
//  weight (rho_p - rho_f) V g of eq (10) keeps its value. The other forces do
//  not depend on the masses. A Stokes flow's answer is the same for any k
//  while k times its Reynolds and Stokes numbers stays small.
void scaleInertia(Scene& scene, double k);

//- The DEM system of a scene. Throws SceneError when particles overlap by more
//  than 1% of the smaller radius or lie outside the box, or when the time step
//  (if given) exceeds the bound of eq (14) and the scene does not allow it.
DemSystem buildSystem(const Scene& scene);

} // namespace fines::dem
