# Scenario loader, trajectory evaluation, checker and reports.
file(GLOB_RECURSE GF_SCENARIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gf_scenarios STATIC ${GF_SCENARIO_SOURCES})
gf_precompile(gf_scenarios)
target_include_directories(gf_scenarios PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(gf_scenarios PUBLIC gf_sim gf_estimator)
target_compile_definitions(gf_scenarios PUBLIC
  GF_SOURCE_DATA_DIR="${GF_SOURCE_DATA_DIR}" GF_INSTALL_DATA_DIR="${GF_INSTALL_DATA_DIR}")
