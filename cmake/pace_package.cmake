# Pace as a package: its compiler settings applied to its own targets only, and the install
# rules that make find_package(pace CONFIG) work (cmake/paceConfig.cmake.in).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The libraries an application links, by their exported names (pace::NAME).
set(PACE_EXPORTED_TARGETS pace_core pace_config pace_passes pace_assets pace_capture pace_compare pace_shaders pace_window
                          pace_gl pace_vk pace_pace)

# pace_options (warnings as errors, sanitizers) on every library and executable defined under
# DIR: linked privately and only in the build tree, so neither an application that adds Pace
# as a subdirectory nor one that uses the installed package inherits them.
function(pace_apply_options dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    if(type MATCHES "^(STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY|EXECUTABLE)$")
      target_link_libraries(${t} PRIVATE $<BUILD_INTERFACE:pace_options>)
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(d IN LISTS subdirs)
    pace_apply_options(${d})
  endforeach()
endfunction()

# A library's public headers: its include/ folder while building, include/ once installed.
function(pace_public_headers target dir)
  get_target_property(type ${target} TYPE)
  set(scope PUBLIC)
  if(type STREQUAL "INTERFACE_LIBRARY")
    set(scope INTERFACE)
  endif()
  target_include_directories(${target} ${scope} $<BUILD_INTERFACE:${dir}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(PACE_INSTALL)
    install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h" PATTERN "*.hpp" PATTERN "*.inc")
  endif()
endfunction()

function(pace_install_package)
  foreach(t IN LISTS PACE_EXPORTED_TARGETS)
    string(REGEX REPLACE "^pace_" "" name ${t})
    set_target_properties(${t} PROPERTIES EXPORT_NAME ${name})
  endforeach()
  install(TARGETS ${PACE_EXPORTED_TARGETS} EXPORT pace_targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set(dest ${CMAKE_INSTALL_LIBDIR}/cmake/pace)
  install(EXPORT pace_targets NAMESPACE pace:: FILE pace-targets.cmake DESTINATION ${dest})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/paceConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/paceConfig.cmake INSTALL_DESTINATION ${dest})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/paceConfigVersion.cmake COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/paceConfig.cmake ${PROJECT_BINARY_DIR}/paceConfigVersion.cmake DESTINATION ${dest})
endfunction()
