# The build's own settings (issue 14, finding 17): quick, no compiler run but one file.
add_test(NAME build.warning_flags
         COMMAND "${CMAKE_COMMAND}" -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/plain-configure
                 "-DGENERATOR=${CMAKE_GENERATOR}" -DCXX=${CMAKE_CXX_COMPILER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_warning_flags.cmake)
set_tests_properties(build.warning_flags PROPERTIES LABELS unit TIMEOUT 120)

# The reference's version, which keys the reference cache, follows every byte of its sources.
add_test(NAME build.source_hash
         COMMAND "${CMAKE_COMMAND}" -DSCRIPT=${PROJECT_SOURCE_DIR}/cmake/write_source_hash.cmake
                 -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/source-hash
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_source_hash.cmake)
set_tests_properties(build.source_hash PROPERTIES LABELS unit TIMEOUT 60)

# docs/ci.md: the sharded run and its merge through scripts/ci-shard.sh, as a CI job runs it.
add_test(NAME ci.shards
         COMMAND "${CMAKE_COMMAND}" -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DSHADECHECK=$<TARGET_FILE:shadecheck>
                 -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/ci-shards
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_ci_shards.cmake)
set_tests_properties(ci.shards PROPERTIES LABELS "unit;gl" TIMEOUT 180)

# The sources as .clang-format formats them (Debian's clang-format-14, scripts/install-deps.sh).
find_program(SHADECHECK_CLANG_FORMAT NAMES clang-format-14 clang-format REQUIRED)
add_test(NAME build.format
         COMMAND "${CMAKE_COMMAND}" -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DCLANG_FORMAT=${SHADECHECK_CLANG_FORMAT}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
set_tests_properties(build.format PROPERTIES LABELS unit TIMEOUT 120)
