# The build's own settings (issue 14, finding 17): quick, no compiler run but one file.
add_test(NAME build.warning_flags
         COMMAND "${CMAKE_COMMAND}" -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/plain-configure
                 "-DGENERATOR=${CMAKE_GENERATOR}" -DCXX=${CMAKE_CXX_COMPILER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_warning_flags.cmake)
set_tests_properties(build.warning_flags PROPERTIES LABELS unit TIMEOUT 120)
