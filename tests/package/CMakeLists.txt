# The installed package as a user sees it (fmt style): `cmake --install`
# this build into a prefix in the build folder, build the outside project
# consumer/ against it with find_package(spaplan) only, and run its two
# programs (run_consumer.cmake). Not under the sanitizers: the consumer
# would need their flags, and the package is the same code.
if(SPAPLAN_SANITIZE)
  return()
endif()
set(dir ${CMAKE_CURRENT_BINARY_DIR})
file(CONFIGURE OUTPUT ${dir}/package_settings.cmake CONTENT [[
set(BUILD_DIR "@PROJECT_BINARY_DIR@")
set(PREFIX "@dir@/prefix")
set(CONSUMER_SOURCE "@CMAKE_CURRENT_SOURCE_DIR@/consumer")
set(CONSUMER_BUILD "@dir@/consumer-build")
set(GENERATOR "@CMAKE_GENERATOR@")
set(CXX "@CMAKE_CXX_COMPILER@")
set(LAUNCHER "@CMAKE_CXX_COMPILER_LAUNCHER@")
set(SCENARIO "@PROJECT_SOURCE_DIR@/scenarios/paper/example-3-2.json")
]] @ONLY)
add_test(NAME package.consumer
         COMMAND ${CMAKE_COMMAND} -DSETTINGS=${dir}/package_settings.cmake -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
# COST: long (an install and a small build, about 15 s), so a fresh build
# folder starts it early: after amase.build and the two live-link flights
# (tests/amase/CMakeLists.txt, COSTs 1000, 900 and 800).
set_tests_properties(package.consumer PROPERTIES LABELS package COST 500 TIMEOUT 900)
