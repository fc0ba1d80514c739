cmake_minimum_required(VERSION 3.25)
project(fieldguide VERSION 0.1.0 LANGUAGES CXX
  DESCRIPTION "Guess-free trajectory optimization and kriging feedback synthesis")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FIELDGUIDE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FIELDGUIDE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(FIELDGUIDE_BUILD_FUZZ "Build the libFuzzer targets (clang; preset 'fuzz')" OFF)
option(FIELDGUIDE_BUILD_PYTHON "Build the Python module (pybind11; docs/python.md)" ON)
option(FIELDGUIDE_MPI "Let fields run on MPI ranks when Open MPI is found (docs/distributed.md)" ON)
# The static libraries are position independent, so that shared objects can
# link them: the Python module, and users' problem plugins
# (fieldguide_add_problem_plugin), also against an installed package.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

include(GNUInstallDirs)
# The one place the version is written goes into a header (fieldguide/version.hpp).
configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/fieldguide/version.hpp @ONLY)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

# ---------------------------------------------------------------- library
file(GLOB_RECURSE FIELDGUIDE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp src/numerics/*.cpp src/transcribe/*.cpp src/optimize/*.cpp src/surrogate/*.cpp src/guidance/*.cpp)
file(GLOB FIELDGUIDE_PROBLEM_SOURCES CONFIGURE_DEPENDS problems/*.cpp problems/classic/*.cpp)
add_library(fieldguide ${FIELDGUIDE_SOURCES})
add_library(fieldguide::fieldguide ALIAS fieldguide)
target_include_directories(fieldguide PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Vector instructions of the building machine (AVX2/FMA, AVX-512 where
# present) roughly halve the kriging fit, but a library built so runs only on
# machines like it: off by default (the installed package and the Debian
# package run on any x86-64), on in the presets that build for this machine
# (release, debug, asan). PRIVATE, so that consumers' flags are their own; Eigen's
# alignment is fixed for every translation unit instead, so that code
# compiled with and without the tuning agrees on the layout of Eigen objects.
option(FIELDGUIDE_NATIVE "Tune the library for the building machine's CPU (-march=native)" OFF)
target_compile_definitions(fieldguide PUBLIC EIGEN_MAX_ALIGN_BYTES=64 EIGEN_MAX_STATIC_ALIGN_BYTES=64)
if(FIELDGUIDE_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native FIELDGUIDE_HAS_MARCH_NATIVE)
endif()
function(fieldguide_tune target)
  if(FIELDGUIDE_NATIVE AND FIELDGUIDE_HAS_MARCH_NATIVE)
    target_compile_options(${target} PRIVATE -march=native)
  endif()
endfunction()
fieldguide_tune(fieldguide)
target_link_libraries(fieldguide PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
                                        PRIVATE PkgConfig::IPOPT)
target_compile_options(fieldguide PRIVATE -Wall -Wextra -Wpedantic)
# The predictor and its exp are repeated operation for operation by the
# exported C law; a fused multiply-add would make the two differ.
set_source_files_properties(src/numerics/portable_exp.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# -fno-trapping-math lets GCC if-convert the product correlations' selects
# (both branches are computed anyway) so those loops vectorize; it changes no
# result, and the C-export tests compare the two bit for bit.
set_source_files_properties(src/surrogate/kriging_predict.cpp
  PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-trapping-math")

# ---------------------------------------------------------------- problems
# The dissertation's and the classic benchmark problems: user code of the
# library (only its public headers), in a library of their own
# (fieldguide::problems; headers fieldguide/problems/, namespaces
# fieldguide::seed and fieldguide::classic).
add_library(fieldguide_problems ${FIELDGUIDE_PROBLEM_SOURCES})
add_library(fieldguide::problems ALIAS fieldguide_problems)
set_target_properties(fieldguide_problems PROPERTIES EXPORT_NAME problems)
target_link_libraries(fieldguide_problems PUBLIC fieldguide)
target_compile_options(fieldguide_problems PRIVATE -Wall -Wextra -Wpedantic)
# Tuned like the library: the problems' dynamics were compiled into it before
# they had a target of their own, and some swarm results hang on the last
# bit of a fused multiply-add (docs/reliability.md).
fieldguide_tune(fieldguide_problems)

# ---------------------------------------------------------------- CLI
# src/app/reproduce: the seed's experiments, the report and its plots, a
# module of their own over the commands' internals.
file(GLOB FIELDGUIDE_APP_SOURCES CONFIGURE_DEPENDS src/app/*.cpp src/app/reproduce/*.cpp)
add_library(fieldguide_app STATIC ${FIELDGUIDE_APP_SOURCES})
target_include_directories(fieldguide_app PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/app)
# The experiments' run configs (experiments/*.toml) are compiled in, so that
# `reproduce` runs from the same files a user passes to --config.
file(GLOB FIELDGUIDE_EXPERIMENT_CONFIGS CONFIGURE_DEPENDS experiments/*.toml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${FIELDGUIDE_EXPERIMENT_CONFIGS})
set(FIELDGUIDE_EXPERIMENT_ENTRIES "")
foreach(config IN LISTS FIELDGUIDE_EXPERIMENT_CONFIGS)
  file(READ "${config}" text)
  get_filename_component(name "${config}" NAME)
  string(APPEND FIELDGUIDE_EXPERIMENT_ENTRIES "      {\"${name}\", R\"fgtoml(${text})fgtoml\"},\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/experiment_configs.cpp @ONLY
     CONTENT "// Generated from experiments/*.toml by CMakeLists.txt: do not edit.
#include \"reproduce/experiment_configs.hpp\"

namespace fieldguide::app {

const std::vector<ExperimentConfig>& experiment_configs() {
  static const std::vector<ExperimentConfig> configs = {
@FIELDGUIDE_EXPERIMENT_ENTRIES@  };
  return configs;
}

}  // namespace fieldguide::app
")
target_sources(fieldguide_app PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated/experiment_configs.cpp)
# Installed as fieldguide::cli: run_cli over a ProblemRegistry gives a user's
# own program every fieldguide command for its problems.
add_library(fieldguide::cli ALIAS fieldguide_app)
set_target_properties(fieldguide_app PROPERTIES EXPORT_NAME cli)
target_link_libraries(fieldguide_app PUBLIC fieldguide fieldguide_problems CLI11::CLI11
                                     PRIVATE ${CMAKE_DL_LIBS})
# MPI (Debian: libopenmpi-dev): the same binary runs alone, or as the ranks of
# an mpirun job when a launcher starts it (src/app/mpi_session.hpp).
if(FIELDGUIDE_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(FIELDGUIDE_MPI AND MPI_CXX_FOUND)
  target_link_libraries(fieldguide_app PUBLIC MPI::MPI_CXX)
  target_compile_definitions(fieldguide_app PRIVATE FIELDGUIDE_HAVE_MPI)
  set(FIELDGUIDE_HAVE_MPI ON)
else()
  set(FIELDGUIDE_HAVE_MPI OFF)
endif()
target_compile_options(fieldguide_app PRIVATE -Wall -Wextra)
add_executable(fieldguide_cli apps/main.cpp)
set_target_properties(fieldguide_cli PROPERTIES OUTPUT_NAME fieldguide)
target_link_libraries(fieldguide_cli PRIVATE fieldguide_app)

include(cmake/fieldguidePlugin.cmake)

# ---------------------------------------------------------------- tests & bench
if(FIELDGUIDE_BUILD_TESTS)
  enable_testing()
endif()
# Before tests/: the package test also runs the Python example, with the
# interpreter found here.
if(FIELDGUIDE_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(FIELDGUIDE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(FIELDGUIDE_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
if(FIELDGUIDE_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

# ---------------------------------------------------------------- install
install(TARGETS fieldguide fieldguide_problems fieldguide_app EXPORT fieldguideTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS fieldguide_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/fieldguide DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The experiments' run configs, for reading and editing; the commands that
# name them also work without, from the copies compiled into the program.
install(DIRECTORY experiments DESTINATION ${CMAKE_INSTALL_DATADIR}/fieldguide)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/fieldguide/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fieldguide)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/fieldguideConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/fieldguideConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fieldguide)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/fieldguideConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(EXPORT fieldguideTargets NAMESPACE fieldguide:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fieldguide)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fieldguideConfig.cmake
  cmake/fieldguidePlugin.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/fieldguideConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fieldguide)

# ---------------------------------------------------------------- Debian package
# cpack -G DEB (or the "package" presets) builds fieldguide_VERSION_ARCH.deb:
# the library, its headers and CMake package, the command-line tool and the
# Python module, under /usr (docs/packaging.md).
set(CPACK_PACKAGE_NAME fieldguide)
set(CPACK_PACKAGE_VENDOR "fieldguide")
set(CPACK_PACKAGE_CONTACT "fieldguide maintainers <fieldguide@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# What the installed CMake package and the tool need, as Debian names them:
# the headers' own dependencies and IPOPT; Open MPI and the Python module's
# interpreter and numpy when they are built.
set(CPACK_DEBIAN_PACKAGE_DEPENDS
  "libeigen3-dev (>= 3.4), nlohmann-json3-dev (>= 3), libcli11-dev, coinor-libipopt-dev, pkg-config")
if(FIELDGUIDE_HAVE_MPI)
  string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", libopenmpi-dev")
endif()
# The Python module is built for one CPython minor version.
if(FIELDGUIDE_BUILD_PYTHON)
  math(EXPR fieldguide_next_python "${FIELDGUIDE_PYTHON_MINOR} + 1")
  string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", python3 (>= 3.${FIELDGUIDE_PYTHON_MINOR}), "
    "python3 (<< 3.${fieldguide_next_python}), python3-numpy")
endif()
include(CPack)
