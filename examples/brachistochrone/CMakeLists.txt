# A user's project: the brachistochrone, solved and guided with fieldguide
# found as an installed package (docs/tutorial.md).
cmake_minimum_required(VERSION 3.25)
project(brachistochrone LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(fieldguide 0.1 REQUIRED)
add_executable(brachistochrone main.cpp)
target_link_libraries(brachistochrone PRIVATE fieldguide::fieldguide)
# The same problem with every fieldguide command (solve, field, fit-law, guide, ...).
add_executable(brachistochrone_cli cli.cpp)
target_link_libraries(brachistochrone_cli PRIVATE fieldguide::cli)
# The same problem for Python: fieldguide.load_problems("libbrachistochrone_problems.so").
fieldguide_add_problem_plugin(brachistochrone_problems plugin.cpp)
