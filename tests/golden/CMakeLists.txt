# Golden references (tests/reference/, README there): the comparer and writer
# of the reference files, and the tests that compare against them. With
# FINES_REGENERATE_GOLDEN=1 in the environment the tests rewrite their files.
find_package(nlohmann_json 3 REQUIRED)
add_library(finesGolden STATIC golden.cpp)
target_include_directories(finesGolden PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(finesGolden PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)

add_executable(goldenTests
    testColloidLawsGolden.cpp
    testDlvoVerificationGolden.cpp
)
target_link_libraries(goldenTests PRIVATE finesGolden finesDem GTest::gtest_main)
target_compile_definitions(goldenTests PRIVATE
    FINES_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/tests/reference"
    FINES_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(goldenTests TEST_PREFIX "golden." DISCOVERY_TIMEOUT 60)

# The LBM-DEM coupling on one thread: the immersed boundary's force sums are
# then added in one order (see tests/reference/README.md)
add_executable(goldenLbmTests testLbmDemGolden.cpp)
target_link_libraries(goldenLbmTests PRIVATE finesGolden finesLbm GTest::gtest_main)
target_compile_definitions(goldenLbmTests PRIVATE
    FINES_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/tests/reference"
    FINES_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# (the lock: under ctest -j the two-thread test below must not read the file
# while this one rewrites it)
gtest_discover_tests(goldenLbmTests TEST_PREFIX "golden." DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE"
               RESOURCE_LOCK lbmDemGoldenReference)

# The lbmDem executable on the same scene, its particles.csv against the
# reference (particleSeriesGolden.py, through the Python comparer)
add_test(NAME golden.lbmDem.executable
    COMMAND ${FINES_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/particleSeriesGolden.py
        --run $<TARGET_FILE:lbmDem> --scene ${CMAKE_CURRENT_SOURCE_DIR}/scenes/bedAndFines.json
        --work ${CMAKE_CURRENT_BINARY_DIR}/lbmDemExecutable
        --reference ${PROJECT_SOURCE_DIR}/tests/reference/lbmDem.executable.bedAndFines.json
        --outputs 1,10,20 --box-length 8e-6,1.2e-5,8e-6
        --what "Per-particle state and forces in lbmDem's particles.csv on tests/golden/scenes/bedAndFines.json after 1, 10 and 20 coupled steps (outputs 1, 10, 20), one thread"
        --generator "tests/golden/CMakeLists.txt (ctest golden.lbmDem.executable)")
set_tests_properties(golden.lbmDem.executable PROPERTIES
    FAIL_REGULAR_EXPRESSION "FAILED"
    ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE")

# The same reference on two threads: the immersed boundary's per-thread sums
# give the same bits on this scene (checked when it was written); a threaded
# reduction that changes them by more than round-off fails here. It compares
# only: the one-thread test writes the file
add_test(NAME golden.LbmDem.bedAndFines.twoThreads
    COMMAND goldenLbmTests --gtest_filter=LbmDem.bedAndFines)
set_tests_properties(golden.LbmDem.bedAndFines.twoThreads PROPERTIES
    ENVIRONMENT "OMP_NUM_THREADS=2;OMP_WAIT_POLICY=PASSIVE;FINES_REGENERATE_GOLDEN=0"
    RESOURCE_LOCK lbmDemGoldenReference)

# The demRun executable on the dlvoVerification tutorial's fiveParticle scene
# (a free particle above four fixed ones, contact and DLVO) cut to its first
# 5e-4 s (25000 steps, the approach before contact), an output every 1e-4 s:
# its particles.csv at the 6 outputs against the reference
add_test(NAME golden.demRun.executable
    COMMAND ${FINES_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/particleSeriesGolden.py
        --run $<TARGET_FILE:demRun>
        --scene ${PROJECT_SOURCE_DIR}/tutorials/dlvoVerification/scenes/fiveParticle.json
        --set time.end=5e-4 --set output.interval=1e-4 --set output.directory=\"results\"
        --work ${CMAKE_CURRENT_BINARY_DIR}/demRunExecutable
        --reference ${PROJECT_SOURCE_DIR}/tests/reference/demRun.executable.fiveParticle.json
        --outputs 0,1,2,3,4,5 --box-length 1e-5,1e-5,1e-5 --position-relative 1e-10
        --what "Per-particle state and forces in demRun's particles.csv on tutorials/dlvoVerification/scenes/fiveParticle.json cut to 5e-4 s (25000 steps), at its 6 outputs"
        --generator "tests/golden/CMakeLists.txt (ctest golden.demRun.executable)")
set_tests_properties(golden.demRun.executable PROPERTIES FAIL_REGULAR_EXPRESSION "FAILED")

# The comparers themselves: the C++ one (a value beyond its tolerance, a NaN,
# another scene, a missing quantity or file each named) and the Python one on
# the files the C++ one wrote
add_executable(goldenComparerTests testGolden.cpp)
target_link_libraries(goldenComparerTests PRIVATE finesGolden GTest::gtest_main)
target_compile_definitions(goldenComparerTests PRIVATE
    FINES_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
gtest_discover_tests(goldenComparerTests TEST_PREFIX "golden." DISCOVERY_TIMEOUT 60)
add_test(NAME golden.compareGoldenPython
    COMMAND ${FINES_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/testCompareGolden.py
            ${PROJECT_SOURCE_DIR}/tests/reference)
set_tests_properties(golden.compareGoldenPython PROPERTIES FAIL_REGULAR_EXPRESSION "FAILED")
