add_executable(demTests
    testAppliedDriving.cpp
    testCollision.cpp
    testCorrectedLubrication.cpp
    testDetectors.cpp
    testDlvoApproach.cpp
    testForceLaws.cpp
    testImplicitLubrication.cpp
    testMemoryBudget.cpp
    testMovingWall.cpp
    testNeighbourList.cpp
    testRestart.cpp
    testScene.cpp
    testSceneWriter.cpp
    testSliding.cpp
    testSystem.cpp
    testTangential.cpp
)
target_link_libraries(demTests PRIVATE finesDem GTest::gtest_main)
target_compile_definitions(demTests PRIVATE
    FINES_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
gtest_discover_tests(demTests TEST_PREFIX "dem." DISCOVERY_TIMEOUT 60)

add_test(NAME dem.demRunEndToEnd
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testDemRun.sh $<TARGET_FILE:demRun>
            ${PROJECT_SOURCE_DIR}/tutorials/dlvoVerification/scenes/twoParticleAttractive.json
            ${CMAKE_CURRENT_BINARY_DIR}/demRunEndToEnd)
