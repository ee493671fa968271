find_package(pugixml REQUIRED)
spaplan_add_test(test_interop
  SOURCES test_import.cpp test_import_tasks.cpp test_lmcp.cpp test_lmcp_wire.cpp test_amase_files.cpp
  LIBS spaplan::interop spaplan::bnb GeographicLib::GeographicLib pugixml::pugixml fmt::fmt)

# The command line on the UxAS examples.
set(UXAS ${PROJECT_SOURCE_DIR}/scenarios/uxas)
set(UXAS_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${UXAS_WORK})
function(spaplan_uxas_cli_test name)
  spaplan_check_cli(${name} PREFIX cli.uxas WORKDIR ${UXAS_WORK} ${ARGN})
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

# The OpenUxAS examples (scenarios/uxas/<example>/MessagesToSend, their cfg
# beside): each imports, solves with UxAS's own settings (the cfg's MINMAX
# and NumberNodesMaximum, a bounded time) and verifies.
set(OPENUXAS_EXAMPLES 00_Template 02_Example_WaterwaySearch 02a_Ada_WaterwaySearch 02b_Double_WaterwaySearch
    02c_Ada_ARV_RA_WaterwaySearch 02d_Ada_WPM_WaterwaySearch 03_Example_DistributedCooperation 05_AssignTasks
    05a_Ada_AssignTasks 06_AutomationDiagram 08_ExampleSparkService 99_Tasks-AngledAreaSearchTask 99_Tasks-BlockadeTask
    99_Tasks-CmasiAreaSearchTask-Circle 99_Tasks-CmasiAreaSearchTask-Polygon 99_Tasks-CmasiAreaSearchTask-Rectangle
    99_Tasks-CmasiLineSearchTask 99_Tasks-CmasiPointSearchTask 99_Tasks-CommRelayTask 99_Tasks-CordonTask
    99_Tasks-EscortTask 99_Tasks-ImpactLineSearchTask 99_Tasks-ImpactPointSearchTask 99_Tasks-LoiterTask
    99_Tasks-MultiVehicleWatchTask 99_Tasks-MustFlyTask 99_Tasks-PatternSearchTask 99_Tasks-RendezvousTask
    99_Tasks-WatchTask)
foreach(ex ${OPENUXAS_EXAMPLES})
  spaplan_uxas_cli_test(openuxas_solve_${ex} EXIT 0 ARGS solve ${UXAS}/${ex}/MessagesToSend --method bnb --time-limit 30
                        -o ${ex}-plan.json OUT_HAS "scenario ${ex}  method bnb  objective minmax")
  spaplan_uxas_cli_test(openuxas_verify_${ex} EXIT 0 ARGS verify ${UXAS}/${ex}/MessagesToSend ${ex}-plan.json
                        OUT_HAS "valid")
  set_tests_properties(cli.uxas.openuxas_verify_${ex} PROPERTIES DEPENDS cli.uxas.openuxas_solve_${ex})
endforeach()
# NumberNodesMaximum 0 is UxAS's "stop at the first complete assignment":
# the node limit, so no `optimal` is claimed for 06's 20 tasks.
spaplan_uxas_cli_test(openuxas_node_limit EXIT 0 ARGS solve ${UXAS}/06_AutomationDiagram/MessagesToSend --time-limit 30
                      ERR_HAS "note: node limit 0 from the UxAS cfg's NumberNodesMaximum")
spaplan_uxas_cli_test(openuxas_node_limit_status EXIT 0 ARGS solve ${UXAS}/06_AutomationDiagram/MessagesToSend
                      --time-limit 30 OUT_HAS "status node_limit")
spaplan_uxas_cli_test(openuxas_cfg_none EXIT 0 ARGS solve ${UXAS}/99_Tasks-LoiterTask/MessagesToSend --uxas-cfg none
                      -q --json OUT_HAS "\"objective\": \"cumulative\"")
spaplan_uxas_cli_test(openuxas_import_note EXIT 0 ARGS import-uxas ${UXAS}/06_AutomationDiagram/MessagesToSend
                      ERR_HAS "its NumberNodesMaximum 0 is `spaplan solve --node-limit 0`")
spaplan_uxas_cli_test(openuxas_import_name EXIT 0 ARGS import-uxas ${UXAS}/06_AutomationDiagram/MessagesToSend
                      OUT_HAS "\"name\": \"06_AutomationDiagram\"")
spaplan_uxas_cli_test(openuxas_request EXIT 0 ARGS import-uxas ${UXAS}/99_Tasks-BlockadeTask/MessagesToSend
                      --request AutomationRequest_PointSearch.xml OUT_HAS "\"id\": \"200\"")
spaplan_uxas_cli_test(openuxas_bad_request EXIT 2 ARGS import-uxas ${UXAS}/99_Tasks-BlockadeTask/MessagesToSend
                      --request Nope.xml ERR_HAS "--request Nope.xml: no automation request in a file of that name")
# A cfg given for a folder that has none beside it (copied from
# ../shared/uxas-runs/firefight): its MINMAX and NumberNodesMaximum 10000.
spaplan_uxas_cli_test(uxas_cfg_import EXIT 0 ARGS import-uxas ${UXAS}/firefight
                      --uxas-cfg ${PROJECT_SOURCE_DIR}/scenarios/uxas-runs/firefight/cfg.xml
                      OUT_HAS "\"objective\": \"minmax\"")
spaplan_uxas_cli_test(uxas_cfg_solve EXIT 0 ARGS solve ${UXAS}/firefight --time-limit 30
                      --uxas-cfg ${PROJECT_SOURCE_DIR}/scenarios/uxas-runs/firefight/cfg.xml
                      ERR_HAS "note: node limit 10000 from the UxAS cfg's NumberNodesMaximum")
spaplan_uxas_cli_test(uxas_cfg_missing EXIT 2 ARGS import-uxas ${UXAS}/firefight --uxas-cfg no-such-cfg.xml
                      ERR_HAS "no-such-cfg.xml")
# A malformed TaskRelationships fails the import, located in the request.
spaplan_uxas_cli_test(bad_relationships EXIT 2 ARGS import-uxas ${CMAKE_CURRENT_SOURCE_DIR}/data/bad-relationships
                      ERR_HAS "AutomationRequest.xml:4:3: TaskRelationships:1:11: error:")
# A plan solved for one request of several verifies with the same --request.
spaplan_uxas_cli_test(openuxas_request_solve EXIT 0 ARGS solve ${UXAS}/99_Tasks-BlockadeTask/MessagesToSend
                      --request AutomationRequest_PointSearch.xml -q -o blockade-point.json)
spaplan_uxas_cli_test(openuxas_request_verify EXIT 0 ARGS verify ${UXAS}/99_Tasks-BlockadeTask/MessagesToSend
                      blockade-point.json --request AutomationRequest_PointSearch.xml OUT_HAS "valid")
set_tests_properties(cli.uxas.openuxas_request_verify PROPERTIES DEPENDS cli.uxas.openuxas_request_solve)

# Byte for byte against AMASE's lmcplib.jar (LmcpJava.java, compiled by the
# test). Its own main exits 77 without a JDK or an AMASE tree: skipped.
add_executable(test_lmcp_java test_lmcp_java.cpp)
target_link_libraries(test_lmcp_java PRIVATE Catch2::Catch2 spaplan_warnings spaplan::interop spaplan::bnb pugixml::pugixml)
# The test-support headers, not its Catch2 main.
target_include_directories(test_lmcp_java PRIVATE $<TARGET_PROPERTY:spaplan_test_support,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(test_lmcp_java PRIVATE SPAPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME interop.lmcp_java COMMAND test_lmcp_java)
set_tests_properties(interop.lmcp_java PROPERTIES SKIP_RETURN_CODE 77 LABELS amase)
