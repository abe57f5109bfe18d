# GoogleTest suite. Every tests/<area>/test_*.cpp is one executable linked against that
# area's library; its cases are registered with ctest one by one (label = area).
find_package(GTest REQUIRED)
include(GoogleTest)

# Reference data the tests compare with: copies kept in the project (tests/data/README files
# say where they come from), so that a clone needs nothing beside it.
set(VTI_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

function(vti_add_tests area)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/test_*.cpp)
  foreach(source ${sources})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock)
    target_compile_definitions(${name} PRIVATE
      VTISIM_EXE="$<TARGET_FILE:vtisim>"
      VTI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      VTI_TEST_DATA_DIR="${VTI_TEST_DATA_DIR}")
    add_dependencies(${name} vtisim)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${area})
  endforeach()
endfunction()

vti_add_tests(fe_track vti_fe_track)
vti_add_tests(mbs vti_mbs)
vti_add_tests(coupling vti_runs)
vti_add_tests(scenario vti_scenario)
vti_add_tests(runs vti_runs)
vti_add_tests(cli vti_runs)
vti_add_tests(fuzz vti_runs)

# A fixed-delay IP link between two network namespaces (TUN devices), used by the two-host
# test where the kernel has no netem qdisc (tests/support/delay_link.cpp).
add_executable(vti_delay_link support/delay_link.cpp)
target_compile_definitions(test_two_hosts PRIVATE VTI_DELAY_LINK_EXE="$<TARGET_FILE:vti_delay_link>")
add_dependencies(test_two_hosts vti_delay_link)
