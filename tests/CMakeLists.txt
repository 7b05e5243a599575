include(GoogleTest)

# Test programs stay in the build tree, off the users' PATH
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests/bin")
add_subdirectory(colloid)
add_subdirectory(liggghts)
add_subdirectory(dem)
add_subdirectory(lbm)
add_subdirectory(geometry)
add_subdirectory(tutorials)
add_subdirectory(sceneCheck)
add_subdirectory(golden)

# The OpenFOAM part is built by wmake (Allwmake) into the same platform folder;
# its tests run from there, in the environment of etc/bashrc.
option(FINES_OPENFOAM_TESTS "Run the tests of the wmake-built OpenFOAM part" ON)
if(FINES_OPENFOAM_TESTS)
    add_test(NAME openfoam.colloidFoamLink
        COMMAND ${FINES_PLATFORM_DIR}/bin/colloidFoamLinkTest)
    # OpenFOAM finds its etc/ files through WM_PROJECT_DIR: the prepared tree
    set_tests_properties(openfoam.colloidFoamLink PROPERTIES
        PASS_REGULAR_EXPRESSION "passed"
        ENVIRONMENT "WM_PROJECT_DIR=${PROJECT_SOURCE_DIR}/.cache/openfoam/OpenFOAM-v1912")

    # The utilities placeParticles and caseToScene on small cases (blockMesh,
    # the utility, lbmDem); the scripts source etc/bashrc themselves
    add_test(NAME openfoam.placeParticles
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/placeParticles/testPlaceParticles.sh
                ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/openfoam/placeParticles)
    add_test(NAME openfoam.caseToScene
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/caseToScene/testCaseToScene.sh
                ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/openfoam/caseToScene)
    set_tests_properties(openfoam.placeParticles openfoam.caseToScene PROPERTIES
        TIMEOUT 300
        ENVIRONMENT "WM_PROJECT_DIR=${PROJECT_SOURCE_DIR}/.cache/openfoam/OpenFOAM-v1912")

    # resolvedDemFoam validations (tests/openfoam/resolvedDemFoam/runTest.sh):
    # case folders copied to the build tree and run with blockMesh and the
    # solver, Python checks; parallel runs decomposePar and mpirun -np 2;
    # detectors provokes each run-time failure, restart continues a run (also
    # decomposed, restartParallel)
    foreach(name poiseuille couette zickHomsy settlingSphere spinningSphere parallel badInput
                 detectors restart restartParallel launchedSphere diffusionBound)
        add_test(NAME openfoam.resolvedDemFoam.${name}
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/resolvedDemFoam/runTest.sh
                    ${name} ${CMAKE_CURRENT_BINARY_DIR}/openfoam/resolvedDemFoam)
        set_tests_properties(openfoam.resolvedDemFoam.${name} PROPERTIES
            TIMEOUT 300
            FAIL_REGULAR_EXPRESSION "FAILED"
            ENVIRONMENT "WM_PROJECT_DIR=${PROJECT_SOURCE_DIR}/.cache/openfoam/OpenFOAM-v1912")
    endforeach()

    # Golden reference of resolvedDemFoam (tests/reference/README.md): a fixed
    # bed and two free fines, 20 steps on one process, particles.csv against
    # tests/reference/resolvedDemFoam.bedAndFines.json
    add_test(NAME golden.resolvedDemFoam.bedAndFines
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/golden/runGolden.sh
                ${CMAKE_CURRENT_BINARY_DIR}/openfoam/golden)
    set_tests_properties(golden.resolvedDemFoam.bedAndFines PROPERTIES
        TIMEOUT 300
        FAIL_REGULAR_EXPRESSION "FAILED"
        ENVIRONMENT "WM_PROJECT_DIR=${PROJECT_SOURCE_DIR}/.cache/openfoam/OpenFOAM-v1912")

    # The dislodgement scene (tutorials/dislodgement/openfoam) run by both
    # methods at 8 cells per diameter (compareMethods.py): the lattice side
    # through caseToScene against the lbmDem tutorial's own scene, and
    # resolvedDemFoam against the lattice (about 30 s)
    add_test(NAME openfoam.dislodgementCompare
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/dislodgementCompare/testDislodgementCompare.sh
                ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/openfoam/dislodgementCompare)
    set_tests_properties(openfoam.dislodgementCompare PROPERTIES
        TIMEOUT 300
        FAIL_REGULAR_EXPRESSION "FAILED"
        ENVIRONMENT "WM_PROJECT_DIR=${PROJECT_SOURCE_DIR}/.cache/openfoam/OpenFOAM-v1912")
endif()

# The speed-accuracy study and the stability map (benchmarks/*/run) in their
# -quick form, into the build tree: the scripts run both methods and write
# CSV, PNG and summary; checkStudy.py checks what they wrote (a smoke test,
# not a timing)
if(FINES_OPENFOAM_TESTS)
    foreach(study speedAccuracy stabilityMap)
        add_test(NAME benchmarks.${study}.quick
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/runStudy.sh ${PROJECT_SOURCE_DIR}
                    ${study} ${CMAKE_CURRENT_BINARY_DIR}/benchmarks/${study})
        set_tests_properties(benchmarks.${study}.quick PROPERTIES
            TIMEOUT 600
            ENVIRONMENT "FINES_DIR=${PROJECT_SOURCE_DIR};WM_PROJECT_DIR=${PROJECT_SOURCE_DIR}/.cache/openfoam/OpenFOAM-v1912")
    endforeach()
endif()

# The near-contact study (benchmarks/nearContact): its references against the
# published numbers, its reduced set run (lbmDem and resolvedDemFoam, 8 cells
# per diameter, tau 1, wall-normal and two-sphere sweeps) against the references, and the committed
# results against the issue's goals
add_test(NAME benchmarks.nearContact.references
    COMMAND ${FINES_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/testNearContactReferences.py)
add_test(NAME benchmarks.nearContact.reduced
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/runNearContact.sh ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/benchmarks/nearContact)
set_tests_properties(benchmarks.nearContact.reduced PROPERTIES TIMEOUT 300)
if(FINES_OPENFOAM_TESTS)
    # The same reduced set with resolvedDemFoam and its own calibration (about
    # 7 minutes of one core: the 12-radius box the normalisation needs)
    add_test(NAME benchmarks.nearContact.reducedResolvedDemFoam
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/runNearContact.sh ${PROJECT_SOURCE_DIR}
                ${CMAKE_CURRENT_BINARY_DIR}/benchmarks/nearContactResolvedDemFoam resolvedDemFoam)
    # COST: started first, beside the short tests, not after them
    set_tests_properties(benchmarks.nearContact.reducedResolvedDemFoam PROPERTIES
        TIMEOUT 1200
        COST 1000
        ENVIRONMENT "WM_PROJECT_DIR=${PROJECT_SOURCE_DIR}/.cache/openfoam/OpenFOAM-v1912")
endif()
add_test(NAME benchmarks.nearContact.committed
    COMMAND ${FINES_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/checkNearContact.py committed
            ${PROJECT_SOURCE_DIR}/benchmarks/nearContact/results)

# bin/caseEdit.py and bin/loggedRun.py, the scripts' one way to edit a case
# file and to run a solver into its log showing its progress
add_test(NAME scripts.caseEdit
    COMMAND ${FINES_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/testCaseEdit.py)
add_test(NAME scripts.loggedRun
    COMMAND ${FINES_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/testLoggedRun.py)
# The detachment convergence study's Richardson analysis and committed goals
add_test(NAME scripts.detachmentConvergence
    COMMAND ${FINES_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/testDetachmentConvergence.py)
# The detachment study's reference: the first-order fit of its finest levels
add_test(NAME scripts.detachmentReference
    COMMAND ${FINES_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/testDetachmentReference.py)
# The lift-off study
add_test(NAME scripts.liftOff
    COMMAND ${FINES_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/testLiftOff.py)
# The deficit model of the detachment's x at 2 ms (lift-off resistance and held drag)
add_test(NAME scripts.deficitModel
    COMMAND ${FINES_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/testDeficitModel.py)
# The detachment tutorial's committed full-length runs (fullLength/)
add_test(NAME scripts.detachmentFullLength
    COMMAND ${FINES_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/testDetachmentFullLength.py)

# The mutation fuzzer: its short pass and regression cases (tests/fuzz)
add_subdirectory(fuzz)

# The layout and size rules of the sources (tests/style)
add_subdirectory(style)
