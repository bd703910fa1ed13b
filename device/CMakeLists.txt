# Sources are globbed so that adding a file needs no edit here.
file(GLOB tessera_device_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/detail/*.cpp)
add_library(tessera_device STATIC ${tessera_device_sources})
target_include_directories(tessera_device PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tessera_device PUBLIC Eigen3::Eigen)
