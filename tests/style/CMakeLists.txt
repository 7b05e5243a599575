# The layout and the size rules of the sources: the plain C++ core as
# .clang-format says, and no function longer than 150 lines
add_test(NAME style.clangFormat
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkFormat.sh ${PROJECT_SOURCE_DIR})
add_test(NAME style.functionLengths
    COMMAND ${FINES_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/functionLengths.py ${PROJECT_SOURCE_DIR})
add_test(NAME style.functionLengthsChecker
    COMMAND ${FINES_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/testFunctionLengths.py)
set_tests_properties(style.clangFormat style.functionLengths style.functionLengthsChecker
    PROPERTIES FAIL_REGULAR_EXPRESSION "FAILED")
