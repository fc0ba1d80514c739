# A user's project: a pursuit-evasion game solved to its saddle point, checked
# by each player's best response, and guided in closed loop with fieldguide
# found as an installed package (docs/tutorial.md, section 9).
cmake_minimum_required(VERSION 3.25)
project(pursuit LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(fieldguide 0.1 REQUIRED)
add_executable(pursuit main.cpp)
target_link_libraries(pursuit PRIVATE fieldguide::fieldguide)
