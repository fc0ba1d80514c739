find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per area; every test is registered with CTest.
set(FIELDGUIDE_TESTS dual ode bspline legendre problems derivatives io cli problem_registry pso collocation transcription mesh_refinement classic swarm kriging surrogate guidance switch_time_law guidance_constrained indirect indirect_phases guidance_indirect report resume determinism fuzz_regressions c_export faults solution_reports semi_direct game_swarm)
foreach(name ${FIELDGUIDE_TESTS})
  add_executable(test_${name} test_${name}.cpp)
  target_link_libraries(test_${name} PRIVATE fieldguide_app GTest::gtest_main)
  # Tests reach internal headers (src/app/..., tests/...) from the source root.
  target_include_directories(test_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(test_${name} PRIVATE
    FIELDGUIDE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60)
endforeach()
target_compile_definitions(test_fuzz_regressions PRIVATE FIELDGUIDE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The exported C law is compiled by the system's C compiler.
find_program(FIELDGUIDE_C_COMPILER NAMES cc gcc clang REQUIRED)
target_compile_definitions(test_c_export PRIVATE FIELDGUIDE_C_COMPILER="${FIELDGUIDE_C_COMPILER}")
# The resume test kills the real command-line tool.
target_compile_definitions(test_resume PRIVATE FIELDGUIDE_CLI="$<TARGET_FILE:fieldguide_cli>")
add_dependencies(test_resume fieldguide_cli)

# The report as a user sees it: rendered in headless Chromium.
add_test(NAME Report.RendersInABrowser
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_report.sh $<TARGET_FILE:fieldguide_cli>
          ${CMAKE_CURRENT_BINARY_DIR}/render_report)
set_tests_properties(Report.RendersInABrowser PROPERTIES LABELS browser TIMEOUT 300)

# The tutorial's program built from its own folder against the installed package.
# With the Python module built, its example runs against the installed copy too.
if(FIELDGUIDE_BUILD_PYTHON)
  set(fieldguide_package_python ${Python_EXECUTABLE})
else()
  set(fieldguide_package_python "")
endif()
add_test(NAME Package.TutorialBuildsAgainstTheInstalledPackage
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_package.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/package ${fieldguide_package_python})
set_tests_properties(Package.TutorialBuildsAgainstTheInstalledPackage PROPERTIES LABELS package TIMEOUT 600)
# The same from the Debian package cpack builds of this tree (unpacked, and
# its dependencies resolved by apt without installing).
add_test(NAME Package.DebianPackageBuildsTheTutorial
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_package.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/debian_package "${fieldguide_package_python}" deb)
set_tests_properties(Package.DebianPackageBuildsTheTutorial PROPERTIES LABELS package TIMEOUT 600)

# Fields and Monte Carlo on MPI ranks (loopback, more ranks than cores): equal
# to the serial run, and a field resumed after a rank is killed
# (docs/distributed.md).
if(FIELDGUIDE_HAVE_MPI)
  add_test(NAME Mpi.FieldOnThreeRanksEqualsSerialAndResumesAfterAKill
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_field.sh $<TARGET_FILE:fieldguide_cli>
            ${MPIEXEC_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/mpi_field)
  set_tests_properties(Mpi.FieldOnThreeRanksEqualsSerialAndResumesAfterAKill PROPERTIES
    LABELS mpi TIMEOUT 600)
  add_test(NAME Mpi.GuideOnThreeRanksFliesTheSerialTrials
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_guide.sh $<TARGET_FILE:fieldguide_cli>
            ${MPIEXEC_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/mpi_guide)
  set_tests_properties(Mpi.GuideOnThreeRanksFliesTheSerialTrials PROPERTIES
    LABELS mpi TIMEOUT 600)
endif()

# A problem struct with a broken member must not compile, and the compiler
# must name the member and the signature it needs (core/problem_checks.hpp).
# Each file is only parsed; a test passes only if the output holds our
# message, so a file that fails for another reason fails its test. The valid
# control proves the command itself works.
set(FIELDGUIDE_SYNTAX_CHECK ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only
    -I${CMAKE_SOURCE_DIR}/include -I${CMAKE_SOURCE_DIR} -isystem ${EIGEN3_INCLUDE_DIR})
function(fieldguide_compile_fail name file regex)
  add_test(NAME CompileFail.${name}
    COMMAND ${FIELDGUIDE_SYNTAX_CHECK} ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/${file})
  set_tests_properties(CompileFail.${name} PROPERTIES
    PASS_REGULAR_EXPRESSION "${regex}" LABELS compile_fail)
endfunction()
fieldguide_compile_fail(MissingTerminal missing_terminal.cpp
  "fieldguide::Problem: `terminal` is missing: the problem declares kTerminal > 0")
fieldguide_compile_fail(TerminalNonConstSpan terminal_non_const_span.cpp
  "fieldguide::Problem: `terminal` must be `template <class T> void terminal")
fieldguide_compile_fail(NonTemplateDynamics non_template_dynamics.cpp
  "fieldguide::Problem: `dynamics` must be `template <class T> void dynamics.*works for double only")
fieldguide_compile_fail(MissingPath missing_path.cpp
  "fieldguide::Problem: `path` is missing: the problem declares kPath > 0")
fieldguide_compile_fail(PathWithoutSize path_without_size.cpp
  "fieldguide::Problem: `path` is defined but the problem declares no kPath")
fieldguide_compile_fail(MissingTerminalInequality missing_terminal_inequality.cpp
  "fieldguide::Problem: `terminal_inequality` is missing")
fieldguide_compile_fail(LagrangeWrongReturnType lagrange_wrong_return_type.cpp
  "fieldguide::Problem: `lagrange` must be `template <class T> T lagrange")
fieldguide_compile_fail(LagrangeReturnsDouble lagrange_returns_double.cpp
  "fieldguide::Problem: `lagrange` must be `template <class T> T lagrange.*works for double only")
fieldguide_compile_fail(JunctionWrongSignature junction_wrong_signature.cpp
  "fieldguide::Problem: `junction` must be `template <class T> void junction")
fieldguide_compile_fail(TranscriptionTermForDoubleOnly term_double_only.cpp
  "a transcription term must be a copyable callable")
add_test(NAME CompileFail.ValidProblemCompiles
  COMMAND ${FIELDGUIDE_SYNTAX_CHECK} ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/valid_problem.cpp)
set_tests_properties(CompileFail.ValidProblemCompiles PROPERTIES LABELS compile_fail)

# Functions short enough to read at once: none of the library's, the
# problems' or the Python bindings' longer than 80 lines, as pmccabe counts
# them (skipped, not passed, where pmccabe is not installed).
add_test(NAME Style.NoFunctionLongerThan80Lines
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/function-lengths.sh ${PROJECT_SOURCE_DIR} 80)
set_tests_properties(Style.NoFunctionLongerThan80Lines PROPERTIES LABELS style SKIP_RETURN_CODE 77)
