# colloidForces: the force laws of src/colloid as CSV over separations.
# The logic is a library so that the tests can call it in-process.
add_library(colloidForcesCli STATIC colloidForcesCli.cpp)
target_include_directories(colloidForcesCli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(colloidForcesCli PUBLIC finesColloid PRIVATE finesCli)

add_executable(colloidForces colloidForces.cpp)
target_link_libraries(colloidForces PRIVATE colloidForcesCli finesCli)
