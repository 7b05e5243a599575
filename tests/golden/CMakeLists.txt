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
gtest_discover_tests(goldenLbmTests TEST_PREFIX "golden." DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE")

# The lbmDem executable on the same scene, its particles.csv against the
# reference (the Python comparer, tests/golden/compareGolden.py)
add_test(NAME golden.lbmDem.executable
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lbmDemGolden.sh $<TARGET_FILE:lbmDem>
            ${CMAKE_CURRENT_BINARY_DIR}/lbmDemExecutable)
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
    ENVIRONMENT "OMP_NUM_THREADS=2;OMP_WAIT_POLICY=PASSIVE;FINES_REGENERATE_GOLDEN=0")

# The demRun executable on a dlvoVerification scene, its particles.csv
# against the reference
add_test(NAME golden.demRun.executable
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/demRunGolden.sh $<TARGET_FILE:demRun>
            ${CMAKE_CURRENT_BINARY_DIR}/demRunExecutable)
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
