find_package(pugixml REQUIRED)
spaplan_add_test(test_interop
  SOURCES test_import.cpp test_lmcp.cpp test_routing.cpp test_lmcp_wire.cpp
  LIBS spaplan::interop spaplan::bnb GeographicLib::GeographicLib pugixml::pugixml fmt::fmt)

# The command line on the UxAS examples.
set(UXAS ${PROJECT_SOURCE_DIR}/scenarios/uxas)
set(UXAS_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${UXAS_WORK})
function(spaplan_uxas_cli_test name)
  cmake_parse_arguments(T "" "EXIT;ERR_HAS;OUT_HAS" "ARGS" ${ARGN})
  # Escaped, so add_test passes the list as one -D argument.
  string(REPLACE ";" "\\;" args "${T_ARGS}")
  set(defs -DEXE=$<TARGET_FILE:spaplan> "-DARGS=${args}" -DEXIT=${T_EXIT} -DWORKDIR=${UXAS_WORK})
  if(DEFINED T_ERR_HAS)
    list(APPEND defs "-DERR_HAS=${T_ERR_HAS}")
  endif()
  if(DEFINED T_OUT_HAS)
    list(APPEND defs "-DOUT_HAS=${T_OUT_HAS}")
  endif()
  add_test(NAME cli.uxas.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
endfunction()

spaplan_uxas_cli_test(import EXIT 0 ARGS import-uxas ${UXAS}/firefight -o firefight.json
                      ERR_HAS "warning: PointSearchTask 1014")
spaplan_uxas_cli_test(import_stdout EXIT 0 ARGS import-uxas ${UXAS}/waterway-search OUT_HAS "\"dot\": \"assignment\"")
spaplan_uxas_cli_test(solve_json EXIT 0 ARGS solve firefight.json -q --lmcp firefight-from-json.xml)
set_tests_properties(cli.uxas.solve_json PROPERTIES DEPENDS cli.uxas.import)
spaplan_uxas_cli_test(solve_dir EXIT 0 ARGS solve ${UXAS}/firefight --lmcp firefight-response.xml -o firefight-plan.json
                      OUT_HAS "status optimal")
spaplan_uxas_cli_test(verify_dir EXIT 0 ARGS verify ${UXAS}/firefight firefight-plan.json OUT_HAS "valid")
set_tests_properties(cli.uxas.verify_dir PROPERTIES DEPENDS cli.uxas.solve_dir)
# The timing examples (`~` and windows in UxAS's prefix syntax) import,
# solve and verify.
foreach(dir temporal-test-1 temporal-test-2 temporal-test-3 temporal-test-4 heatmap-temporal)
  spaplan_uxas_cli_test(solve_${dir} EXIT 0 ARGS solve ${UXAS}/${dir} -q -o ${dir}-plan.json)
  spaplan_uxas_cli_test(verify_${dir} EXIT 0 ARGS verify ${UXAS}/${dir} ${dir}-plan.json OUT_HAS "valid")
  set_tests_properties(cli.uxas.verify_${dir} PROPERTIES DEPENDS cli.uxas.solve_${dir})
endforeach()
spaplan_uxas_cli_test(not_uxas EXIT 2 ARGS import-uxas ${PROJECT_SOURCE_DIR}/scenarios/paper
                      ERR_HAS "no *.xml files (expected UxAS LMCP messages)")

# Dubins travel: the plan verifies against the same travel model.
spaplan_uxas_cli_test(solve_dubins EXIT 0 ARGS solve ${UXAS}/assign-tasks --travel dubins -q -o assign-dubins.json)
spaplan_uxas_cli_test(verify_dubins EXIT 0 ARGS verify ${UXAS}/assign-tasks assign-dubins.json --travel dubins
                      OUT_HAS "valid")
set_tests_properties(cli.uxas.verify_dubins PROPERTIES DEPENDS cli.uxas.solve_dubins)

# Byte for byte against AMASE's lmcplib.jar (LmcpJava.java, compiled by the
# test). Its own main exits 77 without a JDK or an AMASE tree: skipped.
add_executable(test_lmcp_java test_lmcp_java.cpp)
target_link_libraries(test_lmcp_java PRIVATE Catch2::Catch2 spaplan_warnings spaplan::interop spaplan::bnb pugixml::pugixml)
target_compile_definitions(test_lmcp_java PRIVATE SPAPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME interop.lmcp_java COMMAND test_lmcp_java)
set_tests_properties(interop.lmcp_java PROPERTIES SKIP_RETURN_CODE 77 LABELS amase)
