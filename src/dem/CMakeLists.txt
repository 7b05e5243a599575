# src/dem: the DEM engine both methods move their particles with, its scene
# files and the particle time-series format.
find_package(nlohmann_json 3 REQUIRED)

add_library(finesDem SHARED
    demSystem.cpp
    demSystemState.cpp
    memoryBudget.cpp
    neighbourList.cpp
    particleTimeSeries.cpp
    scene.cpp
    sceneFile.cpp
    sceneWriter.cpp
    implicitLubrication.cpp
    subSteps.cpp
)
target_include_directories(finesDem PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(finesDem PUBLIC finesColloid Eigen3::Eigen nlohmann_json::nlohmann_json)
