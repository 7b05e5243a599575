// Writing a Scene back as a JSON scene file (src/dem/sceneFormat.md), so that
// a scene built elsewhere (an OpenFOAM case, caseToScene) runs in demRun and
// lbmDem: readScene(writeScene(s)) reproduces s value for value.
#pragma once

#include "dem/scene.h"

#include <nlohmann/json.hpp>

#include <string>

namespace fines::dem
{

//- Every key readScene understands, in SI. Values are written exactly (the
//  shortest text that reads back to the same double). From scene.document
//  the sections the struct does not hold are kept: "description" and "fluid".
nlohmann::json sceneToJson(const Scene& scene);

//- sceneToJson(scene) with its "fluid" section replaced by fluid, unless
//  fluid is null
nlohmann::json sceneToJson(const Scene& scene, const nlohmann::json& fluid);

//- Writes sceneToJson(scene, fluid) to file; throws SceneError naming the
//  file when it cannot be written
void writeScene(const Scene& scene, const std::string& file, const nlohmann::json& fluid = nullptr);

} // namespace fines::dem
