cmake_minimum_required(VERSION 3.25)
project(shadecheck VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# Warnings are errors in the presets (CMakePresets.json: what README and CI use), not in a
# plain configure: a packager's build must not break on a newer compiler's warning.
option(SHADECHECK_WERROR "Treat warnings as errors" OFF)
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(SHADECHECK_WERROR)
    add_compile_options(-Werror)
endif()
# GCC 12 at -O3 (Release) misreads `"literal" + std::string`, a pattern all over the code,
# as an overlapping memcpy (-Wrestrict, GCC bug 105329): a warning there, never an error.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    add_compile_options(-Wno-error=restrict)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
find_package(glm CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(GTest REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
# Debian's libre2-dev ships no CMake config, only pkg-config.
pkg_check_modules(RE2 REQUIRED IMPORTED_TARGET re2)
find_package(PNG REQUIRED)
# libdeflate writes the PNGs' zlib streams (reference/png_encoder.h); pkg-config only in 1.14.
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
find_package(OpenEXR CONFIG REQUIRED)
# OpenImageIO only as an independent decoder in tests (tests/reference/CMakeLists.txt).
# Debian's OpenImageIO config names a missing /usr/include/opencv4 (platform-notes.md):
# use pkg-config instead.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

set(SHADECHECK_VERSION "${PROJECT_VERSION}")

add_subdirectory(reference)
add_subdirectory(backends)
add_subdirectory(reports)
add_subdirectory(apps/shadecheck)
add_subdirectory(apps/microbench)

enable_testing()
add_subdirectory(tests)
