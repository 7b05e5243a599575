add_executable(colloidTests
    centralDifference.h
    testColloidForcesCli.cpp
    testDetachment.cpp
    testDlvo.cpp
    testElectricDoubleLayer.cpp
    testLubrication.cpp
    testPairGeometry.cpp
    testVanDerWaals.cpp
)
target_link_libraries(colloidTests PRIVATE finesColloid colloidForcesCli
    GTest::gtest_main)
gtest_discover_tests(colloidTests TEST_PREFIX "colloid." DISCOVERY_TIMEOUT 60)

# The command-line tool against an independent implementation of the paper's
# equations, written in Python from the printed formulas.
add_test(NAME colloid.colloidForcesAgainstIndependentReference
    COMMAND ${FINES_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/independentReference.py
            $<TARGET_FILE:colloidForces>)

# The installed tool runs and documents its options
add_test(NAME colloid.colloidForcesHelp COMMAND colloidForces --help)
set_tests_properties(colloid.colloidForcesHelp PROPERTIES
    PASS_REGULAR_EXPRESSION "--approach-velocity V +approach speed of the surfaces \\[m/s\\]")
add_test(NAME colloid.colloidForcesRejectsUnknownOption
    COMMAND colloidForces --hamaker 1e-21 --debye-length 1e-9 --radius 1)
set_tests_properties(colloid.colloidForcesRejectsUnknownOption PROPERTIES WILL_FAIL TRUE)
