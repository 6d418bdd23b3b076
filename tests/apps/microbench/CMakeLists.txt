# The microbenchmarks run once, each for a moment: the program exits 0 and reports every
# benchmark it should. A smoke test, never a timing (CI's box is shared and noisy).
add_test(NAME microbench.smoke
         COMMAND "${CMAKE_COMMAND}" -DMICROBENCH=$<TARGET_FILE:shadecheck_microbench>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_microbench.cmake)
set_tests_properties(microbench.smoke PROPERTIES LABELS bench TIMEOUT 120)
