# sceneCheck: a scene's dimensionless numbers and bounds before a run, which
# physics matter and which can be switched off. The logic is a library so that
# tests/sceneCheck can call it in-process.
add_library(sceneCheckLib STATIC sceneCheck.cpp movingContact.cpp)
target_include_directories(sceneCheckLib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sceneCheckLib PUBLIC finesLbm finesDem finesColloid)

add_executable(sceneCheck sceneCheckMain.cpp)
target_link_libraries(sceneCheck PRIVATE sceneCheckLib finesCli)
# Beside the other tools (tests/ sets its own output folder)
set_target_properties(sceneCheck PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${FINES_PLATFORM_DIR}/bin")
