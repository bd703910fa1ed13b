# Sources are globbed so that adding a file needs no edit here.
file(GLOB tessera_device_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/detail/*.cpp)
add_library(tessera_device STATIC ${tessera_device_sources})
target_include_directories(tessera_device PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tessera_device PUBLIC Eigen3::Eigen)

# What build this is (device/build_info.hpp): the version and build type at
# configure time, the commit at every build.
set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(tessera_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${generated}/tessera_commit.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/commit.cmake
  BYPRODUCTS ${generated}/tessera_commit.hpp)
add_dependencies(tessera_device tessera_commit)
target_include_directories(tessera_device PRIVATE ${generated})
target_compile_definitions(tessera_device PRIVATE
  TESSERA_VERSION="${PROJECT_VERSION}" TESSERA_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/build_info.cpp PROPERTIES
  OBJECT_DEPENDS ${generated}/tessera_commit.hpp)
