# Installing the libraries: `cmake --install build --prefix P` puts the headers in P/include, the
# static libraries in P/lib and a package config in P/lib/cmake/fuzzysmc, so that another project's
#   find_package(fuzzysmc [0.1] [REQUIRED] [COMPONENTS core io identification tuning])
# gives fsmc::core, fsmc::io, fsmc::identification and fsmc::tuning (no COMPONENTS: every one that
# was installed).
#
# Each library is one component: its own exported-targets file, loaded after the components it
# links and after the find_dependency() calls of the packages it links. Those are all of its
# packages, the PRIVATE ones too, because the libraries are static: a consumer's link line needs
# libceres for fsmc::identification even though none of its headers names Ceres. So a consumer of
# fsmc::core alone needs Eigen and the Boost headers and nothing else.
#
# fsmc_find_package() is the one place a library's dependency is written: it finds the package for
# this build and records it for that library's component in the installed config.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(FSMC_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/fuzzysmc)

# fsmc_find_package(<component> <package> [arguments...]): find_package(<package> arguments...
# REQUIRED) now, and find_dependency(<package> arguments...) in the installed config before the
# targets of <component>. A macro, so that the package's variables reach the caller as
# find_package's would.
macro(fsmc_find_package component package)
  find_package(${package} ${ARGN} REQUIRED)
  string(JOIN " " _fsmc_dependency ${package} ${ARGN})
  set_property(GLOBAL APPEND PROPERTY FSMC_DEPENDENCIES_${component} "${_fsmc_dependency}")
  unset(_fsmc_dependency)
endmacro()

# fsmc_install_library(<target> <component>): installs the static library <target> as
# fsmc::<component> with the headers of ${CMAKE_CURRENT_SOURCE_DIR}/include.
function(fsmc_install_library target component)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${component})
  install(TARGETS ${target} EXPORT fuzzysmc-${component}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          FILES_MATCHING PATTERN "*.hpp")
  install(EXPORT fuzzysmc-${component} NAMESPACE fsmc:: FILE fuzzysmc-${component}-targets.cmake
          DESTINATION ${FSMC_INSTALL_CMAKEDIR})
  set_property(GLOBAL APPEND PROPERTY FSMC_COMPONENTS ${component})
  set_property(GLOBAL PROPERTY FSMC_TARGET_${component} ${target})
endfunction()

# fsmc_install_package_config(): after every library, writes fuzzysmcConfig.cmake (for each
# component, in the order they were added, which is the order they link in: the components it
# links, its find_dependency calls and its targets file) and the version file.
function(fsmc_install_package_config)
  get_property(components GLOBAL PROPERTY FSMC_COMPONENTS)
  set(requires_lines "")
  set(loaders "")
  set(seen "")
  foreach(component IN LISTS components)
    # The components it links: its link items named fsmc::<component>, which must come earlier.
    get_property(target GLOBAL PROPERTY FSMC_TARGET_${component})
    get_target_property(links ${target} LINK_LIBRARIES)
    set(requires "")
    foreach(link IN LISTS links)
      if(link MATCHES "^fsmc::([a-z_]+)$")
        if(NOT CMAKE_MATCH_1 IN_LIST seen)
          message(FATAL_ERROR "fsmc::${component} links fsmc::${CMAKE_MATCH_1}, which is not installed before it")
        endif()
        list(APPEND requires ${CMAKE_MATCH_1})
      endif()
    endforeach()
    string(APPEND requires_lines "set(_fsmc_requires_${component} ${requires})\n")
    string(APPEND loaders "if(\"${component}\" IN_LIST _fsmc_load)\n")
    get_property(dependencies GLOBAL PROPERTY FSMC_DEPENDENCIES_${component})
    foreach(dependency IN LISTS dependencies)
      string(APPEND loaders "  find_dependency(${dependency})\n")
    endforeach()
    string(APPEND loaders "  include(\"\${CMAKE_CURRENT_LIST_DIR}/fuzzysmc-${component}-targets.cmake\")\n"
                          "  set(fuzzysmc_${component}_FOUND TRUE)\n"
                          "endif()\n")
    list(APPEND seen ${component})
  endforeach()
  set(FSMC_CONFIG_COMPONENTS "${components}")
  set(FSMC_CONFIG_REQUIRES "${requires_lines}")
  set(FSMC_CONFIG_LOADERS "${loaders}")
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/fuzzysmcConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/fuzzysmcConfig.cmake
                                INSTALL_DESTINATION ${FSMC_INSTALL_CMAKEDIR})
  # 0.x: a minor version may change the API, so only the same 0.minor is compatible.
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/fuzzysmcConfigVersion.cmake
                                   VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/fuzzysmcConfig.cmake ${PROJECT_BINARY_DIR}/fuzzysmcConfigVersion.cmake
          DESTINATION ${FSMC_INSTALL_CMAKEDIR})
endfunction()
