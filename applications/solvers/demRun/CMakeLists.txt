# demRun: the DEM driver, a scene without fluid
add_executable(demRun demRun.cpp)
target_link_libraries(demRun PRIVATE finesDem finesCli)
