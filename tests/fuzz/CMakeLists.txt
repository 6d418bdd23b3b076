# libFuzzer targets (docs/fuzzing.md): the case parser and the results.json reader, with the
# code under them compiled here, coverage-instrumented and under ASan and UBSan, so that a
# fuzz build compiles nothing else (no backend, no harness).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SHADECHECK_FUZZ needs Clang (libFuzzer, -fsanitize=fuzzer); the "
                        "compiler is ${CMAKE_CXX_COMPILER_ID}: configure with the preset "
                        "'fuzz' or -DCMAKE_CXX_COMPILER=clang++")
endif()
set(SHADECHECK_FUZZ_SANITIZERS "-fsanitize=address,undefined;-fno-sanitize-recover=all"
    CACHE STRING "Sanitizer flags of the fuzz targets and the code they test (a list)")
set(SHADECHECK_FUZZ_SECONDS 45 CACHE STRING "Seconds each fuzz.* ctest runs its target")

# The sources the two targets reach. toml++ is compiled in, header-only, so that libFuzzer
# sees its branches too (Debian's shared libtomlplusplus is not instrumented), and without
# its own assertions, as Debian builds it (NDEBUG): toml++ 3.3.0 asserts on "[," where its
# release build reports the syntax error (upstream marzer/tomlplusplus#301; seed
# seeds/case_parser/table_header_comma.toml).
set(root ${PROJECT_SOURCE_DIR})
set(parser_sources
    ${root}/reference/case_parser.cpp ${root}/reference/case_limits.cpp
    ${root}/reference/case.cpp ${root}/reference/perturbation.cpp
    ${root}/reference/precision.cpp ${root}/reference/texels.cpp
    ${root}/reference/exact_unorm.cpp)
set(reader_sources
    ${root}/reports/results_json.cpp ${root}/reports/run_report.cpp
    ${root}/backends/backend_info_json.cpp ${root}/reference/band.cpp)
add_library(shadecheck_fuzz_code STATIC ${parser_sources} ${reader_sources})
target_include_directories(shadecheck_fuzz_code PUBLIC
    ${root}/reference ${root}/reports ${root}/backends)
target_compile_definitions(shadecheck_fuzz_code PUBLIC TOML_HEADER_ONLY=1)
target_compile_options(shadecheck_fuzz_code PUBLIC
    -fsanitize=fuzzer-no-link ${SHADECHECK_FUZZ_SANITIZERS} -fno-omit-frame-pointer
    -include ${CMAKE_CURRENT_SOURCE_DIR}/toml_assert.h
    -fsanitize-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/toml_ignorelist.txt)
target_link_libraries(shadecheck_fuzz_code PUBLIC nlohmann_json::nlohmann_json glm::glm)

# Dictionaries (-dict=): the string literals of the sources that name keys and values,
# written at build time, so that a key the parser learns is in its dictionary.
set(dictionary_script ${CMAKE_CURRENT_SOURCE_DIR}/write_dictionary.cmake)
set(case_dictionary ${CMAKE_CURRENT_BINARY_DIR}/case_parser.dict)
set(json_dictionary ${CMAKE_CURRENT_BINARY_DIR}/results_json.dict)
add_custom_command(OUTPUT ${case_dictionary}
    COMMAND ${CMAKE_COMMAND} -DFORMAT=toml "-DSOURCES=${parser_sources}"
            -DOUTPUT=${case_dictionary} -P ${dictionary_script}
    DEPENDS ${parser_sources} ${dictionary_script} VERBATIM)
add_custom_command(OUTPUT ${json_dictionary}
    COMMAND ${CMAKE_COMMAND} -DFORMAT=json "-DSOURCES=${reader_sources}"
            -DOUTPUT=${json_dictionary} -P ${dictionary_script}
    DEPENDS ${reader_sources} ${dictionary_script} VERBATIM)

foreach(name case_parser results_json)
    add_executable(fuzz_${name} fuzz_${name}.cpp ${CMAKE_CURRENT_BINARY_DIR}/${name}.dict)
    target_link_libraries(fuzz_${name} PRIVATE shadecheck_fuzz_code)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${SHADECHECK_FUZZ_SANITIZERS})
endforeach()

# The PNG reader (texture files): image_io.cpp compiled here under the same flags, over the
# system's libpng, libdeflate and OpenEXR (not instrumented: what is checked is the code around
# them), and png_encoder.cpp, which its writePng calls.
add_executable(fuzz_png_reader fuzz_png_reader.cpp ${root}/reference/image_io.cpp
               ${root}/reference/png_encoder.cpp)
target_include_directories(fuzz_png_reader PRIVATE ${root}/reference)
target_compile_options(fuzz_png_reader PRIVATE
    -fsanitize=fuzzer-no-link ${SHADECHECK_FUZZ_SANITIZERS} -fno-omit-frame-pointer)
target_link_libraries(fuzz_png_reader PRIVATE PNG::PNG PkgConfig::DEFLATE OpenEXR::OpenEXR)
target_link_options(fuzz_png_reader PRIVATE -fsanitize=fuzzer ${SHADECHECK_FUZZ_SANITIZERS})

# A bounded run of each target on a fresh corpus seeded from its seeds; fails on any crash,
# leak, timeout or out-of-memory (run_fuzzer.cmake).
set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
add_test(NAME fuzz.case_parser
         COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:fuzz_case_parser>
                 -DDICTIONARY=${case_dictionary} -DSECONDS=${SHADECHECK_FUZZ_SECONDS}
                 "-DSEEDS=${seeds}/case_parser;${root}/cases" -DPATTERN=*.toml
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/run-case_parser
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
add_test(NAME fuzz.results_json
         COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:fuzz_results_json>
                 -DDICTIONARY=${json_dictionary} -DSECONDS=${SHADECHECK_FUZZ_SECONDS}
                 -DSEEDS=${seeds}/results_json -DPATTERN=*
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/run-results_json
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
add_test(NAME fuzz.png_reader
         COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:fuzz_png_reader>
                 -DDICTIONARY=${CMAKE_CURRENT_SOURCE_DIR}/png_reader.dict
                 -DSECONDS=${SHADECHECK_FUZZ_SECONDS}
                 "-DSEEDS=${seeds}/png_reader;${root}/cases" -DPATTERN=*.png
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/run-png_reader
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
# Every key the catalogue's cases and the committed results use is in the dictionaries.
add_test(NAME fuzz.dictionaries
         COMMAND ${CMAKE_COMMAND} -DCASE_DICTIONARY=${case_dictionary}
                 -DJSON_DICTIONARY=${json_dictionary} -DCASES=${root}/cases
                 -DRESULTS=${seeds}/results_json
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_dictionaries.cmake)
math(EXPR fuzz_timeout "${SHADECHECK_FUZZ_SECONDS} + 120")
set_tests_properties(fuzz.case_parser fuzz.results_json fuzz.png_reader PROPERTIES
    LABELS fuzz TIMEOUT ${fuzz_timeout} ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1")
set_tests_properties(fuzz.dictionaries PROPERTIES LABELS fuzz TIMEOUT 30)
