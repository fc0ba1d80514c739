# fieldguide_add_problem_plugin(TARGET SOURCES...)
#
# Builds a shared library of problems that Python (fieldguide.load_problems)
# and any other host can load at run time. Its sources register the problems
# with FIELDGUIDE_PROBLEM_PLUGIN (fieldguide/app/problem_plugin.hpp):
#
#     fieldguide_add_problem_plugin(myproblems my_problems.cpp)
#
# gives libmyproblems.so. The plugin links the same fieldguide library the
# host was built from (same version, same compile flags); only its entry point
# is exported.
function(fieldguide_add_problem_plugin target)
  if(NOT ARGN)
    message(FATAL_ERROR "fieldguide_add_problem_plugin(${target}): give the plugin's sources")
  endif()
  add_library(${target} MODULE ${ARGN})
  target_link_libraries(${target} PRIVATE fieldguide::cli)
  set_target_properties(${target} PROPERTIES
    PREFIX "lib"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
endfunction()
