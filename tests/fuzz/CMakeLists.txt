# The mutation fuzzer (tests/fuzz/README.md): its short seeded pass and the
# regression cases, each in a work folder of its own under this build folder.
# The case dictionaries run through the wmake-built OpenFOAM tools.
if(FINES_OPENFOAM_TESTS)
    add_test(NAME fuzz.short
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz --short --work ${CMAKE_CURRENT_BINARY_DIR})
    add_test(NAME fuzz.regressions
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz
                --regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions.json
                --work ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(fuzz.short fuzz.regressions PROPERTIES
        TIMEOUT 600
        ENVIRONMENT "WM_PROJECT_DIR=${PROJECT_SOURCE_DIR}/.cache/openfoam/OpenFOAM-v1912")
endif()
