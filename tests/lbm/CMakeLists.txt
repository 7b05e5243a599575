add_executable(lbmTests
    lbmTestCases.h
    testConservation.cpp
    testCouette.cpp
    testImmersedBoundary.cpp
    testInertiaScale.cpp
    testMarkedCells.cpp
    testPoiseuille.cpp
    testRestart.cpp
    testSettlingSphere.cpp
    testStreaming.cpp
    testTaylorGreen.cpp
    testTrt.cpp
    testUnits.cpp
    testVtkWriter.cpp
)
target_link_libraries(lbmTests PRIVATE finesLbm GTest::gtest_main)
target_compile_definitions(lbmTests PRIVATE
    FINES_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
    FINES_ZICK_HOMSY_STUDY_CSV="${PROJECT_SOURCE_DIR}/benchmarks/lbm/zickHomsyStudy.csv"
    FINES_ZICK_HOMSY_PLACEMENT_CSV="${PROJECT_SOURCE_DIR}/benchmarks/lbm/zickHomsyPlacement.csv")
# Threads sleep rather than spin at the end of a step: ctest runs tests side
# by side, and spinning threads on a full machine wait a scheduler slice per step
gtest_discover_tests(lbmTests TEST_PREFIX "lbm." DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")

add_test(NAME lbm.lbmDemEndToEnd
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testLbmDem.sh $<TARGET_FILE:lbmDem>
            ${CMAKE_CURRENT_BINARY_DIR}/lbmDemEndToEnd)
set_tests_properties(lbm.lbmDemEndToEnd PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")

add_test(NAME lbm.lbmDemInertiaScale
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testLbmDemInertiaScale.sh $<TARGET_FILE:lbmDem>
            ${CMAKE_CURRENT_BINARY_DIR}/lbmDemInertiaScale)
set_tests_properties(lbm.lbmDemInertiaScale PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")

add_test(NAME lbm.lbmDemDetectors
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testLbmDemDetectors.sh $<TARGET_FILE:lbmDem>
            ${CMAKE_CURRENT_BINARY_DIR}/lbmDemDetectors)
set_tests_properties(lbm.lbmDemDetectors PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")

# The command line, and the scenes refused at start-up because eq (14) asks
# for more DEM sub-steps than an int holds (a huge lubrication viscosity, a
# vanishing inner cut-off, a stiff contact)
add_test(NAME lbm.lbmDemStartUp
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testLbmDemStartUp.sh $<TARGET_FILE:lbmDem>
            ${CMAKE_CURRENT_BINARY_DIR}/lbmDemStartUp)
set_tests_properties(lbm.lbmDemStartUp PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")

# Restart bit for bit: one thread, so that the sums of the immersed boundary's
# forces are added in one order (the script sets OMP_NUM_THREADS=1 itself)
add_test(NAME lbm.lbmDemRestart
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testLbmDemRestart.sh $<TARGET_FILE:lbmDem>
            $<TARGET_FILE:demRun> ${CMAKE_CURRENT_BINARY_DIR}/lbmDemRestart)
set_tests_properties(lbm.lbmDemRestart PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")

# The collision kernel inlined into every sweep (no out-of-line copy in the
# library): a structural check of the sweeps' speed, not a timing
add_test(NAME lbm.kernelInlined
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testKernelInlined.sh $<TARGET_FILE:finesLbm>)
