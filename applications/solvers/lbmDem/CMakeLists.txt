# lbmDem: the coupled lattice Boltzmann - DEM driver (the paper's method): a
# short main (the command line), the run (lbmDemRun) and its checkpoint
add_executable(lbmDem lbmDem.cpp lbmDemRun.cpp lbmDemCheckpoint.cpp)
target_link_libraries(lbmDem PRIVATE finesLbm finesDem finesCli)
