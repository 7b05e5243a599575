# The scene check (applications/utilities/sceneCheck) and the incremental
# immersed-boundary update it asks the lattice to honour.
# (the utility itself is added at the top level, with the other tools)

add_executable(sceneCheckTests testSceneCheck.cpp testIncrementalImmersedBoundary.cpp)
target_link_libraries(sceneCheckTests PRIVATE sceneCheckLib GTest::gtest_main)
target_compile_definitions(sceneCheckTests PRIVATE
    FINES_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
gtest_discover_tests(sceneCheckTests TEST_PREFIX "sceneCheck." DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")

# The command line: a report and sceneCheck.json for a scene, errors for bad
# arguments (testSceneCheckCli.sh)
add_test(NAME sceneCheck.commandLine
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testSceneCheckCli.sh $<TARGET_FILE:sceneCheck>
            ${CMAKE_CURRENT_SOURCE_DIR}/scenes ${CMAKE_CURRENT_BINARY_DIR}/commandLine)

# sceneCheck -case on the detachment tutorial's OpenFOAM case (blockMesh,
# placeParticles, caseToScene: the OpenFOAM part built by wmake)
# (the option is declared in tests/CMakeLists.txt after this folder: ON unless set OFF)
if(NOT DEFINED FINES_OPENFOAM_TESTS OR FINES_OPENFOAM_TESTS)
    add_test(NAME sceneCheck.openFoamCase
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testSceneCheckCase.sh ${PROJECT_SOURCE_DIR}
                ${CMAKE_CURRENT_BINARY_DIR}/openFoamCase)
    set_tests_properties(sceneCheck.openFoamCase PROPERTIES
        TIMEOUT 120
        FAIL_REGULAR_EXPRESSION "FAILED"
        ENVIRONMENT "WM_PROJECT_DIR=${PROJECT_SOURCE_DIR}/.cache/openfoam/OpenFOAM-v1912")
endif()
