file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(tessera ${app_sources})
target_include_directories(tessera PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(tessera PRIVATE tessera_io CLI11::CLI11)
