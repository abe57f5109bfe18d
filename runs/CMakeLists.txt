# vti_runs: the kinds of run `vtisim run` knows (moving loads, a vehicle on rigid track, a
# vehicle on the FE track in the new and the standard approach), their outputs (written as
# .partial and renamed at the end), the progress line, the launcher of the standard
# approach's two processes, and method comparison studies (study_*.cpp) with their figures
# (figure_plotter.cpp, drawn by tools/plot_figures.py). Knows scenario and coupling; the peer
# processes' command lines come from tools/ as data.
file(GLOB VTI_RUNS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# The plotting script is compiled in (kPlotScript), so figures need no file beside vtisim.
set(VTI_PLOT_SCRIPT_FILE ${PROJECT_SOURCE_DIR}/tools/plot_figures.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${VTI_PLOT_SCRIPT_FILE})
file(READ ${VTI_PLOT_SCRIPT_FILE} VTI_PLOT_SCRIPT)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/plot_script.cpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/plot_script.cpp @ONLY)

# The source tree's commit as of this build (cmake/build_commit.cmake), refreshed every build.
set(VTI_BUILD_COMMIT_FILE ${CMAKE_CURRENT_BINARY_DIR}/build_commit.cpp)
add_custom_target(vti_build_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${VTI_BUILD_COMMIT_FILE}
          -P ${PROJECT_SOURCE_DIR}/cmake/build_commit.cmake
  BYPRODUCTS ${VTI_BUILD_COMMIT_FILE}
  COMMENT "Source commit of this build" VERBATIM)

add_library(vti_runs STATIC ${VTI_RUNS_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/plot_script.cpp
  ${VTI_BUILD_COMMIT_FILE})
add_dependencies(vti_runs vti_build_commit)
target_include_directories(vti_runs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vti_runs PUBLIC vti_scenario vti_coupling nlohmann_json::nlohmann_json
  fmt::fmt)
# machine_info.cpp: the build type of this binary.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/machine_info.cpp PROPERTIES
  COMPILE_DEFINITIONS "VTI_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\"")
