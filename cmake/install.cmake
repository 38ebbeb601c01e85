# `cmake --install build --prefix P`: the CLI, the library and its public headers, a CMake package
# (find_package(fracdem) gives fracdem::fracdem with its dependencies found) and a pkg-config file.
include(CMakePackageConfigHelpers)

install(TARGETS fracdem EXPORT fracdemTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/fracdem DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_BINARY_DIR}/generated/fracdem/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fracdem)

set(FRACDEM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/fracdem)
install(EXPORT fracdemTargets NAMESPACE fracdem:: DESTINATION ${FRACDEM_CMAKE_DIR})
set(FRACDEM_WITH_MPI ${FRACDEM_HAVE_MPI})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/fracdemConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/generated/fracdemConfig.cmake INSTALL_DESTINATION ${FRACDEM_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/generated/fracdemConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/generated/fracdemConfig.cmake ${CMAKE_BINARY_DIR}/generated/fracdemConfigVersion.cmake
        DESTINATION ${FRACDEM_CMAKE_DIR})

# pkg-config: a static library, so its dependencies' flags travel with it
if(FRACDEM_HAVE_MPI)
  set(FRACDEM_PC_REQUIRES "fmt yaml-cpp ompi-cxx")
else()
  set(FRACDEM_PC_REQUIRES "fmt yaml-cpp")
endif()
# (its prefix found from where the file lies, so that --prefix at install time holds)
file(RELATIVE_PATH FRACDEM_PC_UP /p/${CMAKE_INSTALL_LIBDIR}/pkgconfig /p)
configure_file(${PROJECT_SOURCE_DIR}/cmake/fracdem.pc.in ${CMAKE_BINARY_DIR}/generated/fracdem.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/generated/fracdem.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
