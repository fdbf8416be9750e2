# Pace as a package: its compiler settings applied to its own targets only, and the install
# rules that make find_package(pace CONFIG) work (cmake/paceConfig.cmake.in).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The libraries an application links, by their exported names (pace::NAME), each a component of
# the package with the components it links and the dependencies it needs found: an application
# that asks for COMPONENTS gl finds OSMesa, EGL, GLFW and glslang, not Vulkan or tinygltf.
#   NAME:COMPONENTS IT NEEDS:WHAT paceConfig.cmake finds for it (NAME[@ARG]: find_dependency(NAME
#   ARG); pkg-NAME: a pkg-config module)
set(PACE_COMPONENTS
  "base::TBB,glm,pkg-stb"
  "stream:base:"
  "device:stream:"
  "frame:device:"
  "composite:frame:"
  "compare:base:nlohmann_json@3"
  "window:base:pkg-glfw3"
  "shaders:device:Threads,glslang@CONFIG"
  "config:frame:nlohmann_json@3"
  "passes:composite,config:pkg-stb"
  "assets:passes:tinyobjloader,meshoptimizer,TinyGLTF"
  "capture:frame,config:nlohmann_json@3"
  "gl:device,shaders,window:pkg-osmesa,pkg-egl,pkg-glfw3"
  "vk:device,shaders,window:Vulkan,pkg-glfw3"
  "pace:frame,composite,passes,config,assets:")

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
  set(dest ${CMAKE_INSTALL_LIBDIR}/cmake/pace)
  set(PACE_COMPONENT_TABLE "")
  foreach(entry IN LISTS PACE_COMPONENTS)
    string(REPLACE ":" ";" parts "${entry}")
    list(GET parts 0 name)
    set_target_properties(pace_${name} PROPERTIES EXPORT_NAME ${name})
    install(TARGETS pace_${name} EXPORT pace_${name}_targets
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
            LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
            INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
    install(EXPORT pace_${name}_targets NAMESPACE pace:: FILE pace-${name}-targets.cmake DESTINATION ${dest})
    string(APPEND PACE_COMPONENT_TABLE "  \"${entry}\"\n")
  endforeach()
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/paceConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/paceConfig.cmake INSTALL_DESTINATION ${dest})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/paceConfigVersion.cmake COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/paceConfig.cmake ${PROJECT_BINARY_DIR}/paceConfigVersion.cmake DESTINATION ${dest})
endfunction()
