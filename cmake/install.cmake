# The installed package (docs/api.md, "Installing"): `cmake --install build
# --prefix P` puts under P the public headers of every library, the static
# libraries, the `spaplan` executable and lib/cmake/spaplan, whose
# spaplanConfig.cmake gives find_package(spaplan) the targets spaplan::spaplan
# (the API, api/), spaplan::cli (the command line as a function, app/) and
# spaplan::NAME for each folder library NAME. Included from the root
# CMakeLists.txt after every folder.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Every folder library, in link order: the API's and the CLI's dependencies,
# public and private (a static library's private dependencies are still
# linked by its users, so they are exported too). A library missing here is
# an error of `cmake --install` ("requires target ... not in any export set").
set(SPAPLAN_INSTALLED_LIBRARIES spec mission schedule bnb lns interop render flight solvers colgen formulation pipeline
                                bench replan service api)
foreach(lib IN LISTS SPAPLAN_INSTALLED_LIBRARIES)
  set_target_properties(spaplan_${lib} PROPERTIES EXPORT_NAME ${lib})
  # The headers are C++20: a consumer compiles them as such.
  target_compile_features(spaplan_${lib} INTERFACE cxx_std_20)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${lib}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
# What a consumer links: spaplan::spaplan (api/) and spaplan::cli (app/).
set_target_properties(spaplan_api PROPERTIES EXPORT_NAME spaplan)
set_target_properties(spaplan_app_lib PROPERTIES EXPORT_NAME cli OUTPUT_NAME spaplan_cli)
target_compile_features(spaplan_app_lib INTERFACE cxx_std_20)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/app/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

list(TRANSFORM SPAPLAN_INSTALLED_LIBRARIES PREPEND spaplan_ OUTPUT_VARIABLE spaplan_installed_targets)
install(TARGETS ${spaplan_installed_targets} spaplan_app_lib EXPORT spaplanTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS spaplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

set(SPAPLAN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/spaplan)
install(EXPORT spaplanTargets NAMESPACE spaplan:: DESTINATION ${SPAPLAN_CMAKE_DIR})

# The config finds again what the exported targets name: OMPL only when
# this build used it (mission/ then defines SPAPLAN_HAVE_OMPL).
get_target_property(spaplan_mission_defs spaplan_mission INTERFACE_COMPILE_DEFINITIONS)
if("SPAPLAN_HAVE_OMPL" IN_LIST spaplan_mission_defs)
  set(SPAPLAN_WITH_OMPL ON)
else()
  set(SPAPLAN_WITH_OMPL OFF)
endif()
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/spaplanConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/spaplanConfig.cmake INSTALL_DESTINATION ${SPAPLAN_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/spaplanConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/spaplanConfig.cmake ${PROJECT_BINARY_DIR}/spaplanConfigVersion.cmake
        DESTINATION ${SPAPLAN_CMAKE_DIR})
