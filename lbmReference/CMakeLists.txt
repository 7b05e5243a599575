# lbmReference: the D3Q15 lattice Boltzmann reference (the paper's method).
# Headers are included as "lbm/...", from src/.
find_package(OpenMP REQUIRED)

add_library(finesLbm SHARED
    src/lbm/coupledSystem.cpp
    src/lbm/fluidLattice.cpp
    src/lbm/fluidSettings.cpp
    src/lbm/immersedBoundary.cpp
    src/lbm/solidCells.cpp
    src/lbm/units.cpp
    src/lbm/vtkWriter.cpp
)
target_include_directories(finesLbm PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>)
target_link_libraries(finesLbm PUBLIC OpenMP::OpenMP_CXX finesGeometry finesDem)
# The sweep's arithmetic is written with explicit fused multiply-adds
# (lbm/collision.h); no other contraction, so that the vectorised bulk loop,
# the scalar cells and the marked-cell policies, compiled wherever they are
# instantiated, give the same bits. Public, because the sweep is a template.
target_compile_options(finesLbm PUBLIC -ffp-contract=off)
