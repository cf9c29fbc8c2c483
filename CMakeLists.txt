# shipsim — ship-and-sea simulation server and training stations.
# One build for everything; programs land in build/bin/.
cmake_minimum_required(VERSION 3.16)
project(shipsim VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SHIPSIM_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
set(SHIPSIM_SANITIZER "" CACHE STRING
    "Comma-separated -fsanitize= list for every target, e.g. address,undefined")

# Warnings for our own code (generated IDL code gets the compiler defaults).
add_library(shipsim_warnings INTERFACE)
target_compile_options(shipsim_warnings INTERFACE
  -Wall -Wextra -Wshadow -Wconversion -Wsign-conversion -Wdouble-promotion
  -Wformat=2 -Wstrict-prototypes -Wmissing-prototypes -Wundef -Wcast-align
  -Wpointer-arith -Wvla -Wnull-dereference)
if(SHIPSIM_WERROR)
  target_compile_options(shipsim_warnings INTERFACE -Werror)
endif()
target_compile_definitions(shipsim_warnings INTERFACE _POSIX_C_SOURCE=200809L)

if(SHIPSIM_SANITIZER)
  add_compile_options(-fsanitize=${SHIPSIM_SANITIZER} -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${SHIPSIM_SANITIZER})
endif()

find_package(CycloneDDS REQUIRED)
find_package(SUNDIALS REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CYAML REQUIRED IMPORTED_TARGET libcyaml)
pkg_check_modules(LIBYAML REQUIRED IMPORTED_TARGET yaml-0.1)
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)
pkg_check_modules(JANSSON REQUIRED IMPORTED_TARGET jansson)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)
pkg_check_modules(NCURSES REQUIRED IMPORTED_TARGET ncurses)
find_library(MATH_LIBRARY m REQUIRED)

# shipsim_math: the header-only scalar and 3-vector helpers (include/shipsim/scalar_math.h,
# vector3.h) for the targets that do not link the core (no DDS, libm only).
add_library(shipsim_math INTERFACE)
target_include_directories(shipsim_math INTERFACE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(shipsim_math INTERFACE ${MATH_LIBRARY})

# Where programs look for config/ when not told otherwise.
set(SHIPSIM_SOURCE_CONFIG_DIR "${PROJECT_SOURCE_DIR}/config")

enable_testing()

add_subdirectory(idl)
add_subdirectory(server)
add_subdirectory(clients)
add_subdirectory(tests)
add_subdirectory(bench)
