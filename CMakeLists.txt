# The plain C++17 part of the project: force laws, DEM, lattice Boltzmann
# reference, their command-line tools and tests. The OpenFOAM part is built by
# wmake (see Allwmake); it links against the libraries built here.
cmake_minimum_required(VERSION 3.18)
project(fines VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FINES_SANITIZE
    "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FINES_WERROR "Treat compiler warnings as errors" OFF)

# Executables and libraries go to the project's platform folder (set by
# Allwmake from etc/bashrc), never to /usr.
set(FINES_PLATFORM_DIR "${CMAKE_BINARY_DIR}/platform" CACHE PATH
    "Folder that receives bin/ and lib/")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${FINES_PLATFORM_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${FINES_PLATFORM_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/archive")
set(CMAKE_BUILD_RPATH "${FINES_PLATFORM_DIR}/lib")

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow)
# Nothing reads errno after a math call: lets sqrt compile to one instruction
# in the hot loops
add_compile_options(-fno-math-errno)
# Instruction set. The project is built on the machine that runs it (Allwmake),
# so by default it uses x86-64-v3 (AVX2, FMA) when that machine has it: about
# a fifth faster in the DEM contact loop than generic x86-64.
set(FINES_ARCH "auto" CACHE STRING
    "auto (x86-64-v3 when the build machine has AVX2 and FMA), generic, or a -march value")
if(FINES_ARCH STREQUAL "auto")
    include(CheckCXXSourceRuns)
    set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v3")
    check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\")
        && __builtin_cpu_supports(\"fma\") ? 0 : 1; }" FINES_HAVE_X86_64_V3)
    unset(CMAKE_REQUIRED_FLAGS)
    if(FINES_HAVE_X86_64_V3)
        add_compile_options(-march=x86-64-v3)
    endif()
elseif(NOT FINES_ARCH STREQUAL "generic")
    add_compile_options(-march=${FINES_ARCH})
endif()

if(FINES_WERROR)
    add_compile_options(-Werror)
endif()
if(FINES_SANITIZE)
    set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined
        -fno-omit-frame-pointer)
    add_compile_options(${sanitizers})
    add_link_options(${sanitizers})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)

# Debian's numpy and matplotlib belong to /usr/bin/python3, which need not be
# the python3 first on PATH.
set(FINES_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with numpy and matplotlib")

enable_testing()

add_subdirectory(src/cli)
add_subdirectory(src/colloid)
add_subdirectory(src/geometry)
add_subdirectory(src/dem)
add_subdirectory(lbmReference)
add_subdirectory(applications/utilities/colloidForces)
add_subdirectory(applications/utilities/sceneCheck)
add_subdirectory(applications/solvers/demRun)
add_subdirectory(applications/solvers/lbmDem)
add_subdirectory(tests)
add_subdirectory(benchmarks/dem)
add_subdirectory(benchmarks/lbm)
add_subdirectory(benchmarks/geometry)
